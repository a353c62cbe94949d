// The HTML report of a rig fit (`dampsel fit --html`): the record, the
// fitted reference and its verdict, measured against fitted deflection over
// time, and the measured force against the fitted damper law (at the
// measured deflection velocity).
#pragma once

#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "rig/fit.h"
#include "rig/record.h"

namespace dampsel::report {

struct FitReportInputs {
  std::string title;                                      // "rig run 3 'pass 1', asymmetric reference"
  std::vector<std::pair<std::string, std::string>> rows;  // the record and the options, name → value
  double window_s = 4.0;                                  // the deflection trace drawn: the middle of the record
};

void WriteFitHtml(const rig::RigRecord& record, const rig::ReferenceFit& fit, const FitReportInputs& inputs,
                  std::ostream& out);

}  // namespace dampsel::report
