#include "cli/runs.h"

#include <stdexcept>

#include "catalogue/catalogue.h"
#include "cli/catalogue_access.h"
#include "cli/catalogue_commands.h"
#include "report/rank_output.h"
#include "report/rig_output.h"
#include "rig/store.h"

namespace dampsel::cli {

Command SetupRuns(CLI::App& parent, RunsOptions* o) {
  CLI::App* app = parent.add_subcommand("runs", "Stored rank runs and rig runs: list them, or show a rank run again");
  app->add_option("--db", o->db, "Catalogue the runs were stored in");
  Id(app->add_option("--show", o->show,
                     "Show rank run ID again: its ranking as rank printed it (--json: its stored inputs and results)"),
     "rank run (dampsel runs)");
  app->add_flag("--json", o->json, "JSON output of the list");
  app->add_flag("--wide", o->wide, "Every column in full (the default fits 120 columns)");
  return {app, [o](std::ostream& out) { return RunRuns(*o, out); }};
}

int RunRuns(const RunsOptions& o, std::ostream& out) {
  catalogue::Database db = OpenCatalogueForReading(o.db.empty() ? DefaultCatalogue() : o.db);
  if (o.show != RunsOptions::kNotGiven) {
    const auto run = o.show > 0 ? catalogue::LoadRankRun(db, o.show) : std::nullopt;
    if (!run) throw std::invalid_argument("--show: no rank run " + std::to_string(o.show) + " (see dampsel runs)");
    if (o.json) {
      const Json j = {{"id", run->id},
                      {"created_at", run->created_at},
                      {"dampsel_version", run->dampsel_version},
                      {"inputs", Json::parse(run->inputs)},
                      {"results", Json::parse(run->results)}};
      out << j.dump() << '\n';
    } else {
      out << "Rank run " << run->id << ", " << run->created_at << ", dampsel " << run->dampsel_version << "\n\n";
      report::Write(report::FromStoredRun(*run), report::Format::kText, out, {o.wide});
    }
    return kExitOk;
  }
  report::RunsOutput result;
  for (const auto& r : catalogue::ListRankRuns(db))
    result.rank_runs.push_back(report::SummarizeRankRun(*catalogue::LoadRankRun(db, r.id)));
  for (const auto& r : rig::ListRigRuns(db))
    result.rig_runs.push_back({r, static_cast<int>(rig::CountRigFits(db, r.id))});
  report::Write(result, report::FormatOf(o.json), out, {o.wide});
  return kExitOk;
}

}  // namespace dampsel::cli
