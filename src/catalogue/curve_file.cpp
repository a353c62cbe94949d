#include "catalogue/curve_file.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <string_view>

#include "catalogue/exchange.h"
#include "common/text.h"
#include "common/units.h"

namespace dampsel::catalogue {
namespace {

struct Table {
  CurveFormat format;
  const char* name;
};
constexpr Table kFormats[] = {{CurveFormat::kAuto, "auto"},          {CurveFormat::kTwoColumn, "two-column"},
                              {CurveFormat::kWide, "wide"},          {CurveFormat::kLong, "long"},
                              {CurveFormat::kJson, "json"},          {CurveFormat::kChronoJson, "chrono-json"},
                              {CurveFormat::kAdamsDpr, "adams-dpr"}, {CurveFormat::kChronoModels, "chrono-models-csv"}};

struct RuleName {
  RepairRule rule;
  const char* name;
};
constexpr RuleName kRules[] = {{RepairRule::kSort, "sort"},
                               {RepairRule::kMergeDuplicates, "merge-duplicates"},
                               {RepairRule::kDropNonpositiveSpeed, "drop-nonpositive-speed"},
                               {RepairRule::kDropZeroForce, "drop-zero-force"},
                               {RepairRule::kDropWrongSign, "drop-wrong-sign"},
                               {RepairRule::kExcludeWrongSignBranch, "exclude-wrong-sign-branch"},
                               {RepairRule::kDropExtrapolated, "drop-extrapolated"},
                               {RepairRule::kDropOrigin, "drop-origin"}};

// A point as read: speed magnitude (may be <= 0 before repairs), force
// magnitude signed so that > 0 is the sign its branch expects; and, for
// messages, the velocity as the file writes it (in m/s) and where it is.
struct RawPoint {
  double speed_mps;
  double force_N;
  double file_velocity_mps;
  int line;                        // text formats; 0 in JSON
  int speed_column, force_column;  // text formats: 0 for none
  int position;                    // its place in the file: the line, or the index in its JSON array
  std::string pointer = {};        // JSON: the point's pointer, "/settings/0/compression/3"
};

struct RawSetting {
  std::string label;
  std::map<std::string, double> adjusters;
  std::vector<RawPoint> compression, rebound;
  bool compression_declared = false, rebound_declared = false;
};

class Context {
 public:
  Context(std::string path, const CurveFileOptions& options) : path_(std::move(path)), options_(options) {}
  [[noreturn]] void Fail(int line, int column, const std::string& what) const {
    std::string where = path_;
    if (line > 0) where += ":" + std::to_string(line);
    if (column > 0) where += ":" + std::to_string(column);
    throw std::invalid_argument(where + ": " + what);
  }
  bool Enabled(RepairRule r) const { return options_.repairs.count(r) > 0; }
  void Note(RepairRule r, const std::string& detail) { notes_.push_back({r, detail}); }
  const CurveFileOptions& options() const { return options_; }
  std::vector<RepairNote>& notes() { return notes_; }
  /// The factor to SI for a column that names no unit: the option's, or 1
  /// (m/s, N), which is then remembered for the import's notes.
  double VelocityFactor() {
    if (!options_.velocity_to_mps) assumed_velocity_unit_ = true;
    return options_.velocity_to_mps.value_or(1.0);
  }
  double ForceFactor() {
    if (!options_.force_to_N) assumed_force_unit_ = true;
    return options_.force_to_N.value_or(1.0);
  }
  /// What VelocityFactor and ForceFactor took without being told.
  std::vector<std::string> AssumedUnits() const {
    std::vector<std::string> out;
    if (assumed_velocity_unit_)
      out.push_back("velocity read in m/s: the file names no unit for it and --velocity-unit was not given");
    if (assumed_force_unit_)
      out.push_back("force read in N: the file names no unit for it and --force-unit was not given");
    if (magnitudes_)
      out.push_back(
          "velocities and forces read as magnitudes signed by the branch column: none in the file is below 0");
    return out;
  }
  void ReadMagnitudes() { magnitudes_ = true; }

 private:
  std::string path_;
  const CurveFileOptions& options_;
  std::vector<RepairNote> notes_;
  bool assumed_velocity_unit_ = false, assumed_force_unit_ = false, magnitudes_ = false;
};

// Fails at a point's speed or force: its line and column, or its JSON pointer.
[[noreturn]] void FailAt(const Context& ctx, const RawPoint& p, bool force, const std::string& what) {
  if (!p.pointer.empty()) ctx.Fail(0, 0, p.pointer + (force ? "/1" : "/0") + ": " + what);
  ctx.Fail(p.line, force ? p.force_column : p.speed_column, what);
}

double Number(const Context& ctx, const std::string& cell, int line, int column, const std::string& name) {
  const auto v = ParseNumber(cell);
  if (!v)
    ctx.Fail(line, column, "column '" + name + "': " + QuoteCell(cell) + " is not a number" + DecimalCommaHint(cell));
  if (!std::isfinite(*v)) ctx.Fail(line, column, "column '" + name + "': " + QuoteCell(cell) + " is not finite");
  return *v;
}

std::string Lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// Lines with their numbers, without comments (#) and blank lines.
std::vector<std::pair<int, std::string>> DataLines(const std::string& text) {
  std::vector<std::pair<int, std::string>> out;
  std::stringstream ss(text);
  std::string line;
  for (int n = 1; std::getline(ss, line); ++n) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::string t = Trim(line);
    if (t.empty() || t[0] == '#') continue;
    out.emplace_back(n, line);
  }
  return out;
}

CurveFormat Detect(const std::vector<std::pair<int, std::string>>& lines, const std::string& text) {
  // JSON, after any leading comments (Chrono's files have them).
  std::size_t first = text.find_first_not_of(" \t\r\n");
  while (first != std::string::npos && text.compare(first, 2, "//") == 0)
    first = text.find_first_not_of(" \t\r\n", text.find('\n', first));
  if (first != std::string::npos && text[first] == '{')
    return text.find("dampsel-curves/") == std::string::npos && LooksLikeChronoJson(text) ? CurveFormat::kChronoJson
                                                                                          : CurveFormat::kJson;
  if (LooksLikeAdamsDpr(text)) return CurveFormat::kAdamsDpr;
  if (LooksLikeChronoModelTable(text)) return CurveFormat::kChronoModels;
  // A JSON array, whose root must be an object: '[' and then a JSON value or
  // ']' (a .dpr's "[MDI_HEADER]" or a header cell "[v]" is not one).
  if (first != std::string::npos && text[first] == '[') {
    const std::size_t next = text.find_first_not_of(" \t\r\n", first + 1);
    if (next == std::string::npos || std::string_view("[]{\"-0123456789tfn").find(text[next]) != std::string_view::npos)
      return CurveFormat::kJson;
  }
  if (lines.empty()) return CurveFormat::kTwoColumn;
  const std::vector<std::string> f = SplitCsv(lines[0].second);
  bool numeric = !f.empty();
  for (const auto& c : f) numeric = numeric && ParseNumber(c).has_value();
  if (numeric) return CurveFormat::kTwoColumn;
  if (lines[0].second.find("V-C") != std::string::npos) return CurveFormat::kWide;
  return CurveFormat::kLong;
}

// ---- two-column: "speed, signed force" rows, compression force > 0 ----------
void ParseTwoColumn(Context& ctx, const std::vector<std::pair<int, std::string>>& lines, std::vector<RawSetting>& out) {
  RawSetting s;
  s.label = ctx.options().setting;
  const double kv = ctx.VelocityFactor(), kf = ctx.ForceFactor();
  for (const auto& [n, line] : lines) {
    const auto f = SplitCsv(line);
    if (f.size() != 2) {
      ctx.Fail(n, 0,
               "expected 2 columns (velocity, force) for format two-column, found " + std::to_string(f.size()) +
                   DelimiterHint(line));
    }
    const double v = Number(ctx, f[0], n, 1, "velocity") * kv, force = Number(ctx, f[1], n, 2, "force") * kf;
    if (force == 0.0) {
      if (!ctx.Enabled(RepairRule::kDropZeroForce)) {
        ctx.Fail(n, 2, "force 0 does not say which branch the point belongs to (repair rule drop-zero-force)");
      }
      ctx.Note(RepairRule::kDropZeroForce, "line " + std::to_string(n) + ": v = " + ToText(v) + " m/s");
      continue;
    }
    (force > 0 ? s.compression : s.rebound).push_back({v, std::abs(force), v, n, 1, 2, n});
  }
  out.push_back(std::move(s));
}

// ---- wide: "(S) V-C,(S) C,(S) V-R,(S) R" groups, ragged columns -------------
void ParseWide(Context& ctx, const std::vector<std::pair<int, std::string>>& lines, std::vector<RawSetting>& out) {
  const auto header = SplitCsv(lines[0].second);
  const int hline = lines[0].first;
  if (header.size() % 2 != 0) ctx.Fail(hline, 0, "wide format needs velocity/force column pairs");
  std::map<std::string, std::size_t> index;  // setting label → out index
  struct Pair {
    std::size_t setting;
    bool compression;
    std::string name;
  };
  std::vector<Pair> pairs;
  for (std::size_t j = 0; j < header.size(); j += 2) {
    const std::string& vname = header[j];
    const std::string& fname = header[j + 1];
    const auto close = vname.find(')');
    if (vname.empty() || vname[0] != '(' || close == std::string::npos) {
      ctx.Fail(hline, static_cast<int>(j) + 1, "wide header '" + vname + "' is not '(setting) V-C' or '(setting) V-R'");
    }
    const std::string label = Trim(vname.substr(1, close - 1)), kind = Trim(vname.substr(close + 1));
    if (kind != "V-C" && kind != "V-R") {
      ctx.Fail(hline, static_cast<int>(j) + 1, "wide header '" + vname + "' must end in V-C or V-R");
    }
    const bool comp = kind == "V-C";
    if (fname != "(" + label + ") " + (comp ? "C" : "R")) {
      ctx.Fail(hline, static_cast<int>(j) + 2,
               "wide header '" + fname + "' must be '(" + label + ") " + (comp ? "C" : "R") + "'");
    }
    if (!index.count(label)) {
      index[label] = out.size();
      out.push_back(RawSetting{label, {}, {}, {}, false, false});
    }
    RawSetting& s = out[index[label]];
    (comp ? s.compression_declared : s.rebound_declared) = true;
    pairs.push_back({index[label], comp, fname});
  }
  const double kv = ctx.VelocityFactor(), kf = ctx.ForceFactor();
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const auto& [n, line] = lines[i];
    const auto f = SplitCsv(line);
    if (f.size() > header.size()) ctx.Fail(n, static_cast<int>(header.size()) + 1, "more cells than header columns");
    for (std::size_t p = 0; p < pairs.size(); ++p) {
      const std::size_t j = 2 * p;
      const std::string vc = j < f.size() ? f[j] : "", fc = j + 1 < f.size() ? f[j + 1] : "";
      if (vc.empty() && fc.empty()) continue;  // ragged column
      if (vc.empty() || fc.empty()) {
        ctx.Fail(n, static_cast<int>(vc.empty() ? j : j + 1) + 1,
                 "column '" + header[vc.empty() ? j : j + 1] + "' is blank while its pair has a value");
      }
      const double v = Number(ctx, vc, n, static_cast<int>(j) + 1, header[j]) * kv;
      const double force = Number(ctx, fc, n, static_cast<int>(j) + 2, header[j + 1]) * kf;
      RawSetting& s = out[pairs[p].setting];
      // Compression forces are positive, rebound forces negative in this layout.
      (pairs[p].compression ? s.compression : s.rebound)
          .push_back(
              {v, pairs[p].compression ? force : -force, v, n, static_cast<int>(j) + 1, static_cast<int>(j) + 2, n});
    }
  }
}

// ---- long: one row per point with signed velocity --------------------------
// The unit in a column name ("velocity_mps", "Velocity (mm/s)",
// "speed_in_per_s", "force [kN]"), to SI; the flag's unit when the name has
// none. A unit that is not recognized is an error naming the column: read as
// SI it would be silently wrong.
double UnitFromName(Context& ctx, int line, int column, const std::string& name, bool velocity) {
  const Quantity quantity = velocity ? Quantity::kVelocity : Quantity::kForce;
  const std::string unit = UnitAfterWord(name, velocity ? std::vector<std::string_view>{"velocity", "speed", "v"}
                                                        : std::vector<std::string_view>{"force", "f"})
                               .value_or("");
  if (unit.empty()) return velocity ? ctx.VelocityFactor() : ctx.ForceFactor();
  const auto k = UnitToSi(quantity, unit);
  if (!k) {
    // Appended piecewise: GCC 12 warns falsely (-Wrestrict) on chains of "literal" + std::string.
    const std::string what_quantity = velocity ? "velocity" : "force";
    std::string what = "column '";
    what += name;
    what += "': unit '";
    what += unit;
    what += "' is not one dampsel knows for " + what_quantity + " (" + UnitNames(quantity) +
            "); rename the column or give the unit with --" + what_quantity + "-unit";
    ctx.Fail(line, column, what);
  }
  return *k;
}

void ParseLong(Context& ctx, const std::vector<std::pair<int, std::string>>& lines, std::vector<RawSetting>& out) {
  auto header = SplitCsv(lines[0].second);
  while (!header.empty() && header.back().empty()) header.pop_back();
  const int hline = lines[0].first;
  int iv = -1, iforce = -1, iset = -1, ibranch = -1, iextra = -1;
  for (int j = 0; j < static_cast<int>(header.size()); ++j) {
    const std::string l = Lower(header[static_cast<std::size_t>(j)]);
    if (l.rfind("velocity", 0) == 0 || l.rfind("speed", 0) == 0 || l == "v")
      iv = j;
    else if (l.rfind("force", 0) == 0 || l == "f")
      iforce = j;
    else if (l == "setting" || l == "table" || l == "axle" || l == "label")
      iset = j;
    else if (l == "branch" || l == "direction")
      ibranch = j;
    else if (l == "extrapolated")
      iextra = j;
  }
  if (iv < 0 || iforce < 0) {
    ctx.Fail(hline, 0,
             "long format needs a velocity column and a force column in the header, got " + QuoteCell(lines[0].second) +
                 DelimiterHint(lines[0].second));
  }
  const double kv = UnitFromName(ctx, hline, iv + 1, header[static_cast<std::size_t>(iv)], true);
  const double kf = UnitFromName(ctx, hline, iforce + 1, header[static_cast<std::size_t>(iforce)], false);
  const bool pos_ext = ctx.options().positive_velocity_is_extension;
  // A file with a branch column and not one negative velocity or force
  // gives magnitudes, as dyno sheets do, and its branch column the sign
  // (read as signed, each compression row would contradict its sign).
  bool magnitudes = ibranch >= 0;
  for (std::size_t i = 1; i < lines.size() && magnitudes; ++i) {
    const auto f = SplitCsv(lines[i].second);
    for (const int j : {iv, iforce}) {
      // A cell that is not a number fails in the loop below, at its place.
      if (static_cast<std::size_t>(j) < f.size() && std::strtod(f[static_cast<std::size_t>(j)].c_str(), nullptr) < 0.0)
        magnitudes = false;
    }
  }
  if (magnitudes) ctx.ReadMagnitudes();
  std::map<std::string, std::size_t> index;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const auto& [n, line] = lines[i];
    auto f = SplitCsv(line);
    while (f.size() > header.size() && f.back().empty()) f.pop_back();
    if (f.size() != header.size()) {
      ctx.Fail(n, 0,
               "expected " + std::to_string(header.size()) + " cells as in the header, found " +
                   std::to_string(f.size()) +
                   (f.size() > header.size() ? " (a decimal comma, as in 0,5, splits a number into two cells: use '.')"
                                             : ""));
    }
    const std::string label = iset >= 0 ? f[static_cast<std::size_t>(iset)] : ctx.options().setting;
    if (!index.count(label)) {
      index[label] = out.size();
      out.push_back(RawSetting{label, {}, {}, {}, false, false});
    }
    RawSetting& s = out[index[label]];
    const double v = Number(ctx, f[static_cast<std::size_t>(iv)], n, iv + 1, header[static_cast<std::size_t>(iv)]) * kv;
    const double force =
        Number(ctx, f[static_cast<std::size_t>(iforce)], n, iforce + 1, header[static_cast<std::size_t>(iforce)]) * kf;
    if (iextra >= 0 && f[static_cast<std::size_t>(iextra)] == "1") {
      if (!ctx.Enabled(RepairRule::kDropExtrapolated)) {
        ctx.Fail(n, iextra + 1, "row is flagged extrapolated (repair rule drop-extrapolated)");
      }
      ctx.Note(RepairRule::kDropExtrapolated, label + ": line " + std::to_string(n) + " v = " + ToText(v) + " m/s");
      continue;
    }
    const std::string declared = ibranch >= 0 ? Lower(f[static_cast<std::size_t>(ibranch)]) : "";
    if (v == 0.0 || declared == "anchor") {
      if (v != 0.0 || force != 0.0) ctx.Fail(n, iv + 1, "an anchor row must be (0, 0)");
      if (!ctx.Enabled(RepairRule::kDropOrigin)) {
        ctx.Fail(n, iv + 1, "velocity 0 belongs to no branch (repair rule drop-origin for (0, 0) anchors)");
      }
      ctx.Note(RepairRule::kDropOrigin, label + ": line " + std::to_string(n));
      continue;
    }
    if (magnitudes) {
      if (declared != "compression" && declared != "rebound") {
        ctx.Fail(
            n, ibranch + 1,
            "branch '" + declared + "': a file of speed magnitudes needs each row's branch, compression or rebound");
      }
      // Magnitudes run in rising speed in each branch; stored as they are.
      (declared == "rebound" ? s.rebound : s.compression).push_back({v, force, v, n, iv + 1, iforce + 1, n});
      continue;
    }
    const bool rebound = (v > 0) == pos_ext;
    if (!declared.empty() && declared != (rebound ? "rebound" : "compression")) {
      ctx.Fail(
          n, ibranch + 1,
          "branch '" + declared + "' contradicts the velocity sign (" + (rebound ? "rebound" : "compression") + ")");
    }
    // The force carries the sign of the velocity in the file's own convention.
    (rebound ? s.rebound : s.compression)
        .push_back(
            {std::abs(v), (force > 0) == (v > 0) ? std::abs(force) : -std::abs(force), v, n, iv + 1, iforce + 1, n});
  }
  // Rows run in order of signed velocity, so the branch on the negative side
  // arrives with falling speeds: turn it round (an unordered file still fails).
  if (magnitudes) return;
  for (RawSetting& s : out)
    std::reverse(pos_ext ? s.compression.begin() : s.rebound.begin(), pos_ext ? s.compression.end() : s.rebound.end());
}

}  // namespace

std::vector<AdjusterInfo> ParseAdjusterArray(const nlohmann::json& array, const std::string& pointer) {
  auto fail = [](const std::string& at, const std::string& what) { throw std::invalid_argument(at + ": " + what); };
  if (!array.is_array()) fail(pointer, "must be an array of adjusters ({\"name\", \"unit\", \"meaning\", …})");
  std::vector<AdjusterInfo> out;
  for (std::size_t i = 0; i < array.size(); ++i) {
    const nlohmann::json& a = array[i];
    const std::string at = pointer + "/" + std::to_string(i);
    if (!a.is_object()) fail(at, "must be an object");
    auto str = [&](const char* key) {
      if (!a.contains(key))
        fail(at, std::string("'") + key + "' is required (each adjuster gives name, unit and meaning)");
      if (!a[key].is_string()) fail(at + "/" + key, "must be a string");
      return a[key].get<std::string>();
    };
    AdjusterInfo x{str("name"), str("unit"), str("meaning"), std::nullopt, std::nullopt};
    if (x.name.empty()) fail(at + "/name", "must not be empty");
    for (const AdjusterInfo& before : out) {
      if (before.name == x.name) fail(at + "/name", "'" + x.name + "' is named twice");
    }
    if (a.contains("step")) {
      if (!a["step"].is_number() || !(a["step"].get<double>() > 0.0) || !std::isfinite(a["step"].get<double>()))
        fail(at + "/step", "must be a number > 0 (the manufacturer's smallest marked step)");
      x.step = a["step"].get<double>();
    }
    if (a.contains("softer")) {
      if (!a["softer"].is_string()) fail(at + "/softer", "must be \"increasing\" or \"decreasing\"");
      try {
        x.softer = damper::SofterFromString(a["softer"].get<std::string>());
      } catch (const std::invalid_argument& e) {
        fail(at + "/softer", e.what());
      }
    }
    out.push_back(std::move(x));
  }
  return out;
}

namespace {

// ---- json: schemas/curve-files.md -------------------------------------------
void ParseJson(Context& ctx, const std::string& text, ParsedDamper& damper, std::vector<RawSetting>& out) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    const std::size_t at = std::min<std::size_t>(e.byte, text.size());
    const int line =
        1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
    ctx.Fail(line, 0, std::string("not valid JSON: ") + e.what());
  } catch (const nlohmann::json::exception& e) {  // a number out of range, for one (found by tests/fuzz)
    ctx.Fail(0, 0, std::string("not valid JSON: ") + e.what());
  }
  auto fail = [&](const std::string& pointer, const std::string& what) { ctx.Fail(0, 0, pointer + ": " + what); };
  // (value("format", "") would throw a type error for a non-string format: found by tests/fuzz.)
  if (!j.is_object()) fail("/", std::string("must be an object (a dampsel-curves/1 file), not ") + j.type_name());
  if (!j.contains("format") || j["format"] != "dampsel-curves/1") fail("/format", "must be \"dampsel-curves/1\"");
  if (j.contains("damper")) {
    const auto& d = j["damper"];
    if (!d.is_object()) fail("/damper", "must be an object");
    auto str = [&](const char* k, std::optional<std::string>& dst) {
      if (!d.contains(k)) return;
      if (!d[k].is_string()) fail(std::string("/damper/") + k, "must be a string");
      dst = d[k].get<std::string>();
    };
    str("make", damper.make);
    str("model", damper.model);
    str("valving", damper.valving);
    str("kind", damper.kind);
    str("licence", damper.licence);
    str("notes", damper.notes);
    if (d.contains("adjusters")) {
      try {
        damper.adjusters = ParseAdjusterArray(d["adjusters"], "/damper/adjusters");
      } catch (const std::invalid_argument& e) {
        ctx.Fail(0, 0, e.what());
      }
    }
    if (d.contains("adjustable")) {
      if (!d["adjustable"].is_boolean()) fail("/damper/adjustable", "must be true or false");
      damper.adjustable = d["adjustable"].get<bool>();
    }
    if (d.contains("stroke_m")) {
      if (!d["stroke_m"].is_number() || !(d["stroke_m"].get<double>() > 0))
        fail("/damper/stroke_m", "must be a number > 0");
      damper.stroke_m = d["stroke_m"].get<double>();
    }
  }
  if (!j.contains("settings") || !j["settings"].is_array() || j["settings"].empty()) {
    fail("/settings", "must be a non-empty array");
  }
  for (std::size_t i = 0; i < j["settings"].size(); ++i) {
    const auto& s = j["settings"][i];
    const std::string at = "/settings/" + std::to_string(i);
    if (!s.is_object() || !s.contains("label") || !s["label"].is_string()) fail(at + "/label", "must be a string");
    RawSetting raw{s["label"].get<std::string>(), {}, {}, {}, true, true};
    if (s.contains("adjusters")) {
      if (!s["adjusters"].is_object()) fail(at + "/adjusters", "must be an object of numbers");
      for (const auto& [k, v] : s["adjusters"].items()) {
        if (!v.is_number()) fail(at + "/adjusters/" + k, "must be a number");
        raw.adjusters[k] = v.get<double>();
      }
    }
    // A setting may give one branch; importing the other's file completes it.
    raw.compression_declared = s.contains("compression");
    raw.rebound_declared = s.contains("rebound");
    if (!raw.compression_declared && !raw.rebound_declared) fail(at, "gives neither \"compression\" nor \"rebound\"");
    for (const char* b : {"compression", "rebound"}) {
      const bool comp = std::string(b) == "compression";
      if (!s.contains(b)) continue;
      if (!s[b].is_array()) fail(at + "/" + b, "must be an array of [velocity_mps, force_N]");
      for (std::size_t k = 0; k < s[b].size(); ++k) {
        const auto& p = s[b][k];
        const std::string pat = at + "/" + b + "/" + std::to_string(k);
        if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number()) {
          fail(pat, "must be [velocity_mps, force_N]");
        }
        const double v = p[0].get<double>(), f = p[1].get<double>();
        if (!std::isfinite(v) || !std::isfinite(f)) fail(pat, "must be finite");
        // Signed by dampsel's convention: compression v < 0, F < 0.
        if (comp ? v >= 0 : v <= 0) fail(pat, std::string("a ") + b + " velocity must be " + (comp ? "< 0" : "> 0"));
        (comp ? raw.compression : raw.rebound)
            .push_back(
                {std::abs(v), (f < 0) == comp ? std::abs(f) : -std::abs(f), v, 0, 0, 0, static_cast<int>(k), pat});
      }
    }
    // Points run in order of signed velocity, as in the long format.
    std::reverse(raw.compression.begin(), raw.compression.end());
    out.push_back(std::move(raw));
  }
}

// ---- checks and repairs common to every format ------------------------------
ParsedBranch Finish(Context& ctx, const std::string& label, const char* branch, std::vector<RawPoint> pts) {
  const std::string who = "setting '" + label + "' " + branch;
  auto drop = [&](RepairRule rule, auto pred, const std::string& what) {
    std::string detail;
    std::size_t count = 0;
    for (const RawPoint& p : pts) {
      if (pred(p)) {
        ++count;
        if (count <= 8)
          detail += (detail.empty() ? "" : "; ") + ToText(p.speed_mps) + " m/s " + ToText(p.force_N) + " N";
      }
    }
    if (count == 0) return;
    ctx.Note(rule,
             who + ": dropped " + std::to_string(count) + " " + what + " (" + detail + (count > 8 ? "; …" : "") + ")");
    pts.erase(std::remove_if(pts.begin(), pts.end(), pred), pts.end());
  };
  // Speeds: > 0.
  auto nonpositive = [](const RawPoint& p) { return p.speed_mps <= 0.0; };
  if (std::any_of(pts.begin(), pts.end(), nonpositive)) {
    if (!ctx.Enabled(RepairRule::kDropNonpositiveSpeed)) {
      const RawPoint& p = *std::find_if(pts.begin(), pts.end(), nonpositive);
      FailAt(ctx, p, false,
             who + ": speed " + ToText(p.speed_mps) + " m/s must be > 0 (repair rule drop-nonpositive-speed)");
    }
    drop(RepairRule::kDropNonpositiveSpeed, nonpositive, "points at speed <= 0");
  }
  // Signs: the force must have its branch's sign.
  auto wrong = [](const RawPoint& p) { return p.force_N < 0.0; };
  const auto nwrong = static_cast<std::size_t>(std::count_if(pts.begin(), pts.end(), wrong));
  if (nwrong > 0) {
    if (2 * nwrong > pts.size() && ctx.Enabled(RepairRule::kExcludeWrongSignBranch)) {
      ctx.Note(RepairRule::kExcludeWrongSignBranch, who + ": excluded, " + std::to_string(nwrong) + " of " +
                                                        std::to_string(pts.size()) + " points have the wrong sign");
      return {};
    }
    if (!ctx.Enabled(RepairRule::kDropWrongSign)) {
      const RawPoint& p = *std::find_if(pts.begin(), pts.end(), wrong);
      FailAt(ctx, p, true,
             who + ": force has the wrong sign for this branch (" + std::to_string(nwrong) + " of " +
                 std::to_string(pts.size()) + " points; repair rules drop-wrong-sign, exclude-wrong-sign-branch)");
    }
    drop(RepairRule::kDropWrongSign, wrong, "points with the wrong sign");
  }
  // Plausibility for the unit given.
  for (const RawPoint& p : pts) {
    if (p.speed_mps > kMaxPlausibleSpeed_mps) {
      FailAt(
          ctx, p, false,
          who + ": speed " + ToText(p.speed_mps) + " m/s is impossible for a damper (> 20 m/s); check --velocity-unit");
    }
    if (p.force_N > kMaxPlausibleForce_N) {
      FailAt(ctx, p, true,
             who + ": force " + ToText(p.force_N) + " N is impossible for a damper (> 200 kN); check --force-unit");
    }
  }
  if (!pts.empty()) {
    const RawPoint& fastest = *std::max_element(
        pts.begin(), pts.end(), [](const RawPoint& a, const RawPoint& b) { return a.speed_mps < b.speed_mps; });
    const RawPoint& strongest = *std::max_element(
        pts.begin(), pts.end(), [](const RawPoint& a, const RawPoint& b) { return a.force_N < b.force_N; });
    if (fastest.speed_mps < kMinPlausibleTopSpeed_mps) {
      FailAt(ctx, fastest, false,
             who + ": its fastest point is at " + ToText(fastest.speed_mps) +
                 " m/s, too slow for a damper's curve (< 0.001 m/s); check --velocity-unit");
    }
    if (strongest.force_N < kMinPlausibleTopForce_N) {
      FailAt(ctx, strongest, true,
             who + ": its largest force is " + ToText(strongest.force_N) +
                 " N, too small for a damper (< 1 N); check --force-unit");
    }
  }
  // Order.
  auto increasing = [&] {
    for (std::size_t i = 1; i < pts.size(); ++i) {
      if (!(pts[i].speed_mps > pts[i - 1].speed_mps)) return i;
    }
    return std::size_t{0};
  };
  if (std::size_t bad = increasing(); bad != 0) {
    // The first decreasing pair, which may follow a duplicate (found by tests/fuzz).
    while (bad < pts.size() && !(pts[bad].speed_mps < pts[bad - 1].speed_mps)) ++bad;
    if (bad < pts.size()) {
      if (!ctx.Enabled(RepairRule::kSort)) {
        // As the file has them: a branch on the negative side was turned round.
        const bool turned = pts[bad].position < pts[bad - 1].position;
        const RawPoint& first = pts[turned ? bad : bad - 1];
        const RawPoint& second = pts[turned ? bad - 1 : bad];
        FailAt(ctx, second, false,
               who + ": velocities are not increasing (" + ToText(first.file_velocity_mps) + " then " +
                   ToText(second.file_velocity_mps) + " m/s; repair rule sort)");
      }
      std::stable_sort(pts.begin(), pts.end(),
                       [](const RawPoint& a, const RawPoint& b) { return a.speed_mps < b.speed_mps; });
      ctx.Note(RepairRule::kSort, who + ": sorted " + std::to_string(pts.size()) + " points by speed");
    }
    if (std::size_t dup = increasing(); dup != 0) {
      if (!ctx.Enabled(RepairRule::kMergeDuplicates)) {
        FailAt(
            ctx, pts[dup], false,
            who + ": duplicate velocity " + ToText(pts[dup].file_velocity_mps) + " m/s (repair rule merge-duplicates)");
      }
      std::vector<RawPoint> merged;
      std::size_t merges = 0;
      for (std::size_t i = 0; i < pts.size();) {
        std::size_t k = i;
        double sum = 0.0;
        while (k < pts.size() && pts[k].speed_mps == pts[i].speed_mps) sum += pts[k++].force_N;
        merges += k - i - 1;
        RawPoint m = pts[i];
        m.force_N = sum / static_cast<double>(k - i);
        merged.push_back(std::move(m));
        i = k;
      }
      pts = std::move(merged);
      ctx.Note(RepairRule::kMergeDuplicates, who + ": merged " + std::to_string(merges) + " duplicate-speed points");
    }
  }
  ParsedBranch b;
  for (const RawPoint& p : pts) {
    b.speed_mps.push_back(p.speed_mps);
    b.force_N.push_back(p.force_N);
  }
  return b;
}

}  // namespace

std::string FallingForceNote(const std::string& label, const char* branch, const std::vector<double>& speed_mps,
                             const std::vector<double>& force_N) {
  int falls = 0;
  std::size_t worst = 0;
  for (std::size_t i = 1; i < force_N.size(); ++i) {
    if (force_N[i] >= force_N[i - 1]) continue;
    ++falls;
    if (worst == 0 || force_N[i - 1] - force_N[i] > force_N[worst - 1] - force_N[worst]) worst = i;
  }
  if (falls == 0) return {};
  return "setting '" + label + "' " + branch + ": the force falls as the speed rises in " + Counted(falls, "place") +
         ", most from " + ToText(force_N[worst - 1], 4) + " N at " + ToText(speed_mps[worst - 1], 4) + " m/s to " +
         ToText(force_N[worst], 4) + " N at " + ToText(speed_mps[worst], 4) +
         " m/s: imported as given, the curve damps negatively there";
}

const char* ToString(CurveFormat f) {
  for (const auto& t : kFormats) {
    if (t.format == f) return t.name;
  }
  return "?";
}

CurveFormat CurveFormatFromString(const std::string& s) {
  for (const auto& t : kFormats) {
    if (s == t.name) return t.format;
  }
  std::string all;
  for (const auto& t : kFormats) all += std::string(all.empty() ? "" : ", ") + t.name;
  throw std::invalid_argument("'" + s + "' is not a curve format (" + all + ")");
}

const char* ToString(RepairRule r) {
  for (const auto& t : kRules) {
    if (t.rule == r) return t.name;
  }
  return "?";
}

RepairRule RepairRuleFromString(const std::string& s) {
  for (const auto& t : kRules) {
    if (s == t.name) return t.rule;
  }
  std::string all;
  for (const auto& t : kRules) all += std::string(all.empty() ? "" : ", ") + t.name;
  throw std::invalid_argument("unknown repair rule '" + s + "' (known: " + all + ")");
}

std::vector<std::string> AllRepairRuleNames() {
  std::vector<std::string> out;
  for (const auto& t : kRules) out.emplace_back(t.name);
  return out;
}

double VelocityUnitToMps(const std::string& unit) {
  if (const auto k = UnitToSi(Quantity::kVelocity, unit)) return *k;
  throw std::invalid_argument("'" + unit + "' is not a velocity unit dampsel knows (" + UnitNames(Quantity::kVelocity) +
                              ")");
}

double ForceUnitToN(const std::string& unit) {
  if (const auto k = UnitToSi(Quantity::kForce, unit)) return *k;
  throw std::invalid_argument("'" + unit + "' is not a force unit dampsel knows (" + UnitNames(Quantity::kForce) + ")");
}

ParsedCurveFile ParseCurveFile(const std::string& path, const std::string& text, const CurveFileOptions& options) {
  RequireText(path, text);
  Context ctx(path, options);
  const auto lines = DataLines(text);
  const CurveFormat detected = Detect(lines, text);
  const CurveFormat format = options.format == CurveFormat::kAuto ? detected : options.format;
  const auto json_family = [](CurveFormat f) { return f == CurveFormat::kJson || f == CurveFormat::kChronoJson; };
  if (format != detected && !(json_family(format) && json_family(detected))) {
    ctx.Fail(
        lines.empty() ? 1 : lines[0].first, 0,
        std::string("the file is not in format ") + ToString(format) + " (it looks like " + ToString(detected) + ")");
  }
  if (format != CurveFormat::kChronoModels && !options.row.empty())
    ctx.Fail(0, 0, "--row chooses a row of a chrono-models-csv table; this file is " + std::string(ToString(format)));
  // Flags the format leaves nothing to do for, refused rather than ignored:
  // a unit other than the m/s and N of the JSON and Chrono formats (the
  // catalogue manifest states those), any unit for an Adams file, whose
  // [UNITS] block decides.
  const bool si_format = json_family(format) || format == CurveFormat::kChronoModels;
  const auto overridden = [&](const std::optional<double>& factor) {
    return factor && (format == CurveFormat::kAdamsDpr || (si_format && *factor != 1.0));
  };
  if (overridden(options.velocity_to_mps) || overridden(options.force_to_N)) {
    ctx.Fail(0, 0,
             std::string(overridden(options.velocity_to_mps) ? "--velocity-unit" : "--force-unit") + ": " +
                 (format == CurveFormat::kAdamsDpr ? "an adams-dpr file's [UNITS] block gives its units"
                                                   : "a " + std::string(ToString(format)) + " file is in m/s and N") +
                 ", which the flag cannot change");
  }
  if (format != CurveFormat::kLong && !options.positive_velocity_is_extension) {
    ctx.Fail(0, 0,
             "--positive-velocity: only a long file has velocities whose sign the flag could say; this file is " +
                 std::string(ToString(format)) +
                 (format == CurveFormat::kTwoColumn || format == CurveFormat::kWide
                      ? " (its speeds are magnitudes and the force's sign gives the branch)"
                      : " (its velocities are in dampsel's convention)"));
  }
  ParsedCurveFile out;
  out.path = path;
  out.format = format;
  std::vector<RawSetting> raw;
  if (format == CurveFormat::kJson) {
    ParseJson(ctx, text, out.damper, raw);
  } else if (format == CurveFormat::kChronoJson || format == CurveFormat::kAdamsDpr ||
             format == CurveFormat::kChronoModels) {
    if (format == CurveFormat::kChronoModels && options.row.empty())
      ctx.Fail(0, 0, "the file is a table of Chrono damping laws, one damper per row: give --row ID");
    ExchangeCurve c = format == CurveFormat::kChronoJson ? ParseChronoJson(path, text)
                      : format == CurveFormat::kAdamsDpr ? ParseAdamsDpr(path, text)
                                                         : ParseChronoModelRow(path, text, options.row);
    RawSetting r;
    r.label = options.setting;
    for (std::size_t i = 0; i < c.velocity_mps.size(); ++i) {  // magnitudes, > 0 in the branch's own sign
      const double v = c.velocity_mps[i], f = c.force_N[i];
      (v < 0.0 ? r.compression : r.rebound).push_back({std::abs(v), v < 0.0 ? -f : f, v, 0, 0, 0, static_cast<int>(i)});
    }
    std::reverse(r.compression.begin(), r.compression.end());
    if (format != CurveFormat::kAdamsDpr) out.damper.kind = "vehicle_model_table";
    out.notes = std::move(c.notes);
    raw.push_back(std::move(r));
  } else {
    if (lines.empty() || (format != CurveFormat::kTwoColumn && lines.size() < 2))
      ctx.Fail(0, 0, "the file holds no data");
    if (format == CurveFormat::kTwoColumn) ParseTwoColumn(ctx, lines, raw);
    if (format == CurveFormat::kWide) ParseWide(ctx, lines, raw);
    if (format == CurveFormat::kLong) ParseLong(ctx, lines, raw);
  }
  for (RawSetting& r : raw) {
    if (r.label.empty()) ctx.Fail(0, 0, "the file does not name its setting: give --setting");
    ParsedSetting s;
    s.label = r.label;
    s.adjusters = r.adjusters;
    const bool had_c = !r.compression.empty(), had_r = !r.rebound.empty();
    if ((r.compression_declared && !had_c) || (r.rebound_declared && !had_r)) {
      ctx.Fail(0, 0, "setting '" + r.label + "': the " + (had_c ? "rebound" : "compression") + " branch is empty");
    }
    s.compression = Finish(ctx, r.label, "compression", std::move(r.compression));
    s.rebound = Finish(ctx, r.label, "rebound", std::move(r.rebound));
    if (s.compression.empty() && s.rebound.empty()) ctx.Fail(0, 0, "setting '" + r.label + "' has no points");
    if ((had_c && s.compression.empty() && !ctx.Enabled(RepairRule::kExcludeWrongSignBranch)) ||
        (had_r && s.rebound.empty() && !ctx.Enabled(RepairRule::kExcludeWrongSignBranch))) {
      ctx.Fail(0, 0, "setting '" + r.label + "': a branch lost every point to repairs");
    }
    for (const auto& [branch, points] : {std::pair{"compression", &s.compression}, std::pair{"rebound", &s.rebound}})
      if (std::string note = FallingForceNote(s.label, branch, points->speed_mps, points->force_N); !note.empty())
        out.findings.push_back(std::move(note));
    out.settings.push_back(std::move(s));
  }
  out.repairs = std::move(ctx.notes());
  for (std::string& n : ctx.AssumedUnits()) out.notes.push_back(std::move(n));
  return out;
}

ParsedCurveFile ReadCurveFile(const std::string& path, const CurveFileOptions& options) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::invalid_argument(path + ": cannot open the file");
  std::stringstream ss;
  ss << in.rdbuf();
  return ParseCurveFile(path, WithoutBom(ss.str()), options);
}

}  // namespace dampsel::catalogue
