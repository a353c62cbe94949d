#include "cli/catalogue_access.h"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include "catalogue/catalogue.h"
#include "cli/catalogue_commands.h"
#include "cli/common.h"

namespace dampsel::cli {

std::string DefaultCatalogue() {
  if (const char* env = std::getenv("DAMPSEL_DB"); env != nullptr && *env != '\0') return env;
  return DAMPSEL_SHIPPED_CATALOGUE;
}

void RequireCataloguePath(const std::string& path, bool create) {
  if (path == ":memory:") return;
  namespace fs = std::filesystem;
  if (fs::is_directory(path)) {
    throw std::invalid_argument("--db: '" + path +
                                "' is a directory; give the catalogue's file (for a new one, a "
                                "file name in that directory)");
  }
  if (!create && !fs::exists(path)) {
    throw std::invalid_argument("--db: no catalogue at '" + path +
                                "' (build the project for the shipped one, or give --db)");
  }
  const fs::path parent = fs::path(path).parent_path();
  if (create && !fs::exists(path) && !parent.empty() && !fs::is_directory(parent)) {
    throw std::invalid_argument("--db: cannot create '" + path + "': its directory '" + parent.string() +
                                "' does not exist");
  }
}

catalogue::Database OpenCatalogueForReading(const std::string& path) {
  RequireCataloguePath(path, /*create=*/false);
  if (path == ":memory:") return catalogue::Database::Open(path, /*create=*/false);
  // Queries open read-only, so that an installed read-only catalogue works;
  // an older schema is migrated first where the file can be written.
  try {
    return catalogue::Database::OpenReadOnly(path);
  } catch (const std::invalid_argument& e) {
    const bool older = std::string(e.what()).find("older than this dampsel") != std::string::npos;
    if (!older || access(path.c_str(), W_OK) != 0) throw;
  }
  catalogue::Database::Open(path, /*create=*/false);  // migrates, in one transaction
  return catalogue::Database::OpenReadOnly(path);
}

bool IsShippedCatalogue(const std::string& path) {
  std::error_code ec;
  return std::filesystem::exists(path) && std::filesystem::equivalent(path, DAMPSEL_SHIPPED_CATALOGUE, ec);
}

catalogue::Database OpenCatalogueForWriting(const std::string& path) {
  if (IsShippedCatalogue(path)) {
    throw std::invalid_argument("--db: the shipped catalogue '" + path +
                                "' is rebuilt from db/ by the build; import into your own catalogue with --db PATH "
                                "(`dampsel db init --db PATH` starts it as a copy of the shipped one)");
  }
  RequireCataloguePath(path, /*create=*/true);
  // A damaged file takes no writes: they could bury the damage deeper.
  if (path != ":memory:" && std::filesystem::exists(path)) {
    const std::string verdict = catalogue::Database::QuickCheck(path);
    if (verdict != "ok") {
      throw std::invalid_argument(
          "--db: '" + path + "' fails SQLite's quick_check (" + verdict.substr(0, 80) +
          "): it is damaged, and nothing was written. Restore it from a copy (or try `sqlite3 FILE .recover`)");
    }
  }
  return catalogue::Database::Open(path, /*create=*/true);
}

catalogue::Database OpenCatalogueForImport(const std::string& path, bool dry_run) {
  // A dry run into a catalogue that does not exist checks against an empty
  // one in memory: it must not create the file.
  RequireCataloguePath(path, /*create=*/true);
  if (dry_run && !std::filesystem::exists(path)) return catalogue::Database::Open(":memory:");
  return OpenCatalogueForWriting(path);
}

void AddDamperChoiceOptions(CLI::App* app, DamperChoice* o) {
  app->add_option("--db", o->db, "Catalogue (default: the shipped one)");
  Id(app->add_option("--damper", o->damper_id, "Catalogue damper id"), "damper (dampsel list)");
  app->add_option("--setting", o->setting, "Setting label of the damper");
  app->add_option("--at", o->at, "Adjuster position of an adjustable damper, e.g. LS=3,HS=4.3");
  Finite(app->add_option("--linear-damping", o->linear_damping_Nspm, "A linear damper instead [N·s/m at the damper]"),
         Range::kPositive);
}

namespace {

std::string Labels(const std::vector<catalogue::SettingRow>& settings) {
  std::string labels;
  for (const auto& s : settings) labels += (labels.empty() ? "" : ", ") + s.label;
  return labels;
}

}  // namespace

ChosenDamper ChooseDamper(const DamperChoice& o) {
  const bool linear = !std::isnan(o.linear_damping_Nspm);
  if ((o.damper_id > 0) == linear) {
    throw std::invalid_argument("give exactly one of --damper ID and --linear-damping C");
  }
  if (linear) {
    if (!o.setting.empty() || !o.at.empty())
      throw std::invalid_argument(std::string(o.setting.empty() ? "--at" : "--setting") +
                                  " goes with --damper ID: a linear damper has no settings");
    return {sim::DamperForce::Linear(o.linear_damping_Nspm),
            "linear " + ToText(o.linear_damping_Nspm) + " N·s/m",
            {},
            "",
            {}};
  }
  if (!o.setting.empty() && !o.at.empty())
    throw std::invalid_argument("--setting and --at: give one (a measured setting, or a position between them)");
  catalogue::Database db = OpenCatalogueForReading(o.db.empty() ? DefaultCatalogue() : o.db);
  const auto d = catalogue::FindDamper(db, catalogue::DamperId{o.damper_id});
  if (!d)
    throw std::invalid_argument("--damper: no damper with id " + std::to_string(o.damper_id) + " (see dampsel list)");
  const std::string name = d->info.DisplayName();
  const auto settings = catalogue::LoadSettings(db, d->id);
  if (!o.at.empty()) {
    std::string why_not;
    const auto adj = catalogue::LoadAdjustable(d->info, catalogue::MeasuredSettings(settings), &why_not);
    if (!adj)
      throw std::invalid_argument("--at: damper " + std::to_string(o.damper_id) + " has no adjuster model: " + why_not);
    const damper::AdjusterPosition p = ParseSettablePosition(o.at, *adj);
    const std::string position = damper::FormatPosition(p, adj->ranges());
    return {sim::DamperForce::FromCurve(adj->At(p)),
            name + " at " + position +
                (adj->IsAdjusterExtrapolation(p)
                     ? " (adjuster extrapolation: outside the envelope of the measured settings)"
                     : ""),
            d->info, position, p};
  }
  if (o.setting.empty() && settings.size() != 1) {
    throw std::invalid_argument("--setting: damper " + std::to_string(o.damper_id) + " has several settings (" +
                                Labels(settings) + "); choose one" +
                                (d->info.adjustable ? ", or --at for an adjuster position" : ""));
  }
  for (const auto& s : settings) {
    if (o.setting.empty() || s.label == o.setting)
      return {sim::DamperForce::FromCurve(s.ToCurve()), name + " " + s.label, d->info, s.label, s.adjusters};
  }
  throw NoSuchSetting(o.damper_id, o.setting, settings);
}

damper::AdjusterPosition ParseSettablePosition(const std::string& text, const damper::AdjustableDamper& adjustable) {
  damper::AdjusterPosition p = ParseAssignments(text, "--at");
  try {
    adjustable.RequireSettable(p);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("--at: ") + e.what());
  }
  return p;
}

std::invalid_argument NoSuchSetting(int64_t damper_id, const std::string& label,
                                    const std::vector<catalogue::SettingRow>& settings) {
  return std::invalid_argument("--setting: damper " + std::to_string(damper_id) + " has no setting '" + label +
                               "' (its settings: " + Labels(settings) + ")");
}

}  // namespace dampsel::cli
