// Comfort and road-holding figures of a ride (ISO 2631-1 comfort; road
// holding and packaging by the conventions of targets.md §5).
#pragma once

#include <string>

#include "ride/iso2631.h"
#include "sim/ride_simulation.h"

namespace dampsel::ride {

struct RideMetrics {
  WeightedMetrics comfort;           // Wk-weighted body acceleration
  double dlc = 0.0;                  // σ(F_tyre,dyn)/F_static
  double liftoff_fraction = 0.0;     // time fraction without tyre contact (time path) or Φ(−1/DLC) (exact path)
  double liftoff_probability = 0.0;  // Gaussian Φ(−1/DLC)
  double rel_rms_m = 0.0, rel_peak_m = 0.0;
  double travel_violation_fraction = 0.0;  // time beyond the travel limits
  double extrapolated_fraction = 0.0;      // damper beyond its measured speeds
};

/// Φ(−1/DLC), the Gaussian probability that the dynamic load exceeds the static one.
double GaussianLiftoffProbability(double dlc);

/// Metrics of a simulated ride; `skip_s` of lead-in is left out.
RideMetrics EvaluateRide(const sim::RideVehicle& vehicle, const sim::RideTrace& trace, double skip_s = 0.0);

}  // namespace dampsel::ride
