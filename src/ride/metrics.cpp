#include "ride/metrics.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace dampsel::ride {

double GaussianLiftoffProbability(double dlc) {
  if (!(dlc > 0.0)) return 0.0;
  return 0.5 * std::erfc(1.0 / (dlc * std::sqrt(2.0)));
}

RideMetrics EvaluateRide(const sim::RideVehicle& v, const sim::RideTrace& t, double skip_s) {
  RequireComfortBand(t.time_step_s);
  const double fs = 1.0 / t.time_step_s;
  const auto first = static_cast<std::size_t>(std::llround(skip_s * fs));
  if (t.rel_m.size() < first + 2) throw std::invalid_argument("ride metrics: the run is shorter than the lead-in");
  const std::vector<double> weighted = WeightingFilter(Weighting::kWk, fs).Apply(t.body_accel_mps2);
  RideMetrics m;
  m.comfort = EvaluateWeighted({weighted.begin() + static_cast<std::ptrdiff_t>(first), weighted.end()}, fs);
  const double n = static_cast<double>(t.rel_m.size() - first);
  double fmean = 0.0, rsum = 0.0;
  std::size_t lost = 0, beyond = 0;
  for (std::size_t i = first; i < t.rel_m.size(); ++i) {
    fmean += t.tyre_force_dyn_N[i];
    lost += t.in_contact[i] ? 0 : 1;
    beyond += (t.rel_m[i] < -v.travel_compression_m || t.rel_m[i] > v.travel_extension_m) ? 1 : 0;
    rsum += t.rel_m[i] * t.rel_m[i];
    m.rel_peak_m = std::max(m.rel_peak_m, std::abs(t.rel_m[i]));
  }
  fmean /= n;
  double fvar = 0.0;
  for (std::size_t i = first; i < t.rel_m.size(); ++i)
    fvar += (t.tyre_force_dyn_N[i] - fmean) * (t.tyre_force_dyn_N[i] - fmean);
  m.dlc = std::sqrt(fvar / n) / v.static_tyre_load_N();
  m.liftoff_fraction = static_cast<double>(lost) / n;
  m.liftoff_probability = GaussianLiftoffProbability(m.dlc);
  m.rel_rms_m = std::sqrt(rsum / n);
  m.travel_violation_fraction = static_cast<double>(beyond) / n;
  m.extrapolated_fraction = static_cast<double>(t.extrapolated_samples) / static_cast<double>(t.rel_m.size());
  return m;
}

}  // namespace dampsel::ride
