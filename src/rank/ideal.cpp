#include "rank/ideal.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/parallel.h"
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

void TargetSpecOptions::Validate() const {
  if (speeds_mps.empty()) throw std::invalid_argument("TargetSpecOptions::speeds_mps is empty: must hold a speed");
  double last = 0.0;
  for (double v : speeds_mps) {
    if (!(std::isfinite(v) && v > last)) {
      throw std::invalid_argument("TargetSpecOptions::speeds_mps: " + ToText(v) +
                                  " m/s must be finite, > 0 and above the speed before it");
    }
    last = v;
  }
  if (!(band > 0.0 && band <= 1.0))
    throw std::invalid_argument("TargetSpecOptions::band = " + ToText(band) + ": must be in (0, 1]");
  if (samples < 8 || samples > 4096)
    throw std::invalid_argument("TargetSpecOptions::samples = " + std::to_string(samples) + ": must be in [8, 4096]");
  if (!(tolerance > 0.0 && tolerance < 1.0))
    throw std::invalid_argument("TargetSpecOptions::tolerance = " + ToText(tolerance) + ": must be in (0, 1)");
}

namespace {

// The parameters at the search's coordinates x = [ln c_comp, ln c_reb, knee, ratio].
IdealDamperParameters AtCoordinates(const double* x) { return {std::exp(x[0]), std::exp(x[1]), x[2], x[3]}; }

// The i-th point of the Halton sequence in base b, in [0, 1).
double Halton(int i, int b) {
  double f = 1.0, r = 0.0;
  for (int k = i; k > 0; k /= b) {
    f /= b;
    r += f * (k % b);
  }
  return r;
}

damper::Curve Scaled(const damper::Curve& c, double compression, double rebound) {
  auto scale = [](const damper::Branch& b, double k) {
    std::vector<double> f = b.force_N();
    for (double& x : f) x *= k;
    return damper::Branch(b.speed_mps(), f);
  };
  return {scale(c.compression, compression), scale(c.rebound, rebound)};
}

}  // namespace

TargetSpec SpecifyTarget(const ScreeningEvaluator& evaluator, const IdealDamperResult& ideal,
                         const IdealDamperOptions& bounds, const TargetSpecOptions& o, int threads) {
  o.Validate();
  bounds.Validate();
  TargetSpec spec;
  spec.speeds_mps = o.speeds_mps;
  spec.band_pct = 100.0 * o.band;
  spec.tolerance_pct = 100.0 * o.tolerance;
  const damper::Curve target = ideal.parameters.ToCurve();
  for (double v : o.speeds_mps) {
    spec.compression_N.push_back(target.compression.At(v).force_N);
    spec.rebound_N.push_back(target.rebound.At(v).force_N);
  }
  spec.compression_min_N = spec.compression_max_N = spec.compression_N;
  spec.rebound_min_N = spec.rebound_max_N = spec.rebound_N;

  // x = [ln c_comp, ln c_reb, knee, ratio], as OptimizeIdealDamper searches.
  const IdealDamperParameters& p = ideal.parameters;
  const std::array<double, 4> centre = {std::log(p.compression_damping_Nspm), std::log(p.rebound_damping_Nspm),
                                        p.knee_speed_mps, p.high_speed_ratio};
  const std::array<double, 4> lower = {std::log(bounds.min_damping_Nspm), std::log(bounds.min_damping_Nspm),
                                       bounds.min_knee_mps, bounds.min_high_speed_ratio};
  const std::array<double, 4> upper = {std::log(bounds.max_damping_Nspm), std::log(bounds.max_damping_Nspm),
                                       bounds.max_knee_mps, bounds.max_high_speed_ratio};
  std::array<double, 4> half = {std::log(2.0), std::log(2.0), 0.25 * (upper[2] - lower[2]),
                                0.25 * (upper[3] - lower[3])};
  const double limit = ideal.score.penalized * (1.0 + o.band);
  constexpr std::array<int, 4> kBases = {2, 3, 5, 7};
  int index = 1;  // of the Halton sequence, over every round
  for (int round = 0; round < TargetSpecOptions::kMaxRounds; ++round) {
    std::array<double, 4> lo{}, hi{};
    for (int k = 0; k < 4; ++k) {
      lo[k] = std::max(lower[k], centre[k] - half[k]);
      hi[k] = std::min(upper[k], centre[k] + half[k]);
    }
    const auto n = static_cast<std::size_t>(o.samples);
    std::vector<std::array<double, 4>> x(n);
    std::vector<Score> score(n);
    std::vector<damper::Curve> curve(n);
    for (std::size_t i = 0; i < n; ++i)
      for (int k = 0; k < 4; ++k) x[i][k] = lo[k] + (hi[k] - lo[k]) * Halton(index + static_cast<int>(i), kBases[k]);
    index += o.samples;
    ParallelFor(n, threads, [&](std::size_t i) {
      curve[i] = AtCoordinates(x[i].data()).ToCurve();
      score[i] = evaluator.Evaluate(curve[i]);
    });
    spec.family_samples += o.samples;
    ++spec.rounds;
    std::array<bool, 4> at_edge{};
    for (std::size_t i = 0; i < n; ++i) {
      if (!(score[i].penalized <= limit) || (ideal.score.feasible && !score[i].feasible)) continue;
      ++spec.family_within_band;
      const damper::Curve& c = curve[i];
      for (std::size_t s = 0; s < o.speeds_mps.size(); ++s) {
        const double fc = c.compression.At(o.speeds_mps[s]).force_N, fr = c.rebound.At(o.speeds_mps[s]).force_N;
        spec.compression_min_N[s] = std::min(spec.compression_min_N[s], fc);
        spec.compression_max_N[s] = std::max(spec.compression_max_N[s], fc);
        spec.rebound_min_N[s] = std::min(spec.rebound_min_N[s], fr);
        spec.rebound_max_N[s] = std::max(spec.rebound_max_N[s], fr);
      }
      // Within a tenth of an edge that is not a bound: the band may go on past it.
      for (int k = 0; k < 4; ++k) {
        const double margin = 0.1 * (hi[k] - lo[k]);
        at_edge[k] = at_edge[k] || (x[i][k] < lo[k] + margin && lo[k] > lower[k]) ||
                     (x[i][k] > hi[k] - margin && hi[k] < upper[k]);
      }
    }
    spec.band_reaches_box = std::any_of(at_edge.begin(), at_edge.end(), [](bool b) { return b; });
    if (!spec.band_reaches_box) break;
    for (int k = 0; k < 4; ++k)
      if (at_edge[k]) half[k] *= 2.0;
  }
  spec.sampling =
      std::to_string(spec.family_samples) +
      " curves of the ideal family, Halton points in a box around "
      "the optimum (each damping rate ×/÷ 2, knee and high-speed ratio ± a quarter of their ranges, "
      "widened ×2 where the band reached an edge: " +
      Counted(spec.rounds, "round") + "); " + std::to_string(spec.family_within_band) + " within " +
      ToText(spec.band_pct) + " % of the ideal's cost" +
      (spec.band_reaches_box ? "; the band still reaches the last box's edge, so it is at least this wide" : "");

  const double t = o.tolerance;
  for (const auto& [kc, kr] : std::vector<std::pair<double, double>>{
           {1.0 - t, 1.0 - t}, {1.0 + t, 1.0 + t}, {1.0 - t, 1.0 + t}, {1.0 + t, 1.0 - t}}) {
    const Score sc = evaluator.Evaluate(Scaled(target, kc, kr));
    spec.tolerance.push_back({kc, kr, sc.cost, sc.feasible});
    spec.tolerance_worst_cost = std::max(spec.tolerance_worst_cost, sc.cost);
  }
  return spec;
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
  auto parameters = [](const std::vector<double>& x) { return AtCoordinates(x.data()); };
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
