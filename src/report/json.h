// dampsel's JSON: nlohmann's, with keys kept in the order they are written.
// Each result type has one to_json (report/rank_json.h, report/rig_output.h);
// non-finite numbers are written as null.
#pragma once

#include <cmath>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

namespace dampsel {

using Json = nlohmann::ordered_json;

namespace report {

/// Shortest round-trip decimal form of v ("null" when not finite), for CSV.
std::string FormatNumber(double v);

/// For from_json: the number at `key`, NaN when it is missing or null (a
/// non-finite number is written as null).
inline double Num(const Json& j, const char* key) {
  const auto it = j.find(key);
  return it == j.end() || it->is_null() ? NAN : it->get<double>();
}

/// For from_json: the value at `key`, or `fallback` when missing or null.
template <typename T>
T Get(const Json& j, const char* key, T fallback) {
  const auto it = j.find(key);
  return it == j.end() || it->is_null() ? fallback : it->get<T>();
}

/// For from_json: the value at `key`, or nothing when it is missing or null.
template <typename T>
std::optional<T> Maybe(const Json& j, const char* key) {
  const auto it = j.find(key);
  return it == j.end() || it->is_null() ? std::nullopt : std::optional<T>(it->get<T>());
}

}  // namespace report
}  // namespace dampsel
