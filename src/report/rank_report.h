// The HTML report of a ranking (`dampsel rank --html FILE`): the inputs, the
// ranked list with every verdict, and the pictures an engineer reads a damper
// choice from: the leaders' force–velocity curves (dashed beyond the measured
// speeds), the comfort/road front beside the ideal damper's, the metrics per
// scenario, the damper-velocity distribution on each random road against
// each curve's measured range, and the transmissibilities of the leaders.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "rank/rank.h"

namespace dampsel::report {

struct RankReportInputs {
  sim::RideVehicle vehicle;
  std::vector<rank::Scenario> scenarios;
  /// name → value rows: weights, limits, catalogue and its SHA-256, version.
  std::vector<std::pair<std::string, std::string>> settings;
  int plotted = 5;  // candidates drawn in the plots (the first feasible ones, else the first ones)
};

void WriteRankHtml(const rank::RankResult& result, const RankReportInputs& inputs, std::ostream& out);

}  // namespace dampsel::report
