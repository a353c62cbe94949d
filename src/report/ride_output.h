// The result of `dampsel ride` (one damper on one road) and its text, JSON
// and time-series CSV (report/output.h).
#pragma once

#include <cstdint>
#include <optional>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "report/json.h"
#include "report/output.h"
#include "ride/metrics.h"
#include "ride/stochastic.h"
#include "road/road.h"
#include "sim/ride_simulation.h"

namespace dampsel::ride {
/// The comfort keys that `ride` and `comfort` share (aw_mps2, vdv_mps175,
/// mtvv_mps2, crest_factor, comfort_label).
void to_json(Json& j, const WeightedMetrics& m);
void from_json(const Json& j, WeightedMetrics& m);
}  // namespace dampsel::ride

namespace dampsel::report {

struct RideOutput {
  std::string damper;                 ///< what was rated, as the user named it
  std::string road;                   ///< road::RoadSpec::ToString()
  std::optional<std::uint64_t> seed;  ///< of the random road (and the record's noise), when one was drawn
  double speed_mps = 0.0, duration_s = 0.0, motion_ratio = 1.0;
  std::string method;          ///< "time" or "exact"
  std::string vehicle_caveat;  ///< cli::VehicleCaveat: the vehicle's placeholder values, if any
  ride::RideMetrics metrics;
  std::optional<ride::LinearizationSummary> linearization;  ///< the exact method's
  std::string csv_path, record_path, html_path;             ///< files also written, if any
};

void to_json(Json& j, const RideOutput& r);
void from_json(const Json& j, RideOutput& r);
void WriteText(const RideOutput& r, const TextOptions& text, std::ostream& out);

/// "iso8608:C (seed 1)": the road as the text forms name it, with the seed
/// that drew it, if any.
std::string RoadWithSeed(const std::string& road, const std::optional<std::uint64_t>& seed);

/// The metrics as the text table and the HTML report show them: label, value.
std::vector<std::pair<std::string, std::string>> RideMetricRows(const ride::RideMetrics& m, const std::string& method);

/// The time series of a simulated ride: t, road, working space, body
/// acceleration, dynamic tyre force and contact, a row per step of `dt_s`.
void WriteRideSeriesCsv(const road::RoadSignal& road, const sim::RideTrace& trace, double dt_s, std::ostream& out);

}  // namespace dampsel::report
