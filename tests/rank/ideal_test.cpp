#include "rank/ideal.h"

#include <gtest/gtest.h>

#include <cmath>

namespace dampsel::rank {
namespace {

TEST(IdealDamper, CurveIsTheBilinearShape) {
  const IdealDamperParameters p{1000.0, 2000.0, 0.1, 0.4};
  const damper::Curve c = p.ToCurve();
  EXPECT_NEAR(c.At(-0.05).force_N, -50.0, 1e-9);
  EXPECT_NEAR(c.At(0.1).force_N, 200.0, 1e-9);
  EXPECT_NEAR(c.At(1.0).force_N, 200.0 + 0.4 * 2000.0 * 0.9, 1e-6);
  EXPECT_NEAR(c.At(-1.5).force_N, -(100.0 + 0.4 * 1000.0 * 1.4), 1e-6);
}

// The family holds every linear damper (equal rates, ratio 1), so its
// optimum can be no worse than the best linear one found by brute force.
TEST(IdealDamper, NoWorseThanTheBestLinearDamper) {
  const ScreeningEvaluator e(sim::RideVehicle{}, DefaultScenarios(), CostWeights{});
  double best_linear = INFINITY;
  for (double c = 200.0; c <= 3000.0; c *= 1.02)
    best_linear = std::min(best_linear, e.Evaluate(sim::DamperForce::Linear(c)).penalized);
  const IdealDamperResult r = OptimizeIdealDamper(e, 370.0);
  RecordProperty("ideal_cost", std::to_string(r.score.penalized));
  RecordProperty("best_linear_cost", std::to_string(best_linear));
  EXPECT_LE(r.score.penalized, best_linear * (1.0 + 1e-3));
  EXPECT_GT(r.evaluations, 10);
  EXPECT_NE(r.termination, optimize::MinimizeTermination::kNoStart);  // a start finished, with NLopt's result
  EXPECT_NE(r.termination, optimize::MinimizeTermination::kFailure);
  const auto& p = r.parameters;
  EXPECT_GE(p.knee_speed_mps, IdealDamperOptions{}.min_knee_mps);
  EXPECT_LE(p.high_speed_ratio, 1.0);
}

TEST(IdealDamper, BadOptionsAreErrors) {
  const ScreeningEvaluator e(sim::RideVehicle{}, DefaultScenarios(), CostWeights{});
  IdealDamperOptions o;
  o.max_damping_Nspm = 50.0;
  EXPECT_THROW(OptimizeIdealDamper(e, 370.0, o), std::invalid_argument);
  EXPECT_THROW(OptimizeIdealDamper(e, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace dampsel::rank
