// The JSON of a rig fit and of a match (see report/json.h): what `fit
// --json` and `match --json` print, and (the fit) what the catalogue stores
// with the rig run.
#pragma once

#include "report/json.h"
#include "rig/fit.h"
#include "rig/match.h"

namespace dampsel::rig {

/// The model, each parameter with its standard error (name, name_stderr),
/// Ceres' outcome and the verdict.
void to_json(Json& j, const ReferenceFit& f);
void to_json(Json& j, const MatchCandidate& c);

}  // namespace dampsel::rig
