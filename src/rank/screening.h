// The first stage of ranking (issue: dampsel rank): every damper is scored
// on each scenario. Random roads use the exact stochastic path, each
// nonlinear curve replaced by its statistical linearization for that road
// and speed (ride/stochastic.h); a bump is deterministic and short, so it is
// simulated (3 s at 1 kHz, sim/ride_simulation.h), with the real curve.
// Costs are normalized by the vehicle's installed linear damper, so 1.0
// means "as delivered":
//
//   comfort index C = Σᵢ wᵢ·aw_i/aw_ref,i / Σᵢ wᵢ,   road index R = Σᵢ wᵢ·DLC_i/DLC_ref,i / Σᵢ wᵢ
//   J = (w_c·C + w_r·R) / (w_c + w_r)
//
// Constraints per random road: working space 3σ within the travel limit,
// and the Gaussian lift-off probability Φ(−1/DLC) below a limit; on a bump,
// the peak working space within the travel. On every scenario the curve may
// be used beyond its measured speeds for at most a share of the ride (the
// Gaussian probability of the linearized damper velocity on a random road,
// the share of simulated time on a bump): past it the ranking would rest on
// the extrapolation rule (damper/curve.h), not on the data. For the optimizer they enter as
// a quadratic penalty; the score reports which one is violated and by how
// much.
//
// Measured limits of the screening (tests/ride/linearization_catalogue_test):
// on the real curves aw is within 12 % and DLC within 7 % of the time domain,
// but the working space can be off by up to 86 %, so the travel constraint
// of the final candidates must be checked in the time domain.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "damper/adjustable.h"
#include "optimize/minimize.h"
#include "ride/stochastic.h"

namespace dampsel::rank {

struct Scenario {
  enum class Kind { kRandomRoad, kBump } kind = Kind::kRandomRoad;
  std::string name;
  road::Iso8608 road;                                // kRandomRoad
  double bump_height_m = 0.05, bump_length_m = 1.0;  // kBump: a cosine bump
  double speed_mps = 20.0;
  double weight = 1.0;
  /// The bump as a road record: 3 s at 1 kHz, the bump after 0.5 s.
  road::RoadSignal BumpSignal() const;
  /// The item ParseScenarios reads back: "iso8608:C@20*1", "bump:0.05@10*1".
  std::string ToSpec() const;
  /// f(), with an std::invalid_argument it throws (a road that cannot be
  /// made at this speed, say) prefixed by the scenario's name.
  template <class F>
  auto Named(F&& f) const {
    try {
      return f();
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument("scenario " + name + ": " + e.what());
    }
  }
};

/// The default ride test: roads production cars are built for, ISO 8608 B
/// at 30 m/s, C at 20 m/s and a 50 mm bump at 10 m/s, equally weighted.
/// ISO 8608 D (a poor road) is left out: at 10 m/s it takes 8 of the 11
/// shipped vehicles past their own limits as delivered (the paper's car
/// needs 80.2 mm of working space against 80 mm, the BMW E90 front lifts its
/// wheel 0.88 % of the time against 0.1 %), so every candidate would be
/// judged against a car that fails its own test. `iso8608:D@10` adds it.
/// tests/cli/ride_cli_test (PresetsAsDeliveredAreFeasible) holds every
/// preset without placeholder values to it.
inline constexpr const char* kDefaultScenarioSpec = "iso8608:B@30,iso8608:C@20,bump:0.05@10";
std::vector<Scenario> DefaultScenarios();  // ParseScenarios(kDefaultScenarioSpec)
/// "iso8608:B@30,iso8608:C@20*2,bump:0.05@10" (ISO class or bump height in
/// m, @ speed in m/s, optional *weight), or the name of a file holding one
/// such item per line (`#` comments). Throws std::invalid_argument naming
/// the item (and file:line) that is not understood, or that repeats an
/// earlier one (a weight says how much a scenario counts) unless
/// `allow_repeats` (a stored run's list, which an earlier dampsel let repeat).
std::vector<Scenario> ParseScenarios(const std::string& text, bool allow_repeats = false);

struct CostWeights {
  double comfort = 1.0, road_holding = 1.0;
  void Validate() const;  // >= 0, finite, not both zero
};

struct Constraints {
  double liftoff_probability_max = 1e-3;
  double extrapolated_fraction_max = 0.05;  // share of the ride beyond the curve's measured speeds
  void Validate() const;
};

struct ScenarioScore {
  double aw_mps2, dlc, rel_rms_m, liftoff_probability, linearized_rate_Nspm;  // rate: NaN on a bump
  bool linearization_converged;
  double rel_peak_m;  // 3σ on a random road, the simulated peak on a bump
  bool bump;
  double extrapolated_fraction;    // damper speed beyond the curve's measured range (probability or time share)
  double damper_velocity_rms_mps;  // of the linearized car on a random road, of the simulation on a bump
};

struct Score {
  double comfort_index = 0.0, road_index = 0.0;  // C and R above (1 = as delivered)
  double cost = 0.0;                             // normalized, without penalty
  double penalized = 0.0;                        // cost + penalty (what the optimizer minimizes)
  bool feasible = true;
  std::string violated;  // "working space (scenario …)" or "lift-off (scenario …)"
  double worst_violation = 0.0;
  double extrapolated_fraction = 0.0;  // the worst scenario's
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
  /// The same scenarios and constraints under other weights.
  ScreeningEvaluator WithWeights(CostWeights weights) const;
  const std::vector<Scenario>& scenarios() const { return scenarios_; }
  const CostWeights& weights() const { return weights_; }

 private:
  sim::RideVehicle vehicle_;
  std::vector<Scenario> scenarios_;
  CostWeights weights_;
  Constraints constraints_;
  std::vector<std::optional<ride::ExactRidePath>> paths_;  // random roads
  std::vector<road::RoadSignal> bumps_;                    // bumps (empty signal otherwise)
  std::vector<ride::RideMetrics> reference_;               // the installed damper
};

using OptimizerOptions = optimize::MinimizeOptions;

struct PositionResult {
  damper::AdjusterPosition position;    // the recommendation: realizable (on every adjuster's grid)
  damper::AdjusterPosition continuous;  // the optimizer's optimum over the continuous model, for information
  Score score;                          // at `position`
  bool adjuster_extrapolation = false;  // `position`'s curve leaves the measured envelope
  std::string best_measured;            // the best measured setting (label) and its score
  Score best_measured_score;
  int evaluations = 0;
  int starts = 0;
  optimize::MinimizeTermination termination = optimize::MinimizeTermination::kNoStart;  // of the best start
};

/// Minimizes the penalized cost over the adjusters' continuous ranges
/// (optimize/minimize.h), started from every measured setting: the cost over the
/// interpolated positions is smooth but need not be unimodal, and the
/// measured settings are the natural spread of starts. Unless
/// allow_adjuster_extrapolation, leaving the measured envelope is penalized
/// like a constraint. Then the realizable positions around the optimum and
/// every measured setting are evaluated, and from the best a descent over
/// the grid (one click of one adjuster at a time) goes on while it improves;
/// the best realizable position is recommended: inside the envelope (unless
/// allowed), feasible, least cost.
PositionResult OptimizeAdjusters(const damper::AdjustableDamper& damper, const ScreeningEvaluator& evaluator,
                                 const OptimizerOptions& options = {}, bool allow_adjuster_extrapolation = false);

/// The damper velocity [m/s] at the damper (MR·d rel/dt, central
/// differences) of the vehicle with `curve` over the bump scenario, one
/// sample per time step of the simulation the screening runs. Throws
/// std::invalid_argument when the scenario is not a bump.
std::vector<double> BumpDamperVelocity(const sim::RideVehicle& vehicle, const Scenario& bump,
                                       const damper::Curve& curve);

}  // namespace dampsel::rank
