#include "cli/report.h"

#include <stdexcept>

#include "catalogue/catalogue.h"
#include "cli/catalogue_access.h"
#include "cli/catalogue_commands.h"
#include "report/html.h"
#include "report/rank_json.h"
#include "report/rank_report.h"

namespace dampsel::cli {

Command SetupReport(CLI::App& parent, ReportOptions* o) {
  CLI::App* app = parent.add_subcommand("report", "The HTML report of a stored rank run (dampsel runs lists them)");
  app->add_option("RUN_ID", o->run, "Rank run id")->required();
  app->add_option("--db", o->db, "Catalogue the run was stored in");
  app->add_option("--html", o->html, "Write the report to FILE (one self-contained HTML file)")->required();
  return {app, [o](std::ostream& out) { return RunReport(*o, out); }};
}

int RunReport(const ReportOptions& o, std::ostream& out) {
  const std::string path = o.db.empty() ? DefaultCatalogue() : o.db;
  catalogue::Database db = OpenCatalogueForReading(path);
  const auto run = catalogue::LoadRankRun(db, o.run);
  if (!run)
    throw std::invalid_argument("RUN_ID: no rank run " + std::to_string(o.run) + " in " + path + " (see dampsel runs)");
  rank::RankResult result;
  report::RankReportInputs in;
  try {
    const Json inputs = Json::parse(run->inputs);
    result = Json::parse(run->results).get<rank::RankResult>();
    const Json& car = inputs.at("vehicle");
    for (auto* f = model::QuarterCarFieldsBegin(); f != model::QuarterCarFieldsEnd(); ++f)
      in.vehicle.car.*(f->member) = car.at(f->name).get<double>();
    in.vehicle.motion_ratio = car.at("motion_ratio").get<double>();
    in.vehicle.travel_compression_m = in.vehicle.travel_extension_m = car.at("travel_m").get<double>();
    std::string specs;
    for (const auto& s : inputs.at("scenario_specs")) specs += (specs.empty() ? "" : ",") + s.get<std::string>();
    in.scenarios = rank::ParseScenarios(specs);
    for (const auto& row : inputs.at("settings"))
      in.settings.emplace_back(row.at(0).get<std::string>(), row.at(1).get<std::string>());
  } catch (const Json::exception& e) {
    throw std::runtime_error("rank run " + std::to_string(o.run) + " was stored by dampsel " + run->dampsel_version +
                             " without what the report needs (" + e.what() + "); rank again to report it");
  }
  in.settings.emplace_back("rank run", std::to_string(run->id) + ", " + run->created_at + " UTC");
  report::WriteHtmlFile(o.html, [&](std::ostream& file) { report::WriteRankHtml(result, in, file); });
  out << "HTML report of rank run " << run->id << " (" << run->created_at << ") written to " << o.html << '\n';
  return kExitOk;
}

}  // namespace dampsel::cli
