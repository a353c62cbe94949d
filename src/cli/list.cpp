#include "catalogue/catalogue.h"
#include "cli/catalogue_access.h"
#include "cli/catalogue_commands.h"
#include "report/list_output.h"

namespace dampsel::cli {

Command SetupList(CLI::App& parent, ListOptions* o) {
  CLI::App* app = parent.add_subcommand("list", "List the catalogue's dampers with their provenance");
  app->add_option("--db", o->db, "Catalogue (default: the shipped one)");
  app->add_option("--make", o->make, "Only this make");
  app->add_flag("--adjustable", o->adjustable, "Only adjustable dampers");
  app->add_flag("--wide", o->wide, "Every column in full (the default fits 120 columns)");
  app->add_option("--kind", o->kinds,
                  "Only these kinds, comma-separated: measured, digitized, vehicle_model, manufacturer, user");
  auto* json = app->add_flag("--json", o->json, "JSON output");
  app->add_flag("--csv", o->csv, "CSV output")->excludes(json);
  return {app, [o](std::ostream& out) { return RunList(*o, out); }};
}

int RunList(const ListOptions& o, std::ostream& out) {
  catalogue::Database db = OpenCatalogueForReading(o.db.empty() ? DefaultCatalogue() : o.db);
  catalogue::ListFilter f;
  if (!o.make.empty()) f.make = o.make;
  f.adjustable_only = o.adjustable;
  if (!o.kinds.empty()) f.kinds = catalogue::KindsFromText(o.kinds, "--kind");
  report::Write(report::ListOutput{catalogue::ListDampers(db, f)}, report::FormatOf(o.json, o.csv), out, {o.wide});
  return kExitOk;
}

}  // namespace dampsel::cli
