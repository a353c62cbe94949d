#include "rig/match.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "common/text.h"
#include "damper/adjustable.h"
#include "optimize/minimize.h"

namespace dampsel::rig {

void MatchOptions::Validate() const {
  if (!(motion_ratio > 0.0) || !std::isfinite(motion_ratio))
    throw std::invalid_argument("--motion-ratio must be finite and > 0");
  if (grid_points < 5) throw std::invalid_argument("match: at least 5 grid points");
  if (top < 1) throw std::invalid_argument("--top must be >= 1, got " + std::to_string(top));
  if (!(max_relative_distance > 0.0)) throw std::invalid_argument("match: max_relative_distance must be > 0");
}

VelocityWeights WeightsOf(const ReferenceFit& fit, int grid_points) {
  std::vector<double> v = fit.reference_velocity_mps;
  if (v.size() < 2) throw std::invalid_argument("match: the fit has no reference velocities");
  std::sort(v.begin(), v.end());
  auto quantile = [&](double q) { return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))]; };
  double lo = quantile(0.005), hi = quantile(0.995);
  if (!(hi > lo)) hi = lo + 1e-3;
  VelocityWeights w;
  const double step = (hi - lo) / (grid_points - 1);
  for (int i = 0; i < grid_points; ++i) w.velocity_mps.push_back(lo + step * i);
  w.weight.assign(static_cast<std::size_t>(grid_points), 0.0);
  double total = 0.0;
  for (double x : v) {
    if (x < lo - 0.5 * step || x > hi + 0.5 * step) continue;
    const auto i =
        static_cast<std::size_t>(std::clamp(std::lround((x - lo) / step), 0L, static_cast<long>(grid_points - 1)));
    w.weight[i] += 1.0;
    total += 1.0;
  }
  for (double& x : w.weight) x /= total;
  return w;
}

namespace {

struct Distance {
  double rms_N, max_N, extrapolated;
  std::vector<double> wheel_force_N;
  std::vector<bool> extrapolated_at;
};

Distance DistanceOf(const damper::Curve& curve, const ReferenceFit& fit, const VelocityWeights& g, double mr) {
  Distance d{0.0, 0.0, 0.0, {}, {}};
  for (std::size_t i = 0; i < g.velocity_mps.size(); ++i) {
    const double v = g.velocity_mps[i];
    const auto at = curve.At(mr * v);
    const double diff = mr * at.force_N - fit.DamperForce(v);
    d.rms_N += g.weight[i] * diff * diff;
    d.max_N = std::max(d.max_N, std::abs(diff));
    if (at.extrapolated) d.extrapolated += g.weight[i];
    d.wheel_force_N.push_back(mr * at.force_N);
    d.extrapolated_at.push_back(at.extrapolated);
  }
  d.rms_N = std::sqrt(d.rms_N);
  return d;
}

}  // namespace

MatchResult MatchDampers(const std::vector<damper::CatalogueDamper>& dampers, const ReferenceFit& fit,
                         const MatchOptions& options) {
  options.Validate();
  MatchResult out;
  out.grid = WeightsOf(fit, options.grid_points);
  for (std::size_t i = 0; i < out.grid.velocity_mps.size(); ++i) {
    const double f = fit.DamperForce(out.grid.velocity_mps[i]);
    out.reference_rms_force_N += out.grid.weight[i] * f * f;
  }
  out.reference_rms_force_N = std::sqrt(out.reference_rms_force_N);
  const double mr = options.motion_ratio;
  auto candidate = [&](const DamperId id, const std::string& name, const std::string& setting, bool optimized,
                       const damper::Curve& c) {
    Distance d = DistanceOf(c, fit, out.grid, mr);
    MatchCandidate m{id,
                     name,
                     setting,
                     optimized,
                     d.rms_N,
                     d.rms_N / std::max(out.reference_rms_force_N, 1e-12),
                     d.max_N,
                     d.extrapolated,
                     std::move(d.wheel_force_N),
                     std::move(d.extrapolated_at)};
    out.candidates.push_back(std::move(m));
  };
  for (const damper::CatalogueDamper& d : dampers) {
    ++out.dampers;
    for (const auto& m : d.measured) {
      candidate(d.id, d.name, m.label, false, m.curve);
      ++out.settings;
    }
    // Settings that do not form sweeps were matched one by one above.
    const std::optional<damper::AdjustableDamper>& adj = d.adjustable;
    if (!adj) continue;
    const optimize::PositionSearch s = optimize::MinimizeOverPositions(
        *adj, [&](const damper::Curve& c) { return DistanceOf(c, fit, out.grid, mr).rms_N; }, {});
    if (!s.summary.IsSolutionUsable()) {  // as rank's adjuster optimization: not a silent gap in the list
      throw std::runtime_error("match: the position search of damper " + std::to_string(d.id.value) + " (" + d.name +
                               ") failed in every NLopt start (" + s.summary.Describe() + ")");
    }
    // The nearest realizable position around the optimum that stays inside
    // the measured envelope (a measured setting is always a candidate above).
    std::optional<damper::AdjusterPosition> best;
    double best_rms = INFINITY;
    for (const auto& p : adj->RealizableNeighbours(s.position)) {
      if (adj->MeasuredAt(p)) continue;
      const damper::Curve curve = adj->At(p);
      if (adj->LeavesEnvelope(curve)) continue;
      const double rms = DistanceOf(curve, fit, out.grid, mr).rms_N;
      if (rms < best_rms) best_rms = rms, best = p;
    }
    if (best) candidate(d.id, d.name, damper::FormatPosition(*best, adj->ranges()), true, adj->At(*best));
  }
  std::sort(out.candidates.begin(), out.candidates.end(),
            [](const MatchCandidate& a, const MatchCandidate& b) { return a.distance_N < b.distance_N; });
  if (out.candidates.size() > static_cast<std::size_t>(options.top))
    out.candidates.resize(static_cast<std::size_t>(options.top));
  out.max_relative_distance = options.max_relative_distance;
  out.matched = !out.candidates.empty() && out.candidates.front().relative_distance <= options.max_relative_distance;
  return out;
}

}  // namespace dampsel::rig
