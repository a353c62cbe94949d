// The JSON form of a ranking (nlohmann): one to_json and one from_json per
// result type. It is what `rank --json` prints, what a stored rank run keeps
// (catalogue rank_runs.results) and what `dampsel report RUN_ID` reads back
// to draw the report again. Keys keep their written order. Non-finite numbers are written as null and read
// back as NaN.
//
// Besides the fields of each type, a candidate carries a few derived keys for
// readers of the JSON (aw_mps2, dlc, rel_rms_m over the random roads,
// emulation_error, infeasible_reason); from_json ignores them.
#pragma once

#include "damper/curve.h"
#include "rank/rank.h"
#include "report/json.h"

namespace dampsel::damper {
void to_json(Json& j, const Curve& c);
void from_json(const Json& j, Curve& c);
}  // namespace dampsel::damper

namespace dampsel::rank {

void to_json(Json& j, const ScenarioScore& s);
void from_json(const Json& j, ScenarioScore& s);
void to_json(Json& j, const Score& s);
void from_json(const Json& j, Score& s);
void to_json(Json& j, const TimeDomainCheck& t);
void from_json(const Json& j, TimeDomainCheck& t);
void to_json(Json& j, const Verification& v);
void from_json(const Json& j, Verification& v);
void to_json(Json& j, const Candidate& c);
void from_json(const Json& j, Candidate& c);
void to_json(Json& j, const ParetoPoint& p);
void from_json(const Json& j, ParetoPoint& p);
void to_json(Json& j, const IdealDamperResult& r);
void from_json(const Json& j, IdealDamperResult& r);
void to_json(Json& j, const TargetSpec& s);
void from_json(const Json& j, TargetSpec& s);
void to_json(Json& j, const Decision& d);
void from_json(const Json& j, Decision& d);
void to_json(Json& j, const RigRequirement& q);
void from_json(const Json& j, RigRequirement& q);
void to_json(Json& j, const RankResult& r);
void from_json(const Json& j, RankResult& r);

}  // namespace dampsel::rank
