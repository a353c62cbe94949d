#include "cli/rig.h"

#include <cmath>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "catalogue/catalogue.h"
#include "cli/catalogue_access.h"
#include "cli/catalogue_commands.h"
#include "common/output_file.h"
#include "report/fit_report.h"
#include "report/html.h"
#include "report/json.h"
#include "report/match_report.h"
#include "report/rig_output.h"
#include "rig/fit.h"
#include "rig/match.h"
#include "rig/store.h"

namespace dampsel::cli {
namespace {

std::string CataloguePath(const std::string& db) { return db.empty() ? DefaultCatalogue() : db; }

rig::RigRunInfo FindRun(catalogue::Database& db, const std::string& run) {
  const auto info = rig::FindRigRun(db, run);
  if (!info)
    throw std::invalid_argument("RUN: no rig run '" + run + "' in " + db.path() +
                                " (import one with dampsel import rig)");
  return *info;
}

// The fit of a run's record (loaded from the catalogue).
rig::ReferenceFit FitRun(const rig::RigRecord& record, const std::string& model) {
  rig::ReferenceFitOptions fo;
  fo.model = rig::ReferenceModelFromString(model);
  return rig::FitReference(record, fo);
}

// RUN, --db, --model and --json, shared by fit and match; `model_help`
// describes --model's default.
void AddRunOptions(CLI::App* app, std::string* run, std::string* db, std::string* model, bool* json,
                   const std::string& model_help) {
  app->add_option("run", *run, "Rig run id or name")->required();
  app->add_option("--db", *db, "Catalogue holding the run (and, for match, the dampers)");
  app->add_option("--model", *model, "Reference model: linear | asymmetric | bilinear" + model_help)
      ->check(CLI::IsMember({"linear", "asymmetric", "bilinear"}));
  app->add_flag("--json", *json, "JSON output");
}

}  // namespace

Command SetupImportRig(CLI::App& import, ImportRigOptions* o) {
  CLI::App* app = import.add_subcommand("rig", "Import a quarter-car rig record (schemas/rig-records.md)");
  app->add_option("file", o->file, "Rig record CSV")->required()->check(CLI::ExistingFile);
  app->add_option("--db", o->db, "Catalogue to import into (created if missing); not the shipped one");
  app->add_option("--name", o->name, "Run name (default: the file name without extension)");
  app->add_option(
      "--column", o->columns,
      "CANONICAL=[-]SOURCE[:UNIT], e.g. rel_m=-stroke:mm (repeatable); without :UNIT, a unit SOURCE's name ends in "
      "(stroke_mm) is read");
  Finite(app->add_option("--jitter-tolerance", o->jitter_tolerance,
                         "Largest sample-interval deviation from the median, as a fraction"),
         Range::kOpenHalf)
      ->capture_default_str();
  app->add_flag("--dry-run", o->dry_run, "Check everything, write nothing");
  app->add_flag("--json", o->json, "JSON output");
  return {app, [o](std::ostream& out) { return RunImportRig(*o, out); }};
}

int RunImportRig(const ImportRigOptions& o, std::ostream& out) {
  rig::RigReadOptions ro;
  for (const std::string& c : o.columns) ro.columns.push_back(rig::ColumnMapping::Parse(c));
  ro.jitter_tolerance = o.jitter_tolerance;
  const rig::RigRecord record = rig::ReadRigRecord(o.file, ro);  // every rule checked before the database is opened
  const std::string name = o.name.empty() ? std::filesystem::path(o.file).stem().string() : o.name;
  catalogue::Database db = OpenCatalogueForImport(CataloguePath(o.db), o.dry_run);
  const int64_t id = rig::ImportRigRun(db, record, name, o.file, catalogue::Sha256OfFile(o.file), o.dry_run);
  report::ImportRigOutput result;
  result.dry_run = o.dry_run;
  result.run_id = id;
  result.name = name;
  result.db_path = CataloguePath(o.db);  // a dry run into a catalogue not yet made checks against one in memory
  result.samples = static_cast<int64_t>(record.size());
  result.sample_rate_hz = record.sample_rate_hz;
  result.duration_s = record.duration_s();
  for (const rig::ColumnMapping& c : ro.columns)
    if (!c.note.empty()) result.notes.push_back(c.note);
  result.metadata_keys = static_cast<int>(record.metadata.size());
  for (const auto& [c, v] : record.extra) result.extra_channels.push_back(c);
  report::Write(result, report::FormatOf(o.json), out);
  return kExitOk;
}

Command SetupFit(CLI::App& parent, FitOptions* o) {
  CLI::App* app = parent.add_subcommand("fit", "Fit the impedance reference to a rig run with Ceres (output error)");
  AddRunOptions(app, &o->run, &o->db, &o->model, &o->json, " (default: asymmetric)");
  WritableFile(
      app->add_option("--html", o->html,
                      "Also write the report (measured against fitted deflection and force) as one self-contained HTML "
                      "file"));
  return {app, [o](std::ostream& out) { return RunFit(*o, out); }};
}

int RunFit(const FitOptions& o, std::ostream& out) {
  catalogue::Database db = OpenCatalogueForWriting(CataloguePath(o.db));
  const rig::RigRunInfo run = FindRun(db, o.run);
  const rig::RigRecord record = rig::LoadRigRecord(db, run);
  report::FitOutput result;
  result.run = run;
  result.fit = FitRun(record, o.model);
  result.db_path = db.path();
  const rig::ReferenceFit& f = result.fit;
  if (!o.html.empty()) {
    report::FitReportInputs in;
    in.title = "rig run " + std::to_string(run.id) + " '" + run.name + "', " + o.model + " reference";
    in.rows = {{"run", std::to_string(run.id) + " '" + run.name + "'"},
               {"source", run.source_path},
               {"imported (UTC)", run.imported_at},
               {"samples", std::to_string(run.samples) + " at " + ToText(run.sample_rate_hz, 6) + " Hz"},
               {"reference model", o.model},
               {"dampsel version", DAMPSEL_VERSION}};
    WriteOutputFile("--html", o.html, [&](std::ostream& file) { report::WriteFitHtml(record, f, in, file); });
  }
  // Kept with its verdict, usable or not.
  result.fit_id = rig::StoreRigFit(db, run.id, o.model, Json(result).dump());
  if (!o.html.empty()) result.html_path = o.html;
  report::Write(result, report::FormatOf(o.json), out);
  return f.usable ? kExitOk : kExitRuntimeError;
}

Command SetupMatch(CLI::App& parent, MatchOptions* o) {
  CLI::App* app = parent.add_subcommand("match", "Catalogue dampers nearest to the reference fitted to a rig run");
  AddRunOptions(app, &o->run, &o->db, &o->model, &o->json,
                " (default: that of the run's latest usable fit, else asymmetric)");
  app->add_flag("--csv", o->csv, "CSV output: a row per candidate, nearest first")->excludes("--json");
  app->add_option("--top", o->top, "How many to list")->capture_default_str();
  Finite(app->add_option("--motion-ratio", o->motion_ratio, "Damper travel per wheel travel"), Range::kPositive)
      ->capture_default_str();
  WritableFile(app->add_option(
      "--html", o->html,
      "Also write the report (the nearest dampers' laws against the fitted one, the velocity weights) as "
      "one self-contained HTML file"));
  return {app, [o](std::ostream& out) { return RunMatch(*o, out); }};
}

int RunMatch(const MatchOptions& o, std::ostream& out) {
  catalogue::Database db = OpenCatalogueForReading(CataloguePath(o.db));
  const rig::RigRunInfo run = FindRun(db, o.run);
  report::MatchOutput result;
  // The model a user fitted last (`fit --model bilinear`, then `match`), not silently another.
  std::string model = o.model;
  if (model.empty()) {
    const std::optional<rig::StoredRigFit> stored = rig::LatestUsableFit(db, run.id);
    model = stored ? stored->model : "asymmetric";
    result.model_source = stored ? report::MatchModelSource::kStoredFit : report::MatchModelSource::kDefault;
    if (stored) result.model_fit_id = stored->id;
  }
  result.fit.run = run;
  result.fit.fit = FitRun(rig::LoadRigRecord(db, run), model);
  result.fit.db_path = db.path();
  result.motion_ratio = o.motion_ratio;
  const rig::ReferenceFit& f = result.fit.fit;
  if (!f.usable)
    throw std::runtime_error("match: rig run " + std::to_string(run.id) + ": " + f.unusable_reason +
                             ", so there is nothing to match");
  rig::MatchOptions mo;
  mo.top = o.top;
  mo.motion_ratio = o.motion_ratio;
  const std::vector<damper::CatalogueDamper> dampers = catalogue::LoadCandidates(db);
  if (dampers.empty()) {  // a catalogue started empty by import rig (it said only "import curves first")
    throw std::invalid_argument(db.path() +
                                " holds no damper to match the fit against: import curves or dyno runs into it, or "
                                "import the rig run into your own copy of the shipped catalogue (dampsel db init "
                                "--db FILE)");
  }
  result.match = rig::MatchDampers(dampers, f, mo);
  result.left_out = catalogue::OneBranchSettings(dampers);
  const rig::MatchResult& m = result.match;
  if (!o.html.empty()) {
    report::MatchReportInputs in;
    in.title = "rig run " + std::to_string(run.id) + " '" + run.name + "', " + model + " reference";
    in.rows = {{"run", std::to_string(run.id) + " '" + run.name + "'"},
               {"reference model", model + (result.model_source == report::MatchModelSource::kOption
                                                ? ""
                                                : " (" + report::MatchModelBasis(result) + ")")},
               {"distance", report::MatchDistanceMeasure(m)},
               {"motion ratio", ToText(o.motion_ratio)},
               {"catalogue", std::to_string(m.dampers) + " dampers, " + std::to_string(m.settings) +
                                 " measured settings (adjustable ones also at their nearest position)"},
               {"verdict", m.matched ? "matched: the nearest is within " + ToText(100.0 * m.max_relative_distance) +
                                           " % of the reference's r.m.s. force"
                                     : "no catalogue damper matches (none within " +
                                           ToText(100.0 * m.max_relative_distance) + " %)"},
               {"dampsel version", DAMPSEL_VERSION}};
    if (!result.left_out.empty())
      in.rows.insert(in.rows.end() - 1, {"left out", report::OneBranchLine("matched", result.left_out)});
    WriteOutputFile("--html", o.html, [&](std::ostream& file) { report::WriteMatchHtml(f, m, in, file); });
  }
  report::Write(result, report::FormatOf(o.json, o.csv), out);
  return kExitOk;
}

}  // namespace dampsel::cli
