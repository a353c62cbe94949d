// Shared pieces of the command layer: exit codes, number formatting and the
// registry that main() dispatches through.
#pragma once

#include <CLI/CLI.hpp>
#include <complex>
#include <functional>
#include <map>
#include <ostream>
#include <string>

#include "common/text.h"

namespace dampsel::cli {

/// Exit codes: 0 success, 1 runtime error, 2 usage or input error.
enum ExitCode : int { kExitOk = 0, kExitRuntimeError = 1, kExitUsageError = 2 };

/// A subcommand: its CLI11 App and the function that runs it after parsing.
struct Command {
  CLI::App* app;
  std::function<int(std::ostream&)> run;
};

/// "−39.6514" or "−0.617 + 7.326j".
std::string FormatComplex(std::complex<double> z, int precision = 6);

/// Writes a plain-text table with aligned columns.
/// `text` cut to `width` display columns, "…" marking the cut: at the end,
/// or in the middle (keeping both ends of a label such as a run name).
std::string Truncate(const std::string& text, std::size_t width, bool middle = false);
/// `text` wrapped at spaces to lines of at most `width` display columns
/// (a longer word stands alone), continuation lines indented; ends in '\n'.
std::string Wrap(const std::string& text, std::size_t width = 120, const std::string& indent = "");

/// A header cell may have several lines, such as a name over its unit
/// ("C low\n[N·s/m]").
void PrintTable(std::ostream& os, const std::vector<std::string>& header,
                const std::vector<std::vector<std::string>>& rows);
/// Shortens the cells of `column` ("…" in the middle, or at the end), just
/// enough that PrintTable writes the table in at most `width` display
/// columns; the column keeps at least its header's width and `min_width`.
void FitColumn(const std::vector<std::string>& header, std::vector<std::vector<std::string>>* rows, std::size_t column,
               std::size_t width = 120, std::size_t min_width = 12, bool middle = true);

/// "A=1,B=2.5" (or one "A=1") as a map; throws std::invalid_argument naming
/// `option` for anything else.
std::map<std::string, double> ParseAssignments(const std::string& text, const std::string& option);

/// Adds the validator that rejects NaN and ±inf for a floating-point option.
CLI::Option* Finite(CLI::Option* opt);

/// Line number of the first line of a TOML file that assigns `key`, 0 if none (for messages).
int ConfigLineOf(const std::string& path, const std::string& key);

/// Calls fn(item, "FILE:LINE") for each key of a TOML file, at the top level
/// or in the table [`table`]. Throws std::invalid_argument naming `what`
/// and the file for a syntax error, and file:line for another table.
void ForEachConfigKey(const std::string& path, const std::string& what, const std::vector<std::string>& tables,
                      const std::function<void(const CLI::ConfigItem&, const std::string&)>& fn);

/// A job file (TOML): each key names one of the command's options (without
/// the dashes), at the top level or in the table [`table`]. Values apply
/// only to options not given on the command line, which win. Throws
/// std::invalid_argument with file:line for an unknown key or a bad value.
void ApplyJobFile(CLI::App* app, const std::string& path, const std::string& table);

}  // namespace dampsel::cli
