#include "report/paper.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "common/text.h"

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

}  // namespace dampsel::report
