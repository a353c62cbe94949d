// The result of `import curves` and `import dyno`: a line per file, with its
// text and JSON (report/output.h). The text of each file is written as soon
// as it is imported (a later file may fail); the JSON lists every file.
#pragma once

#include <cstdint>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "catalogue/catalogue.h"
#include "catalogue/curve_file.h"
#include "report/json.h"
#include "report/output.h"

namespace dampsel::report {

/// What processing a dyno run gave (damper/dyno.h).
struct DynoImportFigures {
  std::string setting;
  int cycles = 0;
  double sample_rate_hz = 0.0, peak_speed_mps = 0.0;
  int compression_points = 0, rebound_points = 0;
  bool force_reversed = false;       // the load cell's sign, fixed from the dissipation
  double gas_force_removed_N = 0.0;  // NaN when kept (--keep-gas-force)
  bool gas_force_pulls = false;      // a static force that pulls: check the displacement axis
};

struct ImportedFile {
  std::string file;
  catalogue::ImportOutcome outcome = catalogue::ImportOutcome::kImported;
  int64_t import_id = 0;  // the earlier import, when already imported
  int64_t damper_id = 0;
  std::string damper;  // make and model
  int settings_added = 0, branches_added = 0, points_added = 0, fits_added = 0;
  int cross_checks = 0;
  std::vector<catalogue::RepairNote> repairs;
  std::vector<std::string> notes;
  std::optional<DynoImportFigures> dyno;  // import dyno
};

struct ImportOutput {
  std::vector<ImportedFile> files;
};

/// ImportSummary and what reading the file did, as one file's result.
ImportedFile ImportedFileOf(const std::string& file, const catalogue::ImportSummary& s, const std::string& damper);

void to_json(Json& j, const ImportOutput& i);  // {"files": [...]}
void from_json(const Json& j, ImportOutput& i);
void WriteText(const ImportOutput& i, const TextOptions& text, std::ostream& out);

}  // namespace dampsel::report
