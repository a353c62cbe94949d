// The HTML report of one ride (`dampsel ride --html`, time method): the
// inputs and metrics, and the time traces — body acceleration with its
// ISO 2631-1 Wk-weighted form, the working space against the travel, and
// the dynamic tyre force against the static load (below it, the wheel lifts).
#pragma once

#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "sim/ride_simulation.h"

namespace dampsel::report {

struct RideReportInputs {
  std::string title;                                      // "Öhlins TTX25 … on iso8608:C at 20 m/s"
  std::vector<std::pair<std::string, std::string>> rows;  // inputs and metrics, name → value (as the text table)
  std::vector<double> weighted_accel_mps2;                // Wk-weighted body acceleration, one per sample
  double travel_m = 0.0, static_load_N = 0.0;
  double start_s = 0.0;  // the traces drawn start here (after the lead-in)
  double window_s = 4.0;
};

void WriteRideHtml(const sim::RideTrace& trace, const RideReportInputs& inputs, std::ostream& out);

}  // namespace dampsel::report
