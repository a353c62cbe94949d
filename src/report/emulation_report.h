// The HTML report of one emulation (`dampsel emulate --html`): the inputs,
// the errors and the actuator's demand, and the time traces — body
// acceleration and working space of the emulating car against the passive
// car with the candidate, and the actuator force against its limit.
#pragma once

#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "verify/emulation.h"

namespace dampsel::report {

struct EmulationReportInputs {
  std::string title;                                      // "linear 1000 N·s/m on iso8608:C at 20 m/s"
  std::vector<std::pair<std::string, std::string>> rows;  // the inputs, name → value
  double force_limit_N = 0.0;
  double window_s = 4.0;  // the traces drawn: this long, around the largest acceleration error
};

void WriteEmulationHtml(const verify::EmulationResult& result, const EmulationReportInputs& inputs, std::ostream& out);

}  // namespace dampsel::report
