#include "cli/export.h"

#include "catalogue/exchange.h"
#include "common/output_file.h"

namespace dampsel::cli {

Command SetupExport(CLI::App& parent, ExportOptions* o) {
  CLI::App* app = parent.add_subcommand(
      "export", "Write a catalogue setting, or an adjustable damper at a position, as Chrono JSON, Adams .dpr or CSV");
  Id(app->add_option("ID", o->damper.damper_id, "Catalogue damper id (dampsel list)"), "damper (dampsel list)")
      ->required();
  app->add_option("--setting", o->damper.setting, "Setting label");
  app->add_option("--at", o->damper.at,
                  "Adjuster position of an adjustable damper, e.g. LS=3,HS=4.3 (as rank gives it)");
  app->add_option("--format", o->format,
                  "chrono-json (\"Damping Curve Data\", m/s and N), adams-dpr ([UNITS] mm, newton, second) or csv "
                  "(dampsel's long format)")
      ->required()
      ->check(CLI::IsMember({"chrono-json", "adams-dpr", "csv"}));
  WritableFile(app->add_option("--output", o->output, "File to write (default: stdout)"));
  app->add_option("--db", o->damper.db, "Catalogue (default: the shipped one)");
  return {app, [o](std::ostream& out) { return RunExport(*o, out); }};
}

int RunExport(const ExportOptions& o, std::ostream& out) {
  const ChosenDamper chosen = ChooseDamper(o.damper);
  const std::optional<damper::Curve>& curve = chosen.force.curve();
  if (!curve) throw std::invalid_argument("damper " + std::to_string(o.damper.damper_id) + " has no curve to export");
  const catalogue::ExchangeCurve c = catalogue::FromCurve(*curve, chosen.description);
  std::string comment = "exported by dampsel ";
  comment += DAMPSEL_VERSION;
  comment += " from catalogue damper " + std::to_string(o.damper.damper_id) + ": " + chosen.description;
  const std::string text = o.format == "chrono-json" ? catalogue::WriteChronoJson(c, comment)
                           : o.format == "adams-dpr" ? catalogue::WriteAdamsDpr(c, comment)
                                                     : catalogue::WriteSignedCsv(c, comment);
  if (o.output.empty()) {
    out << text;
    return kExitOk;
  }
  WriteOutputFile(
      "--output", o.output, [&text](std::ostream& f) { f << text; }, std::ios::binary);
  out << "wrote " << chosen.description << " (" << c.velocity_mps.size() << " points) to " << o.output << " as "
      << o.format << '\n';
  return kExitOk;
}

}  // namespace dampsel::cli
