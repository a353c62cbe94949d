#include "sim/closed_loop.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "common/errors.h"
#include "common/text.h"
#include "road/road.h"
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

const char* ToString(ControllerKind kind) { return kind == ControllerKind::kPaper ? "paper" : "two-dof"; }

ControllerKind ParseControllerKind(const std::string& text) {
  if (text == "paper") return ControllerKind::kPaper;
  if (text == "two-dof") return ControllerKind::kTwoDof;
  throw std::invalid_argument("controller '" + text + "': must be paper or two-dof");
}

void FeedforwardSettings::Validate() const {
  auto positive_or_nan = [](double v, const char* name) {
    if (!std::isnan(v) && !(std::isfinite(v) && v > 0.0)) {
      throw std::invalid_argument(std::string("feedforward: ") + name + " must be > 0, got " + ToText(v));
    }
  };
  positive_or_nan(installed_damping_Nspm, "installed_damping_Nspm");
  positive_or_nan(installed_stiffness_Npm, "installed_stiffness_Npm");
  if (!std::isnan(actuator_time_constant_s) &&
      !(std::isfinite(actuator_time_constant_s) && actuator_time_constant_s >= 0.0)) {
    throw std::invalid_argument("feedforward: actuator_time_constant_s must be >= 0, got " +
                                ToText(actuator_time_constant_s));
  }
  if (!(std::isfinite(lead_ratio) && lead_ratio >= 1.0)) {
    throw std::invalid_argument("feedforward: lead_ratio must be >= 1, got " + ToText(lead_ratio));
  }
}

double FeedforwardSettings::damping_Nspm(const model::QuarterCar& car) const {
  return std::isnan(installed_damping_Nspm) ? car.suspension_damping_Nspm : installed_damping_Nspm;
}

double FeedforwardSettings::stiffness_Npm(const model::QuarterCar& car) const {
  return std::isnan(installed_stiffness_Npm) ? car.suspension_stiffness_Npm : installed_stiffness_Npm;
}

double FeedforwardSettings::lead_time_constant_s(double actuator_tau_s) const {
  return std::isnan(actuator_time_constant_s) ? actuator_tau_s : actuator_time_constant_s;
}

void LoopOptions::Validate() const {
  feedforward.Validate();
  if (!(std::isfinite(actuator_time_constant_s) && actuator_time_constant_s >= 0.0)) {
    throw std::invalid_argument("loop: actuator_time_constant_s must be >= 0, got " + ToText(actuator_time_constant_s));
  }
}

namespace {

// A linear signal of the open loop: row·x + zr·z_r + u·F_cmd.
struct Signal {
  Eigen::RowVectorXd x;
  double zr = 0.0, u = 0.0;
  Signal operator+(const Signal& o) const { return {x + o.x, zr + o.zr, u + o.u}; }
  Signal operator-(const Signal& o) const { return {x - o.x, zr - o.zr, u - o.u}; }
  Signal operator*(double k) const { return {k * x, k * zr, k * u}; }
};

}  // namespace

lti::StateSpace ImpedanceOpenLoop(const model::QuarterCar& car, const control::ImpedanceReference& reference,
                                  const lti::StateSpace& controller, const LoopOptions& options) {
  reference.Validate();
  options.Validate();
  controller.CheckShape();
  if (controller.inputs() != 1 || controller.outputs() != 1) {
    throw InternalError("ImpedanceLoop: the controller must be SISO");
  }
  const FeedforwardSettings& ff = options.feedforward;
  const bool two_dof = options.kind == ControllerKind::kTwoDof;
  const double tau = options.actuator_time_constant_s;
  const double tau_lead = ff.lead_time_constant_s(tau);
  const bool lead = two_dof && tau_lead > 0.0 && ff.lead_ratio > 1.0, actuator = tau > 0.0;
  const lti::StateSpace h = model::PlantModel(car);
  const int nk = controller.states();
  const int ip = 0, ir = 4, ik = 5, iw = ik + nk, ia = iw + (lead ? 1 : 0), n = ia + (actuator ? 1 : 0);
  auto state = [n](int i) {
    Signal s{Eigen::RowVectorXd::Zero(n)};
    s.x(i) = 1.0;
    return s;
  };
  auto plant = [&](int output) {
    Signal s{Eigen::RowVectorXd::Zero(n), h.d(output, model::kRoad)};
    s.x.segment(ip, 4) = h.c.row(output);
    return s;
  };
  const Signal zero{Eigen::RowVectorXd::Zero(n)};
  const Signal fa = actuator ? state(ia) : Signal{Eigen::RowVectorXd::Zero(n), 0.0, 1.0};
  const Signal rel = plant(model::kRel);
  const Signal fr = plant(model::kPassiveForce) + fa * h.d(model::kPassiveForce, model::kActuator);
  const Signal e = rel - state(ir);
  Signal fb = e * (-controller.d(0, 0));  // −F(s)·e: F_c = Ck·xk + Dk·(−e)
  fb.x.segment(ik, nk) += controller.c;
  Signal command = fb, feedforward = zero;
  if (two_dof) {
    // F_ff = K̄·rel + B̄·v̂ − f_r, v̂ = (f_r − Ks·rel)/Bs.
    const double bs = ff.damping_Nspm(car), ks = ff.stiffness_Npm(car);
    if (!(bs > 0.0)) throw std::invalid_argument("two-dof controller: the installed damping must be > 0 to estimate v̂");
    const Signal v_hat = (fr - rel * ks) * (1.0 / bs);
    feedforward = rel * reference.stiffness_Npm + v_hat * reference.damping_Nspm - fr;
    if (lead) {
      // (τs + 1)/(τs/N + 1) = N − N(N − 1)/τ · 1/(s + N/τ): w' = −(N/τ)·w + F_ff.
      const double big_n = ff.lead_ratio;
      command = command + feedforward * big_n - state(iw) * (big_n * (big_n - 1.0) / tau_lead);
    } else {
      command = command + feedforward;
    }
  }

  lti::StateSpace ol;
  ol.a = Eigen::MatrixXd::Zero(n, n);
  ol.b = Eigen::MatrixXd::Zero(n, 2);
  auto set_row = [&ol](int row, const Signal& s) {
    ol.a.row(row) = s.x;
    ol.b(row, kLoopRoadInput) = s.zr;
    ol.b(row, kLoopCommandInput) = s.u;
  };
  // Plant: ξ̇ = A·ξ + B_road·z_r + B_act·F_a (eq. 3 in the ξ form)
  for (int i = 0; i < 4; ++i) {
    Signal s = fa * h.b(i, model::kActuator);
    s.x.segment(ip, 4) += h.a.row(i);
    s.zr += h.b(i, model::kRoad);
    set_row(ip + i, s);
  }
  // Reference I1: ẋ_ref = (f_r + F_a − K̄·x_ref)/B̄   (eq. 23)
  set_row(ir, (fr + fa - state(ir) * reference.stiffness_Npm) * (1.0 / reference.damping_Nspm));
  // Controller: ẋk = Ak·xk + Bk·(−e)
  for (int i = 0; i < nk; ++i) {
    Signal s = e * (-controller.b(i, 0));
    s.x.segment(ik, nk) += controller.a.row(i);
    set_row(ik + i, s);
  }
  if (lead) set_row(iw, feedforward - state(iw) * (ff.lead_ratio / tau_lead));
  // Actuator: ḟa = (F_cmd − F_a)/τ
  if (actuator) set_row(ia, (Signal{Eigen::RowVectorXd::Zero(n), 0.0, 1.0} - fa) * (1.0 / tau));

  ol.c = Eigen::MatrixXd::Zero(kLoopOutputCount + 1, n);
  ol.d = Eigen::MatrixXd::Zero(kLoopOutputCount + 1, 2);
  auto set_output = [&ol](int row, const Signal& s) {
    ol.c.row(row) = s.x;
    ol.d(row, kLoopRoadInput) = s.zr;
    ol.d(row, kLoopCommandInput) = s.u;
  };
  set_output(kLoopRel, rel);
  set_output(kLoopAccel, plant(model::kSprungAccel) + fa * h.d(model::kSprungAccel, model::kActuator));
  set_output(kLoopActuator, fa);
  set_output(kLoopForce, fr + fa);
  set_output(kLoopReferenceRel, state(ir));
  set_output(kLoopCommand, command);
  return ol;
}

lti::StateSpace ImpedanceLoop(const model::QuarterCar& car, const control::ImpedanceReference& reference,
                              const lti::StateSpace& controller, const LoopOptions& options) {
  const lti::StateSpace ol = ImpedanceOpenLoop(car, reference, controller, options);
  const lti::StateSpace closed = lti::LowerLft(ol, lti::StaticGain(1.0), 1, 1);
  std::vector<int> outputs(kLoopOutputCount);
  for (int i = 0; i < kLoopOutputCount; ++i) outputs[static_cast<std::size_t>(i)] = i;
  return lti::Subsystem(closed, outputs, {kLoopRoadInput});
}

LoopMargins AnalyzeLoop(const model::QuarterCar& car, const control::ImpedanceReference& reference,
                        const lti::StateSpace& controller, const LoopOptions& options) {
  LoopMargins m;
  m.stable = lti::IsStable(ImpedanceLoop(car, reference, controller, options));
  const lti::StateSpace path =
      lti::Subsystem(ImpedanceOpenLoop(car, reference, controller, options), {kLoopCommand}, {kLoopCommandInput});
  auto loop_gain = [&path](double log_f) {
    return -lti::Evaluate(path, {0.0, 2.0 * std::numbers::pi * std::pow(10.0, log_f)})(0, 0);
  };
  // Bisection in log frequency for the root of g between a and b.
  auto refine = [](auto g, double a, double b) {
    double ga = g(a);
    for (int i = 0; i < 50; ++i) {
      const double mid = 0.5 * (a + b), gm = g(mid);
      if ((gm < 0.0) == (ga < 0.0))
        a = mid, ga = gm;
      else
        b = mid;
    }
    return 0.5 * (a + b);
  };
  auto magnitude = [&](double lf) { return std::abs(loop_gain(lf)) - 1.0; };
  auto imaginary = [&](double lf) { return loop_gain(lf).imag(); };
  const int per_decade = 2000;
  const double lo = -2.0, hi = 4.0;
  std::complex<double> prev = loop_gain(lo);
  for (int i = 0; i <= per_decade * static_cast<int>(hi - lo); ++i) {
    const double lf = lo + static_cast<double>(i) / per_decade;
    const std::complex<double> l = loop_gain(lf);
    const double s = 1.0 / std::abs(1.0 + l);
    if (s > m.sensitivity_peak) m.sensitivity_peak = s, m.sensitivity_peak_frequency_hz = std::pow(10.0, lf);
    if (i > 0) {
      const double lf0 = lf - 1.0 / per_decade;
      if ((std::abs(prev) - 1.0) * (std::abs(l) - 1.0) < 0.0) {
        const double x = refine(magnitude, lf0, lf);
        const double pm = 180.0 + std::arg(loop_gain(x)) * 180.0 / std::numbers::pi;
        if (std::abs(pm) < std::abs(m.phase_margin_deg))
          m.phase_margin_deg = pm, m.phase_margin_frequency_hz = std::pow(10.0, x);
      }
      if (prev.imag() * l.imag() < 0.0 && 0.5 * (prev.real() + l.real()) < 0.0) {
        const double x = refine(imaginary, lf0, lf);
        const double gm = -20.0 * std::log10(std::abs(loop_gain(x)));
        if (gm < m.gain_margin_dB) m.gain_margin_dB = gm, m.gain_margin_frequency_hz = std::pow(10.0, x);
      }
    }
    prev = l;
  }
  return m;
}

lti::StateSpace EquivalentPassiveCar(const model::QuarterCar& car, const control::ImpedanceReference& reference) {
  reference.Validate();
  model::QuarterCar passive = car;
  passive.suspension_damping_Nspm = reference.damping_Nspm;
  passive.suspension_stiffness_Npm = reference.stiffness_Npm;
  return lti::Subsystem(model::PlantModel(passive), {model::kRel, model::kSprungAccel}, {model::kRoad});
}

void StepOptions::Validate() const {
  road::RequireExcitingHeight(height_m, "step height");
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
  road::RequireSampleCount(duration_s, time_step_s);
}

StepResponse SimulateStep(const model::QuarterCar& car, const control::ImpedanceReference& reference,
                          const lti::StateSpace& controller, const StepOptions& options,
                          const LoopOptions& loop_options) {
  options.Validate();
  const auto samples = static_cast<std::size_t>(std::floor(options.duration_s / options.time_step_s + 1e-9)) + 1;
  StepResponse r;
  r.zr_m.assign(samples, options.height_m);
  r.t_s.resize(samples);
  for (std::size_t k = 0; k < samples; ++k) r.t_s[k] = static_cast<double>(k) * options.time_step_s;

  const MatrixXd loop = SimulateSingleInput(
      DiscretizeFirstOrderHold(ImpedanceLoop(car, reference, controller, loop_options), options.time_step_s), r.zr_m);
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
