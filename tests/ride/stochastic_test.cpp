#include "ride/stochastic.h"

#include <gtest/gtest.h>

#include <cmath>

namespace dampsel::ride {
namespace {

struct Case {
  double rate_Nspm;
  char road_class;
  double speed_mps;
};

class ExactVersusTime : public ::testing::TestWithParam<Case> {};

// The paper's car, linear dampers; 600 s records (20 s lead-in left out).
// The synthesized road has exact amplitudes and random phases, so the only
// differences are the quadrature, the frequency grid and the integrator.
TEST_P(ExactVersusTime, AgreeWithinThreePercent) {
  const Case c = GetParam();
  sim::RideVehicle v;
  road::Iso8608 iso;
  iso.road_class = c.road_class;
  road::SamplingOptions s;
  s.speed_mps = c.speed_mps;
  s.duration_s = 620.0;
  const road::RoadSignal r = road::SynthesizeIso8608(iso, s, 2026);
  const RideMetrics time = EvaluateRide(v, sim::SimulateRide(v, sim::DamperForce::Linear(c.rate_Nspm), r), 20.0);
  const RideMetrics exact = ExactRidePath(v, iso, c.speed_mps).Evaluate(c.rate_Nspm);
  EXPECT_NEAR(time.comfort.aw_mps2 / exact.comfort.aw_mps2, 1.0, 0.03);
  EXPECT_NEAR(time.dlc / exact.dlc, 1.0, 0.03);
  EXPECT_NEAR(time.rel_rms_m / exact.rel_rms_m, 1.0, 0.03);
}

INSTANTIATE_TEST_SUITE_P(PapersCar, ExactVersusTime,
                         ::testing::Values(Case{370, 'B', 10}, Case{370, 'C', 30}, Case{1000, 'B', 30},
                                           Case{1000, 'C', 10}, Case{2000, 'B', 10}, Case{2000, 'C', 30},
                                           Case{370, 'B', 30}, Case{2000, 'C', 10}));

TEST(ExactPath, QuadratureHasConverged) {
  sim::RideVehicle v;
  road::Iso8608 iso;
  ExactPathOptions fine;
  fine.panels_per_decade = 256;
  const RideMetrics a = ExactRidePath(v, iso, 20.0).Evaluate(370.0),
                    b = ExactRidePath(v, iso, 20.0, fine).Evaluate(370.0);
  EXPECT_NEAR(a.comfort.aw_mps2 / b.comfort.aw_mps2, 1.0, 1e-4);
  EXPECT_NEAR(a.dlc / b.dlc, 1.0, 1e-4);
}

// Over a duration, the Gaussian record's VDV is aw·(3T)^¼ (E[a⁴] = 3σ⁴),
// and MTVV and the crest factor, which a spectrum does not define, are NaN.
TEST(ExactPath, EvaluateOverADurationGivesTheGaussianVdv) {
  const ExactRidePath path(sim::RideVehicle{}, road::Iso8608{}, 20.0);
  const RideMetrics m = path.EvaluateOver(370.0, 120.0);
  EXPECT_DOUBLE_EQ(m.comfort.aw_mps2, path.Evaluate(370.0).comfort.aw_mps2);
  EXPECT_NEAR(m.comfort.vdv_mps175, m.comfort.aw_mps2 * std::pow(360.0, 0.25), 1e-12);
  EXPECT_TRUE(std::isnan(m.comfort.mtvv_mps2));
  EXPECT_TRUE(std::isnan(m.comfort.crest_factor));
  EXPECT_THROW(path.EvaluateOver(370.0, 0.0), std::invalid_argument);
}

TEST(Linearization, LinearDamperIsItsOwnLinearization) {
  EXPECT_NEAR(EquivalentDampingRate(sim::DamperForce::Linear(1234.0), 0.07), 1234.0, 1e-9);
  // A branch-asymmetric linear damper averages its two rates.
  const damper::Curve c{damper::Branch({0.1, 1.0}, {100, 1000}), damper::Branch({0.1, 1.0}, {300, 3000})};
  EXPECT_NEAR(EquivalentDampingRate(sim::DamperForce::FromCurve(c), 0.1), 2000.0, 5.0);
}

TEST(Linearization, ConvergesOnADigressiveCurve) {
  sim::RideVehicle v;
  road::Iso8608 iso;
  const ExactRidePath path(v, iso, 20.0);
  std::vector<double> sp, f;
  for (double x = 0.01; x <= 1.0; x += 0.01) sp.push_back(x), f.push_back(4000.0 * x / (1.0 + 6.0 * x));
  const damper::Curve c{damper::Branch(sp, f), damper::Branch(sp, f)};
  const LinearizationSummary s = Linearize(path, sim::DamperForce::FromCurve(c));
  ASSERT_TRUE(s.converged);
  EXPECT_NEAR(EquivalentDampingRate(sim::DamperForce::FromCurve(c), s.damper_velocity_rms_mps), s.damper_rate_Nspm,
              1e-3 * s.damper_rate_Nspm);
  EXPECT_GT(s.damper_rate_Nspm, 4000.0 / (1.0 + 6.0));  // between the high-speed secant and the origin slope
  EXPECT_LT(s.damper_rate_Nspm, 4000.0);
}

TEST(ExactPath, RejectsBadScenarios) {
  sim::RideVehicle v;
  road::Iso8608 iso;
  EXPECT_THROW(ExactRidePath(v, iso, 0.0), std::invalid_argument);
  iso.band_high_cycpm = iso.band_low_cycpm / 2;
  EXPECT_THROW(ExactRidePath(v, iso, 20.0), std::invalid_argument);
  EXPECT_NEAR(GaussianLiftoffProbability(0.5), 2.275e-2, 1e-5);
  EXPECT_NEAR(GaussianLiftoffProbability(1.0 / 3.0), 1.350e-3, 1e-6);
  EXPECT_NEAR(GaussianLiftoffProbability(0.25), 3.167e-5, 1e-8);
}

}  // namespace
}  // namespace dampsel::ride
