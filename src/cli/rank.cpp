#include "cli/rank.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>

#include "catalogue/catalogue.h"
#include "cli/catalogue_access.h"
#include "cli/catalogue_commands.h"
#include "common/output_file.h"
#include "rank/rank.h"
#include "report/html.h"
#include "report/rank_output.h"
#include "report/rank_report.h"

namespace dampsel::cli {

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
  app->add_option("--pareto", o->pareto,
                  "Comfort/road front over N weights (0: none; else 2 to " +
                      std::to_string(rank::RankOptions::kMaxParetoPoints) + ")")
      ->capture_default_str();
  app->add_option("--threads", o->threads, "Worker threads (0: one per core)")->capture_default_str();
  app->add_option(
      "--kind", o->kinds,
      "Rank only these kinds, comma-separated: measured, digitized, vehicle_model, manufacturer, user, target");
  AddMotionRatioOption(app, &o->vehicle, &o->motion_ratio);
  Finite(app->add_option("--travel", o->travel_m, "Wheel travel from static to either limit [m]"), Range::kTravel)
      ->capture_default_str();
  Finite(app->add_option("--liftoff-max", o->liftoff_max, "Largest Gaussian lift-off probability Φ(−1/DLC)"),
         Range::kOpenFraction)
      ->capture_default_str();
  Finite(
      app->add_option("--max-extrapolation", o->max_extrapolation,
                      "Largest share of the ride (worst scenario) with the damper beyond its curve's measured speeds"),
      Range::kFraction)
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
  AddActuatorOptions(app, &o->actuator);
  // Without --verify they would change nothing, without a word.
  for (const char* name : {"--controller", "--force-limit", "--power-limit", "--actuator-bandwidth"})
    app->get_option(name)->needs("--verify");
  auto* json = app->add_flag("--json", o->json, "JSON output");
  app->add_flag("--csv", o->csv, "CSV output")->excludes(json);
  WritableFile(
      app->add_option("--html", o->html, "Also write the report as one self-contained HTML file (plots in SVG)"));
  app->add_flag("--wide", o->wide, "Every column in full (the default fits 120 columns)");
  app->add_flag("--explain", o->explain, "Also say how the costs, the decision and the verification were computed");
  app->add_option("--spec-speeds", o->spec_speeds, "Speeds of the target's specification [m/s], comma-separated")
      ->delimiter(',')
      ->capture_default_str();
  Finite(
      app->add_option("--band", o->band_pct, "The target's tolerance band: the curves within this many % of its cost"),
      Range::kPositive)
      ->capture_default_str();
  WritableFile(app->add_option("--spec", o->spec,
                               "Write the target curve as a specification: FILE.csv, or FILE.json (a "
                               "dampsel-curves/1 damper of kind target that import curves takes, with the spec)"));
  return {app, [o, app](std::ostream& out) {
            if (!o->job.empty()) ApplyJobFile(app, o->job, "rank");
            return RunRank(*o, out);
          }};
}

namespace {

// --spec FILE: JSON by a .json extension, CSV by .csv; anything else is refused before any work.
bool SpecIsJson(const std::string& path) {
  const std::string ext = std::filesystem::path(path).extension().string();
  if (ext == ".json") return true;
  if (ext == ".csv") return false;
  throw std::invalid_argument("--spec: '" + path + "' must end in .csv or .json (the format is taken from it)");
}

}  // namespace

int RunRank(const RankCliOptions& o, std::ostream& out) {
  if (!o.spec.empty()) SpecIsJson(o.spec);
  sim::RideVehicle v;
  v.car = ResolveVehicle(o.vehicle);
  RequireInstalledDamper(v.car,
                         "rank searches its ideal damper from the installed rate, and --verify designs the test "
                         "vehicle's controller on it");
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
  ro.actuator = o.actuator;
  ro.spec.speeds_mps = o.spec_speeds;
  ro.spec.band = o.band_pct / 100.0;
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
  // A setting with one branch is not ranked, and the run says so: a damper left out without a word looks ranked.
  const std::vector<std::string> left_out = catalogue::OneBranchSettings(dampers);
  if (std::all_of(dampers.begin(), dampers.end(),
                  [](const damper::CatalogueDamper& d) { return d.measured.empty(); })) {
    std::string which;
    for (const std::string& l : left_out) which += (which.empty() ? "" : "; ") + l;
    throw std::invalid_argument("the catalogue has no complete curve to rank" +
                                (which.empty() ? std::string() : ": " + which + report::kCompleteTheSetting));
  }
  // A progress line on stderr, only for a terminal and only after a second.
  const bool tty = isatty(STDERR_FILENO) != 0;
  const auto start = std::chrono::steady_clock::now();
  report::RankOutput output;
  output.result = rank::RankDampers(dampers, v, scenarios, ro, [&](int done, int total) {
    if (tty && std::chrono::steady_clock::now() - start > std::chrono::seconds(1)) {
      const int width = 30, filled = width * done / total;
      std::cerr << "\rranking [" << std::string(static_cast<std::size_t>(filled), '#')
                << std::string(static_cast<std::size_t>(width - filled), ' ') << "] " << done << "/" << total
                << (done == total ? "\n" : "") << std::flush;
    }
  });
  const rank::RankResult& r = output.result;
  // Every run is kept with its inputs, in the user's own catalogue.
  const std::string folder =
      std::filesystem::path(path).parent_path().empty() ? "." : std::filesystem::path(path).parent_path().string();
  const bool writable = !shipped && access(path.c_str(), W_OK) == 0 && access(folder.c_str(), W_OK) == 0;
  report::RankRunInputs& in = output.inputs;
  in.vehicle = v;
  in.scenarios = scenarios;
  in.weights = o.weights;
  in.top = o.top;
  in.pareto = o.pareto;
  in.liftoff_max = o.liftoff_max;
  in.max_extrapolation = o.max_extrapolation;
  in.allow_adjuster_extrapolation = o.allow_adjuster_extrapolation;
  in.verify = o.verify;
  in.controller = o.controller;
  in.force_limit_N = o.actuator.force_limit_N;
  in.power_limit_W = o.actuator.power_limit_W;
  in.actuator_bandwidth_hz = o.actuator.bandwidth_hz;
  in.job = o.job;
  in.kinds = o.kinds;
  in.catalogue = path;
  in.vehicle_caveat = VehicleCaveat(o.vehicle, v.car);
  in.left_out = left_out;
  in.settings_only = catalogue::WithoutAdjusterModel(dampers);
  if (!o.html.empty() || writable) {  // the report's rows (hashes the catalogue file)
    in.settings = {{"weights", o.weights},
                   {"liftoff_max", ToText(o.liftoff_max)},
                   {"max_extrapolation", ToText(o.max_extrapolation)},
                   {"allow_adjuster_extrapolation", o.allow_adjuster_extrapolation ? "yes" : "no"},
                   {"top", std::to_string(o.top)},
                   {"verification", o.verify ? o.controller + " controller" : std::string("off")},
                   {"actuator", DescribeActuator(o.actuator)},
                   {"catalogue", path},
                   {"catalogue SHA-256", catalogue::Sha256OfFile(path)},
                   {"dampsel version", DAMPSEL_VERSION}};
  }
  if (!o.spec.empty()) {
    WriteOutputFile("--spec", o.spec, [&](std::ostream& file) {
      (SpecIsJson(o.spec) ? report::WriteTargetSpecJson : report::WriteTargetSpecCsv)(r, in, file);
    });
  }
  if (!o.html.empty()) {
    WriteOutputFile("--html", o.html, [&](std::ostream& file) { report::WriteRankHtml(r, in, file); });
    output.html_path = o.html;
  }
  if (writable) {
    catalogue::Database store = OpenCatalogueForWriting(path);  // the query ran on a read-only connection
    output.run_id = catalogue::StoreRankRun(store, DAMPSEL_VERSION, Json(in).dump(), Json(r).dump());
  } else {
    output.not_stored_reason = shipped ? "the shipped catalogue is read-only; rank with --db your own catalogue "
                                         "(dampsel db init) to keep runs"
                                       : path + " (or its folder) is read-only";
  }
  report::Write(output, report::FormatOf(o.json, o.csv), out, {o.wide, o.explain});
  return kExitOk;
}

}  // namespace dampsel::cli
