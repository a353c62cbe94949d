// The first stage of ranking (issue: dampsel rank): every damper is scored
// on the random-road scenarios with the exact stochastic path, each
// nonlinear curve replaced by its statistical linearization for that road
// and speed (ride/stochastic.h). Costs are normalized by the vehicle's
// installed linear damper, so 1.0 means "as delivered":
//
//   J = Σᵢ wᵢ·(w_c·aw_i/aw_ref,i + w_r·DLC_i/DLC_ref,i) / (Σᵢ wᵢ·(w_c + w_r))
//
// Constraints per scenario: working space 3σ within the travel limit, and
// the Gaussian lift-off probability Φ(−1/DLC) below a limit. For the
// optimizer they enter as a quadratic penalty; the score reports which one
// is violated and by how much.
//
// Measured limits of the screening (tests/ride/linearization_catalogue_test):
// on the real curves aw is within 12 % and DLC within 7 % of the time domain,
// but the working space can be off by up to 86 %, so the travel constraint
// of the final candidates must be checked in the time domain.
#pragma once

#include <string>
#include <vector>

#include "damper/adjustable.h"
#include "ride/stochastic.h"

namespace dampsel::rank {

struct Scenario {
  std::string name;
  road::Iso8608 road;
  double speed_mps = 20.0;
  double weight = 1.0;
};

/// ISO 8608 B at 30 m/s, C at 20 m/s, D at 10 m/s, equally weighted.
std::vector<Scenario> DefaultRandomRoadScenarios();
/// "iso8608:B@30,iso8608:C@20*2" (class @ speed in m/s, optional *weight).
/// Throws std::invalid_argument naming the scenario that is not understood.
std::vector<Scenario> ParseScenarios(const std::string& text);

struct CostWeights {
  double comfort = 1.0, road_holding = 1.0;
  void Validate() const;  // >= 0, finite, not both zero
};

struct Constraints {
  double liftoff_probability_max = 1e-3;
  void Validate() const;
};

struct ScenarioScore {
  double aw_mps2, dlc, rel_rms_m, liftoff_probability, linearized_rate_Nspm;
  bool linearization_converged;
};

struct Score {
  double cost = 0.0;       // normalized, without penalty
  double penalized = 0.0;  // cost + penalty (what the optimizer minimizes)
  bool feasible = true;
  std::string violated;    // "working space (scenario …)" or "lift-off (scenario …)"
  double worst_violation = 0.0;
  std::vector<ScenarioScore> scenarios;
};

class ScreeningEvaluator {
 public:
  /// Throws std::invalid_argument for an empty scenario list, bad weights,
  /// constraints, vehicle or scenario.
  ScreeningEvaluator(const sim::RideVehicle& vehicle, std::vector<Scenario> scenarios, CostWeights weights,
                     Constraints constraints = {});
  Score Evaluate(const sim::DamperForce& damper) const;
  Score Evaluate(const damper::Curve& curve) const;  // tabulated for the integrals
  const std::vector<Scenario>& scenarios() const { return scenarios_; }

 private:
  sim::RideVehicle vehicle_;
  std::vector<Scenario> scenarios_;
  CostWeights weights_;
  Constraints constraints_;
  std::vector<ride::ExactRidePath> paths_;
  std::vector<ride::RideMetrics> reference_;  // the installed damper
};

struct OptimizerOptions {
  int max_evaluations_per_start = 150;
  double relative_tolerance = 1e-4;
  void Validate() const;
};

struct PositionResult {
  damper::AdjusterPosition position;
  Score score;
  int evaluations = 0;
  int starts = 0;
  std::string termination;  // NLopt's result of the best start
};

/// Minimizes the penalized cost over the adjusters' continuous ranges with
/// NLopt's BOBYQA (derivative-free, bound-constrained, quadratic models),
/// started from every measured setting: the cost over the interpolated
/// positions is smooth but need not be unimodal, and the measured settings
/// are the natural spread of starts.
PositionResult OptimizeAdjusters(const damper::AdjustableDamper& damper, const ScreeningEvaluator& evaluator,
                                 const OptimizerOptions& options = {});

}  // namespace dampsel::rank
