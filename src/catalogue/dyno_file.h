// Reader for damper dyno time series (CSV with a header): a time column
// (seconds, or wall-clock "YYYY-MM-DD HH:MM:SS.ffffff"), displacement, force
// and optionally temperature. Columns are found by name unless named on the
// command line; units come from the name ("Displacement (mm)", "force_kN",
// common/units.h) or options.
#pragma once

#include <istream>
#include <map>
#include <optional>
#include <string>

#include "catalogue/catalogue.h"
#include "damper/dyno.h"

namespace dampsel::catalogue {

struct DynoFileOptions {
  std::string time_column, displacement_column, force_column, temperature_column;  // empty: detect
  std::string displacement_unit;  // a length unit (common/units.h); empty: from the column name
  std::string force_unit;         // a force unit likewise
  std::string temperature_unit;   // C, F or K (common/units.h); empty: from the column name
};

struct DynoFile {
  std::string path;
  damper::DynoSamples samples;
  std::vector<int> sample_lines;  // the file's line of each sample
  std::string time_column, displacement_column, force_column, temperature_column;
  std::vector<std::string> notes;  // what was found and not read (a temperature in no unit dampsel knows)
};

/// Throws std::invalid_argument with "path:line:column: ..." on bad input.
DynoFile ReadDynoFile(const std::string& path, const DynoFileOptions& options = {});
/// The same for text already open; `path` names it in messages.
DynoFile ParseDynoFile(const std::string& path, std::istream& in, const DynoFileOptions& options = {});

/// Reads, processes (damper/dyno.h) and hashes a run into an import request.
/// Processing errors are reported against the file.
DynoImportRequest PrepareDynoImport(const std::string& path, const DynoFileOptions& file_options,
                                    const damper::DynoOptions& processing, DamperInfo damper, std::string setting,
                                    std::map<std::string, double> adjusters, std::optional<double> gas_pressure_psi);

}  // namespace dampsel::catalogue
