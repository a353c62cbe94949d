#include "cli/design.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "control/impedance.h"
#include "report/json.h"
#include "sim/closed_loop.h"
#include "verify/emulation.h"

namespace dampsel::cli {
namespace {

std::vector<double> ParseCoefficients(const std::string& text, const std::string& what) {
  std::vector<double> c;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    const auto v = ParseDouble(item);
    if (!v) throw std::invalid_argument(what + ": '" + item + "' is not a finite number");
    c.push_back(*v);
  }
  if (c.empty()) throw std::invalid_argument(what + ": no coefficients");
  return c;
}

void PrintMatrix(std::ostream& out, const char* name, const Eigen::MatrixXd& m) {
  out << "  " << name << " =";
  if (m.size() == 0) out << " []";
  out << '\n';
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    out << "   ";
    for (Eigen::Index j = 0; j < m.cols(); ++j) out << ' ' << ToText(m(i, j), 8);
    out << '\n';
  }
}

Json JsonMatrix(const Eigen::MatrixXd& m) {
  Json rows = Json::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    Json row = Json::array();
    for (Eigen::Index k = 0; k < m.cols(); ++k) row.push_back(m(i, k));
    rows.push_back(std::move(row));
  }
  return rows;
}

// [[re, im], ...]
Json JsonComplex(const Eigen::VectorXcd& v) {
  Json a = Json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back({v(i).real(), v(i).imag()});
  return a;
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
  return r;
}

Command SetupDesign(CLI::App& parent, DesignOptions* o) {
  CLI::App* app = parent.add_subcommand("design", "Design the H2 impedance controller F(s) and report it");
  AddVehicleOptions(app, &o->vehicle);
  Finite(app->add_option("--damping-scale", o->damping_scale, "Reference damping B̄/Bs the design plant is built for"))
      ->capture_default_str();
  Finite(app->add_option("--stiffness-scale", o->stiffness_scale,
                         "Reference stiffness K̄/Ks the design plant is built for"))
      ->capture_default_str();
  Finite(
      app->add_option("--sensitivity-at", o->sensitivity_at_rad_s, "Frequencies ω [rad/s] at which to report |S(jω)|"));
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
                         "Actuator first-order bandwidth [Hz] for the two-dof margins (0: ideal)"))
      ->capture_default_str();
  return {app, [o](std::ostream& out) { return RunDesign(*o, out); }};
}

int RunDesign(const DesignOptions& o, std::ostream& out) {
  const model::QuarterCar car = ResolveVehicle(o.vehicle);
  const control::ImpedanceReference ref = control::ImpedanceReference::Scaled(car, o.damping_scale, o.stiffness_scale);
  for (double w : o.sensitivity_at_rad_s) {
    if (!std::isfinite(w) || w < 0.0) {
      throw std::invalid_argument("--sensitivity-at: frequencies must be finite and >= 0, got " + ToText(w));
    }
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
    throw std::invalid_argument(std::string("H2 design failed (") + control::ToString(s.termination) +
                                "): " + s.message);
  }
  const lti::ZeroPoleGain zpk = lti::ToZeroPoleGain(s.controller);
  const double dc = lti::DcGain(s.controller)(0, 0);
  std::vector<std::pair<double, double>> sens;
  for (double w : o.sensitivity_at_rad_s) {
    sens.emplace_back(w, 20.0 * std::log10(std::abs(control::Sensitivity(d, w))));
  }

  std::optional<sim::LoopMargins> margins;
  if (o.controller == "two-dof") {
    if (!(o.actuator_bandwidth_hz >= 0.0))
      throw std::invalid_argument("--actuator-bandwidth must be >= 0 Hz, got " + ToText(o.actuator_bandwidth_hz));
    sim::LoopOptions loop;
    loop.kind = sim::ControllerKind::kTwoDof;
    verify::ActuatorLimits actuator;
    actuator.bandwidth_hz = o.actuator_bandwidth_hz;
    loop.actuator_time_constant_s = actuator.time_constant_s();
    margins = sim::AnalyzeLoop(car, ref, s.controller, loop);
  }

  if (o.json) {
    Json j = {{"controller", o.controller},
              {"reference_damping_Nspm", ref.damping_Nspm},
              {"reference_stiffness_Npm", ref.stiffness_Npm},
              {"design_plant_order", d.design_plant.states()},
              {"termination", control::ToString(s.termination)},
              {"sb10hd_order", s.full_order},
              {"controller_order", s.controller.states()},
              {"controller_a", JsonMatrix(s.controller.a)},
              {"controller_b", JsonMatrix(s.controller.b)},
              {"controller_c", JsonMatrix(s.controller.c)},
              {"controller_d", JsonMatrix(s.controller.d)},
              {"controller_poles", JsonComplex(zpk.poles)},
              {"controller_zeros", JsonComplex(zpk.zeros)},
              {"controller_gain", zpk.gain},
              {"controller_dc_gain", dc},
              {"closed_loop_h2_norm", s.closed_loop_h2_norm}};
    if (margins) {
      j["loop_margins"] = {{"actuator_bandwidth_hz", o.actuator_bandwidth_hz},
                           {"stable", margins->stable},
                           {"gain_margin_dB", margins->gain_margin_dB},
                           {"gain_margin_frequency_hz", margins->gain_margin_frequency_hz},
                           {"phase_margin_deg", margins->phase_margin_deg},
                           {"phase_margin_frequency_hz", margins->phase_margin_frequency_hz},
                           {"sensitivity_peak", margins->sensitivity_peak},
                           {"sensitivity_peak_frequency_hz", margins->sensitivity_peak_frequency_hz}};
    }
    Json& sj = j["sensitivity_db"] = Json::array();
    for (const auto& [w, db] : sens) sj.push_back({w, db});
    out << j.dump() << '\n';
    return kExitOk;
  }

  out << "H2 mixed-sensitivity impedance controller F(s), with F_c = -F(s)·e\n";
  out << "  reference I1 = 1/(s·B̄ + K̄): B̄ = " << ToText(ref.damping_Nspm) << " N·s/m, K̄ = " << ToText(ref.stiffness_Npm)
      << " N/m\n";
  out << "  W1 = " << weights.w1.ToString() << ", W2 = " << (weights.w2 ? weights.w2->ToString() : "none")
      << ", W3 = " << (weights.w3 ? weights.w3->ToString() : "none") << '\n';
  out << "  design plant PP (eq. 24): minimal order " << d.design_plant.states() << '\n';
  out << "  controller order " << s.controller.states() << " (SB10HD returned " << s.full_order << ")\n\n";
  out << "State space (ẋ = A·x + B·(−e), F_c = C·x + D·(−e)):\n";
  PrintMatrix(out, "A", s.controller.a);
  PrintMatrix(out, "B", s.controller.b);
  PrintMatrix(out, "C", s.controller.c);
  PrintMatrix(out, "D", s.controller.d);
  out << "\nPoles [rad/s]:";
  for (Eigen::Index i = 0; i < zpk.poles.size(); ++i) out << "  " << FormatComplex(zpk.poles(i));
  out << "\nZeros [rad/s]:";
  for (Eigen::Index i = 0; i < zpk.zeros.size(); ++i) out << "  " << FormatComplex(zpk.zeros(i));
  out << "\nGain k (F = k·Π(s−z)/Π(s−p)): " << ToText(zpk.gain, 8);
  out << "\nDC gain F(0) [N/m]: " << ToText(dc, 8);
  out << "\nClosed-loop H2 norm ‖[W1·S; W2·F·S; W3·T]‖₂: " << ToText(s.closed_loop_h2_norm, 8) << "\n\n";
  std::vector<std::vector<std::string>> rows;
  rows.reserve(sens.size());
  for (const auto& [w, db] : sens) rows.push_back({ToText(w), ToText(db, 6)});
  PrintTable(out, {"omega_rad_s", "|S| dB"}, rows);
  if (margins) {
    auto at = [](double v, const char* unit, double f_hz) {
      return std::isfinite(v) ? ToText(v, 4) + " " + unit + " at " + ToText(f_hz, 4) + " Hz" : std::string("none");
    };
    out << "\nTwo-dof loop (feedback plus feedforward), broken at the actuator command, actuator "
        << ToText(o.actuator_bandwidth_hz) << " Hz:\n";
    PrintTable(
        out, {"quantity", "value"},
        {{"closed loop", margins->stable ? "stable" : "UNSTABLE"},
         {"gain margin", at(margins->gain_margin_dB, "dB", margins->gain_margin_frequency_hz)},
         {"phase margin", at(margins->phase_margin_deg, "deg", margins->phase_margin_frequency_hz)},
         {"sensitivity peak max|S|", at(margins->sensitivity_peak, "", margins->sensitivity_peak_frequency_hz)}});
  }
  return kExitOk;
}

}  // namespace dampsel::cli
