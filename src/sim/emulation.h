// Verification of a candidate damper by emulation (the paper's idea): the
// test vehicle keeps its installed passive suspension (Bs, Ks), and an
// actuator driven by the H2 impedance controller F(s) (designed once on the
// nominal plant, as in the paper) makes it follow a reference that
// generalizes I1 = 1/(s·B̄ + K̄) to a nonlinear curve:
//
//   K̄·x_ref + D̄(ẋ_ref) = f_r + F_a   ⇒   ẋ_ref = D̄⁻¹(f_r + F_a − K̄·x_ref),
//
// with D̄(v) = MR·F_d(MR·v) the candidate at the wheel (for a linear damper
// this is I1 exactly). e = rel − x_ref, F_cmd = −F(s)·e, and the actuator
// follows F_cmd through a first-order lag and a force limit. Plant eq. (3)
// in the ξ form (exact for a piecewise-linear road), RK4 at a fine step.
#pragma once

#include <vector>

#include "control/state_space.h"
#include "road/road.h"
#include "sim/ride_simulation.h"

namespace dampsel::sim {

struct ActuatorLimits {
  double force_limit_N = 2000.0;
  double power_limit_W = 2000.0;
  double bandwidth_hz = 50.0;  // first-order lag; <= 0: ideal
  void Validate() const;
};

struct EmulationOptions {
  double substep_s = 1e-4;  // RK4 step inside each road sample
  ActuatorLimits actuator;
  void Validate() const;
};

/// D̄⁻¹ of a curve at the wheel, from a monotone table; flat stretches of a
/// digitized curve are given a floor slope of 1 N·s/m so that it inverts.
class InverseDamper {
 public:
  InverseDamper(const DamperForce& damper, double motion_ratio, double speed_limit_mps = 3.0, int points = 6001);
  double Velocity(double force_N) const;  // ẋ with D̄(ẋ) = force

 private:
  std::vector<double> v_, f_;
};

struct EmulationTrace {
  std::vector<double> rel_m, body_accel_mps2, actuator_force_N, actuator_power_W;
};

struct EmulationResult {
  // reference: the passive car with the candidate installed, with the same
  // linear tyre as the plant (eq. 3) and no bump stops
  EmulationTrace emulated, reference;
  double accel_error_pct = 0, rel_error_pct = 0;  // 100·rms(difference)/rms(reference)
  double peak_force_N = 0, rms_force_N = 0, peak_power_W = 0;
  bool emulatable = true;
  std::string limit_broken;
};

/// The test vehicle `vehicle.car` (its Bs and Ks installed) emulating
/// `candidate` with the impedance controller `controller` (F_c = −F·e).
EmulationResult Emulate(const RideVehicle& vehicle, const DamperForce& candidate, const control::StateSpace& controller,
                        const road::RoadSignal& road, const EmulationOptions& options = {});

}  // namespace dampsel::sim
