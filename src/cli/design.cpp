#include "cli/design.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <complex>
#include <sstream>
#include <stdexcept>

#include "control/impedance.h"
#include "report/design_output.h"
#include "sim/closed_loop.h"
#include "verify/emulation.h"

namespace dampsel::cli {
namespace {

constexpr int kMaxWeightOrder = 20;  // of a weight's denominator

std::vector<double> ParseCoefficients(const std::string& text, const std::string& what) {
  std::vector<double> c;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    const auto v = ParseDouble(Trim(item));
    if (!v) throw std::invalid_argument(what + ": '" + Trim(item) + "' is not a finite number");
    c.push_back(*v);
  }
  if (c.empty()) throw std::invalid_argument(what + ": no coefficients");
  return c;
}

}  // namespace

std::optional<control::Rational> ParseWeight(const std::string& text, const std::string& what) {
  if (text == "none") return std::nullopt;
  const auto slash = text.find('/');
  if (slash == std::string::npos) {
    throw std::invalid_argument(what + ": expected NUM/DEN with comma-separated coefficients, got '" + text + "'");
  }
  control::Rational r{ParseCoefficients(text.substr(0, slash), what + " numerator"),
                      ParseCoefficients(text.substr(slash + 1), what + " denominator")};
  r.Validate(what);
  // Checked here, before the synthesis: it would name the failed assumption
  // (D12 rank, detectability) rather than the weight.
  if (std::all_of(r.num.begin(), r.num.end(), [](double c) { return c == 0.0; }))
    throw std::invalid_argument(what + ": the numerator is zero, which weights nothing" +
                                (what == "--w1" ? std::string() : " (to leave the term out, give none)"));
  // The weight's poles, the roots of the denominator, from its companion matrix.
  std::vector<double> den = r.den;
  while (den.front() == 0.0) den.erase(den.begin());
  const int order = static_cast<int>(den.size()) - 1;
  if (order > kMaxWeightOrder)
    throw std::invalid_argument(what + ": the denominator has degree " + std::to_string(order) + ", above " +
                                std::to_string(kMaxWeightOrder) + " (a weight shapes a few corner frequencies)");
  if (order > 0) {
    Eigen::MatrixXd companion = Eigen::MatrixXd::Zero(order, order);
    for (int k = 0; k < order; ++k) companion(0, k) = -den[static_cast<std::size_t>(k) + 1] / den[0];
    if (order > 1) companion.bottomLeftCorner(order - 1, order - 1).setIdentity();
    if (!companion.allFinite())
      throw std::invalid_argument(what + ": the denominator's coefficients are too far apart to find its poles");
    for (const std::complex<double>& pole : companion.eigenvalues()) {
      // On the imaginary axis to rounding (1/(s² + 1) gives a real part of ±1e-17) is not stable either.
      const double tol = 1e-9 * std::max(1.0, std::abs(pole));
      if (pole.real() < -tol) continue;
      const double re = std::abs(pole.real()) < tol ? 0.0 : pole.real(), im = std::abs(pole.imag());
      throw std::invalid_argument(what + ": " + text + " has a pole at s = " + ToText(re, 4) +
                                  (im < tol ? "" : " ± " + ToText(im, 4) + "i") +
                                  ", not in the open left half-plane: a weight must be stable (an integrator 1/s "
                                  "cannot be weighted in H2)");
    }
  }
  return r;
}

Command SetupDesign(CLI::App& parent, DesignOptions* o) {
  CLI::App* app = parent.add_subcommand("design", "Design the H2 impedance controller F(s) and report it");
  AddVehicleOptions(app, &o->vehicle);
  Finite(app->add_option("--damping-scale", o->damping_scale, "Reference damping B̄/Bs the design plant is built for"),
         Range::kPositive)
      ->capture_default_str();
  Finite(app->add_option("--stiffness-scale", o->stiffness_scale,
                         "Reference stiffness K̄/Ks the design plant is built for"),
         Range::kPositive)
      ->capture_default_str();
  Finite(app->add_option("--sensitivity-at", o->sensitivity_at_rad_s,
                         "Frequencies ω [rad/s] at which to report |S(jω)| (1 10, or 1,10)")
             ->delimiter(','),
         Range::kPositive);
  app->add_option("--w1", o->w1, "Weight on S, NUM/DEN (strictly proper)")->capture_default_str();
  app->add_option("--w2", o->w2, "Weight on K·S, NUM/DEN or none")->capture_default_str();
  app->add_option("--w3", o->w3, "Weight on T, NUM/DEN or none (may be improper if W3·PP is proper)")
      ->capture_default_str();
  app->add_flag("--json", o->json, "Print JSON instead of text");
  app->add_option("--controller", o->controller,
                  "paper | two-dof: also the stability margins and sensitivity peak of the two-dof loop (the feedback "
                  "plus a feedforward of the reference's force) with the actuator")
      ->check(CLI::IsMember({"paper", "two-dof"}))
      ->capture_default_str();
  Finite(app->add_option("--actuator-bandwidth", o->actuator_bandwidth_hz,
                         "Actuator first-order bandwidth [Hz] for the two-dof margins (default 50; 0: ideal)"),
         Range::kNonNegative);
  Finite(app->add_option("--feedback-gain", o->feedback_gain,
                         "The paper's feedback F(s) scaled by this in the two-dof margins (default 1), as emulate "
                         "--feedback-gain runs it"),
         Range::kNonNegative);
  return {app, [o](std::ostream& out) { return RunDesign(*o, out); }};
}

int RunDesign(const DesignOptions& o, std::ostream& out) {
  const model::QuarterCar car = ResolveVehicle(o.vehicle);
  RequireInstalledDamper(car, kDesignNeedsInstalledDamper);
  const control::ImpedanceReference ref = control::ImpedanceReference::Scaled(car, o.damping_scale, o.stiffness_scale);
  for (double w : o.sensitivity_at_rad_s) {
    if (!std::isfinite(w) || w < 0.0) {
      throw std::invalid_argument("--sensitivity-at: frequencies must be finite and >= 0, got " + ToText(w));
    }
  }
  if (o.controller == "paper") {
    RefuseGiven({{"--actuator-bandwidth", o.actuator_bandwidth_hz}, {"--feedback-gain", o.feedback_gain}},
                "the two-dof loop's margins (--controller two-dof); the paper's design has no actuator");
  }
  control::MixedSensitivityWeights weights;
  const auto w1 = ParseWeight(o.w1, "--w1");
  if (!w1) throw std::invalid_argument("--w1: the sensitivity weight W1 is required");
  weights.w1 = *w1;
  weights.w2 = ParseWeight(o.w2, "--w2");
  weights.w3 = ParseWeight(o.w3, "--w3");

  const control::ImpedanceDesign d = control::DesignImpedanceController(car, ref, weights);
  const control::H2Summary& s = d.synthesis;
  if (!s.IsSolutionUsable()) {
    // The reference and weights the design was asked for, in physical units:
    // a scale far from 1 is the usual cause, and the message is all the user has.
    throw std::invalid_argument("--damping-scale " + ToText(o.damping_scale) + ", --stiffness-scale " +
                                ToText(o.stiffness_scale) + ": " + control::DesignFailure(car, d, weights));
  }
  report::DesignOutput result;
  result.controller = o.controller;
  result.reference_damping_Nspm = ref.damping_Nspm;
  result.reference_stiffness_Npm = ref.stiffness_Npm;
  result.w1 = weights.w1.ToString();
  result.w2 = control::WeightText(weights.w2);
  result.w3 = control::WeightText(weights.w3);
  result.design_plant_order = d.design_plant.states();
  result.termination = control::ToString(s.termination);
  result.sb10hd_order = s.full_order;
  result.feedback = s.controller;
  result.zpk = lti::ToZeroPoleGain(s.controller);
  result.dc_gain = lti::DcGain(s.controller)(0, 0);
  result.closed_loop_h2_norm = s.closed_loop_h2_norm;
  for (double w : o.sensitivity_at_rad_s)
    result.sensitivity_db.emplace_back(w, 20.0 * std::log10(std::abs(control::Sensitivity(d, w))));
  if (o.controller == "two-dof") {
    sim::LoopOptions loop;
    loop.kind = sim::ControllerKind::kTwoDof;
    verify::ActuatorLimits actuator;
    if (!std::isnan(o.actuator_bandwidth_hz)) actuator.bandwidth_hz = o.actuator_bandwidth_hz;
    actuator.Validate();
    loop.actuator_time_constant_s = actuator.time_constant_s();
    result.feedback_gain = std::isnan(o.feedback_gain) ? 1.0 : o.feedback_gain;
    // The loop as emulate and rank --verify run it: F designed once, on the
    // nominal plant (the design above when both scales are 1), and the
    // reference B̄, K̄ at run time.
    const control::ImpedanceDesign once =
        control::DesignImpedanceController(car, control::ImpedanceReference::Scaled(car, 1.0, 1.0), weights);
    if (!once.synthesis.IsSolutionUsable()) {
      throw std::invalid_argument("the two-dof loop's feedback, designed once on the nominal plant: " +
                                  control::DesignFailure(car, once, weights));
    }
    result.margins = sim::AnalyzeLoop(car, ref, lti::Scaled(once.synthesis.controller, result.feedback_gain), loop);
    result.actuator_bandwidth_hz = actuator.bandwidth_hz;
  }
  report::Write(result, report::FormatOf(o.json), out);
  return kExitOk;
}

}  // namespace dampsel::cli
