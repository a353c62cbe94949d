// The emulation loop of the paper's section 5: the car keeps its installed
// passive suspension (Bs, Ks) and the actuator, driven by the impedance
// controller F(s), makes it behave like the reference I1 = 1/(s·B̄ + K̄).
// It is compared with the equivalent passive car, the one with B̄ and K̄
// installed.
#pragma once

#include <vector>

#include "control/impedance.h"
#include "control/state_space.h"
#include "model/quarter_car.h"

namespace dampsel::sim {

/// Outputs of ImpedanceLoop().
enum LoopOutput : int {
  kLoopRel = 0,       // z_s − z_us [m]
  kLoopAccel = 1,     // z̈_s [m/s²]
  kLoopActuator = 2,  // F_c [N]
  kLoopForce = 3,     // f_r + F_c [N]
  kLoopReferenceRel = 4,  // the reference's deflection I1·(f_r + F_c) [m]
  kLoopOutputCount = 5,
};

/// The closed loop z_r → LoopOutput with states [plant ξ (4), I1 (1),
/// controller]. F_c = −F·e, e = rel − I1·(f_r + F_c); the controller F comes
/// from a design that may be for another reference (the paper designs once).
control::StateSpace ImpedanceLoop(const model::QuarterCar& car, const control::ImpedanceReference& reference,
                                  const control::StateSpace& controller);

/// The passive car with B̄ and K̄ installed: z_r → [rel, z̈_s].
control::StateSpace EquivalentPassiveCar(const model::QuarterCar& car, const control::ImpedanceReference& reference);

struct StepOptions {
  double height_m = 0.01;     // road step at t = 0
  double duration_s = 2.0;
  double time_step_s = 1e-4;
  /// Throws std::invalid_argument naming the field and the rule.
  void Validate() const;
};

/// Sampled responses to the road step; every column has the same length.
struct StepResponse {
  std::vector<double> t_s, zr_m, rel_m, acc_mps2, fc_N, rel_ref_m, acc_ref_mps2;
};

struct StepSummary {
  double peak_fc_N = 0.0;
  double time_of_peak_fc_s = 0.0;
  /// max|rel − rel_ref| / max|rel_ref| over the run (and the same for z̈_s).
  double rel_match_error = 0.0;
  double acc_match_error = 0.0;
};

StepResponse SimulateStep(const model::QuarterCar& car, const control::ImpedanceReference& reference,
                          const control::StateSpace& controller, const StepOptions& options);
StepSummary Summarize(const StepResponse& response);

}  // namespace dampsel::sim
