#include "cli/runs.h"

#include <stdexcept>

#include "catalogue/catalogue.h"
#include "cli/catalogue_access.h"
#include "cli/catalogue_commands.h"
#include "report/json.h"
#include "rig/store.h"

namespace dampsel::cli {

Command SetupRuns(CLI::App& parent, RunsOptions* o) {
  CLI::App* app = parent.add_subcommand("runs", "Stored rank runs and rig runs: list them, or show a rank run again");
  app->add_option("--db", o->db, "Catalogue the runs were stored in");
  app->add_option("--show", o->show, "Print run ID: its inputs and results as JSON");
  return {app, [o](std::ostream& out) { return RunRuns(*o, out); }};
}

int RunRuns(const RunsOptions& o, std::ostream& out) {
  catalogue::Database db = OpenCatalogueForReading(o.db.empty() ? DefaultCatalogue() : o.db);
  if (o.show > 0) {
    const auto run = catalogue::LoadRankRun(db, o.show);
    if (!run) throw std::invalid_argument("--show: no rank run " + std::to_string(o.show) + " (see dampsel runs)");
    const Json j = {{"id", run->id},
                    {"created_at", run->created_at},
                    {"dampsel_version", run->dampsel_version},
                    {"inputs", Json::parse(run->inputs)},
                    {"results", Json::parse(run->results)}};
    out << j.dump() << '\n';
    return kExitOk;
  }
  std::vector<std::vector<std::string>> rows;
  for (const auto& r : catalogue::ListRankRuns(db))
    rows.push_back({std::to_string(r.id), r.created_at, r.dampsel_version});
  out << "Rank runs\n";
  PrintTable(out, {"run", "created (UTC)", "dampsel"}, rows);
  std::vector<std::vector<std::string>> rigs;
  for (const auto& r : rig::ListRigRuns(db)) {
    rigs.push_back({std::to_string(r.id), r.name, r.imported_at, std::to_string(r.samples), ToText(r.sample_rate_hz, 6),
                    std::to_string(rig::CountRigFits(db, r.id)), r.source_path});
  }
  out << "\nRig runs (dampsel import rig; fit and match them by id or name)\n";
  PrintTable(out, {"run", "name", "imported (UTC)", "samples", "rate [Hz]", "fits", "source"}, rigs);
  return kExitOk;
}

}  // namespace dampsel::cli
