#include <chrono>
#include <filesystem>
#include <optional>
#include <stdexcept>

#include "catalogue/build.h"
#include "catalogue/catalogue.h"
#include "cli/catalogue_access.h"
#include "cli/catalogue_commands.h"
#include "report/db_output.h"
#include "rig/store.h"

namespace dampsel::cli {

std::vector<Command> SetupDb(CLI::App& parent, DbOptions* check, DbOptions* build, DbOptions* init, DbOptions* remove) {
  CLI::App* db = parent.add_subcommand("db", "Catalogue maintenance");
  db->require_subcommand(1);
  CLI::App* c = db->add_subcommand("check", "integrity_check, foreign_key_check and the schema version");
  c->add_option("--db", check->db, "Catalogue (default: the shipped one)");
  c->add_flag("--json", check->json, "JSON output");
  CLI::App* b = db->add_subcommand("build", "Build a catalogue from a manifest (the build runs this for db/)");
  b->add_option("--manifest", build->manifest, "Manifest (JSON, see schemas/catalogue-manifest.md)")
      ->check(CLI::ExistingFile)
      ->capture_default_str();
  WritableFile(b->add_option("--out", build->out, "Catalogue file to write (replaced)")->required());
  b->add_flag("--json", build->json, "JSON output (with the cross-checked branches)");
  CLI::App* i = db->add_subcommand("init", "Start your own catalogue as a copy of the shipped one");
  i->add_option("--db", init->db, "New catalogue file")->required();
  i->add_flag("--json", init->json, "JSON output");
  CLI::App* d = db->add_subcommand("delete", "Delete a damper, setting, rig run or rank run and what depends on it");
  d->add_option("KIND", remove->kind, "damper | setting | rig-run | rank-run")
      ->required()
      ->check(CLI::IsMember({"damper", "setting", "rig-run", "rank-run"}));
  d->add_option("ID", remove->target, "Its id (dampsel list, show, runs); a rig run's also its name")->required();
  d->add_option("--db", remove->db, "Your catalogue (the shipped one is read-only)")->required();
  d->add_flag("--yes", remove->yes, "Delete: without it, dampsel only says what would be deleted");
  d->add_flag("--json", remove->json, "JSON output (\"deleted\": false for what would be deleted)");
  return {{c, [check](std::ostream& out) { return RunDbCheck(*check, out); }},
          {b, [build](std::ostream& out) { return RunDbBuild(*build, out); }},
          {i, [init](std::ostream& out) { return RunDbInit(*init, out); }},
          {d, [remove](std::ostream& out) { return RunDbDelete(*remove, out); }}};
}

int RunDbCheck(const DbOptions& o, std::ostream& out) {
  report::DbCheckOutput result;
  result.db_path = o.db.empty() ? DefaultCatalogue() : o.db;
  RequireCataloguePath(result.db_path, /*create=*/false);
  // A file SQLite cannot open failed with its raw error ("SQLite exec failed:
  // file is not a database [PRAGMA journal_mode = WAL]"): the check names
  // what it is instead, and exits 1 as for any catalogue that is not ok.
  std::optional<catalogue::Database> db;
  try {
    db.emplace(catalogue::Database::OpenRaw(result.db_path, false));
  } catch (const std::runtime_error&) {
    const std::string verdict = catalogue::Database::QuickCheck(result.db_path);  // NotACatalogue: not SQLite
    if (verdict == "ok") throw;
    throw std::runtime_error("--db: '" + result.db_path + "' is damaged: SQLite cannot open it (" + verdict +
                             "). Restore it from a copy (or try `sqlite3 FILE .recover`)");
  }
  result.check = catalogue::CheckDatabase(*db);
  report::Write(result, report::FormatOf(o.json), out);
  return result.check.ok() ? kExitOk : kExitRuntimeError;
}

int RunDbBuild(const DbOptions& o, std::ostream& out) {
  if (!std::filesystem::exists(o.manifest))  // the default, db/catalogue.json, is relative to the working directory
    throw std::invalid_argument("--manifest: " + o.manifest +
                                " does not exist (run from the repository's top level, or give --manifest FILE)");
  const auto start = std::chrono::steady_clock::now();
  const catalogue::BuildReport r = catalogue::BuildCatalogueFile(o.manifest, o.out);
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  report::Write(report::DbBuildOutput(o.manifest, o.out, r, ms), report::FormatOf(o.json), out);
  return kExitOk;
}

int RunDbInit(const DbOptions& o, std::ostream& out) {
  RequireCataloguePath(o.db, /*create=*/true);
  if (std::filesystem::exists(o.db)) throw std::invalid_argument("--db: '" + o.db + "' exists already");
  catalogue::Database shipped = OpenCatalogueForReading(DefaultCatalogue());
  shipped.Prepare("VACUUM INTO ?").Bind(1, o.db).Run();
  report::Write(report::DbInitOutput{o.db, DefaultCatalogue()}, report::FormatOf(o.json), out);
  return kExitOk;
}

int RunDbDelete(const DbOptions& o, std::ostream& out) {
  const catalogue::DeleteKind kind = catalogue::DeleteKindFromString(o.kind);
  const bool rig_run = kind == catalogue::DeleteKind::kRigRun;
  std::optional<int64_t> id = IdOf(o.target);
  if (!id && !rig_run) {
    const std::string what = kind == catalogue::DeleteKind::kDamper    ? "damper (dampsel list)"
                             : kind == catalogue::DeleteKind::kSetting ? "setting (dampsel show)"
                                                                       : "rank run (dampsel runs)";
    throw std::invalid_argument("ID: " + NotAnId(o.target, what));
  }
  report::DbDeleteOutput result;
  result.db_path = o.db;
  result.deleted = o.yes;
  catalogue::Database db = o.yes ? OpenCatalogueForWriting(o.db) : OpenCatalogueForReading(o.db);
  if (rig_run) {  // by id or by name, as fit and match take it
    const auto run = rig::FindRigRun(db, o.target);
    if (!run) throw std::invalid_argument("db delete: no rig run '" + o.target + "' (see dampsel runs)");
    id = run->id;
  }
  result.plan = o.yes ? catalogue::Delete(db, kind, *id) : catalogue::PlanDelete(db, kind, *id);
  report::Write(result, report::FormatOf(o.json), out);
  return kExitOk;  // a preview is not an error: it did what was asked
}

}  // namespace dampsel::cli
