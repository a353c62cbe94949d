#include "report/rank_output.h"

#include <algorithm>
#include <cmath>

#include "catalogue/exchange.h"
#include "common/errors.h"
#include "common/text.h"
#include "report/rank_json.h"
#include "report/table.h"
#include "ride/iso2631.h"

namespace dampsel::report {

void to_json(Json& j, const RankRunInputs& in) {
  j = Json::object();
  Json& car = j["vehicle"];
  for (auto* f = model::QuarterCarFieldsBegin(); f != model::QuarterCarFieldsEnd(); ++f)
    car[f->name] = in.vehicle.car.*(f->member);
  car["motion_ratio"] = in.vehicle.motion_ratio;
  car["travel_m"] = in.vehicle.travel_compression_m;
  j["scenarios"] = Json::array();
  j["scenario_specs"] = Json::array();
  for (const auto& x : in.scenarios) {
    j["scenarios"].push_back(x.name + " weight " + ToText(x.weight));
    j["scenario_specs"].push_back(x.ToSpec());
  }
  j["weights"] = in.weights;
  j["top"] = in.top;
  j["pareto"] = in.pareto;
  j["liftoff_max"] = in.liftoff_max;
  j["max_extrapolation"] = in.max_extrapolation;
  j["allow_adjuster_extrapolation"] = in.allow_adjuster_extrapolation;
  j["verify"] = in.verify;
  j["controller"] = in.controller;
  j["force_limit_N"] = in.force_limit_N;
  j["power_limit_W"] = in.power_limit_W;
  j["job"] = in.job;
  j["kinds"] = in.kinds.empty() ? "all" : in.kinds;
  j["actuator_bandwidth_hz"] = in.actuator_bandwidth_hz;
  j["catalogue"] = in.catalogue;
  if (!in.vehicle_caveat.empty()) j["vehicle_caveat"] = in.vehicle_caveat;
  if (!in.left_out.empty()) j["left_out"] = in.left_out;
  if (!in.settings_only.empty()) j["settings_only"] = in.settings_only;
  Json rows = Json::array();
  for (const auto& [name, value] : in.settings) rows.push_back({name, value});
  j["settings"] = rows;
}

void from_json(const Json& j, RankRunInputs& in) {
  const Json& car = j.at("vehicle");
  for (auto* f = model::QuarterCarFieldsBegin(); f != model::QuarterCarFieldsEnd(); ++f)
    in.vehicle.car.*(f->member) = car.at(f->name).get<double>();
  in.vehicle.motion_ratio = car.at("motion_ratio").get<double>();
  in.vehicle.travel_compression_m = in.vehicle.travel_extension_m = car.at("travel_m").get<double>();
  std::string specs;
  for (const auto& s : j.at("scenario_specs")) {
    if (!specs.empty()) specs += ',';
    specs += s.get<std::string>();
  }
  in.scenarios = rank::ParseScenarios(specs, /*allow_repeats=*/true);
  in.weights = Get(j, "weights", std::string());
  in.top = Get(j, "top", 0);
  in.pareto = Get(j, "pareto", 0);
  in.liftoff_max = Num(j, "liftoff_max");
  in.vehicle_caveat = Get(j, "vehicle_caveat", std::string());
  in.left_out = Get(j, "left_out", std::vector<std::string>());
  in.settings_only = Get(j, "settings_only", std::vector<std::string>());
  in.max_extrapolation = Num(j, "max_extrapolation");
  in.allow_adjuster_extrapolation = Get(j, "allow_adjuster_extrapolation", false);
  in.verify = Get(j, "verify", false);
  in.controller = Get(j, "controller", std::string());
  in.force_limit_N = Num(j, "force_limit_N");
  in.power_limit_W = Num(j, "power_limit_W");
  in.job = Get(j, "job", std::string());
  const std::string kinds = Get(j, "kinds", std::string());
  in.kinds = kinds == "all" ? std::string() : kinds;
  in.actuator_bandwidth_hz = Num(j, "actuator_bandwidth_hz");
  in.catalogue = Get(j, "catalogue", std::string());
  in.settings.clear();
  for (const auto& row : j.at("settings"))
    in.settings.emplace_back(row.at(0).get<std::string>(), row.at(1).get<std::string>());
}

RankOutput FromStoredRun(const catalogue::StoredRankRun& run) {
  RankOutput r;
  try {
    r.inputs = Json::parse(run.inputs).get<RankRunInputs>();
    r.result = Json::parse(run.results).get<rank::RankResult>();
  } catch (const Json::exception& e) {
    throw std::runtime_error("rank run " + std::to_string(run.id) + " was stored by dampsel " + run.dampsel_version +
                             " without what the report needs (" + e.what() + "); rank again to report it");
  }
  r.run_id = run.id;
  r.inputs.settings.emplace_back("rank run", std::to_string(run.id) + ", " + run.created_at);
  return r;
}

void to_json(Json& j, const RankOutput& r) {
  j = Json(r.result);
  j["inputs"] = r.inputs;
  if (r.run_id) j["run_id"] = *r.run_id;
  if (!r.run_id) j["not_stored_reason"] = r.not_stored_reason;
  if (!r.html_path.empty()) j["html"] = r.html_path;
}

void from_json(const Json& j, RankOutput& r) {
  r.result = j.get<rank::RankResult>();
  r.inputs = j.at("inputs").get<RankRunInputs>();
  r.run_id.reset();
  if (j.contains("run_id")) r.run_id = j.at("run_id").get<int64_t>();
  r.not_stored_reason = Get(j, "not_stored_reason", std::string());
  r.html_path = Get(j, "html", std::string());
}

void WriteCsv(const RankOutput& output, std::ostream& out) {
  out << "rank,damper_id,setting,cost,aw_mps2,dlc,rel_rms_m,feasible\n";
  for (const auto& c : output.result.candidates) {
    out << (c.rank > 0 ? std::to_string(c.rank) : std::string()) << ',' << c.damper.value << ',' << CsvField(c.setting)
        << ',' << FormatNumber(c.score.cost) << ',' << FormatNumber(c.mean_aw_mps2()) << ','
        << FormatNumber(c.mean_dlc()) << ',' << FormatNumber(c.max_rel_rms_m()) << ',' << (c.score.feasible ? 1 : 0)
        << '\n';
  }
}

std::string SettingsOnlyLine(const RankRunInputs& in) {
  std::string which;
  for (const std::string& s : in.settings_only) which += (which.empty() ? "" : "; ") + s;
  return "Adjustable, but ranked at the measured settings only, with no position between them: " + which + ".";
}

std::string InstalledVerdict(const rank::RankResult& r, const RankRunInputs& in) {
  const std::optional<rank::Score>& installed = r.installed;
  if (!installed || installed->feasible) return {};
  // The figures behind the verdict: the worst lift-off probability and working space.
  double liftoff = 0.0, rel = 0.0;
  for (const rank::ScenarioScore& s : installed->scenarios) {
    if (!s.bump) liftoff = std::max(liftoff, s.liftoff_probability);
    rel = std::max(rel, s.rel_peak_m);
  }
  const double travel = std::min(in.vehicle.travel_compression_m, in.vehicle.travel_extension_m);
  std::string figures;
  if (liftoff > in.liftoff_max)
    figures +=
        "; lift-off probability " + ToText(100.0 * liftoff, 3) + " %, limit " + ToText(100.0 * in.liftoff_max) + " %";
  if (rel > travel)
    figures += "; working space " + ToText(1e3 * rel, 3) + " mm, travel " + ToText(1e3 * travel, 3) + " mm";
  const bool none = r.best_feasible() == nullptr;
  return "The vehicle as delivered breaks a constraint itself: the installed " +
         ToText(in.vehicle.car.suspension_damping_Nspm) + " N·s/m damper gives " + installed->violated + figures +
         (none ? ". No candidate meets the limits either: they may be out of reach on this vehicle. Check its "
                 "parameters, or rank without that scenario or with the limit relaxed (--liftoff-max, --travel)."
               : ". The feasible candidates meet the limits it breaks.");
}

namespace {

std::string Pct(double x, int digits = 2) { return ToText(x, digits) + " %"; }

std::string DamperLabel(DamperId id, const std::string& name) { return std::to_string(id.value) + " " + name; }

void WriteSpec(const rank::TargetSpec& spec, const rank::IdealDamperResult& ideal, std::ostream& out) {
  out << Wrap(SpecParagraph(spec, ideal) + ":");
  std::vector<std::vector<std::string>> rows;
  for (std::size_t i = 0; i < spec.speeds_mps.size(); ++i) {
    rows.push_back({ToText(spec.speeds_mps[i], 4), ToText(spec.compression_N[i], 4),
                    ToText(spec.compression_min_N[i], 4) + "–" + ToText(spec.compression_max_N[i], 4),
                    ToText(spec.rebound_N[i], 4),
                    ToText(spec.rebound_min_N[i], 4) + "–" + ToText(spec.rebound_max_N[i], 4)});
  }
  PrintTable(out, {"speed\n[m/s]", "compression\n[N]", "band\n[N]", "rebound\n[N]", "band\n[N]"}, rows);
  out << Wrap(ToleranceParagraph(spec));
}

std::string EmulationCell(const rank::Verification& x) {
  if (std::isnan(x.emulation_error_pct)) return "diverged";
  std::string s = ToText(x.emulation_error_pct, 3) + " %";
  if (x.emulatable) return s;
  for (const char* what : {"force", "power"})
    if (x.limit_broken.find(what) != std::string::npos) return s + " (" + what + ")";
  return s + " (limit)";
}

std::string RequirementText(const rank::ActuatorRequirement& q) {
  if (std::isnan(q.error_pct))
    return "without the force limit the loop diverges at " + ToText(q.bandwidth_hz) + " Hz, so no actuator emulates it";
  return "needs ≥ " + ToText(q.peak_force_N, 4) + " N peak (" + ToText(q.rms_force_N, 3) + " N r.m.s.) and ≥ " +
         ToText(q.peak_power_W, 4) + " W at " + ToText(q.bandwidth_hz) + " Hz" +
         (q.lead_ratio > 0.0 ? ", lead N = " + ToText(q.lead_ratio) : "") + ", error " + Pct(q.error_pct, 3) +
         " without limits";
}

std::string RequirementLine(const rank::RankResult& r) {
  if (!r.actuator_requirement) return {};
  const rank::RigRequirement& q = *r.actuator_requirement;
  const std::string target = ToText(rank::ActuatorRequirement::kTargetErrorPct) + " %";
  if (!q.target_included && q.covered == 0)
    return "No actuator at " + ToText(q.bandwidth_hz) + " Hz emulates the target or a verified candidate within " +
           target + ": raise --actuator-bandwidth.";
  std::string what = q.target_included ? "the target" : "";
  if (q.covered > 0)
    what += (what.empty() ? "" : " and ") + Counted(q.covered, "verified candidate", "verified candidates");
  std::string line = "Actuator requirement: an actuator of ≥ " + ToText(q.force_N, 4) + " N and ≥ " +
                     ToText(q.power_W, 4) + " W at " + ToText(q.bandwidth_hz) + " Hz emulates " + what + " within " +
                     target;
  if (q.covered < q.verified)
    line += " (" + std::to_string(q.verified - q.covered) + " of the " + std::to_string(q.verified) +
            " verified feasible candidates cannot be emulated within it at this bandwidth)";
  if (!q.target_included) line += "; the target cannot be emulated within it at this bandwidth";
  return line + ".";
}

// The verdict in a few words; the full reasons follow the table.
std::string ShortReason(const std::string& v) {
  for (const auto& [prefix, word] : std::vector<std::pair<std::string, std::string>>{
           {"curve used beyond", "beyond data"},
           {"lift-off", "lift-off"},
           {"working space 3σ", "ws 3σ>travel"},
           {"peak working space", "bump ws>travel"},
           {"working space beyond the travel in the time", "ws time domain"},
           {"adjuster extrapolation", "adj. extrap."}}) {
    if (v.rfind(prefix, 0) == 0) return word;
  }
  return Truncate(v, 14);
}

// Road and race cars run a low-speed ζ of about 0.2 to 0.7 at the wheel; far
// outside, a damper was made for another vehicle.
constexpr double kZetaFarBelow = 0.05, kZetaFarAbove = 1.0;

std::string ZetaLine(const rank::RankResult& r) {
  int far = 0;
  for (const rank::Candidate& c : r.candidates) {
    const double lo = std::min(c.zeta_compression, c.zeta_rebound), hi = std::max(c.zeta_compression, c.zeta_rebound);
    far += lo < kZetaFarBelow || hi > kZetaFarAbove ? 1 : 0;
  }
  if (far == 0) return {};
  return Counted(far, "candidate has", "candidates have") + " a low-speed ζ at this vehicle's wheel (at " +
         ToText(rank::Candidate::kZetaSpeed_mps) + " m/s, column ζ C/R) below " + ToText(kZetaFarBelow) + " or above " +
         ToText(kZetaFarAbove) +
         ": far outside the 0.2–0.7 that road and race cars run. Above 1 the body mode is overdamped and the "
         "damper was made for a heavier vehicle or another motion ratio; they are ranked, but no one would fit them.";
}

}  // namespace

std::vector<std::string> DecisionParagraphs(const rank::RankResult& r, const RankRunInputs& in) {
  const rank::Decision& d = r.decision;
  const std::string installed = "the installed " + ToText(in.vehicle.car.suspension_damping_Nspm) + " N·s/m damper";
  const std::string against = ". Cost " + ToText(d.cost, 4) + ", " + Pct(std::abs(d.improvement_pct), 3) +
                              (d.improvement_pct >= 0.0 ? " better than " : " worse than ") + installed;
  std::string s;
  switch (d.action) {
    case rank::Action::kFit:
      s = "Decision: FIT " + DamperLabel(*d.damper, d.damper_name) + " at " + d.setting + against;
      break;
    case rank::Action::kKeep:
      s = "Decision: KEEP " + installed + " (cost 1)";
      break;
    case rank::Action::kBuild:
      s = "Decision: BUILD the target curve below" + against;
      break;
  }
  s += ": " + d.reason + " (tie margin " + ToText(100.0 * rank::Decision::kTieMargin) + " %, build threshold " +
       ToText(100.0 * rank::Decision::kBuildThreshold) + " %).";
  if (d.action != rank::Action::kBuild && !std::isnan(d.headroom_pct))
    s += " A damper built to the target would gain a further " + Pct(d.headroom_pct, 2) + ".";
  std::vector<std::string> out{s};
  if (!d.ties.empty()) {
    std::string t;
    for (const rank::Tie& x : d.ties)
      t += (t.empty() ? "" : "; ") + DamperLabel(x.damper, x.damper_name) + " at " + x.setting + " (" +
           ToText(x.cost, 4) + ")";
    out.push_back("Tied with it (within the tie margin, which the screening cannot separate): " + t + ".");
  }
  return out;
}

std::string SpecParagraph(const rank::TargetSpec& spec, const rank::IdealDamperResult& ideal) {
  return "Target curve (the ideal damper, " + ideal.Describe() + "; cost " + ToText(ideal.score.cost, 4) +
         (ideal.score.feasible ? "" : ", infeasible: " + ideal.score.violated) +
         "), force at the damper, with the band of curves within " + ToText(spec.band_pct) + " % of its cost";
}

std::string ToleranceParagraph(const rank::TargetSpec& spec) {
  std::string corners;
  for (const rank::TargetSpec::Corner& c : spec.tolerance) {
    corners += (corners.empty() ? "" : ", ") + std::string("C ×") + ToText(c.compression_scale) + " R ×" +
               ToText(c.rebound_scale) + " " + ToText(c.cost, 4) + (c.feasible ? "" : " (infeasible)");
  }
  return "A supplier's ±" + ToText(spec.tolerance_pct) + " %: worst cost " + ToText(spec.tolerance_worst_cost, 4) +
         " (" + corners + "). Band: " + spec.sampling + ".";
}

std::vector<std::string> VerificationParagraphs(const rank::RankResult& r) {
  std::vector<std::string> out;
  if (r.ideal_verification) {
    const rank::Verification& x = *r.ideal_verification;
    out.push_back("Target on the test vehicle (try it there before anyone builds it): error " +
                  Pct(x.emulation_error_pct, 3) + (x.emulatable ? "" : ", not on this rig: " + x.limit_broken) + "; " +
                  RequirementText(x.requirement) + ".");
  }
  if (const std::string q = RequirementLine(r); !q.empty()) out.push_back(q);
  return out;
}

namespace {

// What a spec file says of where its target comes from.
std::string TargetProvenance(const rank::RankResult& r, const RankRunInputs& in) {
  std::string scen;
  for (const auto& x : in.scenarios) scen += (scen.empty() ? "" : ", ") + x.ToSpec();
  return "The ideal damper of a dampsel ranking (" + r.ideal->Describe() + "; cost " + ToText(r.ideal->score.cost, 4) +
         ", 1 = the installed " + ToText(in.vehicle.car.suspension_damping_Nspm) + " N·s/m damper) on " + scen +
         ", vehicle Ms " + ToText(in.vehicle.car.sprung_mass_kg) + " kg, Ks " +
         ToText(in.vehicle.car.suspension_stiffness_Npm) + " N/m, MR " + ToText(in.vehicle.motion_ratio) +
         ". Forces at the damper, magnitudes per branch.";
}

const rank::TargetSpec& RequireSpec(const rank::RankResult& r) {
  if (!r.spec || !r.ideal) throw std::invalid_argument("rank --spec: the run has no target curve to specify");
  return *r.spec;
}

}  // namespace

void WriteTargetSpecCsv(const rank::RankResult& r, const RankRunInputs& in, std::ostream& out) {
  const rank::TargetSpec& spec = RequireSpec(r);
  out << "# dampsel target specification. " << TargetProvenance(r, in) << "\n"
      << "# band: the forces of the curves within " << ToText(spec.band_pct) << " % of the target's cost ("
      << spec.sampling << ")\n"
      << "# a supplier's ±" << ToText(spec.tolerance_pct) << " % costs at most "
      << FormatNumber(spec.tolerance_worst_cost) << "\n"
      << "speed_mps,compression_N,compression_min_N,compression_max_N,rebound_N,rebound_min_N,rebound_max_N\n";
  for (std::size_t i = 0; i < spec.speeds_mps.size(); ++i) {
    out << FormatNumber(spec.speeds_mps[i]) << ',' << FormatNumber(spec.compression_N[i]) << ','
        << FormatNumber(spec.compression_min_N[i]) << ',' << FormatNumber(spec.compression_max_N[i]) << ','
        << FormatNumber(spec.rebound_N[i]) << ',' << FormatNumber(spec.rebound_min_N[i]) << ','
        << FormatNumber(spec.rebound_max_N[i]) << '\n';
  }
}

void WriteTargetSpecJson(const rank::RankResult& r, const RankRunInputs& in, std::ostream& out) {
  const rank::TargetSpec& spec = RequireSpec(r);
  catalogue::DamperInfo target;
  target.make = "dampsel target";
  target.model = r.ideal->Describe();
  target.kind = "target";
  target.licence = "as the ranking's inputs";
  target.notes = TargetProvenance(r, in);
  catalogue::SettingRow row;
  row.label = "target";
  const damper::Curve curve = r.ideal->parameters.ToCurve();
  row.compression = {curve.compression.speed_mps(), curve.compression.force_N()};
  row.rebound = {curve.rebound.speed_mps(), curve.rebound.force_N()};
  // The curves file as export writes it, with the specification as one more key.
  std::string file = catalogue::WriteCurvesJson(target, {row}, "dampsel rank --spec: " + target.model);
  const std::size_t end = file.rfind("\n}");
  if (end == std::string::npos) throw InternalError("rank --spec: the curves file does not end in '}'");
  out << file.substr(0, end) << ",\n  \"spec\": " << Json(spec).dump() << file.substr(end);
}

void WriteText(const RankOutput& output, const TextOptions& text, std::ostream& out) {
  const rank::RankResult& r = output.result;
  const RankRunInputs& in = output.inputs;
  const std::string installed_rate = ToText(in.vehicle.car.suspension_damping_Nspm);
  // Every line within 120 columns; --wide prints the full table.
  for (const std::string& p : DecisionParagraphs(r, in)) out << Wrap(p);
  std::string scen;
  for (std::size_t i = 0; i < r.scenario_names.size(); ++i) {
    const double w = i < in.scenarios.size() ? in.scenarios[i].weight : 1.0;
    scen += (scen.empty() ? "" : " | ") + r.scenario_names[i] + (w != 1.0 ? " (weight " + ToText(w) + ")" : "");
  }
  out << Wrap("Ranked on " + scen + "; cost 1 = the installed " + installed_rate + " N·s/m damper" +
              (in.weights.empty() ? std::string() : ", weights " + in.weights) +
              (text.explain ? "." : " (--explain says how)."));
  if (!in.vehicle_caveat.empty()) out << Wrap("caveat: " + in.vehicle_caveat);
  const std::string installed = InstalledVerdict(r, in);
  if (!installed.empty()) out << Wrap(installed);
  if (r.spec && r.ideal) {
    out << '\n';
    WriteSpec(*r.spec, *r.ideal, out);
  }
  for (const std::string& p : VerificationParagraphs(r)) out << Wrap(p);

  const auto pct = [](double f) { return f < 5e-4 ? std::string("0") : ToText(100.0 * f, 2); };
  const auto interp = [](const rank::Candidate& c) {
    return std::isnan(c.interpolation_error_pct)
               ? std::string("?")
               : ToText(c.interpolation_error_pct, 2) + (c.on_measured_sweep ? "" : " off");
  };
  const auto zeta = [](const rank::Candidate& c) {
    return ToText(c.zeta_compression, 2) + "/" + ToText(c.zeta_rebound, 2);
  };
  const auto emulation = [](const rank::Candidate& c) {
    return c.verification ? EmulationCell(*c.verification) : std::string("-");
  };
  std::vector<std::vector<std::string>> feasible, infeasible;
  for (const auto& c : r.candidates) {
    const std::string name = DamperLabel(c.damper, c.damper_name);
    if (text.wide) {
      std::string td = "-";
      if (c.time_domain) {
        td = "peak " + ToText(1e3 * std::max(c.time_domain->rel_peak_m, c.time_domain->bump_rel_peak_m), 3) + " mm" +
             (c.time_domain->within_travel ? "" : " (beyond travel)");
      }
      std::string ver = "-";
      if (c.verification) {
        const auto& x = *c.verification;
        ver = (x.emulatable ? "error " + ToText(x.emulation_error_pct, 3) + " % (Wk " +
                                  ToText(x.accel_error_wk_pct, 3) + " %), peak " + ToText(x.peak_actuator_force_N, 4) +
                                  " N, " + ToText(x.peak_actuator_power_W, 3) + " W" +
                                  (x.lead_ratio > 0.0 ? ", N = " + ToText(x.lead_ratio) : "")
                            : "error " + ToText(x.emulation_error_pct, 3) + " %, not on this rig: " + x.limit_broken) +
              "; " + RequirementText(x.requirement);
      }
      std::vector<std::string> row{name,
                                   c.setting +
                                       (c.measured_label.empty() ? "" : " (measured " + c.measured_label + ")") +
                                       (c.optimized ? " (opt)" : ""),
                                   ToText(c.score.cost, 4),
                                   ToText(c.mean_aw_mps2(), 3),
                                   ride::ComfortLabel(c.mean_aw_mps2()),
                                   ToText(c.mean_dlc(), 3),
                                   ToText(1e3 * c.max_rel_rms_m(), 3),
                                   zeta(c),
                                   pct(c.score.extrapolated_fraction),
                                   interp(c),
                                   c.score.feasible ? "-" : c.score.violated,
                                   td,
                                   ver};
      if (c.score.feasible) row.insert(row.begin(), std::to_string(c.rank));
      (c.score.feasible ? feasible : infeasible).push_back(std::move(row));
    } else {
      // The setting stays whole (two USC runs differ only at its end); the
      // damper's name is cut in its middle to fit, which keeps a car's
      // "front" and "rear" apart.
      std::vector<std::string> row{name,
                                   c.setting,
                                   ToText(c.score.cost, 4),
                                   ToText(c.mean_aw_mps2(), 3),
                                   ToText(c.mean_dlc(), 3),
                                   zeta(c),
                                   pct(c.score.extrapolated_fraction),
                                   interp(c)};
      if (c.score.feasible) {
        row.insert(row.begin(), std::to_string(c.rank));
      } else {
        row.push_back(ShortReason(c.score.violated));
      }
      row.push_back(emulation(c));
      (c.score.feasible ? feasible : infeasible).push_back(std::move(row));
    }
  }
  const std::vector<std::string> common_wide{"damper",
                                             "setting",
                                             "cost",
                                             "aw [m/s²]",
                                             "comfort",
                                             "DLC",
                                             "ws rms [mm]",
                                             "ζ C/R",
                                             "beyond data [%]",
                                             "interp. error [%]",
                                             "infeasible",
                                             "time domain",
                                             "verification (emulated on the test vehicle)"};
  const std::vector<std::string> common{"damper",    "setting", "cost",        "mean aw\n[m/s²]",
                                        "mean\nDLC", "ζ\nC/R",  "beyond\n[%]", "interp.\n[%]"};
  out << '\n';
  if (feasible.empty()) {
    out << Wrap("No feasible catalogue candidate: every one breaks a constraint (below)" +
                std::string(r.candidates.empty()
                                ? "."
                                : "; the best of them is " +
                                      DamperLabel(r.candidates.front().damper, r.candidates.front().damper_name) +
                                      " at " + r.candidates.front().setting + ": " +
                                      r.candidates.front().score.violated + "."));
  } else {
    out << "Feasible candidates, best first:\n";
    std::vector<std::string> header = text.wide ? common_wide : common;
    header.insert(header.begin(), "rank");
    if (text.wide) {
      header.erase(header.begin() + 11);  // "infeasible"
      for (auto& row : feasible) row.erase(row.begin() + 11);
    } else {
      header.push_back("emulation\nerror");
      FitColumn(header, &feasible, 1, 120, 14, /*middle=*/true);
    }
    PrintTable(out, header, feasible);
  }
  if (!infeasible.empty()) {
    out << "\nInfeasible candidates, in cost order:\n";
    std::vector<std::string> header = text.wide ? common_wide : common;
    if (!text.wide) {
      header.push_back("why");
      header.push_back("emulation\nerror");
      FitColumn(header, &infeasible, 0, 120, 14, /*middle=*/true);
    }
    PrintTable(out, header, infeasible);
    if (!text.wide) {
      std::vector<std::string> reasons;
      for (const auto& c : r.candidates)
        if (!c.score.feasible && std::find(reasons.begin(), reasons.end(), c.score.violated) == reasons.end())
          reasons.push_back(c.score.violated);
      for (const std::string& why : reasons) out << Wrap("  " + ShortReason(why) + ": " + why, 120, "    ");
    }
  }
  if (in.verify && !text.wide)
    out << Wrap(
        "emulation error: the worst of body acceleration and working space; in brackets the actuator limit it broke. "
        "--wide shows what each one needs of the actuator.");
  // Notes on what was ranked and what was not.
  std::vector<std::string> notes;
  if (!in.left_out.empty()) notes.push_back(OneBranchLine("ranked", in.left_out));
  if (!in.settings_only.empty()) notes.push_back(SettingsOnlyLine(in));
  const auto beyond = std::count_if(r.candidates.begin(), r.candidates.end(), [](const rank::Candidate& c) {
    return c.score.violated.rfind("curve used beyond", 0) == 0;
  });
  if (beyond > 0) {
    notes.push_back(std::to_string(beyond) + " of " + std::to_string(r.candidates.size()) +
                    " candidates are ruled out because the damper would run beyond its measured speeds for more "
                    "than " +
                    ToText(100.0 * in.max_extrapolation) +
                    " % of a scenario (column 'beyond'): their ranking would rest on the extrapolation rule, not on "
                    "data. Measure the curves to higher speeds, rank on scenarios they cover, or accept more with "
                    "--max-extrapolation F.");
  }
  if (const std::string z = ZetaLine(r); !z.empty()) notes.push_back(z);
  if (r.unchecked_candidates > 0) {
    notes.push_back(Counted(r.unchecked_candidates, "more candidate", "more candidates") +
                    " passed the screening below these and were not checked in the time domain (raise --top to list "
                    "them).");
  }
  for (const rank::Candidate& c : r.candidates) {
    if (c.verification && !c.verification->controller_note.empty())
      notes.push_back(DamperLabel(c.damper, c.damper_name) + " at " + c.setting + ": " +
                      c.verification->controller_note + ".");
  }
  if (!notes.empty()) out << '\n';
  for (const std::string& n : notes) out << Wrap(n);
  if (in.pareto > 0) {
    out << '\n';
    if (r.pareto.empty()) {
      out << Wrap("Pareto front: no catalogue point of the " + std::to_string(in.pareto) +
                  "-weight sweep is feasible.");
    } else {
      out << Wrap("Pareto front (comfort index against road index, 1 = as delivered; feasible points of a " +
                  std::to_string(in.pareto) + "-weight sweep and every measured setting):");
      std::vector<std::vector<std::string>> front;
      for (const auto& p : r.pareto) {
        front.push_back({ToText(p.comfort_index, 4), ToText(p.road_index, 4),
                         Truncate(DamperLabel(p.damper, p.damper_name), 40, true),
                         Truncate(p.setting + (p.optimized ? " (opt)" : ""), 30),
                         std::isnan(p.comfort_weight) ? "-" : ToText(p.comfort_weight, 3)});
      }
      PrintTable(out, {"comfort", "road", "damper", "setting", "comfort weight"}, front);
    }
    if (!r.ideal_front.empty()) {
      out << "\nThe ideal parametric damper at the same weights (the front the catalogue approaches):\n";
      std::vector<std::vector<std::string>> ideal;
      for (const auto& p : r.ideal_front)
        ideal.push_back({ToText(p.comfort_index, 4), ToText(p.road_index, 4), p.setting, ToText(p.comfort_weight, 3)});
      PrintTable(out, {"comfort", "road", "curve", "comfort weight"}, ideal);
    }
  }
  if (text.explain) {
    out << "\nMethod:\n";
    out << Wrap("cost: comfort (Wk aw) and road holding (DLC), each relative to the installed " + installed_rate +
                " N·s/m damper (1 = as delivered); " + std::to_string(r.evaluations) + " screening evaluations on " +
                std::to_string(r.threads) +
                " threads. Screening: the exact stochastic path on each curve's statistical linearization (random "
                "roads), simulation (bumps); then " +
                ToText(rank::RankOptions{}.time_domain_duration_s) +
                " s of each road in the time domain (longer at a speed where a random road's longest wavelength "
                "needs it), down the list until " +
                Counted(in.top, "candidate") + (in.top == 1 ? " passes it." : " pass it."));
    out << Wrap("beyond [%]: share of the worst scenario with the damper beyond its curve's measured speeds (limit " +
                ToText(100.0 * in.max_extrapolation) +
                " %, --max-extrapolation); interp. [%]: leave-one-out estimate of the adjuster model at that position "
                "(0 at a measured setting; 'off': off the measured cross); ζ C/R: low-speed damping ratio at the "
                "wheel, compression/rebound, at " +
                ToText(rank::Candidate::kZetaSpeed_mps) + " m/s. --wide prints every column in full.");
    out << Wrap(
        "decision: fit when the best feasible candidate costs less than the installed damper by more than "
        "the tie margin, " +
        ToText(100.0 * rank::Decision::kTieMargin) +
        " % (the screening's measured cost error against the time domain); keep when the installed damper "
        "is feasible and nothing beats it by that; build otherwise, or when the target beats both by more "
        "than " +
        ToText(100.0 * rank::Decision::kBuildThreshold) +
        " % (about the smallest change in vibration magnitude people notice).");
    for (const auto& c : r.candidates) {
      if (!c.optimized) continue;
      out << Wrap(c.damper_name + ": NLopt BOBYQA, " + std::to_string(c.evaluations) + " evaluations from " +
                  std::to_string(c.starts) + " starts, best start ended with " + optimize::ToString(c.termination) +
                  ". Continuous optimum " + c.continuous_text +
                  " (for information); recommended the best realizable position around it: " + c.setting +
                  (c.measured_label.empty() ? "" : " (the measured setting " + c.measured_label + ")") +
                  ". Best measured setting " + c.best_measured + ": cost " + ToText(c.best_measured_cost, 4) +
                  (c.best_measured_feasible ? "" : " (infeasible in the screening)") + ".");
    }
    if (r.ideal) {
      const auto& i = *r.ideal;
      out << Wrap("Ideal parametric damper (NLopt BOBYQA, " + std::to_string(i.evaluations) + " evaluations, " +
                  optimize::ToString(i.termination) + "): " + i.Describe() + " — cost " + ToText(i.score.cost, 4) +
                  " (comfort " + ToText(i.score.comfort_index, 4) + ", road " + ToText(i.score.road_index, 4) + ")" +
                  (i.score.feasible ? "" : ", infeasible: " + i.score.violated));
    }
    if (in.verify) {
      out << Wrap("Verification: the test vehicle (installed " + installed_rate + " N·s/m, " +
                  ToText(in.vehicle.car.suspension_stiffness_Npm) + " N/m, " + in.controller +
                  " controller) emulates the target and each candidate on the same scenarios (" +
                  ToText(rank::Verification::kRoadSeconds) +
                  " s of each random road, longer at a speed where its longest wavelength needs it); error = worst "
                  "r.m.s. difference of body acceleration and working space against the passive car with the "
                  "curve installed; actuator limits " +
                  ToText(in.force_limit_N) + " N, " + ToText(in.power_limit_W) + " W, " +
                  ToText(in.actuator_bandwidth_hz) +
                  " Hz; each is emulated again without the force and power limits for what the actuator must "
                  "deliver.");
    }
  }
  out << '\n'
      << Wrap(output.run_id ? "Stored as run #" + std::to_string(*output.run_id) + " in " + in.catalogue +
                                  " (dampsel runs --show " + std::to_string(*output.run_id) + ")"
                            : "Not stored: " + output.not_stored_reason);
  if (!output.html_path.empty()) out << Wrap("HTML report: " + output.html_path);
}

}  // namespace dampsel::report
