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
#include "report/rank_output.h"

namespace dampsel::report {

/// The report of `result`, from the run's inputs (its vehicle, scenarios and
/// settings rows); the plots draw the first five feasible candidates, else
/// the first five.
void WriteRankHtml(const rank::RankResult& result, const RankRunInputs& inputs, std::ostream& out);

}  // namespace dampsel::report
