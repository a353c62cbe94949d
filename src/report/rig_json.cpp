#include "report/rig_json.h"

namespace dampsel::rig {

void to_json(Json& j, const ReferenceFit& f) {
  j = {{"model", ToString(f.model)}};
  for (const auto& p : f.parameters) {
    j[p.name] = p.value;
    j[p.name + "_stderr"] = p.stderr_value;
  }
  j["cost"] = f.cost;
  j["termination"] = f.termination;
  j["converged"] = f.converged;
  j["usable"] = f.usable;
  if (!f.usable) j["unusable_reason"] = f.unusable_reason;
  j["iterations"] = f.iterations;
  j["rms_error_m"] = f.rms_error_m;
  j["relative_rms_error"] = f.relative_rms_error;
  j["covariance_available"] = f.covariance_available;
  if (!f.covariance_note.empty()) j["covariance_note"] = f.covariance_note;
}

void to_json(Json& j, const MatchCandidate& c) {
  j = {{"damper_id", c.damper.value},
       {"damper", c.damper_name},
       {"setting", c.setting},
       {"optimized", c.optimized},
       {"distance_N", c.distance_N},
       {"relative_distance", c.relative_distance},
       {"max_difference_N", c.max_difference_N},
       {"extrapolated_fraction", c.extrapolated_fraction}};
}

}  // namespace dampsel::rig
