#include <chrono>
#include <filesystem>
#include <stdexcept>

#include "catalogue/build.h"
#include "catalogue/catalogue.h"
#include "cli/catalogue_access.h"
#include "cli/catalogue_commands.h"

namespace dampsel::cli {

std::vector<Command> SetupDb(CLI::App& parent, DbOptions* check, DbOptions* build, DbOptions* init, DbOptions* remove) {
  CLI::App* db = parent.add_subcommand("db", "Catalogue maintenance");
  db->require_subcommand(1);
  CLI::App* c = db->add_subcommand("check", "integrity_check, foreign_key_check and the schema version");
  c->add_option("--db", check->db, "Catalogue (default: the shipped one)");
  CLI::App* b = db->add_subcommand("build", "Build a catalogue from a manifest (the build runs this for db/)");
  b->add_option("--manifest", build->manifest, "Manifest (JSON, see schemas/catalogue-manifest.md)")
      ->check(CLI::ExistingFile)
      ->capture_default_str();
  b->add_option("--out", build->out, "Catalogue file to write (replaced)")->required();
  CLI::App* i = db->add_subcommand("init", "Start your own catalogue as a copy of the shipped one");
  i->add_option("--db", init->db, "New catalogue file")->required();
  CLI::App* d = db->add_subcommand("delete", "Delete a damper, setting, rig run or rank run and what depends on it");
  d->add_option("KIND", remove->kind, "damper | setting | rig-run | rank-run")
      ->required()
      ->check(CLI::IsMember({"damper", "setting", "rig-run", "rank-run"}));
  d->add_option("ID", remove->id, "Its id (dampsel list, show, runs)")->required();
  d->add_option("--db", remove->db, "Your catalogue (the shipped one is read-only)")->required();
  d->add_flag("--yes", remove->yes, "Delete: without it, dampsel only says what would be deleted");
  return {{c, [check](std::ostream& out) { return RunDbCheck(*check, out); }},
          {b, [build](std::ostream& out) { return RunDbBuild(*build, out); }},
          {i, [init](std::ostream& out) { return RunDbInit(*init, out); }},
          {d, [remove](std::ostream& out) { return RunDbDelete(*remove, out); }}};
}

int RunDbCheck(const DbOptions& o, std::ostream& out) {
  catalogue::Database db = catalogue::Database::OpenRaw(o.db.empty() ? DefaultCatalogue() : o.db, false);
  const catalogue::CheckReport r = catalogue::CheckDatabase(db);
  out << "integrity_check: " << r.integrity << "\nforeign_key_check: "
      << (r.foreign_key_violations.empty() ? "ok" : std::to_string(r.foreign_key_violations.size()) + " violations")
      << '\n';
  for (const auto& v : r.foreign_key_violations) out << "  " << v << '\n';
  out << "schema version: " << r.schema_version << " (this dampsel: " << r.latest_schema_version << ")";
  if (r.schema_version > r.latest_schema_version)
    out << ": newer than this dampsel; use the dampsel that wrote it, or a newer one";
  if (r.schema_version < r.latest_schema_version)
    out << ": older; any query of a writable catalogue migrates it (dampsel list --db FILE)";
  out << '\n' << (r.ok() ? "ok" : "not ok") << '\n';
  return r.ok() ? kExitOk : kExitRuntimeError;
}

int RunDbBuild(const DbOptions& o, std::ostream& out) {
  const auto start = std::chrono::steady_clock::now();
  const catalogue::BuildReport r = catalogue::BuildCatalogueFile(o.manifest, o.out);
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  out << o.out << ": " << r.dampers << " dampers, " << r.settings << " settings, " << r.points << " points from "
      << r.files << " files; " << r.repairs << " repairs logged; " << r.fits << " parametric fits; "
      << r.cross_checks.size() << " cross-checked branches (" << ToText(ms, 3) << " ms)\n";
  return kExitOk;
}

int RunDbInit(const DbOptions& o, std::ostream& out) {
  if (std::filesystem::exists(o.db)) throw std::invalid_argument("--db: '" + o.db + "' exists already");
  catalogue::Database shipped = OpenCatalogueForReading(DefaultCatalogue());
  shipped.Prepare("VACUUM INTO ?").Bind(1, o.db).Run();
  out << "created " << o.db << " from " << DefaultCatalogue() << '\n';
  return kExitOk;
}

int RunDbDelete(const DbOptions& o, std::ostream& out) {
  const catalogue::DeleteKind kind = catalogue::DeleteKindFromString(o.kind);
  if (!o.yes) {
    catalogue::Database db = OpenCatalogueForReading(o.db);
    const catalogue::DeletePlan p = catalogue::PlanDelete(db, kind, o.id);
    out << Wrap("Would delete " + p.what);
    for (const auto& d : p.dependants) out << "  " << Wrap("with " + d, 118, "    ");
    out << "Nothing deleted: add --yes to delete.\n";
    return kExitUsageError;
  }
  catalogue::Database db = OpenCatalogueForWriting(o.db);
  const catalogue::DeletePlan p = catalogue::Delete(db, kind, o.id);
  out << Wrap("Deleted " + p.what);
  for (const auto& d : p.dependants) out << "  " << Wrap("with " + d, 118, "    ");
  return kExitOk;
}

}  // namespace dampsel::cli
