#include "cli/rig.h"

#include <cmath>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "catalogue/catalogue.h"
#include "cli/catalogue_access.h"
#include "cli/catalogue_commands.h"
#include "report/fit_report.h"
#include "report/html.h"
#include "report/json.h"
#include "report/match_report.h"
#include "report/rig_json.h"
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

std::string Number(double x, int precision = 5) { return std::isfinite(x) ? ToText(x, precision) : std::string("n/a"); }

// A fit with the run it belongs to: printed by fit and match, stored by fit.
Json FitJson(const rig::RigRunInfo& run, const rig::ReferenceFit& f) {
  Json j = {{"run_id", run.id}, {"run", run.name}};
  j.update(Json(f));
  j["samples"] = run.samples;
  return j;
}

// The fit of a run's record (loaded from the catalogue).
rig::ReferenceFit FitRun(const rig::RigRecord& record, const std::string& model) {
  rig::ReferenceFitOptions fo;
  fo.model = rig::ReferenceModelFromString(model);
  return rig::FitReference(record, fo);
}

// RUN, --db, --model and --json, shared by fit and match.
void AddRunOptions(CLI::App* app, std::string* run, std::string* db, std::string* model, bool* json) {
  app->add_option("run", *run, "Rig run id or name")->required();
  app->add_option("--db", *db, "Catalogue holding the run (and, for match, the dampers)");
  app->add_option("--model", *model, "Reference model: linear | asymmetric | bilinear")
      ->check(CLI::IsMember({"linear", "asymmetric", "bilinear"}))
      ->capture_default_str();
  app->add_flag("--json", *json, "JSON output");
}

const char* kFormulation =
    "output error: K̄·x + D̄(ẋ) = F − F₀ simulated from the measured force (RK4), compared with the measured deflection; "
    "Ceres, Huber loss, bounded parameters; stderr from Ceres' covariance";

}  // namespace

Command SetupImportRig(CLI::App& import, ImportRigOptions* o) {
  CLI::App* app = import.add_subcommand("rig", "Import a quarter-car rig record (schemas/rig-records.md)");
  app->add_option("file", o->file, "Rig record CSV")->required()->check(CLI::ExistingFile);
  app->add_option("--db", o->db, "Catalogue to import into (created if missing); not the shipped one");
  app->add_option("--name", o->name, "Run name (default: the file name without extension)");
  app->add_option("--column", o->columns, "CANONICAL=[-]SOURCE[:UNIT], e.g. rel_m=-stroke:mm (repeatable)");
  Finite(app->add_option("--jitter-tolerance", o->jitter_tolerance,
                         "Largest sample-interval deviation from the median, as a fraction"))
      ->capture_default_str();
  app->add_flag("--json", o->json, "JSON output");
  return {app, [o](std::ostream& out) { return RunImportRig(*o, out); }};
}

int RunImportRig(const ImportRigOptions& o, std::ostream& out) {
  rig::RigReadOptions ro;
  for (const std::string& c : o.columns) ro.columns.push_back(rig::ColumnMapping::Parse(c));
  ro.jitter_tolerance = o.jitter_tolerance;
  const rig::RigRecord record = rig::ReadRigRecord(o.file, ro);  // every rule checked before the database is opened
  const std::string name = o.name.empty() ? std::filesystem::path(o.file).stem().string() : o.name;
  catalogue::Database db = OpenCatalogueForWriting(CataloguePath(o.db));
  const int64_t id = rig::ImportRigRun(db, record, name, o.file, catalogue::Sha256OfFile(o.file));
  if (o.json) {
    Json j = {{"run_id", id},
              {"name", name},
              {"samples", record.size()},
              {"sample_rate_hz", record.sample_rate_hz},
              {"duration_s", record.duration_s()},
              {"extra_channels", Json::array()}};
    for (const auto& [c, v] : record.extra) j["extra_channels"].push_back(c);
    out << j.dump() << '\n';
    return kExitOk;
  }
  out << "Imported rig run " << id << " '" << name << "': " << record.size() << " samples at "
      << ToText(record.sample_rate_hz, 6) << " Hz (" << ToText(record.duration_s(), 6) << " s), "
      << record.metadata.size() << " metadata keys, " << record.extra.size() << " extra channels, into " << db.path()
      << "\nNext: dampsel fit " << id << " --db " << db.path() << '\n';
  return kExitOk;
}

Command SetupFit(CLI::App& parent, FitOptions* o) {
  CLI::App* app = parent.add_subcommand("fit", "Fit the impedance reference to a rig run with Ceres (output error)");
  AddRunOptions(app, &o->run, &o->db, &o->model, &o->json);
  app->add_option("--html", o->html,
                  "Also write the report (measured against fitted deflection and force) as one self-contained HTML "
                  "file");
  return {app, [o](std::ostream& out) { return RunFit(*o, out); }};
}

int RunFit(const FitOptions& o, std::ostream& out) {
  catalogue::Database db = OpenCatalogueForWriting(CataloguePath(o.db));
  const rig::RigRunInfo run = FindRun(db, o.run);
  const rig::RigRecord record = rig::LoadRigRecord(db, run);
  const rig::ReferenceFit f = FitRun(record, o.model);
  const std::string json = FitJson(run, f).dump();
  if (!o.html.empty()) {
    report::FitReportInputs in;
    in.title = "rig run " + std::to_string(run.id) + " '" + run.name + "', " + o.model + " reference";
    in.rows = {{"run", std::to_string(run.id) + " '" + run.name + "'"},
               {"source", run.source_path},
               {"imported (UTC)", run.imported_at},
               {"samples", std::to_string(run.samples) + " at " + ToText(run.sample_rate_hz, 6) + " Hz"},
               {"reference model", o.model},
               {"dampsel version", DAMPSEL_VERSION}};
    report::WriteHtmlFile(o.html, [&](std::ostream& file) { report::WriteFitHtml(record, f, in, file); });
  }
  const int64_t fit_id = rig::StoreRigFit(db, run.id, o.model, json);  // kept with its verdict, usable or not
  const int code = f.usable ? kExitOk : kExitRuntimeError;
  if (o.json) {
    out << json << '\n';
    return code;
  }
  out << "Rig run " << run.id << " '" << run.name << "' (" << run.samples << " samples at "
      << ToText(run.sample_rate_hz, 6) << " Hz), " << o.model << " reference\n"
      << kFormulation << "\n\n";
  std::vector<std::vector<std::string>> rows;
  rows.reserve(f.parameters.size());
  for (const auto& p : f.parameters) rows.push_back({p.name, Number(p.value, 6), Number(p.stderr_value, 3)});
  PrintTable(out, {"parameter", "value", "stderr"}, rows);
  out << "\ndeflection error r.m.s. " << Number(1e3 * f.rms_error_m, 4) << " mm ("
      << Number(100.0 * f.relative_rms_error, 3) << " % of the deflection r.m.s.); cost " << Number(f.cost, 6) << "; "
      << f.iterations << " iterations; Ceres: " << f.termination << (f.converged ? "" : " (did not converge)") << '\n';
  if (!f.covariance_note.empty()) out << "note: " << f.covariance_note << '\n';
  if (!f.usable) {
    out << "NOT USABLE: " << f.unusable_reason << ".\nStored as fit " << fit_id << " with that verdict.\n";
    return code;
  }
  if (!o.html.empty()) out << "HTML report: " << o.html << '\n';
  out << "Stored as fit " << fit_id << ". Next: dampsel match " << run.id << " --model " << o.model << " --db "
      << db.path() << '\n';
  return kExitOk;
}

Command SetupMatch(CLI::App& parent, MatchOptions* o) {
  CLI::App* app = parent.add_subcommand("match", "Catalogue dampers nearest to the reference fitted to a rig run");
  AddRunOptions(app, &o->run, &o->db, &o->model, &o->json);
  app->add_option("--top", o->top, "How many to list")->capture_default_str();
  Finite(app->add_option("--motion-ratio", o->motion_ratio, "Damper travel per wheel travel"))->capture_default_str();
  app->add_option("--html", o->html,
                  "Also write the report (the nearest dampers' laws against the fitted one, the velocity weights) as "
                  "one self-contained HTML file");
  return {app, [o](std::ostream& out) { return RunMatch(*o, out); }};
}

int RunMatch(const MatchOptions& o, std::ostream& out) {
  catalogue::Database db = OpenCatalogueForReading(CataloguePath(o.db));
  const rig::RigRunInfo run = FindRun(db, o.run);
  const rig::ReferenceFit f = FitRun(rig::LoadRigRecord(db, run), o.model);
  if (!f.usable)
    throw std::runtime_error("match: rig run " + std::to_string(run.id) + ": " + f.unusable_reason +
                             ", so there is nothing to match");
  rig::MatchOptions mo;
  mo.top = o.top;
  mo.motion_ratio = o.motion_ratio;
  const rig::MatchResult m = rig::MatchDampers(catalogue::LoadCandidates(db), f, mo);
  const double v_lo = m.grid.velocity_mps.front(), v_hi = m.grid.velocity_mps.back();
  // The nearest damper is a match only if it is nearer than this share of
  // the reference's own r.m.s. force.
  constexpr double kMaxRelativeDistance = 0.25;
  const bool matched = !m.candidates.empty() && m.candidates.front().relative_distance <= kMaxRelativeDistance;
  const std::string measure = "r.m.s. over the record's velocity distribution (" + ToText(v_lo, 3) + " to " +
                              ToText(v_hi, 3) + " m/s at the wheel, 0.5–99.5 %) of MR·F_d(MR·v) − D̄(v), in N";
  if (!o.html.empty()) {
    report::MatchReportInputs in;
    in.title = "rig run " + std::to_string(run.id) + " '" + run.name + "', " + o.model + " reference";
    in.rows = {{"run", std::to_string(run.id) + " '" + run.name + "'"},
               {"reference model", o.model},
               {"distance", measure},
               {"motion ratio", ToText(o.motion_ratio)},
               {"catalogue", std::to_string(m.dampers) + " dampers, " + std::to_string(m.settings) +
                                 " measured settings (adjustable ones also at their nearest position)"},
               {"verdict",
                matched ? "matched: the nearest is within " + ToText(100.0 * kMaxRelativeDistance) +
                              " % of the reference's r.m.s. force"
                        : "no catalogue damper matches (none within " + ToText(100.0 * kMaxRelativeDistance) + " %)"},
               {"dampsel version", DAMPSEL_VERSION}};
    report::WriteHtmlFile(o.html, [&](std::ostream& file) { report::WriteMatchHtml(f, m, in, file); });
  }
  if (o.json) {
    Json j = {{"fit", FitJson(run, f)},
              {"distance_measure", measure},
              {"velocity_min_mps", v_lo},
              {"velocity_max_mps", v_hi},
              {"reference_rms_force_N", m.reference_rms_force_N},
              {"motion_ratio", o.motion_ratio},
              {"matched", matched},
              {"max_relative_distance", kMaxRelativeDistance},
              {"candidates", Json::array()}};
    int rank = 0;
    for (const auto& c : m.candidates) {
      Json x = {{"rank", ++rank}};
      x.update(Json(c));
      j["candidates"].push_back(std::move(x));
    }
    out << j.dump() << '\n';
    return kExitOk;
  }
  out << "Rig run " << run.id << " '" << run.name << "': " << o.model << " reference (";
  for (std::size_t i = 0; i < f.parameters.size(); ++i)
    out << (i ? ", " : "") << f.parameters[i].name << " " << Number(f.parameters[i].value, 5);
  out << ")\ndistance: " << measure << "; the reference's r.m.s. force there is " << Number(m.reference_rms_force_N, 4)
      << " N\n"
      << m.dampers << " dampers, " << m.settings
      << " measured settings, adjustable ones also at their nearest position (NLopt BOBYQA)\n\n";
  std::vector<std::vector<std::string>> rows;
  int rank = 0;
  for (const auto& c : m.candidates) {
    rows.push_back({std::to_string(++rank), std::to_string(c.damper.value) + " " + c.damper_name,
                    c.setting + (c.optimized ? " (opt)" : ""), Number(c.distance_N, 4),
                    Number(100.0 * c.relative_distance, 3), Number(c.max_difference_N, 4),
                    Number(100.0 * c.extrapolated_fraction, 3)});
  }
  PrintTable(out, {"rank", "damper", "setting", "distance [N]", "relative [%]", "max diff [N]", "extrapolated [%]"},
             rows);
  if (!matched) {
    out << "\nNo catalogue damper matches: even the nearest is "
        << Number(100.0 * m.candidates.front().relative_distance, 3)
        << " % of the reference's r.m.s. force away (a match is within " << Number(100.0 * kMaxRelativeDistance, 3)
        << " %).\n";
  }
  return kExitOk;
}

}  // namespace dampsel::cli
