// Impedance control of the active quarter car, section 4.2 of the paper.
//
// The controller F(s) drives the actuator so that the suspension impedance
// rel/(f_r + F_c) matches the reference I1 of eq. (23). With the matching
// error e = rel − I1·(f_r + F_c):
//   e = PP·F_c − RR·z_r,  PP = P1 − P2·I1 − I1 (eq. 24),  RR = R2·I1 − R1 (eq. 25),
// and the loop is closed as F_c = −F(s)·e, so S = 1/(1 + PP·F).
#pragma once

#include <string>

#include "control/h2_synthesis.h"
#include "lti/state_space.h"
#include "model/quarter_car.h"

namespace dampsel::control {

/// The reference impedance I1 = 1/(s·B̄ + K̄) of eq. (23).
struct ImpedanceReference {
  double damping_Nspm = 370.0;     // B̄ = Bs + Bc
  double stiffness_Npm = 14671.0;  // K̄ = Ks + Kc
  /// Throws std::invalid_argument: both must be finite and > 0.
  void Validate() const;
  /// B̄ = damping_scale·Bs, K̄ = stiffness_scale·Ks.
  static ImpedanceReference Scaled(const model::QuarterCar& car, double damping_scale, double stiffness_scale);
};

/// I1 as a one-state system: input the suspension force, output rel.
lti::StateSpace ReferenceImpedance(const ImpedanceReference& ref);

/// PP of eq. (24), minimal. On the nominal reference (B̄ = Bs, K̄ = Ks) it is
/// exactly −1/(Bs·s + Ks); otherwise it keeps the car's modes.
lti::StateSpace DesignPlant(const model::QuarterCar& car, const ImpedanceReference& ref);

/// RR of eq. (25), minimal (zero order on the nominal reference: f_d = 0).
lti::StateSpace DisturbancePath(const model::QuarterCar& car, const ImpedanceReference& ref);

/// The paper's weights: W1 = 10³/(0.01s + 1) (eq. 27), W3 = 0.01s + 1 (eq. 28).
MixedSensitivityWeights PaperWeights();

/// The impedance controller F(s) (F_c = −F·e) and its design data.
struct ImpedanceDesign {
  ImpedanceReference reference;  // the reference PP was built for
  lti::StateSpace design_plant;  // PP, minimal
  H2Summary synthesis;           // controller = F(s)
};

/// Designs F(s) on PP for `ref` (the paper designs once, on the nominal
/// reference, and changes I1 only at run time).
ImpedanceDesign DesignImpedanceController(const model::QuarterCar& car, const ImpedanceReference& ref,
                                          const MixedSensitivityWeights& weights = PaperWeights(),
                                          const H2Options& options = {});

/// Why `design` gave no usable F(s), in the terms of what it was given: "H2
/// design failed for the reference B̄ = … N·s/m, K̄ = … N/m on the car with
/// Bs = …, Ks = …, with W1 = …, W2 = …, W3 = … (termination): the synthesis'
/// message". A reference or car far from the usual is the common cause.
std::string DesignFailure(const model::QuarterCar& car, const ImpedanceDesign& design,
                          const MixedSensitivityWeights& weights = PaperWeights());

/// S(jω) = 1/(1 + PP(jω)·F(jω)).
std::complex<double> Sensitivity(const ImpedanceDesign& design, double omega_rad_s);

}  // namespace dampsel::control
