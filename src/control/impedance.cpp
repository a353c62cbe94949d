#include "control/impedance.h"

#include <cmath>
#include <stdexcept>

#include "common/text.h"

namespace dampsel::control {

void ImpedanceReference::Validate() const {
  if (!std::isfinite(damping_Nspm) || damping_Nspm <= 0.0) {
    throw std::invalid_argument("reference damping B̄ must be finite and > 0, got " + ToText(damping_Nspm) + " N·s/m");
  }
  if (!std::isfinite(stiffness_Npm) || stiffness_Npm <= 0.0) {
    throw std::invalid_argument("reference stiffness K̄ must be finite and > 0, got " + ToText(stiffness_Npm) + " N/m");
  }
}

ImpedanceReference ImpedanceReference::Scaled(const model::QuarterCar& car, double damping_scale,
                                              double stiffness_scale) {
  if (!std::isfinite(damping_scale) || damping_scale <= 0.0) {
    throw std::invalid_argument("damping scale must be finite and > 0, got " + ToText(damping_scale));
  }
  if (!std::isfinite(stiffness_scale) || stiffness_scale <= 0.0) {
    throw std::invalid_argument("stiffness scale must be finite and > 0, got " + ToText(stiffness_scale));
  }
  return {damping_scale * car.suspension_damping_Nspm, stiffness_scale * car.suspension_stiffness_Npm};
}

lti::StateSpace ReferenceImpedance(const ImpedanceReference& ref) {
  ref.Validate();
  // B̄·ẋ + K̄·x = f  ⇒  ẋ = −(K̄/B̄)·x + f/B̄, rel_ref = x   (eq. 23)
  return {Eigen::MatrixXd::Constant(1, 1, -ref.stiffness_Npm / ref.damping_Nspm),
          Eigen::MatrixXd::Constant(1, 1, 1.0 / ref.damping_Nspm), Eigen::MatrixXd::Constant(1, 1, 1.0),
          Eigen::MatrixXd::Zero(1, 1)};
}

lti::StateSpace DesignPlant(const model::QuarterCar& car, const ImpedanceReference& ref) {
  const lti::StateSpace h = model::PlantModel(car);
  const lti::StateSpace p1 = lti::Subsystem(h, {model::kRel}, {model::kActuator});
  const lti::StateSpace p2 = lti::Subsystem(h, {model::kPassiveForce}, {model::kActuator});
  const lti::StateSpace i1 = ReferenceImpedance(ref);
  // eq. (24): PP = P1 − P2·I1 − I1
  const lti::StateSpace pp =
      lti::Parallel(lti::Parallel(p1, lti::Scaled(lti::Series(p2, i1), -1.0)), lti::Scaled(i1, -1.0));
  return lti::MinimalRealization(pp);
}

lti::StateSpace DisturbancePath(const model::QuarterCar& car, const ImpedanceReference& ref) {
  const lti::StateSpace h = model::PlantModel(car);
  const lti::StateSpace r1 = lti::Subsystem(h, {model::kRel}, {model::kRoad});
  const lti::StateSpace r2 = lti::Subsystem(h, {model::kPassiveForce}, {model::kRoad});
  // eq. (25): RR = R2·I1 − R1
  return lti::MinimalRealization(lti::Parallel(lti::Series(r2, ReferenceImpedance(ref)), lti::Scaled(r1, -1.0)));
}

MixedSensitivityWeights PaperWeights() {
  MixedSensitivityWeights w;
  w.w1 = Rational{{1e3}, {0.01, 1.0}};  // eq. (27)
  w.w3 = Rational{{0.01, 1.0}, {1.0}};  // eq. (28): W3⁻¹ = 1/(0.01s + 1)
  return w;
}

ImpedanceDesign DesignImpedanceController(const model::QuarterCar& car, const ImpedanceReference& ref,
                                          const MixedSensitivityWeights& weights, const H2Options& options) {
  ImpedanceDesign d;
  d.reference = ref;
  d.design_plant = DesignPlant(car, ref);
  // With G = PP and y = w − PP·u = −e in the augmented plant, u = K·y is
  // F_c = −K·e, so the H2 controller K is the paper's F(s).
  d.synthesis = MixedSensitivityH2(d.design_plant, weights, options);
  return d;
}

std::complex<double> Sensitivity(const ImpedanceDesign& design, double omega_rad_s) {
  const std::complex<double> s(0.0, omega_rad_s);
  const std::complex<double> loop =
      lti::Evaluate(design.design_plant, s)(0, 0) * lti::Evaluate(design.synthesis.controller, s)(0, 0);
  return 1.0 / (1.0 + loop);
}

std::string DesignFailure(const model::QuarterCar& car, const ImpedanceDesign& design,
                          const MixedSensitivityWeights& weights) {
  return "H2 design failed for the reference B̄ = " + ToText(design.reference.damping_Nspm) +
         " N·s/m, K̄ = " + ToText(design.reference.stiffness_Npm) +
         " N/m on the car with Bs = " + ToText(car.suspension_damping_Nspm) +
         " N·s/m, Ks = " + ToText(car.suspension_stiffness_Npm) + " N/m, with W1 = " + weights.w1.ToString() +
         ", W2 = " + WeightText(weights.w2) + ", W3 = " + WeightText(weights.w3) + " (" +
         ToString(design.synthesis.termination) + "): " + design.synthesis.message;
}

}  // namespace dampsel::control
