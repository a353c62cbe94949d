#include "sim/closed_loop.h"

#include <algorithm>
#include <cmath>

#include "common/text.h"
#include <stdexcept>
#include <string>

#include "sim/discretize.h"

namespace dampsel::sim {
namespace {

using Eigen::MatrixXd;

double MaxAbs(const std::vector<double>& v) {
  double m = 0.0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}

double MaxAbsDifference(const std::vector<double>& a, const std::vector<double>& b) {
  double m = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) m = std::max(m, std::abs(a[i] - b[i]));
  return m;
}

}  // namespace

control::StateSpace ImpedanceLoop(const model::QuarterCar& car, const control::ImpedanceReference& reference,
                                  const control::StateSpace& controller) {
  reference.Validate();
  controller.CheckShape();
  if (controller.inputs() != 1 || controller.outputs() != 1) {
    throw std::invalid_argument("ImpedanceLoop: the controller must be SISO");
  }
  const control::StateSpace h = model::PlantModel(car);
  const int nk = controller.states(), n = 4 + 1 + nk;
  const int ip = 0, ir = 4, ik = 5;  // first state of plant, reference, controller
  const MatrixXd b_road = h.b.col(model::kRoad), b_act = h.b.col(model::kActuator);

  // e = rel − x_ref as a row over the loop state (no road feedthrough).
  MatrixXd e_row = MatrixXd::Zero(1, n);
  e_row.block(0, ip, 1, 4) = h.c.row(model::kRel);
  e_row(0, ir) = -1.0;
  // F_c = Ck·xk + Dk·(−e)
  MatrixXd fc_row = -controller.d(0, 0) * e_row;
  fc_row.block(0, ik, 1, nk) += controller.c;
  // f_r = C_fr·ξ + D_fr,road·z_r + D_fr,act·F_c
  MatrixXd fr_row = MatrixXd::Zero(1, n);
  fr_row.block(0, ip, 1, 4) = h.c.row(model::kPassiveForce);
  fr_row += h.d(model::kPassiveForce, model::kActuator) * fc_row;
  const double fr_road = h.d(model::kPassiveForce, model::kRoad);

  control::StateSpace cl;
  cl.a = MatrixXd::Zero(n, n);
  cl.b = MatrixXd::Zero(n, 1);
  // Plant: ξ̇ = A·ξ + B_road·z_r + B_act·F_c
  cl.a.block(ip, ip, 4, 4) = h.a;
  cl.a.middleRows(ip, 4) += b_act * fc_row;
  cl.b.middleRows(ip, 4) = b_road;
  // Reference I1: ẋ_ref = (f_r + F_c − K̄·x_ref)/B̄   (eq. 23)
  const double inv_b = 1.0 / reference.damping_Nspm;
  cl.a.row(ir) = inv_b * (fr_row + fc_row);
  cl.a(ir, ir) -= reference.stiffness_Npm * inv_b;
  cl.b(ir, 0) = inv_b * fr_road;
  // Controller: ẋk = Ak·xk + Bk·(−e)
  cl.a.block(ik, ik, nk, nk) = controller.a;
  cl.a.middleRows(ik, nk) -= controller.b * e_row;

  cl.c = MatrixXd::Zero(kLoopOutputCount, n);
  cl.d = MatrixXd::Zero(kLoopOutputCount, 1);
  cl.c.row(kLoopRel).segment(ip, 4) = h.c.row(model::kRel);
  cl.c.row(kLoopAccel).segment(ip, 4) = h.c.row(model::kSprungAccel);
  cl.c.row(kLoopAccel) += h.d(model::kSprungAccel, model::kActuator) * fc_row;
  cl.d(kLoopAccel, 0) = h.d(model::kSprungAccel, model::kRoad);
  cl.c.row(kLoopActuator) = fc_row;
  cl.c.row(kLoopForce) = fr_row + fc_row;
  cl.d(kLoopForce, 0) = fr_road;
  cl.c(kLoopReferenceRel, ir) = 1.0;
  return cl;
}

control::StateSpace EquivalentPassiveCar(const model::QuarterCar& car, const control::ImpedanceReference& reference) {
  reference.Validate();
  model::QuarterCar passive = car;
  passive.suspension_damping_Nspm = reference.damping_Nspm;
  passive.suspension_stiffness_Npm = reference.stiffness_Npm;
  return control::Subsystem(model::PlantModel(passive), {model::kRel, model::kSprungAccel}, {model::kRoad});
}

void StepOptions::Validate() const {
  if (!std::isfinite(height_m)) throw std::invalid_argument("step height must be finite, got " + ToText(height_m));
  if (!std::isfinite(duration_s) || duration_s <= 0.0) {
    throw std::invalid_argument("duration must be finite and > 0, got " + ToText(duration_s) + " s");
  }
  if (!std::isfinite(time_step_s) || time_step_s <= 0.0) {
    throw std::invalid_argument("time step dt must be finite and > 0, got " + ToText(time_step_s) + " s");
  }
  if (time_step_s > duration_s) {
    throw std::invalid_argument("time step dt (" + ToText(time_step_s) + " s) must not exceed the duration (" +
                                ToText(duration_s) + " s)");
  }
  if (duration_s / time_step_s > 5e7) {
    throw std::invalid_argument("duration/dt gives more than 5e7 samples; use a larger dt");
  }
}

StepResponse SimulateStep(const model::QuarterCar& car, const control::ImpedanceReference& reference,
                          const control::StateSpace& controller, const StepOptions& options) {
  options.Validate();
  const auto samples = static_cast<std::size_t>(std::floor(options.duration_s / options.time_step_s + 1e-9)) + 1;
  StepResponse r;
  r.zr_m.assign(samples, options.height_m);
  r.t_s.resize(samples);
  for (std::size_t k = 0; k < samples; ++k) r.t_s[k] = static_cast<double>(k) * options.time_step_s;

  const MatrixXd loop =
      SimulateSingleInput(DiscretizeFirstOrderHold(ImpedanceLoop(car, reference, controller), options.time_step_s), r.zr_m);
  const MatrixXd passive =
      SimulateSingleInput(DiscretizeFirstOrderHold(EquivalentPassiveCar(car, reference), options.time_step_s), r.zr_m);
  auto column = [samples](const MatrixXd& m, int c) {
    std::vector<double> v(samples);
    for (std::size_t k = 0; k < samples; ++k) v[k] = m(c, static_cast<Eigen::Index>(k));
    return v;
  };
  r.rel_m = column(loop, kLoopRel);
  r.acc_mps2 = column(loop, kLoopAccel);
  r.fc_N = column(loop, kLoopActuator);
  r.rel_ref_m = column(passive, 0);
  r.acc_ref_mps2 = column(passive, 1);
  return r;
}

StepSummary Summarize(const StepResponse& r) {
  StepSummary s;
  for (std::size_t k = 0; k < r.fc_N.size(); ++k) {
    if (std::abs(r.fc_N[k]) > s.peak_fc_N) {
      s.peak_fc_N = std::abs(r.fc_N[k]);
      s.time_of_peak_fc_s = r.t_s[k];
    }
  }
  const double rel_scale = MaxAbs(r.rel_ref_m), acc_scale = MaxAbs(r.acc_ref_mps2);
  s.rel_match_error = rel_scale > 0.0 ? MaxAbsDifference(r.rel_m, r.rel_ref_m) / rel_scale : 0.0;
  s.acc_match_error = acc_scale > 0.0 ? MaxAbsDifference(r.acc_mps2, r.acc_ref_mps2) / acc_scale : 0.0;
  return s;
}

}  // namespace dampsel::sim
