#include "report/json.h"

#include <charconv>
#include <cmath>

namespace dampsel::report {

std::string FormatNumber(double v) {
  if (!std::isfinite(v)) return "null";
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

}  // namespace dampsel::report
