// The passive quarter car on a road, with a nonlinear damper (a catalogue
// curve) through a motion ratio, optional bump stops, and a tyre that cannot
// pull: the tyre force is max(0, F_static + Kus·(z_r − z_us) + Bus·(ż_r − ż_us)).
// Fixed-step classical Runge–Kutta (4th order) on [z_s, z_us, ż_s, ż_us];
// the road is linear between its samples.
//
// Forces on the body: Ms·z̈s = −(Ks·rel + MR·F_d(MR·rel̇) + F_bs(rel)),
// with rel = z_s − z_us at the wheel and MR = damper travel per wheel travel.
#pragma once

#include <cmath>
#include <cstdint>
#include <optional>
#include <vector>

#include "damper/curve.h"
#include "model/quarter_car.h"
#include "road/road.h"

namespace dampsel::sim {

/// The damper as seen by the integrator: a linear rate or a catalogue curve
/// tabulated on a uniform speed grid (linear between PCHIP samples; past the
/// measured range the curve's own flagged extrapolation).
class DamperForce {
 public:
  static DamperForce Linear(double damping_Nspm);
  static DamperForce FromCurve(const damper::Curve& curve, int table_points = 4001);
  /// Force [N] at the damper for damper velocity v [m/s] (sign of v).
  /// Always inlined: GCC otherwise calls it out of line from the emulation's
  /// derivative, four times a substep.
  [[gnu::always_inline]] double operator()(double v) const {
    if (table_.empty()) return linear_ * v;
    const double x = (v + vmax_) * inv_step_;
    return InTable(x) ? Interpolate(x) : Extrapolate(v);
  }
  /// The table's coordinate of v is (v + offset)·scale (v itself for a
  /// linear rate): a caller that computes v as a linear combination can fold
  /// this map into it and call AtCoordinate, two operations sooner.
  double coordinate_offset() const { return vmax_; }
  double coordinate_scale() const { return table_.empty() ? 1.0 : inv_step_; }
  [[gnu::always_inline]] double AtCoordinate(double x) const {
    if (table_.empty()) return linear_ * x;
    return InTable(x) ? Interpolate(x) : Extrapolate(x / inv_step_ - vmax_);
  }
  bool is_linear() const { return table_.empty(); }
  /// v beyond the curve's measured speeds (never for a linear rate).
  bool IsExtrapolated(double v) const { return !table_.empty() && (v < -compression_limit_ || v > rebound_limit_); }
  /// P(v beyond the measured speeds, in either branch) for a Gaussian damper
  /// velocity v ~ N(0, sigma²); 0 for a linear rate.
  double ExtrapolatedProbability(double sigma_mps) const;
  double linear_rate() const { return linear_; }
  /// The steepest dF/dv [N·s/m] of the table, and of the curve to twice the
  /// table's speed beyond it; the rate of a linear damper. It sets the
  /// fastest mode an integrator of the ride must follow.
  double max_slope_Nspm() const { return max_slope_; }
  const std::optional<damper::Curve>& curve() const { return curve_; }
  double table_limit_mps() const { return vmax_; }

 private:
  double Extrapolate(double v) const;
  bool InTable(double x) const { return x >= 0.0 && x < last_index_; }  // false beyond the table, or NaN
  double Interpolate(double x) const {
    const auto i = static_cast<std::int64_t>(x);
    const double t = x - static_cast<double>(i);
    const double* f = table_.data() + i;
    return f[0] + t * (f[1] - f[0]);
  }
  double linear_ = 0.0;
  std::optional<damper::Curve> curve_;
  std::vector<double> table_;
  double vmax_ = 0.0, inv_step_ = 0.0;
  double last_index_ = 0.0;  // table_.size() − 1: operator() is on the emulation's hot path
  double max_slope_ = 0.0;
  double compression_limit_ = 0.0, rebound_limit_ = 0.0;  // the measured speeds of each branch
};

struct RideVehicle {
  model::QuarterCar car;      // suspension_damping_Nspm is not used: the damper is given
  double motion_ratio = 1.0;  // damper travel per wheel travel
  double travel_compression_m = 0.08, travel_extension_m = 0.08;  // from static, at the wheel
  bool bump_stops = false;
  bool tyre_lift_off = true;        // false: the linear tyre of eq. (3), which can pull (as the emulation plant)
  double bump_stop_rate_Npm = 2e5;  // at the wheel, beyond the travel limits
  double gravity_mps2 = 9.80665;
  double static_tyre_load_N() const { return (car.sprung_mass_kg + car.unsprung_mass_kg) * gravity_mps2; }
  void Validate() const;  // names the field
};

struct RideTrace {
  double time_step_s = 0.0;
  std::vector<double> rel_m, body_accel_mps2, tyre_force_dyn_N;
  std::vector<char> in_contact;
  std::size_t extrapolated_samples = 0;  // damper speed beyond the measured curve
};

/// Integrates from rest at static equilibrium with the road at 0. A road that
/// starts at z_r(0) ≠ 0 steps there at t = 0: the tyre-damping impulse
/// Bus·z_r(0) goes into the wheel's momentum, as in eq. (3)'s exact solution.
/// RK4 at the road's step, split into RideSubsteps() equal substeps (the
/// road linear between samples) when a stiff damper would make it unstable.
/// Outputs are at the road's samples.
RideTrace SimulateRide(const RideVehicle& vehicle, const DamperForce& damper, const road::RoadSignal& road);

/// Substeps of SimulateRide per road step h: the least n with h/n·λ ≤ 2
/// (RK4 is stable to 2.78 on the real axis), for the fastest mode
/// λ = MR²·max_slope·(1/Ms + 1/Mus) + Bt/Mus + √((Kt + Ks + bump stops)/Mus).
/// 1 for every damper a car carries at 1 ms (up to about 65 kN·s/m at the
/// wheel on the paper's car); more for the truck dampers of the catalogue.
/// Throws std::invalid_argument, with the rate, beyond kMaxRideSubsteps
/// (about 690 MN·s/m on the paper's car at 1 ms, some 10⁵ times a car's
/// damper: a 6 s ride just below it took 5 s, so a 60 s one about a minute;
/// a linear 1e12 N·s/m would have taken about 20 hours).
inline constexpr int kMaxRideSubsteps = 10000;
/// Equal RK4 substeps of a step h [s] that keep h/n·λ ≤ 2 on a mode of rate
/// λ [1/s] (RK4 is stable on a real mode up to 2.78): ceil(h·λ/2), as a
/// double so that the caller compares it with its limit before any cast
/// (NaN for a NaN rate).
inline double StableRk4Substeps(double h, double lambda) { return std::ceil(h * lambda / 2.0); }
int RideSubsteps(const RideVehicle& vehicle, const DamperForce& damper, double time_step_s);

}  // namespace dampsel::sim
