// The units dampsel reads in file headers and unit flags, each with its
// factor to SI: one table per quantity, so that a unit one reader knows
// every reader knows (curve, dyno, rig and acceleration files alike).
#pragma once

#include <cctype>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace dampsel {

enum class Quantity { kTime, kLength, kVelocity, kForce, kAcceleration };

struct Unit {
  const char* name;  // as messages and help texts write it
  double to_si;
};

/// The units of a quantity, in the order messages list them.
inline const std::vector<Unit>& UnitsOf(Quantity q) {
  constexpr double kInch = 0.0254, kFoot = 0.3048, kPoundForce = 4.4482216152605, kG = 9.80665;
  static const std::vector<Unit> time = {{"s", 1.0}, {"ms", 1e-3}, {"us", 1e-6}};
  static const std::vector<Unit> length = {{"m", 1.0}, {"mm", 1e-3}, {"cm", 1e-2}, {"in", kInch}, {"km", 1e3}};
  static const std::vector<Unit> velocity = {
      {"m/s", 1.0},        {"mps", 1.0},       {"ms1", 1.0},        {"mm/s", 1e-3},  {"mmps", 1e-3},  {"cm/s", 1e-2},
      {"cmps", 1e-2},      {"in/s", kInch},    {"inps", kInch},     {"ips", kInch},  {"ft/s", kFoot}, {"ftps", kFoot},
      {"km/h", 1.0 / 3.6}, {"kmh", 1.0 / 3.6}, {"kmph", 1.0 / 3.6}, {"mph", 0.44704}};
  static const std::vector<Unit> force = {{"N", 1.0},          {"kN", 1e3}, {"daN", 10.0}, {"lbf", kPoundForce},
                                          {"lb", kPoundForce}, {"kgf", kG}, {"kp", kG}};
  static const std::vector<Unit> acceleration = {{"mps2", 1.0},     {"m/s2", 1.0},    {"m/s^2", 1.0},  {"g", kG},
                                                 {"mg", kG * 1e-3}, {"ftps2", kFoot}, {"ft/s2", kFoot}};
  switch (q) {
    case Quantity::kTime:
      return time;
    case Quantity::kLength:
      return length;
    case Quantity::kVelocity:
      return velocity;
    case Quantity::kForce:
      return force;
    case Quantity::kAcceleration:
      break;
  }
  return acceleration;
}

/// A temperature unit. Its reading is affine (°C = scale·x + offset_C), so it
/// has a table of its own; dampsel stores temperatures in °C.
struct TemperatureUnit {
  const char* name;
  double scale, offset_C;
};

inline const std::vector<TemperatureUnit>& TemperatureUnits() {
  static const std::vector<TemperatureUnit> units = {{"C", 1.0, 0.0},
                                                     {"degC", 1.0, 0.0},
                                                     {"°C", 1.0, 0.0},
                                                     {"F", 5.0 / 9.0, -32.0 * 5.0 / 9.0},
                                                     {"degF", 5.0 / 9.0, -32.0 * 5.0 / 9.0},
                                                     {"°F", 5.0 / 9.0, -32.0 * 5.0 / 9.0},
                                                     {"K", 1.0, -273.15}};
  return units;
}

/// a == b in ASCII, ignoring case.
inline bool SameIgnoringCase(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (std::tolower(static_cast<unsigned char>(a[i])) != std::tolower(static_cast<unsigned char>(b[i]))) return false;
  }
  return true;
}

/// The factor to SI of `unit`, in any case ("kN", "kn"); nullopt for a unit
/// dampsel does not know (read as SI, it would be silently wrong).
inline std::optional<double> UnitToSi(Quantity q, std::string_view unit) {
  for (const Unit& u : UnitsOf(q))
    if (SameIgnoringCase(u.name, unit)) return u.to_si;
  return std::nullopt;
}

/// "time", "length", "velocity", "force", "acceleration".
inline const char* ToString(Quantity q) {
  switch (q) {
    case Quantity::kTime:
      return "time";
    case Quantity::kLength:
      return "length";
    case Quantity::kVelocity:
      return "velocity";
    case Quantity::kForce:
      return "force";
    case Quantity::kAcceleration:
      break;
  }
  return "acceleration";
}

/// The quantity other than `q` that `unit` is a unit of, if any: a column
/// named "body_speed_mps" mapped to an acceleration says it holds a velocity.
inline std::optional<Quantity> OtherQuantityOf(std::string_view unit, Quantity q) {
  if (unit.empty() || UnitToSi(q, unit)) return std::nullopt;
  for (const Quantity other :
       {Quantity::kTime, Quantity::kLength, Quantity::kVelocity, Quantity::kForce, Quantity::kAcceleration})
    if (other != q && UnitToSi(other, unit)) return other;
  return std::nullopt;
}

/// The temperature unit spelled `unit` ("C", "degf", "°C", "K"), in any
/// case; nullptr for one dampsel does not know.
inline const TemperatureUnit* FindTemperatureUnit(std::string_view unit) {
  for (const TemperatureUnit& u : TemperatureUnits())
    if (SameIgnoringCase(u.name, unit)) return &u;
  return nullptr;
}

/// "C, degC, °C, F, degF, °F, K", for a message.
inline std::string TemperatureUnitNames() {
  std::string list;
  for (const TemperatureUnit& u : TemperatureUnits()) list += (list.empty() ? "" : ", ") + std::string(u.name);
  return list;
}

/// The first name the table gives `unit`'s factor ("MM/S" and "mmps" give
/// "mm/s", "lb" gives "lbf"): one spelling per reading, for what an import
/// records; nullopt for a unit dampsel does not know.
inline std::optional<std::string> CanonicalUnit(Quantity q, std::string_view unit) {
  const std::optional<double> k = UnitToSi(q, unit);
  if (!k) return std::nullopt;
  for (const Unit& u : UnitsOf(q))
    if (u.to_si == *k) return std::string(u.name);
  return std::nullopt;
}

/// "m, mm, cm, in": the units of q, for a message.
inline std::string UnitNames(Quantity q) {
  std::string list;
  for (const Unit& u : UnitsOf(q)) list += (list.empty() ? "" : ", ") + std::string(u.name);
  return list;
}

/// The unit a column name writes after its leading word: "Velocity (mm/s)",
/// "speed_in_per_s", "force [kN]", "Displacement (mm)" give "mm/s", "in/s",
/// "kN", "mm" (the separators _ ( ) [ ] - and spaces dropped, "per" read as
/// '/'), and the word alone "". nullopt when the name starts with none of
/// the words (case-insensitive; the first word that matches is taken).
inline std::optional<std::string> UnitAfterWord(const std::string& name, const std::vector<std::string_view>& words) {
  for (std::string_view word : words) {
    if (name.size() < word.size() || !SameIgnoringCase(std::string_view(name).substr(0, word.size()), word)) continue;
    std::string unit;
    for (char c : name.substr(word.size()))
      if (c != '_' && c != ' ' && c != '(' && c != ')' && c != '[' && c != ']' && c != '-') unit += c;
    if (const auto per = unit.find("per"); per != std::string::npos) {
      const std::string denominator = unit.substr(per + 3);
      unit.resize(per);
      unit += '/';
      unit += denominator;
    }
    return unit;
  }
  return std::nullopt;
}

/// The columns of `header` that hold `name`'s channel in another unit of q:
/// for "acc_mps2", "acc_g" or "acc_MG" (the part up to the last '_' the
/// same, and after it a unit of q), for a message that names them.
inline std::vector<std::string> InOtherUnits(const std::vector<std::string>& header, const std::string& name,
                                             Quantity q) {
  const std::string stem = name.substr(0, name.rfind('_') + 1);
  std::vector<std::string> found;
  for (const std::string& column : header) {
    if (column != name && !stem.empty() && column.size() > stem.size() && column.rfind(stem, 0) == 0 &&
        column.find('_', stem.size()) == std::string::npos && UnitToSi(q, column.substr(stem.size())))
      found.push_back(column);
  }
  return found;
}

/// " ('acc_g' is there: --column KEY=acc_g reads it)" for each column
/// InOtherUnits finds, for the message on a missing `name`.
inline std::string InOtherUnitsHint(const std::vector<std::string>& header, const std::string& name, Quantity q,
                                    const std::string& key) {
  std::string hint;
  for (const std::string& other : InOtherUnits(header, name, q))
    hint += " ('" + other + "' is there: --column " + key + "=" + other + " reads it)";
  return hint;
}

}  // namespace dampsel
