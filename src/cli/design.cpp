#include "cli/design.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "control/impedance.h"
#include "report/json.h"
#include "sim/closed_loop.h"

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

void JsonMatrix(report::JsonWriter& j, const Eigen::MatrixXd& m) {
  j.BeginArray();
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    j.BeginArray();
    for (Eigen::Index k = 0; k < m.cols(); ++k) j.Value(m(i, k));
    j.EndArray();
  }
  j.EndArray();
}

}  // namespace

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
  const control::ZeroPoleGain zpk = control::ToZeroPoleGain(s.controller);
  const double dc = control::DcGain(s.controller)(0, 0);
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
    loop.actuator_time_constant_s = o.actuator_bandwidth_hz > 0.0 ? 1.0 / (2.0 * M_PI * o.actuator_bandwidth_hz) : 0.0;
    margins = sim::AnalyzeLoop(car, ref, s.controller, loop);
  }

  if (o.json) {
    report::JsonWriter j(out);
    j.BeginObject();
    j.Key("controller").Value(o.controller);
    j.Key("reference_damping_Nspm").Value(ref.damping_Nspm);
    j.Key("reference_stiffness_Npm").Value(ref.stiffness_Npm);
    j.Key("design_plant_order").Value(d.design_plant.states());
    j.Key("termination").Value(control::ToString(s.termination));
    j.Key("sb10hd_order").Value(s.full_order);
    j.Key("controller_order").Value(s.controller.states());
    j.Key("controller_a");
    JsonMatrix(j, s.controller.a);
    j.Key("controller_b");
    JsonMatrix(j, s.controller.b);
    j.Key("controller_c");
    JsonMatrix(j, s.controller.c);
    j.Key("controller_d");
    JsonMatrix(j, s.controller.d);
    j.Key("controller_poles").BeginArray();
    for (Eigen::Index i = 0; i < zpk.poles.size(); ++i) j.Pair(zpk.poles(i).real(), zpk.poles(i).imag());
    j.EndArray();
    j.Key("controller_zeros").BeginArray();
    for (Eigen::Index i = 0; i < zpk.zeros.size(); ++i) j.Pair(zpk.zeros(i).real(), zpk.zeros(i).imag());
    j.EndArray();
    j.Key("controller_gain").Value(zpk.gain);
    j.Key("controller_dc_gain").Value(dc);
    j.Key("closed_loop_h2_norm").Value(s.closed_loop_h2_norm);
    if (margins) {
      j.Key("loop_margins").BeginObject();
      j.Key("actuator_bandwidth_hz").Value(o.actuator_bandwidth_hz);
      j.Key("stable").Value(margins->stable);
      j.Key("gain_margin_dB").Value(margins->gain_margin_dB);
      j.Key("gain_margin_frequency_hz").Value(margins->gain_margin_frequency_hz);
      j.Key("phase_margin_deg").Value(margins->phase_margin_deg);
      j.Key("phase_margin_frequency_hz").Value(margins->phase_margin_frequency_hz);
      j.Key("sensitivity_peak").Value(margins->sensitivity_peak);
      j.Key("sensitivity_peak_frequency_hz").Value(margins->sensitivity_peak_frequency_hz);
      j.EndObject();
    }
    j.Key("sensitivity_db").BeginArray();
    for (const auto& [w, db] : sens) j.Pair(w, db);
    j.EndArray();
    j.EndObject();
    out << '\n';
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
