#include "report/paper.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "common/text.h"
#include "report/table.h"

namespace dampsel::report {

const std::vector<PaperStepTest>& PaperStepTests() {
  static const std::vector<PaperStepTest> tests = {
      {"-50 % damping", 0.5, 1.0, 75.0},
      {"+50 % damping", 1.5, 1.0, 70.0},
      {"+50 % stiffness and damping", 1.5, 1.5, 120.0},
  };
  return tests;
}

PaperReproduction ReproducePaper(const model::QuarterCar& car, const sim::StepOptions& options,
                                 const sim::LoopOptions& loop) {
  PaperReproduction out;
  const control::ImpedanceReference nominal = control::ImpedanceReference::Scaled(car, 1.0, 1.0);
  out.design = control::DesignImpedanceController(car, nominal);
  const control::H2Summary& syn = out.design.synthesis;
  if (!syn.IsSolutionUsable()) throw std::runtime_error("the paper's H2 design failed: " + syn.message);
  const lti::ZeroPoleGain zpk = lti::ToZeroPoleGain(syn.controller);

  std::vector<double> poles;
  for (Eigen::Index i = 0; i < zpk.poles.size(); ++i) poles.push_back(zpk.poles(i).real());
  std::sort(poles.begin(), poles.end());  // most negative first
  auto& rows = out.rows;
  rows.push_back({"controller order", "", 2.0, "two real poles", static_cast<double>(syn.controller.states()),
                  "after removing exactly cancelling modes"});
  const double paper_poles[] = {-4374.4, -100.0};
  for (std::size_t i = 0; i < poles.size() && i < 2; ++i) {
    rows.push_back({"controller pole " + std::to_string(i + 1), "rad/s", paper_poles[i], i == 0 ? "-4374,4" : "-100",
                    poles[i], ""});
  }
  for (Eigen::Index i = 0; i < zpk.zeros.size(); ++i) {
    rows.push_back(
        {"controller zero", "rad/s", -56.6, "-56,6", zpk.zeros(i).real(),
         "cancels the PP pole at -Ks/Bs = " + ToText(-car.suspension_stiffness_Npm / car.suspension_damping_Nspm) +
             "; a design on the nominal plant cannot give -56.6 (see README, 'The controller zero')"});
  }
  rows.push_back({"|S(j200)|", "dB", -20.0, "below -20 dB up to about 200 rad/s",
                  20.0 * std::log10(std::abs(control::Sensitivity(out.design, 200.0))), ""});

  for (const PaperStepTest& t : PaperStepTests()) {
    const control::ImpedanceReference ref =
        control::ImpedanceReference::Scaled(car, t.damping_scale, t.stiffness_scale);
    const sim::StepSummary s = sim::Summarize(sim::SimulateStep(car, ref, syn.controller, options, loop));
    rows.push_back({std::string(t.name) + ": peak |F_c|", "N", t.paper_peak_fc_N,
                    "about " + std::to_string(static_cast<int>(t.paper_peak_fc_N)) + " N", s.peak_fc_N,
                    "at t = " + ToText(s.time_of_peak_fc_s) + " s"});
    rows.push_back({std::string(t.name) + ": rel matching error", "%", std::nullopt, "plots match visually",
                    100.0 * s.rel_match_error, "max|rel - rel_ref| / max|rel_ref| over the run"});
  }
  return out;
}

void to_json(Json& j, const PaperOutput& p) {
  Json rows = Json::array();
  for (const auto& r : p.rows) {
    Json x = {{"item", r.item}, {"unit", r.unit}};
    x["paper"] = r.paper_value ? Json(*r.paper_value) : Json(r.paper_text);
    x["paper_text"] = r.paper_text;
    x["dampsel"] = r.dampsel_value;
    if (r.paper_value) x["difference"] = r.dampsel_value - *r.paper_value;
    x["note"] = r.note;
    rows.push_back(std::move(x));
  }
  j = {{"controller", p.controller}, {"rows", rows}};
}

void from_json(const Json& j, PaperOutput& p) {
  p.controller = j.at("controller").get<std::string>();
  p.rows.clear();
  for (const Json& x : j.at("rows")) {
    PaperRow r;
    r.item = x.at("item").get<std::string>();
    r.unit = x.at("unit").get<std::string>();
    const Json& paper = x.at("paper");
    if (paper.is_number()) r.paper_value = paper.get<double>();
    r.paper_text = x.at("paper_text").get<std::string>();
    r.dampsel_value = Num(x, "dampsel");
    r.note = x.at("note").get<std::string>();
    p.rows.push_back(std::move(r));
  }
}

void WriteText(const PaperOutput& p, const TextOptions& text, std::ostream& out) {
  out << "Reproduction of 'Impedance control applied to the selection of a passive shock absorber'\n"
         "Quarter car of the paper (Ms 243 kg, Mus 40 kg, Bs 370 N·s/m, Bus 414 N·s/m, Ks 14671 N/m, "
         "Kus 124660 N/m);\nH2 mixed sensitivity, W1 = 1e3/(0.01s + 1), W3 = 0.01s + 1, designed on the nominal "
         "reference;\nstep tests: 10 mm road step, 2 s, controller fixed, reference I1 changed at run time";
  if (p.controller != "paper") out << ", through the " << p.controller << " controller (not the paper's)";
  out << ".\n\n";
  // 120 columns: the difference relative to the paper's number (absolute
  // when that is 0), and the notes under the table; --wide: all in the table.
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> notes;
  for (const auto& r : p.rows) {
    std::string diff = "-";
    if (r.paper_value) {
      const double d = r.dampsel_value - *r.paper_value;
      const std::string pct =
          *r.paper_value != 0.0 ? ToText(100.0 * d / std::abs(*r.paper_value), 3) + " %" : std::string();
      diff = text.wide ? ToText(d, 4) + (pct.empty() ? "" : " (" + pct + ")") : pct.empty() ? ToText(d, 3) : pct;
    }
    std::string note = r.note;
    if (!text.wide && !note.empty()) {
      note = '[';
      note += std::to_string(notes.size() + 1);
      note += ']';
      notes.push_back(note + ' ' + r.item + ": " + r.note);
    }
    rows.push_back(
        {r.item + (r.unit.empty() ? "" : " [" + r.unit + "]"), r.paper_text, ToText(r.dampsel_value, 7), diff, note});
  }
  PrintTable(out, {"item", "paper", "dampsel", "difference", "note"}, rows);
  if (!notes.empty()) out << '\n';
  for (const std::string& n : notes) out << Wrap(n, 120, "    ");
}

}  // namespace dampsel::report
