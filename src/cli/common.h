// Shared pieces of the command layer: exit codes, number formatting and the
// registry that main() dispatches through.
#pragma once

#include <CLI/CLI.hpp>
#include <complex>
#include <functional>
#include <initializer_list>
#include <map>
#include <ostream>
#include <string>
#include <utility>

#include "common/text.h"
#include "report/table.h"

namespace dampsel::cli {

/// Exit codes: 0 success, 1 runtime error, 2 usage or input error.
/// Exit statuses; the error tiers behind them are in common/errors.h.
enum ExitCode : int { kExitOk = 0, kExitRuntimeError = 1, kExitUsageError = 2, kExitInternalError = 70 };

/// A subcommand: its CLI11 App and the function that runs it after parsing.
struct Command {
  CLI::App* app;
  std::function<int(std::ostream&)> run;
};

// The text helpers of the report layer, which every command's output uses.
using report::FitColumn;
using report::FormatComplex;
using report::PrintTable;
using report::Truncate;
using report::Wrap;

/// "A=1,B=2.5" (or one "A=1") as a map; throws std::invalid_argument naming
/// `option` for anything else.
std::map<std::string, double> ParseAssignments(const std::string& text, const std::string& option);

/// The range a floating-point option's value must lie in (kRangeRules in common.cpp follows this order).
enum class Range {
  kAny,
  kPositive,      // > 0
  kNonNegative,   // >= 0
  kFraction,      // in [0, 1]
  kOpenFraction,  // in (0, 1)
  kAtLeastOne,    // >= 1
  kOpenHalf,      // in (0, 0.5)
  kTravel         // in (0, 1] m: a travel in mm given as metres is refused
};
/// Adds the validator that rejects NaN, ±inf and a value outside `range` for
/// a floating-point option, at parse time and so before any work, naming the
/// option and the rule ("--speed: '-5' must be > 0"); a job file's value is
/// checked the same way.
CLI::Option* Finite(CLI::Option* opt, Range range = Range::kAny);

/// Throws std::invalid_argument for the first of these options that was
/// given (its value is not NaN, the "not given" of an option without a
/// default): "FLAG applies to …" + `why`. For an option that would
/// otherwise be ignored without a word.
void RefuseGiven(std::initializer_list<std::pair<const char*, double>> options, const std::string& why);
/// Adds the validator that rejects a negative value for an unsigned option
/// (CLI11 takes "-1" modulo 2^64).
CLI::Option* NotNegative(CLI::Option* opt);
/// Adds the validator that an option is a catalogue id: a whole number from 1
/// up to 2^63 − 1, written in digits ("-3", "0" and "1e3" are refused, and
/// so is a number CLI11 would clamp; leading zeros are dropped, not read as
/// octal). `what` names the thing it identifies and where ids are listed:
/// "damper (dampsel list)".
CLI::Option* Id(CLI::Option* opt, const std::string& what);
/// The id `text` gives, as Id() reads it; nullopt when it is not one.
std::optional<int64_t> IdOf(const std::string& text);
/// Id()'s refusal of `text`: "'-3' is not the id of a `what`: ids are …".
std::string NotAnId(const std::string& text, const std::string& what);
/// Makes every integer option of `app` and its subcommands read a leading
/// zero as decimal: CLI11 reads "010" as octal 8 (and refuses "08"), so that
/// `--seed 010` ran seed 8.
void DecimalIntegers(CLI::App* app);
/// Adds the check, at parse time and so before any work, that an output file
/// can be written: not a directory, and in a directory that exists.
CLI::Option* WritableFile(CLI::Option* opt);

/// Calls fn(item, "FILE:LINE") for each key of a TOML file, at the top level
/// or in one of `tables`; a key of a table in `same_as_top` means the same as
/// at the top level. Throws std::invalid_argument naming `what` and the file
/// for a syntax error, and file:line for another table or a key given twice.
void ForEachConfigKey(const std::string& path, const std::string& what, const std::vector<std::string>& tables,
                      const std::vector<std::string>& same_as_top,
                      const std::function<void(const CLI::ConfigItem&, const std::string&)>& fn);

/// A job file (TOML): each key names one of the command's options (without
/// the dashes), at the top level or in the table [`table`]. Values apply
/// only to options not given on the command line, which win. Throws
/// std::invalid_argument with file:line for an unknown key or a bad value.
void ApplyJobFile(CLI::App* app, const std::string& path, const std::string& table);

}  // namespace dampsel::cli
