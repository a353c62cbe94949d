#include "report/rank_output.h"

#include <algorithm>
#include <cmath>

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
    out << c.rank << ',' << c.damper.value << ',' << CsvField(c.setting) << ',' << FormatNumber(c.score.cost) << ','
        << FormatNumber(c.mean_aw_mps2()) << ',' << FormatNumber(c.mean_dlc()) << ',' << FormatNumber(c.max_rel_rms_m())
        << ',' << (c.score.feasible ? 1 : 0) << '\n';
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

void WriteText(const RankOutput& output, const TextOptions& text, std::ostream& out) {
  const rank::RankResult& r = output.result;
  const RankRunInputs& in = output.inputs;
  const int feasible = r.feasible_candidates();
  // Every line within 120 columns; --wide prints the full table.
  // Each scenario with its weight when it is not 1, and the cost's weights
  // as given: a run with --weights comfort=1 or iso8608:C@20*3 said neither.
  std::string scen;
  for (std::size_t i = 0; i < r.scenario_names.size(); ++i) {
    const double w = i < in.scenarios.size() ? in.scenarios[i].weight : 1.0;
    scen += (scen.empty() ? "" : " | ") + r.scenario_names[i] + (w != 1.0 ? " (weight " + ToText(w) + ")" : "");
  }
  out << Wrap("Dampers ranked on " + scen);
  out << Wrap("cost: comfort (Wk aw) and road holding (DLC)" +
              (in.weights.empty() ? std::string() : ", weighted " + in.weights + ",") +
              " each relative to the installed " + ToText(in.vehicle.car.suspension_damping_Nspm) +
              " N·s/m damper (1 = as delivered); " + std::to_string(r.evaluations) + " screening evaluations on " +
              std::to_string(r.threads) +
              " threads. Screening: the exact stochastic path on each curve's statistical linearization (random "
              "roads), simulation (bumps); "
              "then " +
              ToText(rank::RankOptions{}.time_domain_duration_s) +
              " s of each road in the time domain (longer at a speed where a random road's longest wavelength "
              "needs it), down the list until " +
              Counted(in.top, "candidate") + (in.top == 1 ? " passes it." : " pass it."));
  out << Wrap("beyond [%]: share of the worst scenario with the damper beyond its curve's measured speeds (limit " +
              ToText(100.0 * in.max_extrapolation) +
              " %, --max-extrapolation); interp. [%]: leave-one-out estimate of the adjuster model at that position (0 "
              "at a measured setting; "
              "'off': off the measured cross). --wide prints every column in full.")
      << '\n';
  if (!in.vehicle_caveat.empty()) out << Wrap("caveat: " + in.vehicle_caveat) << '\n';
  if (!in.left_out.empty()) out << Wrap(OneBranchLine("ranked", in.left_out)) << '\n';
  if (!in.settings_only.empty()) out << Wrap(SettingsOnlyLine(in)) << '\n';
  bool said = feasible == 0;  // a line on the verdict before the table
  if (feasible == 0) {
    const rank::Candidate& best = r.candidates.front();
    out << Wrap("No feasible damper: every candidate breaks a constraint. The best infeasible one is " +
                best.damper_name + " at " + best.setting + ": " + best.score.violated + ".");
  } else {
    const rank::Candidate& best = *r.best_feasible();
    said = best.score.cost >= 1.0;
    if (said) {
      out << Wrap("No feasible candidate improves on the installed " + ToText(in.vehicle.car.suspension_damping_Nspm) +
                  " N·s/m damper: the best, " + best.damper_name + " at " + best.setting + ", costs " +
                  ToText(best.score.cost, 4) + " (1 = as delivered).");
    }
  }
  const std::string installed = InstalledVerdict(r, in);
  if (!installed.empty()) out << Wrap(installed);
  said = said || !installed.empty();
  const auto beyond = std::count_if(r.candidates.begin(), r.candidates.end(), [](const rank::Candidate& c) {
    return c.score.violated.rfind("curve used beyond", 0) == 0;
  });
  if (beyond > 0) {
    out << Wrap(std::to_string(beyond) + " of " + std::to_string(r.candidates.size()) +
                " candidates are ruled out because the damper would run beyond its measured speeds for more than " +
                ToText(100.0 * in.max_extrapolation) +
                " % of a scenario (column 'beyond'): their ranking would rest on the extrapolation rule, not on "
                "data. Measure the curves to "
                "higher speeds, rank on scenarios they cover, or accept more with --max-extrapolation F.");
  }
  if (said || beyond > 0) out << '\n';
  const auto pct = [](double f) { return f < 5e-4 ? std::string("0") : ToText(100.0 * f, 2); };
  const auto interp = [](const rank::Candidate& c) {
    return std::isnan(c.interpolation_error_pct)
               ? std::string("?")
               : ToText(c.interpolation_error_pct, 2) + (c.on_measured_sweep ? "" : " off");
  };
  // The verdict in a few words; the full reasons follow the table.
  const auto verdict = [](const rank::Candidate& c) -> std::string {
    if (c.score.feasible) return "yes";
    const std::string& v = c.score.violated;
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
  };
  const auto emulation = [](const rank::Candidate& c) -> std::string {
    if (!c.verification) return "-";
    const auto& x = *c.verification;
    if (x.emulatable) return ToText(x.emulation_error_pct, 3) + " %";
    for (const char* what : {"force", "power"})
      if (x.limit_broken.find(what) != std::string::npos) return std::string(what) + " limit";
    return Truncate(x.limit_broken, 11);
  };
  std::vector<std::vector<std::string>> rows;
  rows.reserve(r.candidates.size());
  for (const auto& c : r.candidates) {
    if (text.wide) {
      std::string td = "-";
      if (c.time_domain) {
        td = "peak " + ToText(1e3 * std::max(c.time_domain->rel_peak_m, c.time_domain->bump_rel_peak_m), 3) + " mm" +
             (c.time_domain->within_travel ? "" : " (beyond travel)");
      }
      std::string ver = "-";
      if (c.verification) {
        const auto& x = *c.verification;
        ver = x.emulatable ? "error " + ToText(x.emulation_error_pct, 3) + " % (Wk " + ToText(x.accel_error_wk_pct, 3) +
                                 " %), peak " + ToText(x.peak_actuator_force_N, 4) + " N, " +
                                 ToText(x.peak_actuator_power_W, 3) + " W" +
                                 (x.lead_ratio > 0.0 ? ", N = " + ToText(x.lead_ratio) : "")
                           : "not emulatable on this rig: " + x.limit_broken;
      }
      rows.push_back({std::to_string(c.rank), std::to_string(c.damper.value) + " " + c.damper_name,
                      c.setting + (c.measured_label.empty() ? "" : " (measured " + c.measured_label + ")") +
                          (c.optimized ? " (opt)" : ""),
                      ToText(c.score.cost, 4), ToText(c.mean_aw_mps2(), 3), ride::ComfortLabel(c.mean_aw_mps2()),
                      ToText(c.mean_dlc(), 3), ToText(1e3 * c.max_rel_rms_m(), 3), pct(c.score.extrapolated_fraction),
                      interp(c), c.score.feasible ? "yes" : c.score.violated, td, ver});
    } else {
      // The setting stays whole (two USC runs differ only at its end); the
      // damper's name is shortened to fit below.
      rows.push_back({std::to_string(c.rank), std::to_string(c.damper.value) + " " + c.damper_name, c.setting,
                      ToText(c.score.cost, 4), ToText(c.mean_aw_mps2(), 3), ToText(c.mean_dlc(), 3),
                      pct(c.score.extrapolated_fraction), interp(c), verdict(c), emulation(c)});
    }
  }
  if (text.wide) {
    PrintTable(out,
               {"rank", "damper", "setting", "cost", "aw [m/s²]", "comfort", "DLC", "ws rms [mm]", "beyond data [%]",
                "interp. error [%]", "feasible", "time domain", "verification (emulated on the test vehicle)"},
               rows);
  } else {
    const std::vector<std::string> header{"rank",      "damper",      "setting",      "cost",    "mean aw\n[m/s²]",
                                          "mean\nDLC", "beyond\n[%]", "interp.\n[%]", "verdict", "emulation\nerror"};
    FitColumn(header, &rows, 1, 120, 14, /*middle=*/false);
    PrintTable(out, header, rows);
    // The full reasons, one line per reason with the ranks it applies to.
    std::vector<std::pair<std::string, std::string>> reasons;
    for (const auto& c : r.candidates) {
      if (c.score.feasible) continue;
      auto it =
          std::find_if(reasons.begin(), reasons.end(), [&](const auto& x) { return x.first == c.score.violated; });
      if (it == reasons.end()) {
        reasons.push_back({c.score.violated, "#" + std::to_string(c.rank)});
      } else {
        it->second += ", #" + std::to_string(c.rank);
      }
    }
    if (!reasons.empty()) out << "\nInfeasible:\n";
    for (const auto& [why, ranks] : reasons) out << Wrap("  " + ranks + ": " + why, 120, "    ");
    if (in.verify)
      out << Wrap(
          "emulation: the worst emulation error (body acceleration or working space); 'limit' names the actuator limit "
          "broken. "
          "--wide shows the peak force and power.");
  }
  for (const auto& c : r.candidates) {
    if (c.optimized) {
      out << '\n'
          << Wrap(c.damper_name + ": NLopt BOBYQA, " + std::to_string(c.evaluations) + " evaluations from " +
                  std::to_string(c.starts) + " starts, best start ended with " + optimize::ToString(c.termination) +
                  ". Continuous optimum " + c.continuous_text +
                  " (for information); recommended the best realizable position around it: " + c.setting +
                  (c.measured_label.empty() ? "" : " (the measured setting " + c.measured_label + ")") +
                  ". Best measured setting " + c.best_measured + ": cost " + ToText(c.best_measured_cost, 4) +
                  (c.best_measured_feasible ? "" : " (infeasible in the screening)") + ".");
    }
  }
  if (r.unchecked_candidates > 0) {
    out << '\n'
        << Wrap(Counted(r.unchecked_candidates, "more candidate", "more candidates") +
                " passed the screening below these and were not checked in the time domain (raise --top to list "
                "them).");
  }
  if (r.ideal) {
    const auto& i = *r.ideal;
    out << '\n'
        << Wrap("Ideal parametric damper (NLopt BOBYQA, " + std::to_string(i.evaluations) + " evaluations, " +
                optimize::ToString(i.termination) + "): " + i.Describe() + " — cost " + ToText(i.score.cost, 4) +
                " (comfort " + ToText(i.score.comfort_index, 4) + ", road " + ToText(i.score.road_index, 4) + ")" +
                (i.score.feasible ? "" : ", infeasible: " + i.score.violated));
  }
  if (!r.pareto.empty()) {
    out << '\n'
        << Wrap("Pareto front (comfort index against road index, 1 = as delivered; feasible points of a " +
                std::to_string(in.pareto) + "-weight sweep and every measured setting):");
    std::vector<std::vector<std::string>> front;
    for (const auto& p : r.pareto) {
      front.push_back({ToText(p.comfort_index, 4), ToText(p.road_index, 4),
                       Truncate(std::to_string(p.damper.value) + " " + p.damper_name, 40),
                       Truncate(p.setting + (p.optimized ? " (opt)" : ""), 30),
                       std::isnan(p.comfort_weight) ? "-" : ToText(p.comfort_weight, 3)});
    }
    PrintTable(out, {"comfort", "road", "damper", "setting", "comfort weight"}, front);
    if (!r.ideal_front.empty()) {
      out << "\nThe ideal parametric damper at the same weights (the front the catalogue approaches):\n";
      std::vector<std::vector<std::string>> ideal;
      for (const auto& p : r.ideal_front)
        ideal.push_back({ToText(p.comfort_index, 4), ToText(p.road_index, 4), p.setting, ToText(p.comfort_weight, 3)});
      PrintTable(out, {"comfort", "road", "curve", "comfort weight"}, ideal);
    }
  }
  out << '\n'
      << Wrap(output.run_id ? "Stored as run #" + std::to_string(*output.run_id) + " in " + in.catalogue +
                                  " (dampsel runs --show " + std::to_string(*output.run_id) + ")"
                            : "Not stored: " + output.not_stored_reason);
  if (in.verify) {
    out << '\n'
        << Wrap(
               "Verification: the test vehicle (installed " + ToText(in.vehicle.car.suspension_damping_Nspm) +
               " N·s/m, " + ToText(in.vehicle.car.suspension_stiffness_Npm) + " N/m, " + in.controller +
               " controller) emulates each candidate on the same scenarios (" +
               ToText(rank::Verification::kRoadSeconds) +
               " s of each random road, longer at a speed where its longest wavelength needs it); error = worst r.m.s. "
               "difference of body acceleration and working space against the passive car with the candidate "
               "installed; actuator limits " +
               ToText(in.force_limit_N) + " N, " + ToText(in.power_limit_W) + " W, " +
               ToText(in.actuator_bandwidth_hz) + " Hz.");
    for (const rank::Candidate& c : r.candidates) {
      if (c.verification && !c.verification->controller_note.empty())
        out << Wrap("#" + std::to_string(c.rank) + ": " + c.verification->controller_note + ".");
    }
  }
  if (!output.html_path.empty()) out << '\n' << Wrap("HTML report: " + output.html_path);
}

}  // namespace dampsel::report
