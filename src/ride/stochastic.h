// The exact stochastic path: r.m.s. responses of the linear(ized) quarter car
// to an ISO 8608 road over its band, by integrating |H(j2πf)|²·G_z(f) over
// the band (G_z(f) = Gd(f/v)/v, one-sided). Quadrature: composite 4-point
// Gauss–Legendre in log f, 32 panels per decade. Everything that does not
// depend on the damper (nodes, weights, road PSD, |Wk|²) is computed once
// per scenario, so an evaluation is one 2×2 complex solve per node.
//
// Equivalent (statistical) linearization of a nonlinear damper: the rate
// c = E[F(v)·v]/E[v²] for a Gaussian damper velocity v of the r.m.s. the
// linear car with that rate produces, found by fixed-point iteration.
#pragma once

#include <complex>
#include <vector>

#include "ride/metrics.h"
#include "road/road.h"
#include "sim/ride_simulation.h"

namespace dampsel::ride {

struct ExactPathOptions {
  int panels_per_decade = 32;
  void Validate() const;
};

class ExactRidePath {
 public:
  /// Throws std::invalid_argument for a bad vehicle, road, band or speed.
  ExactRidePath(const sim::RideVehicle& vehicle, const road::Iso8608& road, double speed_mps,
                const ExactPathOptions& options = {});

  /// Metrics for a linear damper of `damper_rate_Nspm` at the damper (the
  /// wheel sees rate·MR²). comfort.aw is exact; VDV, MTVV and crest factor
  /// follow from a Gaussian response (crest factor and MTVV are left 0:
  /// they are properties of a record, not of a spectrum).
  RideMetrics Evaluate(double damper_rate_Nspm) const;
  /// Evaluate(damper_rate_Nspm) as a record of `duration_s` would give it:
  /// VDV = aw·(3T)^¼, since E[a⁴] = 3σ⁴ for a Gaussian response; MTVV and
  /// the crest factor are properties of a record, not of a spectrum: NaN.
  RideMetrics EvaluateOver(double damper_rate_Nspm, double duration_s) const;
  /// r.m.s. damper velocity [m/s] (MR·rel̇) for a linear damper.
  double DamperVelocityRms(double damper_rate_Nspm) const;
  std::size_t nodes() const { return omega_.size(); }

 private:
  struct Moments {
    double aw2, rel2, relv2, tyre2;
  };
  Moments Integrate(double wheel_rate_Nspm) const;
  sim::RideVehicle vehicle_;
  double speed_mps_;
  std::vector<double> omega_, weight_, wk2_;  // weight = quadrature weight · G_z(f) [m²]
};

/// The linear passive car's response to a unit road displacement at ω
/// [rad/s], eqs. (4)–(8) with the suspension damping Bs = wheel_damping:
/// body and wheel displacement, deflection (all per metre of road) and the
/// dynamic tyre force [N/m].
struct RoadResponse {
  std::complex<double> body, wheel, rel, tyre_force;
};
RoadResponse PassiveRoadResponse(const model::QuarterCar& car, double wheel_damping_Nspm, double omega_radps);

/// Transmissibilities of the linear passive car with a damper of
/// `damper_rate_Nspm` (at the damper; the wheel sees rate·MR²) per unit road
/// velocity: |z̈s/żr| [1/s] and |F_tyre/żr| [N·s/m], at `points` log-spaced
/// frequencies over [f_min, f_max] Hz.
struct Transmissibility {
  std::vector<double> frequency_hz, body_accel_per_road_velocity, tyre_force_per_road_velocity_Nspm;
};
Transmissibility PassiveTransmissibility(const sim::RideVehicle& vehicle, double damper_rate_Nspm,
                                         double f_min_hz = 0.5, double f_max_hz = 50.0, int points = 200);

struct LinearizationSummary {
  double damper_rate_Nspm = 0.0;
  double damper_velocity_rms_mps = 0.0;
  int iterations = 0;
  bool converged = false;
};

struct LinearizationOptions {
  int max_iterations = 100;
  double relative_tolerance = 1e-6;
  int hermite_points = 40;
};

/// E[F(v)·v]/E[v²] for v ~ N(0, σ²) (Gauss–Hermite).
double EquivalentDampingRate(const sim::DamperForce& damper, double sigma_mps, int hermite_points = 40);

LinearizationSummary Linearize(const ExactRidePath& path, const sim::DamperForce& damper,
                               const LinearizationOptions& options = {});

}  // namespace dampsel::ride
