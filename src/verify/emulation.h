// Verification of a candidate damper by emulation (the paper's idea): the
// test vehicle keeps its installed passive suspension (Bs, Ks), and an
// actuator driven by the impedance controller makes it follow a reference
// that generalizes I1 = 1/(s·B̄ + K̄) to a nonlinear curve:
//
//   K̄·x_ref + D̄(ẋ_ref) = f_r + F_a   ⇒   ẋ_ref = D̄⁻¹(f_r + F_a − K̄·x_ref),
//
// with D̄(v) = MR·F_d(MR·v) the candidate at the wheel (for a linear damper
// this is I1 exactly) and e = rel − x_ref. The controller is the paper's,
// F_cmd = −F(s)·e (designed once on the nominal plant, as in the paper), or
// the two-degree-of-freedom one of sim/closed_loop.h, which adds
// L(s)·[K̄·rel + D̄(v̂) − f_r] with v̂ from the installed damper's law (the
// lead L(s) in its tracking form, which a clipped command does not wind
// up). The actuator follows F_cmd through a first-order lag and a force
// limit. Plant eq. (3) in the ξ form (exact for a piecewise-linear road),
// RK4 at a fine step.
#pragma once

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "lti/state_space.h"
#include "model/quarter_car.h"
#include "road/road.h"
#include "sim/closed_loop.h"
#include "sim/ride_simulation.h"

namespace dampsel::verify {

struct ActuatorLimits {
  double force_limit_N = 2000.0;
  double power_limit_W = 2000.0;
  double bandwidth_hz = 50.0;  // first-order lag; 0: ideal
  void Validate() const;
  double time_constant_s() const;  // 1/(2π·bandwidth), 0 when ideal
};

/// The impedance controller of an emulation: its structure and the paper's
/// feedback F(s) (F_c = −F·e) it is built on.
struct EmulationController {
  sim::ControllerKind kind = sim::ControllerKind::kTwoDof;
  lti::StateSpace feedback;
  sim::FeedforwardSettings feedforward;  // kTwoDof: what it assumes (defaults: the car's Bs, Ks, the actuator's τ)
  /// kTwoDof: the lead ratios N tried, largest first (feedforward.lead_ratio
  /// is set to each). The first whose command the force limit clips in at
  /// most kMaxClippedFraction of the samples is kept, else the last: a
  /// larger N follows the reference's force more closely (the error falls
  /// about as 1/N), but raises the command's high-frequency part N-fold.
  std::vector<double> lead_ratios = {16, 12, 8, 6, 4, 3, 2, 1};
  /// A ratio is kept only when its errors (body acceleration and working
  /// space) are also at most this; when none is, the one of least error.
  /// Infinite by default; sizing a rig without limits sets it to the target.
  double max_error_pct = INFINITY;
  static constexpr double kMaxClippedFraction = 1e-3;
  /// The search's rule: a ratio whose command is clipped in this share of the samples may be kept.
  static bool ClippingAllowed(double saturated_fraction) { return saturated_fraction <= kMaxClippedFraction; }
};

/// RK4 substeps per road step at most (EmulationOptions::substep_s gives
/// 10 at 1 ms); a loop that needs more is refused, naming its fastest block.
inline constexpr int kMaxEmulationSubsteps = 1000;

struct EmulationOptions {
  /// RK4 step inside each road sample, or finer where a block of the loop
  /// is faster than it (h·λ ≤ 2 on the fastest, as sim::RideSubsteps).
  double substep_s = 1e-4;
  ActuatorLimits actuator;
  /// White noise on the two measured signals, rel and f_r, each with a
  /// standard deviation of this fraction of the signal's r.m.s. (held over
  /// a road sample). The r.m.s. are those of a noise-free run, done first.
  double sensor_noise_fraction = 0.0;
  uint64_t noise_seed = 1;
  /// K̄ of the reference (NaN: the installed spring Ks, the paper's choice).
  double reference_stiffness_Npm = NAN;
  void Validate() const;
  double reference_stiffness(const model::QuarterCar& car) const;  // K̄, resolved
};

/// D̄⁻¹ of a curve at the wheel, from a monotone table; flat stretches of a
/// digitized curve are given a floor slope of 1 N·s/m so that it inverts.
class InverseDamper {
 public:
  InverseDamper(const sim::DamperForce& damper, double motion_ratio, double speed_limit_mps = 3.0, int points = 6001);
  /// ẋ with D̄(ẋ) = force: exact on the table's segments, linear beyond
  /// its ends. `hint` is the segment this table's previous call found (0 at
  /// the start). Consecutive calls of a simulation land in it or next to it,
  /// so it is stepped to without a branch and with loads that need not wait
  /// for the force; only a farther jump takes the bucket lookup (Find). The
  /// loop's critical path runs through this call (benchmarks/README.md).
  /// Always inlined: the emulation loop calls it four times a substep.
  [[gnu::always_inline]] double Velocity(double force_N, std::size_t& hint) const {
    const Segment& h = segment_[hint];
    // Strict on both sides, so that ±inf never steps past the ends (whose
    // bounds are ±inf); a force exactly at the upper bound takes Find.
    hint += static_cast<std::size_t>(force_N > h.hi) - static_cast<std::size_t>(force_N < h.lo);
    const Segment& s = segment_[hint];
    if (s.lo <= force_N && force_N < s.hi) return s.At(force_N);
    hint = Find(force_N);
    return segment_[hint].At(force_N);
  }
  double Velocity(double force_N) const { return segment_[Find(force_N)].At(force_N); }
  /// The largest dẋ/dF [m/(N·s)] of the table: on its flattest segment.
  double max_velocity_per_force() const { return max_velocity_per_force_; }

 private:
  struct Segment {
    double f, v, slope;  // from (f, v) on, dv/df
    double lo, hi;       // the forces it is used for: [f, next f), the first from −∞, the last to +∞
    double At(double force_N) const { return v + (force_N - f) * slope; }
  };
  std::size_t Find(double force_N) const;  // the segment of force_N (the first for NaN)
  std::vector<Segment> segment_;           // in increasing force
  std::vector<std::int32_t> bucket_;       // segment index at each force bucket's lower edge
  double f0_ = 0.0;                        // the table's first force
  double bucket_scale_ = 0.0;              // buckets per newton
  double last_bucket_ = 0.0;               // bucket_.size() − 1
  double max_velocity_per_force_ = 0.0;
};

struct EmulationTrace {
  std::vector<double> rel_m, body_accel_mps2, actuator_force_N, actuator_power_W;
};

/// One run of the lead-ratio search (EmulationController::lead_ratios): what
/// the ratio gives, so that a user can weigh a larger one against its clipping.
struct LeadTrial {
  double lead_ratio = 1.0;
  double command_saturated_fraction = 0.0;  // the share of samples the force limit clipped the command in
  double accel_error_pct = 0, accel_error_wk_pct = 0, rel_error_pct = 0;  // as in EmulationResult
  double peak_force_N = 0, peak_power_W = 0;                              // the actuator's
  /// An error above this means the loop diverged: the emulated response is
  /// ten times the reference's r.m.s. or more, no emulation at all.
  static constexpr double kDivergedErrorPct = 1000.0;
  /// False when the run diverged (an error at or above kDivergedErrorPct, or
  /// an error, force or power not finite): a ratio whose run diverges is not
  /// kept, whatever its clipping. Without a force limit a stiff reference can
  /// drive the loop unstable at a large N.
  bool stable() const {
    return accel_error_pct < kDivergedErrorPct && accel_error_wk_pct < kDivergedErrorPct &&
           rel_error_pct < kDivergedErrorPct && std::isfinite(peak_force_N) && std::isfinite(peak_power_W);
  }
};

struct EmulationResult {
  sim::ControllerKind controller = sim::ControllerKind::kTwoDof;
  // reference: the passive car with the candidate installed, with the same
  // linear tyre as the plant (eq. 3) and no bump stops
  EmulationTrace emulated, reference;
  double time_step_s = 0.0;  // of the traces (the road's)
  // 100·rms(difference)/rms(reference): body acceleration unweighted and
  // ISO 2631-1 Wk-weighted (what the ranking's comfort uses), deflection
  double accel_error_pct = 0, accel_error_wk_pct = 0, rel_error_pct = 0;
  double peak_force_N = 0, rms_force_N = 0, peak_power_W = 0;
  // The command before the force limit (the lead of the two-dof controller
  // raises its high-frequency part N-fold), and the share of the samples in
  // which the limit clipped it. The actuator's own force and power decide
  // whether the candidate is emulatable.
  double peak_command_N = 0, command_saturated_fraction = 0;
  double lead_ratio = 1.0;  // kTwoDof: the N kept (EmulationController::lead_ratios)
  /// kTwoDof with an actuator lag: every ratio tried, largest first; the
  /// last is the one kept (empty when there was no ratio to choose).
  std::vector<LeadTrial> lead_trials;
  bool emulatable = true;
  bool diverged = false;  // the loop went unstable (LeadTrial::stable), with every lead ratio tried
  std::string limit_broken;
};

/// The test vehicle `vehicle.car` (its Bs and Ks installed) emulating
/// `candidate` with `controller`.
EmulationResult Emulate(const sim::RideVehicle& vehicle, const sim::DamperForce& candidate,
                        const EmulationController& controller, const road::RoadSignal& road,
                        const EmulationOptions& options = {});

}  // namespace dampsel::verify
