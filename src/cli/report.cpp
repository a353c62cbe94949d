#include "cli/report.h"

#include <stdexcept>

#include "catalogue/catalogue.h"
#include "cli/catalogue_access.h"
#include "cli/catalogue_commands.h"
#include "common/output_file.h"
#include "report/html.h"
#include "report/rank_json.h"
#include "report/rank_output.h"
#include "report/rank_report.h"

namespace dampsel::cli {

Command SetupReport(CLI::App& parent, ReportOptions* o) {
  CLI::App* app = parent.add_subcommand("report", "The HTML report of a stored rank run (dampsel runs lists them)");
  Id(app->add_option("RUN_ID", o->run, "Rank run id"), "rank run (dampsel runs)")->required();
  app->add_option("--db", o->db, "Catalogue the run was stored in");
  WritableFile(
      app->add_option("--html", o->html, "Write the report to FILE (one self-contained HTML file)")->required());
  return {app, [o](std::ostream& out) { return RunReport(*o, out); }};
}

int RunReport(const ReportOptions& o, std::ostream& out) {
  const std::string path = o.db.empty() ? DefaultCatalogue() : o.db;
  catalogue::Database db = OpenCatalogueForReading(path);
  const auto run = catalogue::LoadRankRun(db, o.run);
  if (!run)
    throw std::invalid_argument("RUN_ID: no rank run " + std::to_string(o.run) + " in " + path + " (see dampsel runs)");
  const report::RankOutput stored = report::FromStoredRun(*run);
  WriteOutputFile("--html", o.html,
                  [&](std::ostream& file) { report::WriteRankHtml(stored.result, stored.inputs, file); });
  out << "HTML report of rank run " << run->id << " (" << run->created_at << ") written to " << o.html << '\n';
  return kExitOk;
}

}  // namespace dampsel::cli
