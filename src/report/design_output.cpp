#include "report/design_output.h"

#include <cmath>

#include "common/text.h"
#include "report/table.h"

namespace dampsel::report {
namespace {

Json JsonMatrix(const Eigen::MatrixXd& m) {
  Json rows = Json::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    Json row = Json::array();
    for (Eigen::Index k = 0; k < m.cols(); ++k) row.push_back(m(i, k));
    rows.push_back(std::move(row));
  }
  return rows;
}

// `cols` gives the width of a matrix without rows (a controller of order 0
// has a 0×1 B).
Eigen::MatrixXd MatrixFrom(const Json& j, Eigen::Index cols) {
  const auto rows = static_cast<Eigen::Index>(j.size());
  if (rows > 0) cols = static_cast<Eigen::Index>(j.at(0).size());
  Eigen::MatrixXd m(rows, cols);
  for (Eigen::Index i = 0; i < rows; ++i)
    for (Eigen::Index k = 0; k < cols; ++k) m(i, k) = j.at(i).at(k).get<double>();
  return m;
}

// [[re, im], ...]
Json JsonComplex(const Eigen::VectorXcd& v) {
  Json a = Json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back({v(i).real(), v(i).imag()});
  return a;
}

Eigen::VectorXcd ComplexFrom(const Json& j) {
  Eigen::VectorXcd v(static_cast<Eigen::Index>(j.size()));
  for (Eigen::Index i = 0; i < v.size(); ++i) v(i) = {j.at(i).at(0).get<double>(), j.at(i).at(1).get<double>()};
  return v;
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

}  // namespace

void to_json(Json& j, const DesignOutput& d) {
  j = {{"controller", d.controller},
       {"reference_damping_Nspm", d.reference_damping_Nspm},
       {"reference_stiffness_Npm", d.reference_stiffness_Npm},
       {"w1", d.w1},
       {"w2", d.w2},
       {"w3", d.w3},
       {"design_plant_order", d.design_plant_order},
       {"termination", d.termination},
       {"sb10hd_order", d.sb10hd_order},
       {"controller_order", d.feedback.states()},
       {"controller_a", JsonMatrix(d.feedback.a)},
       {"controller_b", JsonMatrix(d.feedback.b)},
       {"controller_c", JsonMatrix(d.feedback.c)},
       {"controller_d", JsonMatrix(d.feedback.d)},
       {"controller_poles", JsonComplex(d.zpk.poles)},
       {"controller_zeros", JsonComplex(d.zpk.zeros)},
       {"controller_gain", d.zpk.gain},
       {"controller_dc_gain", d.dc_gain},
       {"closed_loop_h2_norm", d.closed_loop_h2_norm}};
  if (d.margins) {
    const sim::LoopMargins& m = *d.margins;
    j["loop_margins"] = {{"actuator_bandwidth_hz", d.actuator_bandwidth_hz},
                         {"feedback_gain", d.feedback_gain},
                         {"stable", m.stable},
                         {"gain_margin_dB", m.gain_margin_dB},
                         {"gain_margin_frequency_hz", m.gain_margin_frequency_hz},
                         {"phase_margin_deg", m.phase_margin_deg},
                         {"phase_margin_frequency_hz", m.phase_margin_frequency_hz},
                         {"sensitivity_peak", m.sensitivity_peak},
                         {"sensitivity_peak_frequency_hz", m.sensitivity_peak_frequency_hz}};
  }
  Json& s = j["sensitivity_db"] = Json::array();
  for (const auto& [w, db] : d.sensitivity_db) s.push_back({w, db});
}

void from_json(const Json& j, DesignOutput& d) {
  d.controller = j.at("controller").get<std::string>();
  d.reference_damping_Nspm = Num(j, "reference_damping_Nspm");
  d.reference_stiffness_Npm = Num(j, "reference_stiffness_Npm");
  d.w1 = j.at("w1").get<std::string>();
  d.w2 = j.at("w2").get<std::string>();
  d.w3 = j.at("w3").get<std::string>();
  d.design_plant_order = j.at("design_plant_order").get<int>();
  d.termination = j.at("termination").get<std::string>();
  d.sb10hd_order = j.at("sb10hd_order").get<int>();
  d.feedback.a = MatrixFrom(j.at("controller_a"), 0);
  d.feedback.b = MatrixFrom(j.at("controller_b"), 1);
  d.feedback.c = MatrixFrom(j.at("controller_c"), d.feedback.a.rows());
  d.feedback.d = MatrixFrom(j.at("controller_d"), 1);
  d.zpk.poles = ComplexFrom(j.at("controller_poles"));
  d.zpk.zeros = ComplexFrom(j.at("controller_zeros"));
  d.zpk.gain = Num(j, "controller_gain");
  d.dc_gain = Num(j, "controller_dc_gain");
  d.closed_loop_h2_norm = Num(j, "closed_loop_h2_norm");
  d.margins.reset();
  if (j.contains("loop_margins")) {
    const Json& m = j.at("loop_margins");
    d.actuator_bandwidth_hz = Num(m, "actuator_bandwidth_hz");
    d.feedback_gain = Get(m, "feedback_gain", 1.0);
    d.margins = sim::LoopMargins{m.at("stable").get<bool>(),
                                 Num(m, "gain_margin_dB"),
                                 Num(m, "gain_margin_frequency_hz"),
                                 Num(m, "phase_margin_deg"),
                                 Num(m, "phase_margin_frequency_hz"),
                                 Num(m, "sensitivity_peak"),
                                 Num(m, "sensitivity_peak_frequency_hz")};
  }
  d.sensitivity_db.clear();
  for (const Json& x : j.at("sensitivity_db"))
    d.sensitivity_db.emplace_back(x.at(0).get<double>(), x.at(1).is_null() ? NAN : x.at(1).get<double>());
}

void WriteText(const DesignOutput& d, const TextOptions&, std::ostream& out) {
  out << "H2 mixed-sensitivity impedance controller F(s), with F_c = -F(s)·e\n";
  out << "  reference I1 = 1/(s·B̄ + K̄): B̄ = " << ToText(d.reference_damping_Nspm)
      << " N·s/m, K̄ = " << ToText(d.reference_stiffness_Npm) << " N/m\n";
  out << "  W1 = " << d.w1 << ", W2 = " << d.w2 << ", W3 = " << d.w3 << '\n';
  out << "  design plant PP (eq. 24): minimal order " << d.design_plant_order << '\n';
  out << "  controller order " << d.feedback.states() << " (SB10HD returned " << d.sb10hd_order << ")\n\n";
  out << "State space (ẋ = A·x + B·(−e), F_c = C·x + D·(−e)):\n";
  PrintMatrix(out, "A", d.feedback.a);
  PrintMatrix(out, "B", d.feedback.b);
  PrintMatrix(out, "C", d.feedback.c);
  PrintMatrix(out, "D", d.feedback.d);
  out << "\nPoles [rad/s]:";
  for (Eigen::Index i = 0; i < d.zpk.poles.size(); ++i) out << "  " << FormatComplex(d.zpk.poles(i));
  out << "\nZeros [rad/s]:";
  for (Eigen::Index i = 0; i < d.zpk.zeros.size(); ++i) out << "  " << FormatComplex(d.zpk.zeros(i));
  out << "\nGain k (F = k·Π(s−z)/Π(s−p)): " << ToText(d.zpk.gain, 8);
  out << "\nDC gain F(0) [N/m]: " << ToText(d.dc_gain, 8);
  out << "\nClosed-loop H2 norm ‖[W1·S; W2·F·S; W3·T]‖₂: " << ToText(d.closed_loop_h2_norm, 8) << "\n\n";
  std::vector<std::vector<std::string>> rows;
  rows.reserve(d.sensitivity_db.size());
  for (const auto& [w, db] : d.sensitivity_db) rows.push_back({ToText(w), ToText(db, 6)});
  PrintTable(out, {"omega_rad_s", "|S| dB"}, rows);
  if (d.margins) {
    const sim::LoopMargins& m = *d.margins;
    auto at = [](double v, const char* unit, double f_hz) {
      return std::isfinite(v) ? ToText(v, 4) + " " + unit + " at " + ToText(f_hz, 4) + " Hz" : std::string("none");
    };
    out << '\n'
        << Wrap(
               "Two-dof loop as emulate runs it (the feedback F(s) designed once on the nominal plant, plus the "
               "feedforward; the reference above), broken at the actuator command, actuator " +
               ToText(d.actuator_bandwidth_hz) + " Hz" +
               (d.feedback_gain == 1.0 ? "" : ", feedback F(s) × " + ToText(d.feedback_gain)) + ":");
    PrintTable(out, {"quantity", "value"},
               {{"closed loop", m.stable ? "stable" : "UNSTABLE"},
                {"gain margin", at(m.gain_margin_dB, "dB", m.gain_margin_frequency_hz)},
                {"phase margin", at(m.phase_margin_deg, "deg", m.phase_margin_frequency_hz)},
                {"sensitivity peak max|S|", at(m.sensitivity_peak, "", m.sensitivity_peak_frequency_hz)}});
  }
}

}  // namespace dampsel::report
