// The HTML report of one damper (`dampsel show ID --html FILE`): its
// provenance, every measured setting's force–velocity curve, and for an
// adjustable damper the adjuster map: the force at 0.05, 0.1 and 0.25 m/s
// against each adjuster along its measured sweep, the model between the
// measured values; for dyno runs, their force–displacement and
// force–velocity loops.
#pragma once

#include <optional>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "damper/adjustable.h"

namespace dampsel::report {

/// One dyno run's processed samples (damper::DynoResult's loops).
struct DynoLoop {
  std::string setting;
  std::vector<double> displacement_m, velocity_mps, force_N;
};

struct DamperReportInputs {
  std::string name;
  std::vector<std::pair<std::string, std::string>> facts;  // kind, source, licence, notes, adjusters …
  std::vector<damper::MeasuredSetting> settings;
  const damper::AdjustableDamper* adjustable = nullptr;  // the adjuster map, when there is a model
  std::vector<DynoLoop> dyno_runs;                       // a run with empty samples predates schema 6
};

void WriteDamperHtml(const DamperReportInputs& inputs, std::ostream& out);

}  // namespace dampsel::report
