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

namespace dampsel::rank {
namespace {

// The specification of the ideal damper: the target's own forces at the
// speeds, a band around them from curves within 2 % of its cost, and the
// cost of a supplier's ±10 %.
TEST(TargetSpec, BandHoldsTheTargetAndCurvesWithinItsCost) {
  const ScreeningEvaluator e(sim::RideVehicle{}, DefaultScenarios(), CostWeights{});
  const IdealDamperResult ideal = OptimizeIdealDamper(e, 370.0);
  const TargetSpecOptions o;
  const TargetSpec spec = SpecifyTarget(e, ideal, IdealDamperOptions{}, o, 2);
  const damper::Curve target = ideal.parameters.ToCurve();
  ASSERT_EQ(spec.speeds_mps, o.speeds_mps);
  for (std::size_t i = 0; i < spec.speeds_mps.size(); ++i) {
    EXPECT_DOUBLE_EQ(spec.compression_N[i], target.compression.At(spec.speeds_mps[i]).force_N);
    EXPECT_DOUBLE_EQ(spec.rebound_N[i], target.rebound.At(spec.speeds_mps[i]).force_N);
    EXPECT_LE(spec.compression_min_N[i], spec.compression_N[i]);
    EXPECT_GE(spec.compression_max_N[i], spec.compression_N[i]);
    EXPECT_LE(spec.rebound_min_N[i], spec.rebound_N[i]);
    EXPECT_GE(spec.rebound_max_N[i], spec.rebound_N[i]);
  }
  EXPECT_GT(spec.family_within_band, 0);
  EXPECT_EQ(spec.family_samples, spec.rounds * o.samples);
  EXPECT_GT(spec.compression_max_N.back(), spec.compression_min_N.back());  // a band, not a line
  // A narrower band lies inside the wider one.
  TargetSpecOptions narrow = o;
  narrow.band = 0.005;
  const TargetSpec tight = SpecifyTarget(e, ideal, IdealDamperOptions{}, narrow, 2);
  EXPECT_LT(tight.family_within_band, spec.family_within_band);
  ASSERT_EQ(spec.tolerance.size(), 4u);
  double worst = 0.0;
  for (const TargetSpec::Corner& c : spec.tolerance) {
    worst = std::max(worst, c.cost);
    EXPECT_NEAR(std::abs(c.compression_scale - 1.0), 0.1, 1e-12);
    EXPECT_NEAR(std::abs(c.rebound_scale - 1.0), 0.1, 1e-12);
  }
  EXPECT_EQ(spec.tolerance_worst_cost, worst);
  EXPECT_GT(worst, ideal.score.cost - 1e-3);  // the target is the optimum, within the optimizer's tolerance
}

TEST(TargetSpec, BadOptionsNameTheField) {
  const auto message = [](const TargetSpecOptions& o) {
    try {
      o.Validate();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  TargetSpecOptions o;
  o.speeds_mps = {0.1, 0.05};
  EXPECT_EQ(message(o).rfind("TargetSpecOptions::speeds_mps: 0.05 m/s must be", 0), 0u) << message(o);
  o = {};
  o.speeds_mps.clear();
  EXPECT_EQ(message(o).rfind("TargetSpecOptions::speeds_mps is empty", 0), 0u);
  o = {};
  o.band = 0.0;
  EXPECT_EQ(message(o), "TargetSpecOptions::band = 0: must be in (0, 1]");
  o = {};
  o.samples = 2;
  EXPECT_EQ(message(o).rfind("TargetSpecOptions::samples = 2", 0), 0u);
}

}  // namespace
}  // namespace dampsel::rank
