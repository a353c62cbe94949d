#include "rank/ideal.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "common/text.h"

namespace dampsel::rank {

damper::Curve IdealDamperParameters::ToCurve() const {
  // To 1.5 m/s, or twice the knee when that is further, so that the curve
  // is the one the parameters describe.
  const double knee = knee_speed_mps, top = std::max(1.5, 2.0 * knee);
  auto branch = [&](double c) {
    std::vector<double> v, f;
    for (int i = 1; i <= 4; ++i) v.push_back(knee * i / 4.0);
    for (int i = 1; i <= 4; ++i) v.push_back(knee + (top - knee) * i / 4.0);
    for (double x : v) f.push_back(x <= knee ? c * x : c * knee + high_speed_ratio * c * (x - knee));
    return damper::Branch(v, f);
  };
  return {branch(compression_damping_Nspm), branch(rebound_damping_Nspm)};
}

void IdealDamperOptions::Validate() const {
  if (!(min_damping_Nspm > 0.0 && max_damping_Nspm > min_damping_Nspm))
    throw std::invalid_argument("ideal damper: bad damping bounds");
  if (!(min_knee_mps > 0.0 && max_knee_mps > min_knee_mps))
    throw std::invalid_argument("ideal damper: bad knee bounds");
  if (!(min_high_speed_ratio > 0.0 && max_high_speed_ratio >= min_high_speed_ratio)) {
    throw std::invalid_argument("ideal damper: bad high-speed ratio bounds");
  }
  minimizer.Validate();
}

std::string IdealDamperResult::Describe() const {
  const auto& p = parameters;
  return "C " + ToText(p.compression_damping_Nspm, 4) + " / R " + ToText(p.rebound_damping_Nspm, 4) + " N·s/m, knee " +
         ToText(p.knee_speed_mps, 2) + " m/s, HS ratio " + ToText(p.high_speed_ratio, 2);
}

IdealDamperResult OptimizeIdealDamper(const ScreeningEvaluator& evaluator, double installed_damper_rate_Nspm,
                                      const IdealDamperOptions& options) {
  options.Validate();
  if (!(installed_damper_rate_Nspm > 0.0)) throw std::invalid_argument("ideal damper: the installed rate must be > 0");
  // x = [ln c_comp, ln c_reb, knee, ratio]
  const std::vector<double> lower = {std::log(options.min_damping_Nspm), std::log(options.min_damping_Nspm),
                                     options.min_knee_mps, options.min_high_speed_ratio};
  const std::vector<double> upper = {std::log(options.max_damping_Nspm), std::log(options.max_damping_Nspm),
                                     options.max_knee_mps, options.max_high_speed_ratio};
  auto parameters = [](const std::vector<double>& x) {
    return IdealDamperParameters{std::exp(x[0]), std::exp(x[1]), x[2], x[3]};
  };
  std::vector<std::vector<double>> starts;
  for (double scale : {0.5, 1.0, 2.0}) {
    const double c = std::log(scale * installed_damper_rate_Nspm);
    starts.push_back({c, c + std::log(1.5), 0.1, 0.5});
  }
  const optimize::MinimizeSummary m = optimize::MinimizeMultistart(
      [&](const std::vector<double>& x) { return evaluator.Evaluate(parameters(x).ToCurve()).penalized; }, lower, upper,
      starts, options.minimizer);
  if (!m.IsSolutionUsable()) throw std::runtime_error("ideal damper: every NLopt start failed (" + m.Describe() + ")");
  IdealDamperResult r;
  r.parameters = parameters(m.x);
  r.score = evaluator.Evaluate(r.parameters.ToCurve());
  r.evaluations = m.evaluations + 1;
  r.termination = m.termination;
  return r;
}

}  // namespace dampsel::rank
