#include <set>
#include <string>

#include "catalogue/catalogue.h"
#include "cli/catalogue_access.h"
#include "cli/catalogue_commands.h"
#include "cli/common.h"
#include "report/list_output.h"

namespace dampsel::cli {

Command SetupList(CLI::App& parent, ListOptions* o) {
  CLI::App* app = parent.add_subcommand("list", "List the catalogue's dampers with their provenance");
  app->add_option("--db", o->db, "Catalogue (default: the shipped one)");
  app->add_option("--make", o->make, "Only this make");
  app->add_flag("--adjustable", o->adjustable, "Only adjustable dampers");
  app->add_flag("--wide", o->wide, "Every column in full (the default fits 120 columns)");
  app->add_option("--kind", o->kinds,
                  "Only these kinds, comma-separated: measured, digitized, vehicle_model, manufacturer, user, target");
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
  const report::ListOutput list{catalogue::ListDampers(db, f)};
  const report::Format format = report::FormatOf(o.json, o.csv);
  report::Write(list, format, out, {o.wide});
  // An empty table said nothing; the text names the filter and the makes there are.
  if (list.dampers.empty() && format == report::Format::kText) {
    std::set<std::string> makes;
    for (const catalogue::DamperRow& d : catalogue::ListDampers(db)) makes.insert(d.info.make);
    std::string names;
    for (const std::string& m : makes) names += (names.empty() ? "" : ", ") + m;
    out << Wrap(std::string("No") + (o.adjustable ? " adjustable" : "") + " damper" +
                (o.make.empty() ? "" : " of make '" + o.make + "'") + (o.kinds.empty() ? "" : " of kind " + o.kinds) +
                " in " + db.path() + "; its makes: " + (names.empty() ? "none (it is empty)" : names));
  }
  return kExitOk;
}

}  // namespace dampsel::cli
