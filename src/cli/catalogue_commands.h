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
  std::string velocity_unit = "m/s";
  std::string force_unit = "N";
  std::string positive_velocity = "extension";
  std::string make, model, valving, setting, kind = "user", licence = "user data";
  std::vector<std::string> label_adjusters;
  std::vector<std::string> repairs;
  bool adjustable = false;
  bool cross_check_duplicates = false;
  bool dry_run = false;
  bool json = false;
};
struct ListOptions {
  std::string db;
  std::string make;
  bool adjustable = false;
  bool json = false, csv = false;
};
struct ShowOptions {
  std::string db;
  int64_t id = 0;
  std::string setting;
  std::string at;  // NAME=VALUE,… for an interpolated curve
  bool validate = false;
  bool json = false, csv = false;
};
struct DbOptions {
  std::string db;
  std::string manifest = "db/catalogue.json";
  std::string out;
};

/// `import curves` under the `import` command.
Command SetupImportCurves(CLI::App& import, ImportCurvesOptions* options);
Command SetupList(CLI::App& parent, ListOptions* options);
Command SetupShow(CLI::App& parent, ShowOptions* options);
/// `db check`, `db build` and `db init`.
std::vector<Command> SetupDb(CLI::App& parent, DbOptions* check, DbOptions* build, DbOptions* init);

int RunImportCurves(const ImportCurvesOptions& o, std::ostream& out);
int RunList(const ListOptions& o, std::ostream& out);
int RunShow(const ShowOptions& o, std::ostream& out);
int RunDbCheck(const DbOptions& o, std::ostream& out);
int RunDbBuild(const DbOptions& o, std::ostream& out);
int RunDbInit(const DbOptions& o, std::ostream& out);

}  // namespace dampsel::cli
