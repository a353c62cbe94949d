// Parsers for damper curve files: the layouts found in the shared data and a
// documented JSON format (schemas/curves-json.md). Parsing is strict: every
// rule a file breaks is an error naming file:line:column. Known defects of
// real files are handled only by the named repair rules below, which the
// caller enables explicitly; every repair applied is recorded.
#pragma once

#include <map>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "damper/adjustable.h"

namespace dampsel::catalogue {

enum class CurveFormat { kAuto, kTwoColumn, kWide, kLong, kJson, kChronoJson, kAdamsDpr, kChronoModels };
const char* ToString(CurveFormat f);
CurveFormat CurveFormatFromString(const std::string& s);  // throws std::invalid_argument

enum class RepairRule {
  kSort,                    // sort a branch by speed (auto-trace digitizer output, descending columns)
  kMergeDuplicates,         // average the forces of points at the same speed
  kDropNonpositiveSpeed,    // drop points at speed <= 0 (digitizer origin points)
  kDropZeroForce,           // drop F = 0 points in sign-coded files (branch undecidable)
  kDropWrongSign,           // drop points whose force sign contradicts their branch
  kExcludeWrongSignBranch,  // drop a branch if more than half its points have the wrong sign
  kDropExtrapolated,        // drop rows flagged extrapolated=1
  kDropOrigin,              // drop (0, 0) anchor rows
};
const char* ToString(RepairRule r);
RepairRule RepairRuleFromString(const std::string& s);  // throws std::invalid_argument
std::vector<std::string> AllRepairRuleNames();

struct CurveFileOptions {
  CurveFormat format = CurveFormat::kAuto;
  /// From --velocity-unit (mm/s 1e-3, in/s 0.0254, m/s 1) and --force-unit
  /// (N 1, lbf 4.4482216152605). Unset: not given; a file that names no unit
  /// is then read in m/s and N, and ParsedCurveFile::notes says so.
  std::optional<double> velocity_to_mps, force_to_N;
  /// Long format: which sign of the velocity column is extension.
  bool positive_velocity_is_extension = true;
  /// Setting label for files that do not name one (two-column).
  std::string setting;
  /// chrono-models-csv: the id of the row (one damper) to import.
  std::string row;
  std::set<RepairRule> repairs;
};
/// "mm/s" | "in/s" | "m/s" → factor to m/s; "N" | "lbf" → factor to N.
double VelocityUnitToMps(const std::string& unit);
double ForceUnitToN(const std::string& unit);

/// A repair that was applied, for the import record.
struct RepairNote {
  RepairRule rule;
  std::string detail;  // which setting/branch, how many points, which values
};

/// One branch as magnitudes (speed > 0 increasing, force >= 0), in SI units.
struct ParsedBranch {
  std::vector<double> speed_mps, force_N;
  bool empty() const { return speed_mps.empty(); }
};

struct ParsedSetting {
  std::string label;
  std::map<std::string, double> adjusters;  // JSON only
  ParsedBranch compression, rebound;
};

/// An adjuster as the catalogue knows it besides its measured values.
struct AdjusterInfo {
  std::string name, unit, meaning;
  std::optional<double> step;            // the manufacturer's smallest marked step; unset: unknown
  std::optional<damper::Softer> softer;  // the direction of the value that gives less force; unset: from the data
  bool operator==(const AdjusterInfo&) const = default;
};
/// An "adjusters" array of the catalogue manifest or of a dampsel-curves/1
/// file: [{"name", "unit", "meaning", "step" (> 0, optional), "softer"
/// ("increasing" | "decreasing", optional)}], names unique. Throws
/// std::invalid_argument "POINTER/i/key: rule", `pointer` being the array's.
std::vector<AdjusterInfo> ParseAdjusterArray(const nlohmann::json& array, const std::string& pointer);

/// Damper metadata, from the JSON format only (other formats take it from
/// the command line or the catalogue manifest).
struct ParsedDamper {
  std::optional<std::string> make, model, valving, kind, licence, notes;
  std::optional<bool> adjustable;
  std::optional<double> stroke_m;
  std::vector<AdjusterInfo> adjusters;  // empty: none declared
};

struct ParsedCurveFile {
  std::string path;
  CurveFormat format = CurveFormat::kAuto;  // the format actually read
  ParsedDamper damper;
  std::vector<ParsedSetting> settings;
  std::vector<RepairNote> repairs;
  /// What reading an exchange format did (catalogue/exchange.h), and the
  /// units assumed; stored with the import's options.
  std::vector<std::string> notes;
  /// What the points themselves show (a force that falls with speed): said
  /// with the import, not stored, so that a re-import compares as before.
  std::vector<std::string> findings;
};

/// Parses `text` (the contents of `path`). Throws std::invalid_argument with
/// "path:line:column: ..." for every broken rule.
ParsedCurveFile ParseCurveFile(const std::string& path, const std::string& text, const CurveFileOptions& options);

/// Where a branch (magnitudes, in increasing speed) has its force fall as its
/// speed rises (a digitizing slip, a typo, a valve that gives way, noise in a
/// dyno's slowest bins): the curve damps negatively there. The note the
/// import gives, naming the largest fall; empty when the force never falls.
std::string FallingForceNote(const std::string& label, const char* branch, const std::vector<double>& speed_mps,
                             const std::vector<double>& force_N);

/// Reads and parses a file. Throws std::invalid_argument if unreadable.
ParsedCurveFile ReadCurveFile(const std::string& path, const CurveFileOptions& options);

/// Largest plausible magnitudes for a damper: 20 m/s, 200 kN.
inline constexpr double kMaxPlausibleSpeed_mps = 20.0;
inline constexpr double kMaxPlausibleForce_N = 2e5;
/// Smallest plausible reach of a branch: its fastest point at 1 mm/s, its
/// largest force 1 N. Below, the unit is wrong (--velocity-unit mm/s on a
/// file in m/s reads 0.1 m/s as 0.1 mm/s).
inline constexpr double kMinPlausibleTopSpeed_mps = 1e-3;
inline constexpr double kMinPlausibleTopForce_N = 1.0;

}  // namespace dampsel::catalogue
