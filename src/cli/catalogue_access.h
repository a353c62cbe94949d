#pragma once

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "catalogue/catalogue.h"
#include "catalogue/database.h"
#include "damper/adjustable.h"
#include "sim/ride_simulation.h"

namespace dampsel::cli {

/// Throws std::invalid_argument naming --db when `path` is a directory, when
/// it does not exist (without `create`), or when it is a new file whose
/// directory does not exist (with `create`); ":memory:" passes.
void RequireCataloguePath(const std::string& path, bool create);
/// Opens an existing catalogue for queries. Throws std::invalid_argument
/// naming --db when there is none.
catalogue::Database OpenCatalogueForReading(const std::string& path);
/// True when `path` is the catalogue the build ships (never written).
bool IsShippedCatalogue(const std::string& path);
/// Opens (creating) a catalogue for imports. The shipped catalogue is rebuilt
/// from db/ by every build, so writing to it is refused rather than lost; a
/// file that fails SQLite's quick_check is refused (std::invalid_argument).
catalogue::Database OpenCatalogueForWriting(const std::string& path);
/// OpenCatalogueForWriting, except that a dry run into a file that does not
/// exist uses an empty catalogue in memory (it must create nothing).
catalogue::Database OpenCatalogueForImport(const std::string& path, bool dry_run);

/// One damper chosen on the command line: a catalogue setting or adjuster
/// position, or a linear rate.
struct DamperChoice {
  std::string db;
  int64_t damper_id = 0;
  std::string setting, at;
  double linear_damping_Nspm = NAN;  // NaN: not given
};
void AddDamperChoiceOptions(CLI::App* app, DamperChoice* choice);

struct ChosenDamper {
  sim::DamperForce force;
  std::string description;  // "Öhlins TTX25 c12/r12 at LS 3 / HS 4.3", flags included
  // A catalogue damper's: its record, and the setting's label and adjuster
  // values (at --at: the position, "LS 3 / HS 4.3", and its values).
  catalogue::DamperInfo info;
  std::string label;
  std::map<std::string, double> adjusters;
};
/// Throws std::invalid_argument naming the option that is wrong or missing.
ChosenDamper ChooseDamper(const DamperChoice& choice);

/// The --at text ("LS=3,HS=4.3") as a position one can set on `adjustable`
/// (damper::AdjustableDamper::RequireSettable); throws std::invalid_argument
/// naming --at otherwise.
damper::AdjusterPosition ParseSettablePosition(const std::string& text, const damper::AdjustableDamper& adjustable);

/// The --setting error for a label the damper does not have, listing the ones it has.
std::invalid_argument NoSuchSetting(int64_t damper_id, const std::string& label,
                                    const std::vector<catalogue::SettingRow>& settings);

}  // namespace dampsel::cli
