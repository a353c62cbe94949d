// The HTML report of `dampsel match --html`: the fitted reference, the
// nearest catalogue dampers, their laws at the wheel against the fitted one
// (dashed where a curve runs past its measured speeds), and the record's
// velocity distribution that weights the distance.
#pragma once

#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "rig/fit.h"
#include "rig/match.h"

namespace dampsel::report {

struct MatchReportInputs {
  std::string title;                                      // "rig run 3 'pass 1', asymmetric reference"
  std::vector<std::pair<std::string, std::string>> rows;  // the options and the verdict, name → value
  int drawn = 5;                                          // candidates drawn against the reference
};

void WriteMatchHtml(const rig::ReferenceFit& fit, const rig::MatchResult& match, const MatchReportInputs& inputs,
                    std::ostream& out);

}  // namespace dampsel::report
