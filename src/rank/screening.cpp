#include "rank/screening.h"

#include <nlopt.hpp>

#include <algorithm>

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "common/text.h"

namespace dampsel::rank {

std::vector<Scenario> DefaultRandomRoadScenarios() {
  std::vector<Scenario> s;
  for (auto [cls, speed] : {std::pair{'B', 30.0}, {'C', 20.0}, {'D', 10.0}}) {
    Scenario x;
    x.name = std::string("ISO 8608 ") + cls + " at " + ToText(speed) + " m/s";
    x.road.road_class = cls;
    x.speed_mps = speed;
    s.push_back(x);
  }
  return s;
}

std::vector<Scenario> ParseScenarios(const std::string& text) {
  std::vector<Scenario> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    const auto at = item.find('@'), star = item.find('*');
    const std::string road = item.substr(0, at);
    if (at == std::string::npos || road.rfind("iso8608:", 0) != 0 || road.size() != 9) {
      throw std::invalid_argument("--scenarios: unknown scenario '" + item + "' (expected iso8608:CLASS@SPEED[*WEIGHT])");
    }
    Scenario s;
    s.road.road_class = road[8];
    s.road.Validate();
    const auto speed = ParseDouble(item.substr(at + 1, star == std::string::npos ? std::string::npos : star - at - 1));
    const auto weight = star == std::string::npos ? std::optional<double>(1.0) : ParseDouble(item.substr(star + 1));
    if (!speed || !(*speed > 0.0)) throw std::invalid_argument("--scenarios: '" + item + "': the speed must be a number > 0 (m/s)");
    if (!weight || !(*weight >= 0.0)) throw std::invalid_argument("--scenarios: '" + item + "': the weight must be a number >= 0");
    s.speed_mps = *speed;
    s.weight = *weight;
    s.name = std::string("ISO 8608 ") + s.road.road_class + " at " + ToText(s.speed_mps) + " m/s";
    out.push_back(s);
  }
  if (out.empty()) throw std::invalid_argument("--scenarios: no scenario given");
  return out;
}

void CostWeights::Validate() const {
  if (!std::isfinite(comfort) || !std::isfinite(road_holding) || comfort < 0.0 || road_holding < 0.0) {
    throw std::invalid_argument("weights must be finite and >= 0, got comfort=" + ToText(comfort) + ", road=" + ToText(road_holding));
  }
  if (comfort + road_holding <= 0.0) throw std::invalid_argument("weights are all zero: nothing to rank by");
}

void Constraints::Validate() const {
  if (!(liftoff_probability_max > 0.0 && liftoff_probability_max < 1.0)) {
    throw std::invalid_argument("lift-off probability limit must be in (0, 1)");
  }
}

void OptimizerOptions::Validate() const {
  if (max_evaluations_per_start < 4) throw std::invalid_argument("optimizer: at least 4 evaluations per start");
  if (!(relative_tolerance > 0.0)) throw std::invalid_argument("optimizer: tolerance must be > 0");
}

ScreeningEvaluator::ScreeningEvaluator(const sim::RideVehicle& vehicle, std::vector<Scenario> scenarios, CostWeights weights,
                                       Constraints constraints)
    : vehicle_(vehicle), scenarios_(std::move(scenarios)), weights_(weights), constraints_(constraints) {
  vehicle_.Validate();
  weights_.Validate();
  constraints_.Validate();
  if (scenarios_.empty()) throw std::invalid_argument("no scenarios to rank on");
  const double installed = vehicle_.car.suspension_damping_Nspm / (vehicle_.motion_ratio * vehicle_.motion_ratio);
  for (const Scenario& s : scenarios_) {
    if (!(s.weight >= 0.0) || !std::isfinite(s.weight)) throw std::invalid_argument("scenario '" + s.name + "': weight must be >= 0");
    paths_.emplace_back(vehicle_, s.road, s.speed_mps);
    reference_.push_back(paths_.back().Evaluate(installed));
  }
}

Score ScreeningEvaluator::Evaluate(const damper::Curve& curve) const {
  return Evaluate(sim::DamperForce::FromCurve(curve, 401));
}

Score ScreeningEvaluator::Evaluate(const sim::DamperForce& damper) const {
  Score out;
  double total_weight = 0.0, penalty = 0.0;
  const double wsum = weights_.comfort + weights_.road_holding;
  for (std::size_t i = 0; i < scenarios_.size(); ++i) {
    const ride::LinearizationSummary lin = ride::Linearize(paths_[i], damper);
    const ride::RideMetrics m = paths_[i].Evaluate(lin.damper_rate_Nspm);
    const ride::RideMetrics& ref = reference_[i];
    const double w = scenarios_[i].weight;
    out.cost += w * (weights_.comfort * m.comfort.aw_mps2 / ref.comfort.aw_mps2 + weights_.road_holding * m.dlc / ref.dlc) / wsum;
    total_weight += w;
    out.scenarios.push_back({m.comfort.aw_mps2, m.dlc, m.rel_rms_m, m.liftoff_probability, lin.damper_rate_Nspm, lin.converged});
    // Constraints as relative excesses.
    const double travel = std::min(vehicle_.travel_compression_m, vehicle_.travel_extension_m);
    const double g_travel = 3.0 * m.rel_rms_m / travel - 1.0;
    const double g_lift = std::log10(std::max(m.liftoff_probability, 1e-300) / constraints_.liftoff_probability_max);
    for (const auto& [g, what] : {std::pair{g_travel, "working space 3σ beyond the travel"}, {g_lift, "lift-off probability above its limit"}}) {
      if (g > 0.0) {
        penalty += 10.0 * g * g + g;
        if (g > out.worst_violation) {
          out.worst_violation = g;
          out.violated = std::string(what) + " (" + scenarios_[i].name + ")";
        }
        out.feasible = false;
      }
    }
  }
  out.cost /= total_weight;
  out.penalized = out.cost + penalty;
  return out;
}

PositionResult OptimizeAdjusters(const damper::AdjustableDamper& damper, const ScreeningEvaluator& evaluator,
                                 const OptimizerOptions& options) {
  options.Validate();
  const auto& ranges = damper.ranges();
  const unsigned n = static_cast<unsigned>(ranges.size());
  std::vector<double> lb, ub;
  lb.reserve(n);
  ub.reserve(n);
  for (const auto& r : ranges) lb.push_back(r.min), ub.push_back(r.max);
  struct Context {
    const damper::AdjustableDamper* damper;
    const ScreeningEvaluator* evaluator;
    const std::vector<damper::AdjusterRange>* ranges;
    int evaluations;
  } ctx{&damper, &evaluator, &ranges, 0};
  auto position_of = [&](const std::vector<double>& x) {
    damper::AdjusterPosition p;
    for (unsigned i = 0; i < n; ++i) p[ranges[i].name] = std::clamp(x[i], lb[i], ub[i]);
    return p;
  };
  auto objective = [](unsigned dim, const double* x, double* grad, void* data) -> double {
    (void)grad;  // derivative-free
    auto* c = static_cast<Context*>(data);
    damper::AdjusterPosition p;
    for (unsigned i = 0; i < dim; ++i) p[(*c->ranges)[i].name] = std::clamp(x[i], (*c->ranges)[i].min, (*c->ranges)[i].max);
    ++c->evaluations;
    return c->evaluator->Evaluate(c->damper->At(p)).penalized;
  };
  PositionResult best;
  best.score.penalized = INFINITY;
  for (const damper::MeasuredSetting& start : damper.settings()) {
    std::vector<double> x(n);
    for (unsigned i = 0; i < n; ++i) x[i] = start.position.at(ranges[i].name);
    nlopt::opt opt(nlopt::LN_BOBYQA, n);
    opt.set_lower_bounds(lb);
    opt.set_upper_bounds(ub);
    opt.set_min_objective(objective, &ctx);
    opt.set_xtol_rel(options.relative_tolerance);
    opt.set_maxeval(options.max_evaluations_per_start);
    std::vector<double> step;
    for (unsigned i = 0; i < n; ++i) step.push_back(0.1 * (ub[i] - lb[i]));
    opt.set_initial_step(step);
    double f = INFINITY;
    std::string termination;
    try {
      const nlopt::result r = opt.optimize(x, f);
      termination = r == nlopt::MAXEVAL_REACHED ? "max_evaluations" : r == nlopt::XTOL_REACHED ? "x_tolerance"
                    : r == nlopt::FTOL_REACHED ? "f_tolerance" : "success";
    } catch (const nlopt::roundoff_limited&) {
      termination = "roundoff_limited";  // the best point found so far is still in x
      f = objective(n, x.data(), nullptr, &ctx);
    } catch (const std::runtime_error& e) {
      termination = std::string("failure: ") + e.what();
      continue;
    }
    ++best.starts;
    if (f < best.score.penalized) {
      best.position = position_of(x);
      best.score = evaluator.Evaluate(damper.At(best.position));
      best.termination = termination;
    }
  }
  best.evaluations = ctx.evaluations;
  if (best.starts == 0) throw std::runtime_error("adjuster optimization: every NLopt start failed");
  return best;
}

}  // namespace dampsel::rank
