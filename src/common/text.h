// Number formatting shared by error messages and reports.
#pragma once

#include <iomanip>
#include <sstream>
#include <string>

namespace dampsel {

/// v with `precision` significant digits ("-3", "0.0001", "1.5e+09").
inline std::string ToText(double v, int precision = 6) {
  std::ostringstream os;
  os << std::setprecision(precision) << v;
  return os.str();
}

}  // namespace dampsel
