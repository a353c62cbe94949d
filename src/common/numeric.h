// Small numerical helpers shared by the simulation rooms.
#pragma once

#include <cmath>
#include <vector>

namespace dampsel {

/// Root mean square of v about `mean` (0 for an empty v).
inline double Rms(const std::vector<double>& v, double mean = 0.0) {
  if (v.empty()) return 0.0;
  double s = 0.0;
  for (double x : v) s += (x - mean) * (x - mean);
  return std::sqrt(s / static_cast<double>(v.size()));
}

}  // namespace dampsel
