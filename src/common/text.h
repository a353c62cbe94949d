// Number formatting shared by error messages and reports.
#pragma once

#include <charconv>
#include <cmath>
#include <iomanip>
#include <optional>
#include <sstream>
#include <string>

namespace dampsel {

/// v with `precision` significant digits ("-3", "0.0001", "1.5e+09").
inline std::string ToText(double v, int precision = 6) {
  std::ostringstream os;
  os << std::setprecision(precision) << v;
  return os.str();
}

/// The whole of `text` as a number ("1e3", "-0.5", "+2", also "nan" and
/// "inf"), else nullopt.
inline std::optional<double> ParseNumber(const std::string& text) {
  const char* b = text.data() + (!text.empty() && text[0] == '+' ? 1 : 0);
  const char* e = text.data() + text.size();
  double v = 0.0;
  const auto res = std::from_chars(b, e, v);
  if (text.empty() || res.ec != std::errc() || res.ptr != e) return std::nullopt;
  return v;
}

/// ParseNumber restricted to finite values.
inline std::optional<double> ParseDouble(const std::string& text) {
  const auto v = ParseNumber(text);
  return v && std::isfinite(*v) ? v : std::nullopt;
}

}  // namespace dampsel
