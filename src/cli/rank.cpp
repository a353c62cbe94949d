#include "cli/rank.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "catalogue/catalogue.h"
#include "cli/catalogue_access.h"
#include "cli/catalogue_commands.h"
#include "rank/rank.h"
#include "report/html.h"
#include "report/json.h"
#include "report/rank_json.h"
#include "report/rank_report.h"

namespace dampsel::cli {

namespace {

// The inputs of a run, enough to repeat it and to draw its report again
// (dampsel report RUN_ID reads vehicle, scenario_specs and settings).
Json Inputs(const RankCliOptions& o, const sim::RideVehicle& v, const std::vector<rank::Scenario>& scenarios,
            const std::vector<std::pair<std::string, std::string>>& settings) {
  Json j;
  Json& car = j["vehicle"];
  for (auto* f = model::QuarterCarFieldsBegin(); f != model::QuarterCarFieldsEnd(); ++f)
    car[f->name] = v.car.*(f->member);
  car["motion_ratio"] = v.motion_ratio;
  car["travel_m"] = o.travel_m;
  j["scenarios"] = Json::array();
  j["scenario_specs"] = Json::array();
  for (const auto& x : scenarios) {
    j["scenarios"].push_back(x.name + " weight " + ToText(x.weight));
    j["scenario_specs"].push_back(x.ToSpec());
  }
  j["weights"] = o.weights;
  j["top"] = o.top;
  j["pareto"] = o.pareto;
  j["liftoff_max"] = o.liftoff_max;
  j["max_extrapolation"] = o.max_extrapolation;
  j["allow_adjuster_extrapolation"] = o.allow_adjuster_extrapolation;
  j["verify"] = o.verify;
  j["controller"] = o.controller;
  j["force_limit_N"] = o.force_limit_N;
  j["power_limit_W"] = o.power_limit_W;
  j["job"] = o.job;
  j["kinds"] = o.kinds.empty() ? "all" : o.kinds;
  j["actuator_bandwidth_hz"] = o.bandwidth_hz;
  j["catalogue"] = o.db.empty() ? DefaultCatalogue() : o.db;
  Json rows = Json::array();
  for (const auto& [name, value] : settings) rows.push_back({name, value});
  j["settings"] = rows;
  return j;
}

}  // namespace

Command SetupRank(CLI::App& parent, RankCliOptions* o) {
  CLI::App* app =
      parent.add_subcommand("rank", "Rank the catalogue's dampers and settings by comfort and road holding");
  AddVehicleOptions(app, &o->vehicle);
  app->add_option("--db", o->db, "Catalogue (default: the shipped one)");
  app->add_option("--weights", o->weights, "comfort=W,road=W (>= 0, not both 0)")->capture_default_str();
  app->add_option(
      "--job", o->job,
      "Job file (TOML): any of these options as key = value, e.g. weights = \"comfort=2,road=1\"; flags win");
  app->add_option(
         "--scenarios", o->scenarios,
         "iso8608:CLASS@SPEED[*WEIGHT] and bump:HEIGHT_M@SPEED[*WEIGHT], comma-separated, or a file of one per line")
      ->capture_default_str();
  app->add_option("--top", o->top, "Candidates checked in the time domain")->capture_default_str();
  app->add_option("--pareto", o->pareto, "Comfort/road front over N weights (0: none)")->capture_default_str();
  app->add_option("--threads", o->threads, "Worker threads (0: one per core)")->capture_default_str();
  app->add_option("--kind", o->kinds,
                  "Rank only these kinds, comma-separated: measured, digitized, vehicle_model, manufacturer, user");
  AddMotionRatioOption(app, &o->vehicle, &o->motion_ratio);
  Finite(app->add_option("--travel", o->travel_m, "Wheel travel from static to either limit [m]"))
      ->capture_default_str();
  Finite(app->add_option("--liftoff-max", o->liftoff_max, "Largest Gaussian lift-off probability Φ(−1/DLC)"))
      ->capture_default_str();
  Finite(
      app->add_option("--max-extrapolation", o->max_extrapolation,
                      "Largest share of the ride (worst scenario) with the damper beyond its curve's measured speeds"))
      ->capture_default_str();
  app->add_flag(
      "--allow-adjuster-extrapolation", o->allow_adjuster_extrapolation,
      "Recommend adjuster positions whose curve leaves the envelope of the measured settings (reported as such)");
  app->add_flag("--verify", o->verify, "Emulate the top candidates on the impedance-controlled test vehicle");
  app->add_option("--controller", o->controller,
                  "Verification controller: two-dof (the paper's nominal feedback plus a feedforward of the "
                  "reference's force) | paper (the paper's H2 feedback, designed once on the nominal plant) | "
                  "per-candidate (the paper's, designed on each candidate's linearized reference)")
      ->check(CLI::IsMember({"two-dof", "paper", "per-candidate"}))
      ->capture_default_str();
  Finite(app->add_option("--force-limit", o->force_limit_N, "Actuator force limit [N]"))->capture_default_str();
  Finite(app->add_option("--power-limit", o->power_limit_W, "Actuator power limit [W]"))->capture_default_str();
  Finite(app->add_option("--actuator-bandwidth", o->bandwidth_hz, "Actuator first-order bandwidth [Hz] (0: ideal)"))
      ->capture_default_str();
  auto* json = app->add_flag("--json", o->json, "JSON output");
  app->add_flag("--csv", o->csv, "CSV output")->excludes(json);
  app->add_option("--html", o->html, "Also write the report as one self-contained HTML file (plots in SVG)");
  app->add_flag("--wide", o->wide, "Every column in full (the default fits 120 columns)");
  return {app, [o, app](std::ostream& out) {
            if (!o->job.empty()) ApplyJobFile(app, o->job, "rank");
            return RunRank(*o, out);
          }};
}

int RunRank(const RankCliOptions& o, std::ostream& out) {
  sim::RideVehicle v;
  v.car = ResolveVehicle(o.vehicle);
  v.motion_ratio = ResolveMotionRatio(o.vehicle, o.motion_ratio);
  v.travel_compression_m = v.travel_extension_m = o.travel_m;
  v.Validate();
  rank::RankOptions ro;
  const auto w = ParseAssignments(o.weights, "--weights");
  for (const auto& [k, x] : w) {
    if (k != "comfort" && k != "road")
      throw std::invalid_argument("--weights: unknown weight '" + k + "' (comfort, road)");
  }
  ro.weights.comfort = w.count("comfort") ? w.at("comfort") : 0.0;
  ro.weights.road_holding = w.count("road") ? w.at("road") : 0.0;
  ro.constraints.liftoff_probability_max = o.liftoff_max;
  ro.constraints.extrapolated_fraction_max = o.max_extrapolation;
  ro.allow_adjuster_extrapolation = o.allow_adjuster_extrapolation;
  ro.top = o.top;
  ro.pareto_points = o.pareto;
  ro.threads = o.threads;
  ro.verify = o.verify;
  ro.controller = rank::VerificationControllerFromString(o.controller);
  ro.actuator = {o.force_limit_N, o.power_limit_W, o.bandwidth_hz};
  const std::string path = o.db.empty() ? DefaultCatalogue() : o.db;
  const bool shipped = IsShippedCatalogue(path);
  catalogue::Database db = OpenCatalogueForReading(path);
  const auto scenarios = rank::ParseScenarios(o.scenarios);
  catalogue::ListFilter filter;
  if (!o.kinds.empty()) filter.kinds = catalogue::KindsFromText(o.kinds, "--kind");
  const std::vector<damper::CatalogueDamper> dampers = catalogue::LoadCandidates(db, filter);
  if (dampers.empty())
    throw std::invalid_argument(filter.kinds.empty() ? "the catalogue is empty: nothing to rank (import curves first)"
                                                     : "no damper of the kinds asked for (--kind): nothing to rank");
  // A progress line on stderr, only for a terminal and only after a second.
  const bool tty = isatty(STDERR_FILENO) != 0;
  const auto start = std::chrono::steady_clock::now();
  const rank::RankResult r = rank::RankDampers(dampers, v, scenarios, ro, [&](int done, int total) {
    if (tty && std::chrono::steady_clock::now() - start > std::chrono::seconds(1)) {
      const int width = 30, filled = width * done / total;
      std::cerr << "\rranking [" << std::string(static_cast<std::size_t>(filled), '#')
                << std::string(static_cast<std::size_t>(width - filled), ' ') << "] " << done << "/" << total
                << (done == total ? "\n" : "") << std::flush;
    }
  });
  const int feasible = static_cast<int>(std::count_if(r.candidates.begin(), r.candidates.end(),
                                                      [](const rank::Candidate& c) { return c.score.feasible; }));
  const std::string results = Json(r).dump();
  // Every run is kept with its inputs, in the user's own catalogue.
  const std::string folder =
      std::filesystem::path(path).parent_path().empty() ? "." : std::filesystem::path(path).parent_path().string();
  const bool writable = !shipped && access(path.c_str(), W_OK) == 0 && access(folder.c_str(), W_OK) == 0;
  std::vector<std::pair<std::string, std::string>> settings;  // of the report and the stored run (hashes the file)
  if (!o.html.empty() || writable) {
    settings = {{"weights", o.weights},
                {"liftoff_max", ToText(o.liftoff_max)},
                {"max_extrapolation", ToText(o.max_extrapolation)},
                {"allow_adjuster_extrapolation", o.allow_adjuster_extrapolation ? "yes" : "no"},
                {"top", std::to_string(o.top)},
                {"verification", o.verify ? o.controller + " controller" : std::string("off")},
                {"actuator",
                 ToText(o.force_limit_N) + " N, " + ToText(o.power_limit_W) + " W, " + ToText(o.bandwidth_hz) + " Hz"},
                {"catalogue", path},
                {"catalogue SHA-256", catalogue::Sha256OfFile(path)},
                {"dampsel version", DAMPSEL_VERSION}};
  }
  if (!o.html.empty()) {
    const report::RankReportInputs in{v, scenarios, settings, 5};
    report::WriteHtmlFile(o.html, [&](std::ostream& file) { report::WriteRankHtml(r, in, file); });
  }
  std::optional<int64_t> run_id;
  if (writable) {
    catalogue::Database store = OpenCatalogueForWriting(path);  // the query ran on a read-only connection
    run_id = catalogue::StoreRankRun(store, DAMPSEL_VERSION, Inputs(o, v, scenarios, settings).dump(), results);
  }
  if (o.json) {
    out << results << '\n';
    return kExitOk;
  }
  if (o.csv) {
    out << "rank,damper_id,setting,cost,aw_mps2,dlc,rel_rms_m,feasible\n";
    for (const auto& c : r.candidates) {
      out << c.rank << ',' << c.damper.value << ",\"" << c.setting << "\"," << report::FormatNumber(c.score.cost) << ','
          << report::FormatNumber(c.mean_aw_mps2()) << ',' << report::FormatNumber(c.mean_dlc()) << ','
          << report::FormatNumber(c.max_rel_rms_m()) << ',' << (c.score.feasible ? 1 : 0) << '\n';
    }
    return kExitOk;
  }
  // Text: every line within 120 columns; --wide prints the full table.
  std::string scen;
  for (const auto& x : r.scenario_names) scen += (scen.empty() ? "" : " | ") + x;
  out << Wrap("Dampers ranked on " + scen);
  out << Wrap("cost: comfort (Wk aw) and road holding (DLC), each relative to the installed " +
              ToText(v.car.suspension_damping_Nspm) + " N·s/m damper (1 = as delivered); " +
              std::to_string(r.evaluations) + " screening evaluations on " + std::to_string(r.threads) +
              " threads. Screening: the exact stochastic path on each curve's statistical linearization (random "
              "roads), simulation (bumps); "
              "then 60 s of each road in the time domain, down the list until " +
              std::to_string(o.top) + " candidates pass it.");
  out << Wrap("beyond [%]: share of the worst scenario with the damper beyond its curve's measured speeds (limit " +
              ToText(100.0 * o.max_extrapolation) +
              " %, --max-extrapolation); interp. [%]: leave-one-out estimate of the adjuster model at that position (0 "
              "at a measured setting; "
              "'off': off the measured cross). --wide prints every column in full.")
      << '\n';
  if (feasible == 0) {
    const rank::Candidate& best = r.candidates.front();
    out << Wrap("No feasible damper: every candidate breaks a constraint. The best infeasible one is " +
                best.damper_name + " at " + best.setting + ": " + best.score.violated + ".");
    const auto beyond = std::count_if(r.candidates.begin(), r.candidates.end(), [](const rank::Candidate& c) {
      return c.score.violated.rfind("curve used beyond", 0) == 0;
    });
    if (beyond > 0) {
      out << Wrap(std::to_string(beyond) + " of " + std::to_string(r.candidates.size()) +
                  " candidates are ruled out because the damper would run beyond its measured speeds for more than " +
                  ToText(100.0 * o.max_extrapolation) +
                  " % of a scenario (column 'beyond'): their ranking would rest on the extrapolation rule, not on "
                  "data. Measure the curves to "
                  "higher speeds, rank on scenarios they cover, or accept more with --max-extrapolation F.");
    }
    out << '\n';
  }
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
    if (o.wide) {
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
                                 ToText(x.peak_actuator_power_W, 3) + " W"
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
  if (o.wide) {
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
    if (o.verify)
      out << Wrap(
          "emulation: the worst emulation error (body acceleration or working space); 'limit' names the actuator limit "
          "broken. "
          "--wide shows the peak force and power.");
  }
  for (const auto& c : r.candidates) {
    if (c.optimized) {
      out << '\n'
          << Wrap(c.damper_name + ": NLopt BOBYQA, " + std::to_string(c.evaluations) + " evaluations from " +
                  std::to_string(c.starts) + " starts, best start ended with " + c.termination +
                  ". Continuous optimum " + c.continuous_text +
                  " (for information); recommended the best realizable position around it: " + c.setting +
                  (c.measured_label.empty() ? "" : " (the measured setting " + c.measured_label + ")") +
                  ". Best measured setting " + c.best_measured + ": cost " + ToText(c.best_measured_cost, 4) +
                  (c.best_measured_feasible ? "" : " (infeasible in the screening)") + ".");
    }
  }
  if (r.unchecked_candidates > 0) {
    out << '\n'
        << Wrap(std::to_string(r.unchecked_candidates) +
                " more candidates passed the screening below these and were not checked in the time domain "
                "(raise --top to list them).");
  }
  if (r.ideal) {
    const auto& i = *r.ideal;
    out << '\n'
        << Wrap("Ideal parametric damper (NLopt BOBYQA, " + std::to_string(i.evaluations) + " evaluations, " +
                i.termination + "): " + i.Describe() + " — cost " + ToText(i.score.cost, 4) + " (comfort " +
                ToText(i.score.comfort_index, 4) + ", road " + ToText(i.score.road_index, 4) + ")" +
                (i.score.feasible ? "" : ", infeasible: " + i.score.violated));
  }
  if (!r.pareto.empty()) {
    out << '\n'
        << Wrap("Pareto front (comfort index against road index, 1 = as delivered; feasible points of a " +
                std::to_string(o.pareto) + "-weight sweep and every measured setting):");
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
      << Wrap(run_id ? "Stored as run #" + std::to_string(*run_id) + " in " + path + " (dampsel runs --show " +
                           std::to_string(*run_id) + ")"
              : shipped ? std::string("Not stored: the shipped catalogue is read-only; rank with --db your own "
                                      "catalogue (dampsel db init) to keep runs")
                        : "Not stored: " + path + " (or its folder) is read-only");
  if (o.verify) {
    out << '\n'
        << Wrap("Verification: the test vehicle (installed " + ToText(v.car.suspension_damping_Nspm) + " N·s/m, " +
                ToText(v.car.suspension_stiffness_Npm) + " N/m, " + o.controller +
                " controller) emulates each candidate on the same scenarios (10 s of each random "
                "road); error = worst r.m.s. "
                "difference of body acceleration and working space against the passive car with the candidate "
                "installed; actuator limits " +
                ToText(o.force_limit_N) + " N, " + ToText(o.power_limit_W) + " W, " + ToText(o.bandwidth_hz) + " Hz.");
  }
  if (!o.html.empty()) out << '\n' << Wrap("HTML report: " + o.html);
  return kExitOk;
}

}  // namespace dampsel::cli
