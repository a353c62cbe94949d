// Catalogue commands: import curves, list, show, db check/build/init.
#pragma once

#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "cli/common.h"

namespace dampsel::cli {

/// The catalogue built from db/ by the build ($DAMPSEL_DB overrides it).
std::string DefaultCatalogue();

struct ImportCurvesOptions {
  std::vector<std::string> files;
  std::string db;
  std::string format = "auto";
  std::string velocity_unit;  // empty: not given
  std::string force_unit;     // empty: not given
  std::string positive_velocity = "extension";
  std::string make, model, valving, setting, kind = "user", licence = "user data";
  std::string row;                   // chrono-models-csv: the row's id
  std::string label_adjusters_text;  // "LS,HS"
  std::vector<std::string> repairs;
  bool adjustable = false;
  bool cross_check_duplicates = false;
  bool dry_run = false;
  bool json = false;
};
struct ImportDynoOptions {
  std::vector<std::string> files;
  std::string db;
  std::string make, model, valving, setting, licence = "user data";
  std::vector<std::string> adjusters;  // NAME=VALUE
  double gas_pressure_psi = -1.0;      // < 0: not given
  double cutoff_hz = 15.0;
  int bins = 12;
  bool keep_gas_force = false;
  std::string time_column, displacement_column, force_column, temperature_column;
  std::string displacement_unit, force_unit, temperature_unit;
  bool dry_run = false, json = false;
};
Command SetupImportDyno(CLI::App& import, ImportDynoOptions* options);
int RunImportDyno(const ImportDynoOptions& o, std::ostream& out);

struct ListOptions {
  std::string db;
  std::string make;
  bool adjustable = false;
  std::string kinds;  // --kind measured,digitized
  bool json = false, csv = false, wide = false;
};
struct ShowOptions {
  std::string db;
  int64_t id = 0;
  std::string setting;
  std::string at;  // NAME=VALUE,… for an interpolated curve
  bool validate = false;
  std::vector<double> speeds_mps;  // force and equivalent damping at these speeds
  // ζ at the wheel (the paper's car by default) through a motion ratio.
  double motion_ratio = 1.0, wheel_rate_Npm = 14671.0, sprung_mass_kg = 243.0;
  bool json = false, csv = false;
  bool wide = false;  // every column and line in full (the default fits 120 columns)
  std::string html;   // write the HTML report to this file
};
struct DbOptions {
  std::string db;
  std::string manifest = "db/catalogue.json";
  std::string out;
  std::string kind;    // db delete: damper | setting | rig-run | rank-run
  std::string target;  // db delete: its id (a rig run's also by name)
  bool yes = false;    // db delete: confirmed
  bool json = false;
};

/// `import curves` under the `import` command.
Command SetupImportCurves(CLI::App& import, ImportCurvesOptions* options);
Command SetupList(CLI::App& parent, ListOptions* options);
Command SetupShow(CLI::App& parent, ShowOptions* options);
/// `db check`, `db build` and `db init`.
std::vector<Command> SetupDb(CLI::App& parent, DbOptions* check, DbOptions* build, DbOptions* init, DbOptions* remove);

int RunImportCurves(const ImportCurvesOptions& o, std::ostream& out);
int RunList(const ListOptions& o, std::ostream& out);
int RunShow(const ShowOptions& o, std::ostream& out);
int RunDbCheck(const DbOptions& o, std::ostream& out);
int RunDbBuild(const DbOptions& o, std::ostream& out);
int RunDbInit(const DbOptions& o, std::ostream& out);
int RunDbDelete(const DbOptions& o, std::ostream& out);

}  // namespace dampsel::cli
