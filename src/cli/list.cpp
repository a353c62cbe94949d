#include "catalogue/catalogue.h"
#include "cli/catalogue_access.h"
#include "cli/catalogue_commands.h"
#include "report/json.h"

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
  const auto rows = catalogue::ListDampers(db, f);
  if (o.json) {
    Json list = Json::array();
    for (const auto& r : rows) {
      list.push_back({{"id", r.id.value},
                      {"make", r.info.make},
                      {"model", r.info.model},
                      {"valving", r.info.valving},
                      {"adjustable", r.info.adjustable},
                      {"kind", r.info.kind},
                      {"settings", r.settings},
                      {"points", r.points},
                      {"source_repository", r.info.source_repository},
                      {"source_commit", r.info.source_commit},
                      {"licence", r.info.licence}});
    }
    out << Json{{"dampers", list}}.dump() << '\n';
    return kExitOk;
  }
  if (o.csv) {
    out << "id,make,model,valving,adjustable,kind,settings,points,source_repository,source_commit,licence\n";
    auto q = [](const std::string& s) { return "\"" + s + "\""; };
    for (const auto& r : rows) {
      out << r.id.value << ',' << q(r.info.make) << ',' << q(r.info.model) << ',' << q(r.info.valving) << ','
          << (r.info.adjustable ? 1 : 0) << ',' << r.info.kind << ',' << r.settings << ',' << r.points << ','
          << q(r.info.source_repository) << ',' << r.info.source_commit << ',' << q(r.info.licence) << '\n';
    }
    return kExitOk;
  }
  // 120 columns: the damper's names in one column, the source repository
  // and the licence's first clause ("BSD-3-Clause", "none stated")
  // shortened; --wide and --json give them whole.
  std::vector<std::vector<std::string>> table;
  table.reserve(rows.size());
  const auto cut = [&](const std::string& text, std::size_t width, bool middle = false) {
    return o.wide ? text : Truncate(text, width, middle);
  };
  for (const auto& r : rows) {
    const std::string licence = r.info.licence.empty() ? "not recorded" : r.info.licence;
    table.push_back({std::to_string(r.id.value), cut(r.info.DisplayName(), 36), r.info.adjustable ? "yes" : "no",
                     catalogue::ShortKind(r.info.kind), std::to_string(r.settings), std::to_string(r.points),
                     cut(r.info.source_repository, 24, true),
                     o.wide ? licence : Truncate(Trim(licence.substr(0, licence.find_first_of(";("))), 12)});
  }
  PrintTable(out, {"id", "damper", "adj.", "kind", "settings", "points", "source", "licence"}, table);
  return kExitOk;
}

}  // namespace dampsel::cli
