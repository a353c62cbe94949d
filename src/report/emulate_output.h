// The result of `dampsel emulate` (the test vehicle emulating one damper on
// one road) with its text and JSON (report/output.h), and the time series it
// writes with --csv.
#pragma once

#include <cstdint>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "report/json.h"
#include "report/output.h"
#include "road/road.h"
#include "verify/emulation.h"

namespace dampsel::report {

struct EmulateOutput {
  std::string damper, road;
  std::optional<std::uint64_t> seed;  // of the random road and the sensor noise, when either was drawn
  double reference_stiffness_Npm = 0.0, speed_mps = 0.0, duration_s = 0.0;
  double installed_damping_Nspm = 0.0, installed_stiffness_Npm = 0.0;  // of the test vehicle
  verify::ActuatorLimits actuator;
  /// two-dof: what the controller assumes (the vehicle's Bs and the
  /// actuator's bandwidth unless told otherwise) and its feedback's gain.
  double assumed_damping_Nspm = NAN, assumed_bandwidth_hz = NAN, feedback_gain = 1.0;
  double sensor_noise = 0.0;
  /// The errors and the actuator's demand; its traces are not part of the
  /// output (they go to --csv and --html).
  verify::EmulationResult emulation;
  std::string vehicle_caveat;  // cli::VehicleCaveat: the vehicle's placeholder values, if any
  std::string csv_path, html_path;
};

/// The errors (accel_error_pct, accel_error_wk_pct, rel_error_pct) and the
/// actuator's demand at the top level.
void to_json(Json& j, const EmulateOutput& e);
void from_json(const Json& j, EmulateOutput& e);
void WriteText(const EmulateOutput& e, const TextOptions& text, std::ostream& out);

/// When the lead-ratio search rejected ratios: which one was kept and why
/// (empty otherwise), and a table of what each ratio tried gives: its
/// clipping, errors and actuator demand. The text and the HTML report print
/// both.
std::string LeadTrialsText(const verify::EmulationResult& e);
std::vector<std::string> LeadTrialsHeader();
std::vector<std::vector<std::string>> LeadTrialsRows(const verify::EmulationResult& e);

inline constexpr const char* kEmulateCsvHeader =
    "t_s,zr_m,acc_emulated_mps2,acc_reference_mps2,rel_emulated_m,rel_reference_m,actuator_force_N";
/// Time, road, emulated and reference body accelerations and deflections,
/// and the actuator force, a row per step.
void WriteEmulationSeriesCsv(const road::RoadSignal& road, const verify::EmulationResult& e, std::ostream& out);

}  // namespace dampsel::report
