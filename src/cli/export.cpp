#include "cli/export.h"

#include <utility>

#include "catalogue/exchange.h"
#include "cli/catalogue_commands.h"
#include "common/output_file.h"
#include "common/text.h"

namespace dampsel::cli {

Command SetupExport(CLI::App& parent, ExportOptions* o) {
  CLI::App* app = parent.add_subcommand(
      "export",
      "Write a catalogue setting, or an adjustable damper at a position, as Chrono JSON, Adams .dpr, CSV or "
      "dampsel's JSON (which can hold the whole damper)");
  Id(app->add_option("ID", o->damper.damper_id, "Catalogue damper id (dampsel list)"), "damper (dampsel list)")
      ->required();
  app->add_option("--setting", o->damper.setting, "Setting label");
  app->add_option("--at", o->damper.at,
                  "Adjuster position of an adjustable damper, e.g. LS=3,HS=4.3 (as rank gives it)");
  app->add_option("--format", o->format,
                  "chrono-json (\"Damping Curve Data\", m/s and N), adams-dpr ([UNITS] mm, newton, second), csv "
                  "(dampsel's long format) or json (dampsel-curves/1: the damper's record with its settings, "
                  "every setting when neither --setting nor --at is given; import curves takes it back without "
                  "flags)")
      ->required()
      ->check(CLI::IsMember({"chrono-json", "adams-dpr", "csv", "json"}));
  WritableFile(app->add_option("--output", o->output, "File to write (default: stdout)"));
  app->add_option("--db", o->damper.db, "Catalogue (default: the shipped one)");
  return {app, [o](std::ostream& out) { return RunExport(*o, out); }};
}

namespace {

std::string ExportedBy(int64_t damper_id) {
  return std::string("exported by dampsel ") + DAMPSEL_VERSION + " from catalogue damper " + std::to_string(damper_id);
}

// The damper record a dampsel-curves/1 file carries: the catalogue's, its
// provenance kept in the notes (the file becomes the source of the copy).
catalogue::DamperInfo ExportedRecord(catalogue::DamperInfo info, int64_t damper_id) {
  std::string from = ExportedBy(damper_id) + " (kind " + info.kind;
  if (!info.source_repository.empty())
    from += "; source " + info.source_repository +
            (info.source_commit.empty() ? std::string() : " @ " + info.source_commit) +
            (info.source_path.empty() ? std::string() : ", " + info.source_path);
  from += ")";
  info.notes = info.notes.empty() ? from : info.notes + " " + from;
  return info;
}

const damper::Curve& CurveOf(const ChosenDamper& chosen) {
  if (!chosen.force.curve()) throw std::invalid_argument(chosen.description + " has no curve to export");
  return *chosen.force.curve();
}

// The whole damper, or the setting or position chosen, as dampsel-curves/1.
std::pair<std::string, std::string> CurvesJson(const ExportOptions& o) {
  const int64_t id = o.damper.damper_id;
  if (o.damper.at.empty()) {
    // Stored settings as they are: every one, or the one asked for (which may lack a branch).
    catalogue::Database db = OpenCatalogueForReading(o.damper.db.empty() ? DefaultCatalogue() : o.damper.db);
    const auto d = catalogue::FindDamper(db, catalogue::DamperId{id});
    if (!d) throw std::invalid_argument("ID: no damper with id " + std::to_string(id) + " (see dampsel list)");
    std::vector<catalogue::SettingRow> settings = catalogue::LoadSettings(db, d->id);
    if (!o.damper.setting.empty()) {
      const std::vector<catalogue::SettingRow> all = settings;
      std::erase_if(settings, [&](const catalogue::SettingRow& s) { return s.label != o.damper.setting; });
      if (settings.empty()) throw NoSuchSetting(id, o.damper.setting, all);
    }
    std::size_t points = 0;
    for (const auto& s : settings) points += s.compression.speed_mps.size() + s.rebound.speed_mps.size();
    const std::string name =
        d->info.DisplayName() + (o.damper.setting.empty() ? std::string() : " " + o.damper.setting);
    return {catalogue::WriteCurvesJson(ExportedRecord(d->info, id), settings,
                                       ExportedBy(id) + (o.damper.setting.empty() ? "" : ": " + name)),
            name + " (" + (o.damper.setting.empty() ? Counted(settings.size(), "setting") + ", " : std::string()) +
                Counted(points, "point") + ")"};
  }
  // A position: the adjuster model's curve, which is not a measurement.
  const ChosenDamper chosen = ChooseDamper(o.damper);
  const damper::Curve& curve = CurveOf(chosen);
  catalogue::SettingRow row;
  row.label = chosen.label;
  row.adjusters = chosen.adjusters;
  row.compression = {curve.compression.speed_mps(), curve.compression.force_N()};
  row.rebound = {curve.rebound.speed_mps(), curve.rebound.force_N()};
  catalogue::DamperInfo info = ExportedRecord(chosen.info, id);
  info.notes = "dampsel's adjuster model at " + chosen.label + ", between the measured settings of " +
               chosen.info.DisplayName() + "; not a measurement. " + info.notes;
  info.kind = "user";
  const std::size_t points = row.compression.speed_mps.size() + row.rebound.speed_mps.size();
  return {catalogue::WriteCurvesJson(info, {row}, ExportedBy(id) + ": " + chosen.description),
          chosen.description + " (" + Counted(points, "point") + ")"};
}

// One curve in a format of other tools, or dampsel's long CSV.
std::pair<std::string, std::string> OneCurve(const ExportOptions& o) {
  const ChosenDamper chosen = ChooseDamper(o.damper);
  const catalogue::ExchangeCurve c = catalogue::FromCurve(CurveOf(chosen), chosen.description);
  const std::string comment = ExportedBy(o.damper.damper_id) + ": " + chosen.description;
  const std::string text = o.format == "chrono-json" ? catalogue::WriteChronoJson(c, comment)
                           : o.format == "adams-dpr" ? catalogue::WriteAdamsDpr(c, comment)
                                                     : catalogue::WriteSignedCsv(c, comment);
  return {text, chosen.description + " (" + Counted(c.velocity_mps.size(), "point") + ")"};
}

}  // namespace

int RunExport(const ExportOptions& o, std::ostream& out) {
  // Not a structured binding: the lambda below captures the text (clang before 16 cannot).
  const std::pair<std::string, std::string> exported = o.format == "json" ? CurvesJson(o) : OneCurve(o);
  const std::string& text = exported.first;
  const std::string& what = exported.second;
  if (o.output.empty()) {
    out << text;
    return kExitOk;
  }
  WriteOutputFile(
      "--output", o.output, [&text](std::ostream& f) { f << text; }, std::ios::binary);
  out << "wrote " << what << " to " << o.output << " as " << o.format << '\n';
  return kExitOk;
}

}  // namespace dampsel::cli
