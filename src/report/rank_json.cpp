#include "report/rank_json.h"

#include <cmath>
#include <stdexcept>

namespace dampsel {

using report::Get;
using report::Num;

namespace damper {

void to_json(Json& j, const Curve& c) {
  for (const BranchKind k : {BranchKind::kCompression, BranchKind::kRebound}) {
    j[ToString(k)] = {{"speed_mps", c.branch(k).speed_mps()}, {"force_N", c.branch(k).force_N()}};
  }
}

void from_json(const Json& j, Curve& c) {
  auto branch = [&j](BranchKind k) {
    const Json& b = j.at(ToString(k));
    return Branch(b.at("speed_mps").get<std::vector<double>>(), b.at("force_N").get<std::vector<double>>());
  };
  c.compression = branch(BranchKind::kCompression);
  c.rebound = branch(BranchKind::kRebound);
}

}  // namespace damper

namespace rank {

void to_json(Json& j, const ScenarioScore& s) {
  j = {{"aw_mps2", s.aw_mps2},
       {"dlc", s.dlc},
       {"rel_rms_m", s.rel_rms_m},
       {"liftoff_probability", s.liftoff_probability},
       {"linearized_rate_Nspm", s.linearized_rate_Nspm},
       {"linearization_converged", s.linearization_converged},
       {"rel_peak_m", s.rel_peak_m},
       {"bump", s.bump},
       {"extrapolated_fraction", s.extrapolated_fraction},
       {"damper_velocity_rms_mps", s.damper_velocity_rms_mps}};
}

void from_json(const Json& j, ScenarioScore& s) {
  s.aw_mps2 = Num(j, "aw_mps2");
  s.dlc = Num(j, "dlc");
  s.rel_rms_m = Num(j, "rel_rms_m");
  s.liftoff_probability = Num(j, "liftoff_probability");
  s.linearized_rate_Nspm = Num(j, "linearized_rate_Nspm");
  s.linearization_converged = Get(j, "linearization_converged", false);
  s.rel_peak_m = Num(j, "rel_peak_m");
  s.bump = Get(j, "bump", false);
  s.extrapolated_fraction = Num(j, "extrapolated_fraction");
  s.damper_velocity_rms_mps = Num(j, "damper_velocity_rms_mps");
}

void to_json(Json& j, const Score& s) {
  j = {{"comfort_index", s.comfort_index},
       {"road_index", s.road_index},
       {"cost", s.cost},
       {"penalized", s.penalized},
       {"feasible", s.feasible},
       {"violated", s.violated},
       {"worst_violation", s.worst_violation},
       {"extrapolated_fraction", s.extrapolated_fraction},
       {"scenarios", s.scenarios}};
}

void from_json(const Json& j, Score& s) {
  s.comfort_index = Num(j, "comfort_index");
  s.road_index = Num(j, "road_index");
  s.cost = Num(j, "cost");
  s.penalized = Num(j, "penalized");
  s.feasible = Get(j, "feasible", false);
  s.violated = Get<std::string>(j, "violated", "");
  s.worst_violation = Num(j, "worst_violation");
  s.extrapolated_fraction = Num(j, "extrapolated_fraction");
  s.scenarios = Get(j, "scenarios", std::vector<ScenarioScore>{});
}

void to_json(Json& j, const TimeDomainCheck& t) {
  j = {{"aw_mps2_worst", t.aw_mps2},           {"dlc_worst", t.dlc},
       {"rel_peak_m", t.rel_peak_m},           {"liftoff_fraction_worst", t.liftoff_fraction},
       {"bump_rel_peak_m", t.bump_rel_peak_m}, {"bump_aw_mps2", t.bump_aw_mps2},
       {"within_travel", t.within_travel}};
}

void from_json(const Json& j, TimeDomainCheck& t) {
  t.aw_mps2 = Num(j, "aw_mps2_worst");
  t.dlc = Num(j, "dlc_worst");
  t.rel_peak_m = Num(j, "rel_peak_m");
  t.liftoff_fraction = Num(j, "liftoff_fraction_worst");
  t.bump_rel_peak_m = Num(j, "bump_rel_peak_m");
  t.bump_aw_mps2 = Num(j, "bump_aw_mps2");
  t.within_travel = Get(j, "within_travel", false);
}

void to_json(Json& j, const Verification& v) {
  j = {{"controller", ToString(v.controller)},
       {"emulation_error", v.emulation_error_pct / 100.0},
       {"emulation_error_pct", v.emulation_error_pct},
       {"accel_error_pct", v.accel_error_pct},
       {"accel_error_wk_pct", v.accel_error_wk_pct},
       {"rel_error_pct", v.rel_error_pct},
       {"peak_actuator_force_N", v.peak_actuator_force_N},
       {"rms_actuator_force_N", v.rms_actuator_force_N},
       {"peak_actuator_power_W", v.peak_actuator_power_W},
       {"emulatable", v.emulatable}};
  if (!v.emulatable) j["limit_broken"] = v.limit_broken;
  if (v.lead_ratio > 0.0) j["lead_ratio"] = v.lead_ratio;
  if (!v.controller_note.empty()) j["controller_note"] = v.controller_note;
  const ActuatorRequirement& q = v.requirement;
  j["required_peak_force_N"] = q.peak_force_N;
  j["required_rms_force_N"] = q.rms_force_N;
  j["required_peak_power_W"] = q.peak_power_W;
  j["required_bandwidth_hz"] = q.bandwidth_hz;
  if (q.lead_ratio > 0.0) j["required_lead_ratio"] = q.lead_ratio;
  j["unlimited_emulation_error_pct"] = q.error_pct;
}

void from_json(const Json& j, Verification& v) {
  v.controller = VerificationControllerFromString(j.at("controller").get<std::string>());
  v.emulation_error_pct = Num(j, "emulation_error_pct");
  v.accel_error_pct = Num(j, "accel_error_pct");
  v.accel_error_wk_pct = Num(j, "accel_error_wk_pct");
  v.rel_error_pct = Num(j, "rel_error_pct");
  v.peak_actuator_force_N = Num(j, "peak_actuator_force_N");
  v.rms_actuator_force_N = Num(j, "rms_actuator_force_N");
  v.peak_actuator_power_W = Num(j, "peak_actuator_power_W");
  v.emulatable = Get(j, "emulatable", false);
  v.limit_broken = Get<std::string>(j, "limit_broken", "");
  v.lead_ratio = Get(j, "lead_ratio", 0.0);
  v.controller_note = Get<std::string>(j, "controller_note", "");
  ActuatorRequirement& q = v.requirement;
  q.peak_force_N = Num(j, "required_peak_force_N");
  q.rms_force_N = Num(j, "required_rms_force_N");
  q.peak_power_W = Num(j, "required_peak_power_W");
  q.bandwidth_hz = Num(j, "required_bandwidth_hz");
  q.lead_ratio = Get(j, "required_lead_ratio", 0.0);
  q.error_pct = Num(j, "unlimited_emulation_error_pct");
}

void to_json(Json& j, const Candidate& c) {
  j = {{"rank", c.rank > 0 ? Json(c.rank) : Json(nullptr)},
       {"damper_id", c.damper.value},
       {"damper", c.damper_name},
       {"setting", c.setting},
       {"position", c.position},
       {"optimized", c.optimized}};
  if (c.optimized) {
    j["evaluations"] = c.evaluations;
    j["starts"] = c.starts;
    j["termination"] = optimize::ToString(c.termination);
    j["continuous_position"] = c.continuous_position;
    j["continuous_text"] = c.continuous_text;
    j["adjuster_extrapolation"] = c.adjuster_extrapolation;
    j["on_measured_sweep"] = c.on_measured_sweep;
    if (!c.measured_label.empty()) j["measured_setting"] = c.measured_label;
    j["best_measured_setting"] = c.best_measured;
    j["best_measured_cost"] = c.best_measured_cost;
    j["best_measured_feasible_in_screening"] = c.best_measured_feasible;
  }
  j["extrapolated_fraction"] = c.score.extrapolated_fraction;
  j["interpolation_error_pct"] = c.interpolation_error_pct;  // null: no estimate
  j["cost"] = c.score.cost;
  j["aw_mps2"] = c.mean_aw_mps2();
  j["dlc"] = c.mean_dlc();
  j["rel_rms_m"] = c.max_rel_rms_m();
  j["zeta_compression"] = c.zeta_compression;
  j["zeta_rebound"] = c.zeta_rebound;
  j["feasible"] = c.score.feasible;
  if (!c.score.feasible) j["infeasible_reason"] = j["violated"] = c.score.violated;
  j["score"] = c.score;
  if (c.time_domain) j["time_domain"] = *c.time_domain;
  if (c.verification) j["verification"] = *c.verification;
  j["curve"] = c.curve;
}

void from_json(const Json& j, Candidate& c) {
  c.rank = j.at("rank").is_null() ? 0 : j.at("rank").get<int>();
  c.zeta_compression = Num(j, "zeta_compression");
  c.zeta_rebound = Num(j, "zeta_rebound");
  c.damper.value = j.at("damper_id").get<int64_t>();
  c.damper_name = j.at("damper").get<std::string>();
  c.setting = j.at("setting").get<std::string>();
  c.position = Get(j, "position", damper::AdjusterPosition{});
  c.optimized = Get(j, "optimized", false);
  c.evaluations = Get(j, "evaluations", 0);
  c.starts = Get(j, "starts", 0);
  c.termination = optimize::MinimizeTerminationFromString(Get<std::string>(j, "termination", "no start"));
  c.continuous_position = Get(j, "continuous_position", damper::AdjusterPosition{});
  c.continuous_text = Get<std::string>(j, "continuous_text", "");
  c.adjuster_extrapolation = Get(j, "adjuster_extrapolation", false);
  c.on_measured_sweep = Get(j, "on_measured_sweep", true);
  c.measured_label = Get<std::string>(j, "measured_setting", "");
  c.best_measured = Get<std::string>(j, "best_measured_setting", "");
  c.best_measured_cost = Num(j, "best_measured_cost");
  c.best_measured_feasible = Get(j, "best_measured_feasible_in_screening", false);
  c.interpolation_error_pct = Num(j, "interpolation_error_pct");
  c.score = j.at("score").get<Score>();
  if (j.contains("time_domain")) c.time_domain = j.at("time_domain").get<TimeDomainCheck>();
  if (j.contains("verification")) c.verification = j.at("verification").get<Verification>();
  c.curve = j.at("curve").get<damper::Curve>();
}

void to_json(Json& j, const ParetoPoint& p) {
  j = {{"damper_id", p.damper.value},       {"damper", p.damper_name},          {"setting", p.setting},
       {"optimized", p.optimized},          {"comfort_index", p.comfort_index}, {"road_index", p.road_index},
       {"comfort_weight", p.comfort_weight}};
}

void from_json(const Json& j, ParetoPoint& p) {
  p.damper.value = j.at("damper_id").get<int64_t>();
  p.damper_name = j.at("damper").get<std::string>();
  p.setting = j.at("setting").get<std::string>();
  p.optimized = Get(j, "optimized", false);
  p.comfort_index = Num(j, "comfort_index");
  p.road_index = Num(j, "road_index");
  p.comfort_weight = Num(j, "comfort_weight");
}

void to_json(Json& j, const IdealDamperResult& r) {
  const IdealDamperParameters& p = r.parameters;
  j = {{"compression_damping_Nspm", p.compression_damping_Nspm},
       {"rebound_damping_Nspm", p.rebound_damping_Nspm},
       {"knee_speed_mps", p.knee_speed_mps},
       {"high_speed_ratio", p.high_speed_ratio},
       {"cost", r.score.cost},
       {"comfort_index", r.score.comfort_index},
       {"road_index", r.score.road_index},
       {"feasible", r.score.feasible},
       {"evaluations", r.evaluations},
       {"termination", optimize::ToString(r.termination)},
       {"score", r.score}};
}

void from_json(const Json& j, IdealDamperResult& r) {
  r.parameters.compression_damping_Nspm = Num(j, "compression_damping_Nspm");
  r.parameters.rebound_damping_Nspm = Num(j, "rebound_damping_Nspm");
  r.parameters.knee_speed_mps = Num(j, "knee_speed_mps");
  r.parameters.high_speed_ratio = Num(j, "high_speed_ratio");
  r.evaluations = Get(j, "evaluations", 0);
  r.termination = optimize::MinimizeTerminationFromString(Get<std::string>(j, "termination", "no start"));
  r.score = j.at("score").get<Score>();
}

void to_json(Json& j, const TargetSpec& s) {
  Json corners = Json::array();
  for (const TargetSpec::Corner& c : s.tolerance) {
    corners.push_back({{"compression_scale", c.compression_scale},
                       {"rebound_scale", c.rebound_scale},
                       {"cost", c.cost},
                       {"feasible", c.feasible}});
  }
  j = {{"speeds_mps", s.speeds_mps},
       {"compression_N", s.compression_N},
       {"rebound_N", s.rebound_N},
       {"compression_min_N", s.compression_min_N},
       {"compression_max_N", s.compression_max_N},
       {"rebound_min_N", s.rebound_min_N},
       {"rebound_max_N", s.rebound_max_N},
       {"band_pct", s.band_pct},
       {"family_samples", s.family_samples},
       {"family_within_band", s.family_within_band},
       {"rounds", s.rounds},
       {"band_reaches_box", s.band_reaches_box},
       {"sampling", s.sampling},
       {"tolerance_pct", s.tolerance_pct},
       {"tolerance", corners},
       {"tolerance_10pct_worst_cost", s.tolerance_worst_cost}};
}

void from_json(const Json& j, TargetSpec& s) {
  using V = std::vector<double>;
  s.speeds_mps = j.at("speeds_mps").get<V>();
  s.compression_N = j.at("compression_N").get<V>();
  s.rebound_N = j.at("rebound_N").get<V>();
  s.compression_min_N = j.at("compression_min_N").get<V>();
  s.compression_max_N = j.at("compression_max_N").get<V>();
  s.rebound_min_N = j.at("rebound_min_N").get<V>();
  s.rebound_max_N = j.at("rebound_max_N").get<V>();
  s.band_pct = Num(j, "band_pct");
  s.family_samples = Get(j, "family_samples", 0);
  s.family_within_band = Get(j, "family_within_band", 0);
  s.rounds = Get(j, "rounds", 0);
  s.band_reaches_box = Get(j, "band_reaches_box", false);
  s.sampling = Get<std::string>(j, "sampling", "");
  s.tolerance_pct = Num(j, "tolerance_pct");
  s.tolerance.clear();
  for (const Json& c : Get(j, "tolerance", Json::array())) {
    s.tolerance.push_back(
        {Num(c, "compression_scale"), Num(c, "rebound_scale"), Num(c, "cost"), Get(c, "feasible", false)});
  }
  s.tolerance_worst_cost = Num(j, "tolerance_10pct_worst_cost");
}

void to_json(Json& j, const Decision& d) {
  Json ties = Json::array();
  for (const Tie& t : d.ties)
    ties.push_back(
        {{"damper_id", t.damper.value}, {"damper", t.damper_name}, {"setting", t.setting}, {"cost", t.cost}});
  j = {{"action", ToString(d.action)},
       {"damper_id", d.damper ? Json(d.damper->value) : Json(nullptr)},
       {"damper", d.damper ? Json(d.damper_name) : Json(nullptr)},
       {"setting", d.setting},
       {"position", d.position},
       {"cost", d.cost},
       {"improvement_pct", d.improvement_pct},
       {"headroom_pct", d.headroom_pct},
       {"tie_margin", Decision::kTieMargin},
       {"build_threshold", Decision::kBuildThreshold},
       {"ties", ties},
       {"reason", d.reason}};
}

void from_json(const Json& j, Decision& d) {
  d.action = ActionFromString(j.at("action").get<std::string>());
  d.damper.reset();
  if (!j.at("damper_id").is_null()) d.damper = DamperId{j.at("damper_id").get<int64_t>()};
  d.damper_name = j.at("damper").is_null() ? std::string() : j.at("damper").get<std::string>();
  d.setting = Get<std::string>(j, "setting", "");
  d.position = Get(j, "position", damper::AdjusterPosition{});
  d.cost = Num(j, "cost");
  d.improvement_pct = Num(j, "improvement_pct");
  d.headroom_pct = Num(j, "headroom_pct");
  d.ties.clear();
  for (const Json& t : j.at("ties"))
    d.ties.push_back({DamperId{t.at("damper_id").get<int64_t>()}, t.at("damper").get<std::string>(),
                      t.at("setting").get<std::string>(), Num(t, "cost")});
  d.reason = Get<std::string>(j, "reason", "");
}

void to_json(Json& j, const RigRequirement& q) {
  j = {{"force_N", q.force_N},
       {"power_W", q.power_W},
       {"bandwidth_hz", q.bandwidth_hz},
       {"target_error_pct", ActuatorRequirement::kTargetErrorPct},
       {"target_included", q.target_included},
       {"candidates_covered", q.covered},
       {"candidates_verified", q.verified}};
}

void from_json(const Json& j, RigRequirement& q) {
  q.force_N = Num(j, "force_N");
  q.power_W = Num(j, "power_W");
  q.bandwidth_hz = Num(j, "bandwidth_hz");
  q.target_included = Get(j, "target_included", false);
  q.covered = Get(j, "candidates_covered", 0);
  q.verified = Get(j, "candidates_verified", 0);
}

void to_json(Json& j, const RankResult& r) {
  j = {{"scenarios", r.scenario_names},
       {"evaluations", r.evaluations},
       {"feasible_candidates", r.feasible_candidates()},
       {"unchecked_candidates", r.unchecked_candidates},
       {"threads", r.threads},
       {"decision", r.decision},
       {"candidates", r.candidates}};
  if (r.ideal) {
    j["ideal"] = *r.ideal;
    if (r.spec) j["ideal"]["spec"] = *r.spec;
    if (r.ideal_verification) j["ideal"]["verification"] = *r.ideal_verification;
  }
  if (r.actuator_requirement) j["actuator_requirement"] = *r.actuator_requirement;
  if (!r.pareto.empty()) j["pareto"] = r.pareto;
  if (!r.ideal_front.empty()) j["ideal_front"] = r.ideal_front;
  if (r.installed) j["installed"] = *r.installed;
}

void from_json(const Json& j, RankResult& r) {
  r.scenario_names = j.at("scenarios").get<std::vector<std::string>>();
  r.evaluations = Get(j, "evaluations", 0);
  r.unchecked_candidates = Get(j, "unchecked_candidates", 0);
  r.threads = Get(j, "threads", 1);
  r.candidates = j.at("candidates").get<std::vector<Candidate>>();
  if (j.contains("ideal")) {
    const Json& ideal = j.at("ideal");
    r.ideal = ideal.get<IdealDamperResult>();
    if (ideal.contains("spec")) r.spec = ideal.at("spec").get<TargetSpec>();
    if (ideal.contains("verification")) r.ideal_verification = ideal.at("verification").get<Verification>();
  }
  if (j.contains("actuator_requirement")) r.actuator_requirement = j.at("actuator_requirement").get<RigRequirement>();
  r.pareto = Get(j, "pareto", std::vector<ParetoPoint>{});
  r.ideal_front = Get(j, "ideal_front", std::vector<ParetoPoint>{});
  if (j.contains("installed")) r.installed = j.at("installed").get<Score>();
  r.decision = j.contains("decision") ? j.at("decision").get<Decision>() : Decide(r);
}

}  // namespace rank
}  // namespace dampsel
