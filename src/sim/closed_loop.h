// The emulation loop of the paper's section 5: the car keeps its installed
// passive suspension (Bs, Ks) and the actuator, driven by the impedance
// controller F(s), makes it behave like the reference I1 = 1/(s·B̄ + K̄).
// It is compared with the equivalent passive car, the one with B̄ and K̄
// installed.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "control/impedance.h"
#include "lti/state_space.h"
#include "model/quarter_car.h"

namespace dampsel::sim {

/// Outputs of ImpedanceLoop().
enum LoopOutput : int {
  kLoopRel = 0,           // z_s − z_us [m]
  kLoopAccel = 1,         // z̈_s [m/s²]
  kLoopActuator = 2,      // F_c [N]
  kLoopForce = 3,         // f_r + F_c [N]
  kLoopReferenceRel = 4,  // the reference's deflection I1·(f_r + F_c) [m]
  kLoopOutputCount = 5,
};

/// How the impedance controller is built around the paper's feedback F(s).
///
/// kPaper: F_cmd = −F(s)·e, e = rel − I1·(f_r + F_a), as in section 4.2.
///
/// kTwoDof: the same feedback plus a feedforward of the force the reference
/// needs, so that the feedback only corrects what the feedforward misses:
///   F_cmd = L(s)·F_ff − F(s)·e,   F_ff = K̄·rel + D̄(v̂) − f_r,
///   v̂ = (f_r − Ks·rel)/Bs   (the installed damper's law, inverted),
///   L(s) = (τs + 1)/(τs/N + 1)  (lead over the actuator lag 1/(τs + 1)).
/// v̂ comes from the two signals the paper measures: it has no lag and
/// differentiates no noisy deflection; an error in the assumed Bs is a gain
/// error on v̂, which the feedback corrects (verify/emulation.h analyses it).
/// With exact Bs, Ks, τ the actuator delivers F_ff through 1/(τs/N + 1).
enum class ControllerKind { kPaper, kTwoDof };
const char* ToString(ControllerKind kind);
/// "paper" | "two-dof"; throws std::invalid_argument naming the value.
ControllerKind ParseControllerKind(const std::string& text);

struct FeedforwardSettings {
  double installed_damping_Nspm = NAN;    // Bs as the controller assumes it (NaN: the car's)
  double installed_stiffness_Npm = NAN;   // Ks likewise
  double actuator_time_constant_s = NAN;  // τ the lead compensates (NaN: the actuator's; 0: no lead)
  double lead_ratio = 4.0;                // N: the actuator's bandwidth is raised N-fold
  void Validate() const;
  /// What the controller assumes: the given values, or the car's and the actuator's.
  double damping_Nspm(const model::QuarterCar& car) const;
  double stiffness_Npm(const model::QuarterCar& car) const;
  double lead_time_constant_s(double actuator_time_constant_s) const;
};

struct LoopOptions {
  ControllerKind kind = ControllerKind::kPaper;
  FeedforwardSettings feedforward;        // kTwoDof only
  double actuator_time_constant_s = 0.0;  // the actuator's lag τ (0: ideal, as in the paper's loop)
  void Validate() const;
};

/// Index of the actuator command among the outputs of ImpedanceOpenLoop().
inline constexpr int kLoopCommand = kLoopOutputCount;
/// Input indices of ImpedanceOpenLoop().
enum LoopInput : int { kLoopRoadInput = 0, kLoopCommandInput = 1 };

/// The loop opened at the actuator's command: inputs [z_r, F_cmd], outputs
/// LoopOutput and then the command the controller computes (kLoopCommand).
/// States [plant ξ (4), I1 (1), controller, lead (kTwoDof with τ > 0),
/// actuator (τ > 0)]. Linear: the reference is I1 = 1/(s·B̄ + K̄).
lti::StateSpace ImpedanceOpenLoop(const model::QuarterCar& car, const control::ImpedanceReference& reference,
                                  const lti::StateSpace& controller, const LoopOptions& options = {});

/// The closed loop z_r → LoopOutput (ImpedanceOpenLoop with F_cmd = the
/// command). With the default options it is the paper's loop: F_c = −F·e,
/// e = rel − I1·(f_r + F_c), the controller F from a design that may be for
/// another reference (the paper designs once).
lti::StateSpace ImpedanceLoop(const model::QuarterCar& car, const control::ImpedanceReference& reference,
                              const lti::StateSpace& controller, const LoopOptions& options = {});

/// Classical margins of the loop broken at the actuator's command, with the
/// loop gain L = −(command/F_cmd) so that S = 1/(1 + L).
struct LoopMargins {
  bool stable = false;               // closed-loop poles all in the open left half-plane
  double gain_margin_dB = INFINITY;  // smallest over the phase crossovers (inf: none)
  double gain_margin_frequency_hz = NAN;
  double phase_margin_deg = INFINITY;  // smallest over the gain crossovers (inf: |L| < 1 everywhere)
  double phase_margin_frequency_hz = NAN;
  double sensitivity_peak = 0.0;  // max |S(jω)|
  double sensitivity_peak_frequency_hz = NAN;
};
/// On a logarithmic grid from 0.01 Hz to 10 kHz (2000 points per decade,
/// crossovers refined by bisection in log frequency).
LoopMargins AnalyzeLoop(const model::QuarterCar& car, const control::ImpedanceReference& reference,
                        const lti::StateSpace& controller, const LoopOptions& options);

/// The passive car with B̄ and K̄ installed: z_r → [rel, z̈_s].
lti::StateSpace EquivalentPassiveCar(const model::QuarterCar& car, const control::ImpedanceReference& reference);

struct StepOptions {
  double height_m = 0.01;  // road step at t = 0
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
                          const lti::StateSpace& controller, const StepOptions& options,
                          const LoopOptions& loop_options = {});
StepSummary Summarize(const StepResponse& response);

}  // namespace dampsel::sim
