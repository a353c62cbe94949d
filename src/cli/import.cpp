#include <exception>
#include <filesystem>
#include <map>
#include <set>
#include <stdexcept>

#include "catalogue/catalogue.h"
#include "catalogue/dyno_file.h"
#include "cli/catalogue_access.h"
#include "cli/catalogue_commands.h"
#include "common/text.h"
#include "common/units.h"
#include "report/import_output.h"

namespace dampsel::cli {
namespace {

// A multi-file import stopped at `failed`: the error, then which files are
// committed and which were not imported. Keeps the exception's kind (usage
// error or runtime error).
// "LS,HS" → {"LS", "HS"}; empty names are refused.
std::vector<std::string> SplitNames(const std::string& text) {
  std::vector<std::string> names;
  if (text.empty()) return names;
  for (const std::string& n : SplitCsv(text)) {
    if (n.empty()) throw std::invalid_argument("--label-adjusters: empty name in '" + text + "' (give e.g. LS,HS)");
    names.push_back(n);
  }
  return names;
}

[[noreturn]] void RethrowWithImportState(const std::exception& e, const std::vector<std::string>& files,
                                         const std::string& failed, const std::vector<std::string>& committed,
                                         bool dry_run) {
  if (files.size() < 2) std::rethrow_exception(std::current_exception());  // called from a handler
  std::string msg = e.what();
  auto list = [](const std::vector<std::string>& v) {
    std::string t;
    for (const auto& f : v) t += (t.empty() ? "" : ", ") + f;
    return t.empty() ? std::string("none") : t;
  };
  std::vector<std::string> not_imported;
  bool after = false;
  for (const auto& f : files) {
    after |= f == failed;
    if (after) not_imported.push_back(f);
  }
  msg += "\n  ";
  msg += dry_run ? "dry run: nothing was written" : "committed before the failure: " + list(committed);
  msg += "\n  not imported: " + list(not_imported) + " (fix " + failed + " and import these again)";
  if (dynamic_cast<const std::invalid_argument*>(&e)) throw std::invalid_argument(msg);
  throw std::runtime_error(msg);
}

// A file's result: its text at once (a later file may fail), or kept for
// the JSON of all files.
void WriteImported(report::ImportedFile file, bool json, report::ImportOutput* all, std::ostream& out) {
  if (json) {
    all->files.push_back(std::move(file));
  } else {
    report::Write(report::ImportOutput{{std::move(file)}}, report::Format::kText, out);
  }
}

}  // namespace

Command SetupImportCurves(CLI::App& import, ImportCurvesOptions* o) {
  CLI::App* app = import.add_subcommand("curves", "Import damper force-velocity curves (one transaction per file)");
  app->add_option("files", o->files, "Curve files (two-column, wide, long or JSON; see schemas/curve-files.md)")
      ->required()
      ->check(CLI::ExistingFile);
  app->add_option("--db", o->db, "Catalogue to import into (created if missing); not the shipped one");
  app->add_option("--format", o->format,
                  "auto | two-column | wide | long | json | chrono-json | adams-dpr | chrono-models-csv")
      ->capture_default_str();
  app->add_option("--velocity-unit", o->velocity_unit,
                  "One of " + UnitNames(Quantity::kVelocity) +
                      ", for columns that name no unit (long files may name it in the header); not given: m/s, and "
                      "the import says so");
  app->add_option("--force-unit", o->force_unit,
                  "One of " + UnitNames(Quantity::kForce) + ", likewise; not given: N, and the import says so");
  app->add_option("--positive-velocity", o->positive_velocity, "long files: the sign that is extension or compression")
      ->check(CLI::IsMember({"extension", "compression"}))
      ->capture_default_str();
  app->add_option("--make", o->make, "Damper make (JSON files carry their own)");
  app->add_option("--model", o->model, "Damper model");
  app->add_option("--valving", o->valving, "Valving or part number");
  app->add_option("--setting", o->setting, "Setting label for files that do not name one");
  app->add_option("--row", o->row, "chrono-models-csv: the id of the row (one damper) to import");
  // One value, split here: a list option would take the files that follow it for names.
  app->add_option("--label-adjusters", o->label_adjusters_text,
                  "Adjuster names encoded in labels 'a-b', comma-separated (e.g. LS,HS)");
  app->add_option("--kind", o->kind,
                  "digitized_chart | dyno_measurement | vehicle_model_table | manufacturer_qc | user | target")
      ->capture_default_str();
  app->add_option("--licence", o->licence, "Licence of the data")->capture_default_str();
  app->add_flag("--adjustable", o->adjustable, "The damper has adjusters");
  // Labels that carry adjuster values are a damper's with adjusters: without --adjustable they were accepted and
  // unused.
  app->get_option("--label-adjusters")->needs("--adjustable");
  app->add_option("--repair", o->repairs, "Enable a named repair rule (logged; see schemas/curve-files.md)")
      ->check(CLI::IsMember(catalogue::AllRepairRuleNames()));
  app->add_flag("--cross-check-duplicates", o->cross_check_duplicates,
                "Record branches the damper already has as a cross-check instead of failing");
  app->add_flag("--dry-run", o->dry_run, "Check everything, write nothing");
  app->add_flag("--json", o->json, "Print the result as JSON");
  return {app, [o](std::ostream& out) { return RunImportCurves(*o, out); }};
}

int RunImportCurves(const ImportCurvesOptions& o, std::ostream& out) {
  catalogue::CurveFileOptions fo;
  fo.format = ParsedAt("--format", o.format, catalogue::CurveFormatFromString);
  if (!o.velocity_unit.empty())
    fo.velocity_to_mps = ParsedAt("--velocity-unit", o.velocity_unit, catalogue::VelocityUnitToMps);
  if (!o.force_unit.empty()) fo.force_to_N = ParsedAt("--force-unit", o.force_unit, catalogue::ForceUnitToN);
  fo.positive_velocity_is_extension = o.positive_velocity == "extension";
  fo.setting = o.setting;
  fo.row = o.row;
  for (const std::string& r : o.repairs) fo.repairs.insert(ParsedAt("--repair", r, catalogue::RepairRuleFromString));
  std::string options = "format=" + o.format;
  // Recorded in one spelling per reading, so that "mm/s" and "MM/S" are the same import.
  if (!o.velocity_unit.empty())
    options += " velocity_unit=" + CanonicalUnit(Quantity::kVelocity, o.velocity_unit).value_or(o.velocity_unit);
  if (!o.force_unit.empty())
    options += " force_unit=" + CanonicalUnit(Quantity::kForce, o.force_unit).value_or(o.force_unit);
  options += " positive_velocity=" + o.positive_velocity;
  for (const std::string& r : o.repairs) options += " repair=" + r;
  if (!o.row.empty()) options += " row=" + o.row;

  catalogue::Database db = OpenCatalogueForImport(o.db.empty() ? DefaultCatalogue() : o.db, o.dry_run);
  report::ImportOutput result;  // every file, for --json; the text is written file by file
  // Each file is imported in a transaction of its own: a bad file changes
  // nothing and the message names it; the files before it stay imported,
  // the ones after it are not tried, and the message says which are which.
  std::vector<std::string> committed;
  for (const std::string& path : o.files) {
    try {
      const catalogue::ParsedCurveFile parsed = catalogue::ReadCurveFile(path, fo);
      catalogue::DamperInfo info;
      // The file's own name wins over a flag (schemas/curve-files.md), and the notes say so.
      std::vector<std::string> overridden;
      const auto named = [&overridden](const char* flag, const std::optional<std::string>& in_file,
                                       const std::string& given) {
        if (in_file && !given.empty() && *in_file != given)
          overridden.push_back(std::string(flag) + " '" + given + "' not used: the file names its own, '" + *in_file +
                               "', which wins");
        return in_file.value_or(given);
      };
      info.make = named("--make", parsed.damper.make, o.make);
      info.model = named("--model", parsed.damper.model, o.model);
      info.valving = named("--valving", parsed.damper.valving, o.valving);
      // Declared adjusters make a damper adjustable unless the file says otherwise (then refused).
      info.adjustable = parsed.damper.adjustable.value_or(o.adjustable || !parsed.damper.adjusters.empty());
      info.stroke_m = parsed.damper.stroke_m;
      info.kind = parsed.damper.kind.value_or(o.kind);
      info.licence = parsed.damper.licence.value_or(o.licence);
      info.notes = parsed.damper.notes.value_or("");
      info.adjusters = parsed.damper.adjusters;
      info.source_path = path;
      info.label_adjusters = SplitNames(o.label_adjusters_text);
      std::string told = options;  // and, stored with it, what reading an exchange format did
      for (const std::string& n : parsed.notes) told += "; " + n;
      const catalogue::ImportRequest req{&parsed, catalogue::ImportHash(path, o.row), told, info,
                                         o.cross_check_duplicates};
      const catalogue::ImportSummary s = catalogue::ImportCurves(db, req, o.dry_run);
      if (s.outcome == catalogue::ImportOutcome::kImported) committed.push_back(path);
      report::ImportedFile file = report::ImportedFileOf(path, s, info.make + " " + info.model);
      file.repairs = parsed.repairs;
      file.notes = parsed.notes;
      file.notes.insert(file.notes.end(), overridden.begin(), overridden.end());
      file.notes.insert(file.notes.end(), parsed.findings.begin(), parsed.findings.end());
      WriteImported(std::move(file), o.json, &result, out);
    } catch (const std::exception& e) {
      RethrowWithImportState(e, o.files, path, committed, o.dry_run);
    }
  }
  if (o.json) report::Write(result, report::Format::kJson, out);
  return kExitOk;
}

Command SetupImportDyno(CLI::App& import, ImportDynoOptions* o) {
  CLI::App* app = import.add_subcommand("dyno", "Import dyno runs (time, displacement, force) as curves");
  app->add_option("files", o->files, "Dyno CSV files with a header")->required()->check(CLI::ExistingFile);
  app->add_option("--db", o->db, "Catalogue to import into (created if missing); not the shipped one");
  app->add_option("--make", o->make, "Damper make")->required();
  app->add_option("--model", o->model, "Damper model")->required();
  app->add_option("--valving", o->valving, "Valving");
  app->add_option("--setting", o->setting, "Setting label (default: the file name without extension)");
  app->add_option("--adjuster", o->adjusters, "Adjuster value of the run, NAME=VALUE (repeatable)");
  Finite(app->add_option("--gas-pressure-psi", o->gas_pressure_psi, "Reservoir gas charge of the run"),
         Range::kPositive);
  Finite(app->add_option("--cutoff-hz", o->cutoff_hz, "Low-pass cutoff before differentiation"), Range::kPositive)
      ->capture_default_str();
  app->add_option("--bins", o->bins, "Speed bins per branch")->capture_default_str();
  app->add_flag("--keep-gas-force", o->keep_gas_force, "Do not remove the static (gas) force");
  app->add_option("--time-column", o->time_column, "Time column (default: detected)");
  app->add_option("--displacement-column", o->displacement_column, "Displacement column (default: detected)");
  app->add_option("--force-column", o->force_column, "Force column (default: detected)");
  app->add_option("--temperature-column", o->temperature_column, "Temperature column (default: detected if present)");
  app->add_option("--displacement-unit", o->displacement_unit,
                  "One of " + UnitNames(Quantity::kLength) + " (default: from the column name)");
  app->add_option("--force-unit", o->force_unit,
                  "One of " + UnitNames(Quantity::kForce) + " (default: from the column name)");
  app->add_option("--temperature-unit", o->temperature_unit,
                  "One of " + TemperatureUnitNames() + " (default: from the column name)");
  app->add_option("--licence", o->licence, "Licence of the data")->capture_default_str();
  app->add_flag("--dry-run", o->dry_run, "Check everything, write nothing");
  app->add_flag("--json", o->json, "Print the result as JSON");
  return {app, [o](std::ostream& out) { return RunImportDyno(*o, out); }};
}

int RunImportDyno(const ImportDynoOptions& o, std::ostream& out) {
  std::string all;  // the repeated options as one list, so that a name given twice is refused
  for (const std::string& a : o.adjusters) all += (all.empty() ? "" : ",") + a;
  const std::map<std::string, double> adjusters =
      all.empty() ? std::map<std::string, double>{} : ParseAssignments(all, "--adjuster");
  catalogue::DynoFileOptions fo{o.time_column,       o.displacement_column, o.force_column,    o.temperature_column,
                                o.displacement_unit, o.force_unit,          o.temperature_unit};
  damper::DynoOptions po;
  po.cutoff_hz = o.cutoff_hz;
  po.bins = o.bins;
  po.remove_gas_force = !o.keep_gas_force;
  catalogue::DamperInfo info;
  info.make = o.make;
  info.model = o.model;
  info.valving = o.valving;
  info.adjustable = !adjusters.empty();
  info.kind = "dyno_measurement";
  info.licence = o.licence;
  catalogue::Database db = OpenCatalogueForImport(o.db.empty() ? DefaultCatalogue() : o.db, o.dry_run);
  report::ImportOutput result;  // every file, for --json; the text is written file by file
  std::vector<std::string> committed;
  for (const std::string& path : o.files) {
    try {
      const std::string label = o.setting.empty() ? std::filesystem::path(path).stem().string() : o.setting;
      info.source_path = path;
      const catalogue::DynoImportRequest req = catalogue::PrepareDynoImport(
          path, fo, po, info, label, adjusters,
          o.gas_pressure_psi >= 0 ? std::optional<double>(o.gas_pressure_psi) : std::nullopt);
      const catalogue::ImportSummary s = catalogue::ImportDyno(db, req, o.dry_run);
      const damper::DynoResult& d = req.result;
      report::ImportedFile file = report::ImportedFileOf(path, s, info.make + " " + info.model);
      file.notes = req.notes;
      file.dyno = report::DynoImportFigures{label,
                                            d.half_cycles_used / 2,
                                            d.sample_rate_hz,
                                            d.peak_speed_mps,
                                            static_cast<int>(d.binned_compression.size()),
                                            static_cast<int>(d.binned_rebound.size()),
                                            d.force_reversed,
                                            po.remove_gas_force ? d.gas_force_N : NAN,
                                            d.gas_force_pulls};
      for (const auto& [branch, points] :
           {std::pair{"compression", &d.binned_compression}, std::pair{"rebound", &d.binned_rebound}}) {
        std::vector<double> speed_mps, force_N;
        for (const damper::DynoPoint& p : *points) speed_mps.push_back(p.speed_mps), force_N.push_back(p.force_N);
        if (std::string note = catalogue::FallingForceNote(label, branch, speed_mps, force_N); !note.empty())
          file.notes.push_back(std::move(note));
        if (points->size() < static_cast<std::size_t>(po.bins)) {  // too many bins for the run: said, not hidden
          file.notes.push_back("setting '" + label + "' " + branch + ": " + std::to_string(points->size()) +
                               " of the " + std::to_string(po.bins) + " speed bins " +
                               (points->size() == 1 ? "gives" : "give") +
                               " a point (a bin needs 3 samples, and a median speed above 0 and above "
                               "the bin before's); fewer bins (--bins) give each more samples");
        }
      }
      WriteImported(std::move(file), o.json, &result, out);
      if (s.outcome == catalogue::ImportOutcome::kImported) committed.push_back(path);
    } catch (const std::exception& e) {
      RethrowWithImportState(e, o.files, path, committed, o.dry_run);
    }
  }
  if (o.json) report::Write(result, report::Format::kJson, out);
  return kExitOk;
}

}  // namespace dampsel::cli
