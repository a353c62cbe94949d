#include "rank/screening.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <tuple>

#include "common/text.h"
#include "ride/metrics.h"
#include "road/road.h"

namespace dampsel::rank {

namespace {

std::string RandomRoadName(char cls, double speed_mps) {
  return std::string("ISO 8608 ") + cls + " at " + ToText(speed_mps) + " m/s";
}
std::string BumpName(double height_m, double speed_mps) {
  return ToText(1e3 * height_m) + " mm bump at " + ToText(speed_mps) + " m/s";
}

// One item "iso8608:C@20*2" or "bump:0.05@10"; `where` prefixes errors.
Scenario ParseScenario(const std::string& item, const std::string& where) {
  const auto colon = item.find(':'), at = item.find('@'), star = item.find('*');
  const std::string expected = " (expected iso8608:CLASS@SPEED[*WEIGHT] or bump:HEIGHT_M@SPEED[*WEIGHT])";
  if (colon == std::string::npos || at == std::string::npos || at < colon) {
    throw std::invalid_argument(where + "unknown scenario '" + item + "'" + expected);
  }
  const std::string kind = item.substr(0, colon), arg = item.substr(colon + 1, at - colon - 1);
  Scenario s;
  if (kind == "iso8608") {
    try {
      s.road.road_class = road::ParseIso8608Class(arg);
      s.road.Validate();
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(where + "'" + item + "': " + e.what());
    }
  } else if (kind == "bump") {
    const auto h = ParseDouble(arg);
    if (!h || !(*h > 0.0 && *h <= road::kMaxRoadHeight_m))
      throw std::invalid_argument(where + "'" + item + "': the bump height must be in (0, " +
                                  ToText(road::kMaxRoadHeight_m) + "] m");
    s.kind = Scenario::Kind::kBump;
    s.bump_height_m = *h;
  } else {
    throw std::invalid_argument(where + "unknown scenario '" + item + "'" + expected);
  }
  const auto speed = ParseDouble(item.substr(at + 1, star == std::string::npos ? std::string::npos : star - at - 1));
  const auto weight = star == std::string::npos ? std::optional<double>(1.0) : ParseDouble(item.substr(star + 1));
  if (!speed || !(*speed > 0.0))
    throw std::invalid_argument(where + "'" + item + "': the speed must be a number > 0 (m/s)");
  if (!weight || !(*weight >= 0.0))
    throw std::invalid_argument(where + "'" + item + "': the weight must be a number >= 0");
  s.speed_mps = *speed;
  s.weight = *weight;
  s.name = s.kind == Scenario::Kind::kBump ? BumpName(s.bump_height_m, s.speed_mps)
                                           : RandomRoadName(s.road.road_class, s.speed_mps);
  return s;
}

}  // namespace

road::RoadSignal Scenario::BumpSignal() const {
  return road::Bump(bump_height_m, bump_length_m, {speed_mps, 3.0, 1e-3});
}

std::string Scenario::ToSpec() const {
  std::string s = kind == Kind::kBump ? "bump:" + ToText(bump_height_m, 17) : std::string("iso8608:") + road.road_class;
  s += '@';
  s += ToText(speed_mps, 17);
  s += '*';
  s += ToText(weight, 17);
  return s;
}

std::vector<Scenario> DefaultScenarios() { return ParseScenarios(kDefaultScenarioSpec); }

std::vector<Scenario> ParseScenarios(const std::string& text, bool allow_repeats) {
  std::vector<Scenario> out;
  std::vector<std::string> items;  // as given, for the message on a repeat
  // `where` prefixes errors; `place` names the item for a later repeat of it.
  auto add = [&](const std::string& item, const std::string& where, const std::string& place) {
    Scenario s = ParseScenario(item, where);
    for (std::size_t i = 0; i < (allow_repeats ? 0 : out.size()); ++i) {
      const Scenario& e = out[i];
      if (e.kind == s.kind && e.road.road_class == s.road.road_class && e.bump_height_m == s.bump_height_m &&
          e.speed_mps == s.speed_mps) {
        throw std::invalid_argument(where + "'" + item + "' repeats " + items[i] + ": give each scenario once, " +
                                    "with a weight (*W) for how much it counts");
      }
    }
    out.push_back(std::move(s));
    items.push_back("'" + item + "' (" + place + ")");
  };
  if (std::ifstream in(text); in && text.find(':') == std::string::npos) {
    // A scenario file: one item per line.
    std::string line;
    for (int n = 1; std::getline(in, line); ++n) {
      if (n == 1) line = WithoutBom(line);
      RequireTextLine(text, n, line);
      line = Trim(line.substr(0, line.find('#')));
      if (!line.empty()) add(line, text + ":" + std::to_string(n) + ": ", "line " + std::to_string(n));
    }
    if (out.empty()) throw std::invalid_argument(text + ": no scenario in the file");
    return out;
  }
  std::stringstream ss(text);
  std::string item;
  for (int n = 1; std::getline(ss, item, ','); ++n) add(Trim(item), "--scenarios: ", "item " + std::to_string(n));
  if (out.empty()) throw std::invalid_argument("--scenarios: no scenario given");
  return out;
}

void CostWeights::Validate() const {
  if (!std::isfinite(comfort) || !std::isfinite(road_holding) || comfort < 0.0 || road_holding < 0.0) {
    throw std::invalid_argument("weights must be finite and >= 0, got comfort=" + ToText(comfort) +
                                ", road=" + ToText(road_holding));
  }
  if (comfort + road_holding <= 0.0) throw std::invalid_argument("weights are all zero: nothing to rank by");
}

void Constraints::Validate() const {
  if (!(liftoff_probability_max > 0.0 && liftoff_probability_max < 1.0)) {
    throw std::invalid_argument("lift-off probability limit must be in (0, 1)");
  }
  if (!(extrapolated_fraction_max >= 0.0 && extrapolated_fraction_max <= 1.0)) {
    throw std::invalid_argument("--max-extrapolation must be in [0, 1] (a share of the ride), got " +
                                ToText(extrapolated_fraction_max));
  }
}

ScreeningEvaluator::ScreeningEvaluator(const sim::RideVehicle& vehicle, std::vector<Scenario> scenarios,
                                       CostWeights weights, Constraints constraints)
    : vehicle_(vehicle), scenarios_(std::move(scenarios)), weights_(weights), constraints_(constraints) {
  vehicle_.Validate();
  weights_.Validate();
  constraints_.Validate();
  if (scenarios_.empty()) throw std::invalid_argument("no scenarios to rank on");
  double weight_sum = 0.0;
  for (const Scenario& s : scenarios_) weight_sum += s.weight;
  if (!(weight_sum > 0.0)) throw std::invalid_argument("the scenario weights are all zero: nothing to rank by");
  const double installed = vehicle_.car.suspension_damping_Nspm / (vehicle_.motion_ratio * vehicle_.motion_ratio);
  for (const Scenario& s : scenarios_) {
    if (!(s.weight >= 0.0) || !std::isfinite(s.weight))
      throw std::invalid_argument("scenario '" + s.name + "': weight must be >= 0");
    s.Named([&] {
      if (s.kind == Scenario::Kind::kBump) {
        paths_.emplace_back();
        bumps_.push_back(s.BumpSignal());
        reference_.push_back(ride::EvaluateRide(
            vehicle_, sim::SimulateRide(vehicle_, sim::DamperForce::Linear(installed), bumps_.back())));
      } else {
        paths_.emplace_back(std::in_place, vehicle_, s.road, s.speed_mps);
        bumps_.emplace_back();
        reference_.push_back(paths_.back()->Evaluate(installed));
      }
    });
  }
}

ScreeningEvaluator ScreeningEvaluator::WithWeights(CostWeights weights) const {
  weights.Validate();
  ScreeningEvaluator e = *this;
  e.weights_ = weights;
  return e;
}

Score ScreeningEvaluator::Evaluate(const damper::Curve& curve) const {
  return Evaluate(sim::DamperForce::FromCurve(curve, 401));
}

Score ScreeningEvaluator::Evaluate(const sim::DamperForce& damper) const {
  Score out;
  double total_weight = 0.0, penalty = 0.0;
  const double travel = std::min(vehicle_.travel_compression_m, vehicle_.travel_extension_m);
  for (std::size_t i = 0; i < scenarios_.size(); ++i) {
    // Constraints as relative excesses (> 0: violated); a bump has no lift-off constraint.
    std::array<std::pair<double, const char*>, 3> g{};
    ride::RideMetrics m;
    if (paths_[i]) {
      const ride::LinearizationSummary lin = ride::Linearize(*paths_[i], damper);
      m = paths_[i]->Evaluate(lin.damper_rate_Nspm);
      out.scenarios.push_back({m.comfort.aw_mps2, m.dlc, m.rel_rms_m, m.liftoff_probability, lin.damper_rate_Nspm,
                               lin.converged, 3.0 * m.rel_rms_m, false,
                               damper.ExtrapolatedProbability(lin.damper_velocity_rms_mps),
                               lin.damper_velocity_rms_mps});
      g[0] = {3.0 * m.rel_rms_m / travel - 1.0, "working space 3σ beyond the travel"};
      g[1] = {std::log10(std::max(m.liftoff_probability, 1e-300) / constraints_.liftoff_probability_max),
              "lift-off probability above its limit"};
    } else {
      m = ride::EvaluateRide(vehicle_, sim::SimulateRide(vehicle_, damper, bumps_[i]));
      out.scenarios.push_back({m.comfort.aw_mps2, m.dlc, m.rel_rms_m, m.liftoff_probability, NAN, true, m.rel_peak_m,
                               true, m.extrapolated_fraction, NAN});
      g[0] = {m.rel_peak_m / travel - 1.0, "peak working space beyond the travel"};
    }
    const double extrapolated = out.scenarios.back().extrapolated_fraction;
    out.extrapolated_fraction = std::max(out.extrapolated_fraction, extrapolated);
    if (constraints_.extrapolated_fraction_max < 1.0) {
      // A probability, so a log ratio like the lift-off constraint; a limit
      // of 0 allows none (any use beyond the data is a full violation).
      const double limit = constraints_.extrapolated_fraction_max;
      g[2] = {limit > 0.0 ? std::log10(std::max(extrapolated, 1e-300) / limit) : (extrapolated > 0.0 ? 1.0 : -1.0),
              "curve used beyond its measured speeds"};
    }
    const ride::RideMetrics& ref = reference_[i];
    const double w = scenarios_[i].weight;
    out.comfort_index += w * m.comfort.aw_mps2 / ref.comfort.aw_mps2;
    out.road_index += w * m.dlc / ref.dlc;
    total_weight += w;
    for (const auto& [excess, what] : g) {
      if (excess > 0.0) {
        penalty += 10.0 * excess * excess + excess;
        if (excess > out.worst_violation) {
          out.worst_violation = excess;
          out.violated = std::string(what) + " (" + scenarios_[i].name + ")";
        }
        out.feasible = false;
      }
    }
  }
  out.comfort_index /= total_weight;
  out.road_index /= total_weight;
  out.cost = (weights_.comfort * out.comfort_index + weights_.road_holding * out.road_index) /
             (weights_.comfort + weights_.road_holding);
  out.penalized = out.cost + penalty;
  return out;
}

namespace {

// The penalty for leaving the measured envelope by a ln-ratio e, shaped like
// the constraint penalties.
double EnvelopePenalty(double e) { return e > 0.0 ? 10.0 * e * e + e : 0.0; }

}  // namespace

PositionResult OptimizeAdjusters(const damper::AdjustableDamper& damper, const ScreeningEvaluator& evaluator,
                                 const OptimizerOptions& options, bool allow_adjuster_extrapolation) {
  const auto objective = [&](const damper::Curve& c) {
    return evaluator.Evaluate(c).penalized +
           (allow_adjuster_extrapolation ? 0.0 : EnvelopePenalty(damper.EnvelopeExcursion(c)));
  };
  const optimize::PositionSearch m = optimize::MinimizeOverPositions(damper, objective, options);
  if (!m.summary.IsSolutionUsable())
    throw std::runtime_error("adjuster optimization: every NLopt start failed (" + m.summary.Describe() + ")");
  PositionResult best;
  best.continuous = m.position;
  best.evaluations = m.summary.evaluations;
  best.starts = m.summary.starts;
  best.termination = m.summary.termination;
  // The realizable positions around the optimum, and every measured setting.
  std::vector<damper::AdjusterPosition> candidates = damper.RealizableNeighbours(m.position);
  const std::size_t neighbours = candidates.size();
  for (const damper::MeasuredSetting& s : damper.settings()) candidates.push_back(s.position);
  // Ordered by: inside the envelope (or allowed), feasible, penalized cost.
  auto key = [](bool extrapolation, const Score& s) { return std::tuple(extrapolation, !s.feasible, s.penalized); };
  std::set<damper::AdjusterPosition> seen;
  bool have = false, have_measured = false;
  // Evaluates `p` and keeps it when it beats the best; true when it did.
  const auto consider = [&](const damper::AdjusterPosition& p, std::size_t measured_index) {
    seen.insert(p);
    const damper::Curve curve = damper.At(p);
    const Score score = evaluator.Evaluate(curve);
    ++best.evaluations;
    const bool extrapolation = damper.LeavesEnvelope(curve);
    bool better = false;
    if (!have || key(extrapolation && !allow_adjuster_extrapolation, score) <
                     key(best.adjuster_extrapolation && !allow_adjuster_extrapolation, best.score)) {
      best.position = p;
      best.score = score;
      best.adjuster_extrapolation = extrapolation;
      have = better = true;
    }
    if (measured_index < damper.settings().size() &&
        (!have_measured || key(false, score) < key(false, best.best_measured_score))) {
      best.best_measured = damper.settings()[measured_index].label;
      best.best_measured_score = score;
      have_measured = true;
    }
    return better;
  };
  for (std::size_t i = 0; i < candidates.size(); ++i)
    consider(candidates[i], i >= neighbours ? i - neighbours : damper.settings().size());
  // Then a descent over the grid, one click of one adjuster at a time: when
  // the continuous optimum lies just past a constraint's boundary (the
  // penalty is soft there), the best feasible position can be several clicks
  // from it, beyond the positions around it.
  for (bool moved = true; moved;) {
    moved = false;
    const damper::AdjusterPosition from = best.position;
    for (const damper::AdjusterRange& r : damper.ranges()) {
      const auto at = std::lower_bound(r.grid.begin(), r.grid.end(), from.at(r.name) - 1e-9);
      for (const auto next : {at == r.grid.begin() ? r.grid.end() : at - 1, at == r.grid.end() ? at : at + 1}) {
        if (next == r.grid.end()) continue;
        damper::AdjusterPosition p = from;
        p[r.name] = *next;
        if (!seen.count(p)) moved = consider(p, damper.settings().size()) || moved;
      }
    }
  }
  return best;
}

std::vector<double> BumpDamperVelocity(const sim::RideVehicle& vehicle, const Scenario& bump,
                                       const damper::Curve& curve) {
  if (bump.kind != Scenario::Kind::kBump) throw std::invalid_argument("scenario " + bump.name + " is not a bump");
  const sim::RideTrace t = sim::SimulateRide(vehicle, sim::DamperForce::FromCurve(curve), bump.BumpSignal());
  const std::size_t n = t.rel_m.size();
  std::vector<double> v(n, 0.0);
  for (std::size_t i = 0; i < n && n > 1; ++i) {
    const std::size_t a = i == 0 ? 0 : i - 1, b = i + 1 == n ? n - 1 : i + 1;
    v[i] = vehicle.motion_ratio * (t.rel_m[b] - t.rel_m[a]) / (static_cast<double>(b - a) * t.time_step_s);
  }
  return v;
}

}  // namespace dampsel::rank
