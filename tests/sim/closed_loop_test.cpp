#include "sim/closed_loop.h"

#include <gtest/gtest.h>

#include <cmath>

namespace dampsel::sim {
namespace {

const model::QuarterCar kCar;

const lti::StateSpace& NominalController() {
  static const lti::StateSpace k =
      control::DesignImpedanceController(kCar, control::ImpedanceReference::Scaled(kCar, 1.0, 1.0))
          .synthesis.controller;
  return k;
}

struct PaperCase {
  double damping_scale, stiffness_scale, peak_fc_N, time_of_peak_s, rel_error;
};

class PaperStepTest : public ::testing::TestWithParam<PaperCase> {};

// Values of targets.md §1 (GNU Octave 7.3 + control 3.4): forces within 1 %,
// matching errors within 0.2 percentage points.
TEST_P(PaperStepTest, ReproducesTheIndependentComputation) {
  const PaperCase c = GetParam();
  const StepSummary s = Summarize(SimulateStep(
      kCar, control::ImpedanceReference::Scaled(kCar, c.damping_scale, c.stiffness_scale), NominalController(), {}));
  EXPECT_NEAR(s.peak_fc_N, c.peak_fc_N, 0.01 * c.peak_fc_N);
  EXPECT_NEAR(s.time_of_peak_fc_s, c.time_of_peak_s, 1.5e-3);
  EXPECT_NEAR(100.0 * s.rel_match_error, c.rel_error, 0.2);
}

INSTANTIATE_TEST_SUITE_P(Section5, PaperStepTest,
                         ::testing::Values(PaperCase{0.5, 1.0, 78.07, 0.021, 0.82},
                                           PaperCase{1.5, 1.0, 68.76, 0.020, 0.40},
                                           PaperCase{1.5, 1.5, 117.54, 0.030, 2.6}));

TEST(ClosedLoop, NominalReferenceNeedsNoActuatorForce) {
  // On the nominal reference RR = 0, so e stays 0 and F_c stays 0: the
  // controlled car is the passive car exactly.
  const StepResponse r =
      SimulateStep(kCar, control::ImpedanceReference::Scaled(kCar, 1.0, 1.0), NominalController(), {});
  const StepSummary s = Summarize(r);
  EXPECT_LT(s.peak_fc_N, 1e-8);
  EXPECT_LT(s.rel_match_error, 1e-9);
  EXPECT_LT(s.acc_match_error, 1e-9);
}

TEST(ClosedLoop, LoopIsStableAndHasSevenStates) {
  const lti::StateSpace loop =
      ImpedanceLoop(kCar, control::ImpedanceReference::Scaled(kCar, 0.5, 1.0), NominalController());
  EXPECT_EQ(loop.states(), 7);
  EXPECT_TRUE(lti::IsStable(loop));
  // At DC the deflection settles where the spring balances the step: 0.
  EXPECT_NEAR(lti::DcGain(loop)(kLoopRel, 0), 0.0, 1e-9);
}

TEST(ClosedLoop, ResultsDoNotDependOnTheSampleTime) {
  const auto ref = control::ImpedanceReference::Scaled(kCar, 1.5, 1.5);
  StepOptions coarse;
  coarse.time_step_s = 1e-3;
  StepOptions fine;
  fine.time_step_s = 1e-4;
  const StepResponse a = SimulateStep(kCar, ref, NominalController(), coarse);
  const StepResponse b = SimulateStep(kCar, ref, NominalController(), fine);
  for (std::size_t k = 0; k < a.t_s.size(); k += 37) {
    EXPECT_NEAR(a.rel_m[k], b.rel_m[10 * k], 1e-12);
    EXPECT_NEAR(a.fc_N[k], b.fc_N[10 * k], 1e-8);
  }
}

TEST(ClosedLoop, StepOptionsNameTheBadField) {
  StepOptions o;
  o.time_step_s = 0.0;
  EXPECT_THROW(o.Validate(), std::invalid_argument);
  o = {};
  o.duration_s = -1.0;
  EXPECT_THROW(o.Validate(), std::invalid_argument);
  o = {};
  o.height_m = INFINITY;
  EXPECT_THROW(o.Validate(), std::invalid_argument);
  o = {};
  o.time_step_s = 5.0;
  EXPECT_THROW(o.Validate(), std::invalid_argument);
}

}  // namespace
}  // namespace dampsel::sim

namespace dampsel::sim {
namespace {

// The linear two-dof loop with an ideal actuator and exact Bs, Ks is the
// passive car with B̄, K̄: the step response matches to rounding, where the
// paper's loop misses by a visible margin (the paper's "visual" match).
TEST(TwoDofLoop, IdealActuatorStepResponseIsThePassiveCar) {
  const model::QuarterCar car;
  const auto design = control::DesignImpedanceController(car, control::ImpedanceReference::Scaled(car, 1.0, 1.0));
  const auto ref = control::ImpedanceReference::Scaled(car, 4.0, 1.0);
  LoopOptions two;
  two.kind = ControllerKind::kTwoDof;
  const StepSummary s = Summarize(SimulateStep(car, ref, design.synthesis.controller, {}, two));
  const StepSummary p = Summarize(SimulateStep(car, ref, design.synthesis.controller, {}));
  EXPECT_LT(s.rel_match_error, 1e-6);
  EXPECT_LT(s.acc_match_error, 1e-6);
  EXPECT_GT(p.rel_match_error, 0.01);
}

// Margins of the loop broken at the actuator's command, with the 50 Hz
// actuator: stable with sensible margins for B̄ = 1000 and 3000 N·s/m, also
// with the assumed Bs or τ 20 % off; on the nominal reference the
// feedforward is zero and the margins are the paper's loop's.
TEST(TwoDofLoop, MarginsWithTheActuatorAndTwentyPercentModelErrors) {
  const model::QuarterCar car;
  const auto design = control::DesignImpedanceController(car, control::ImpedanceReference::Scaled(car, 1.0, 1.0));
  const double tau = 1.0 / (2.0 * M_PI * 50.0);
  LoopOptions paper;
  paper.actuator_time_constant_s = tau;
  LoopOptions two = paper;
  two.kind = ControllerKind::kTwoDof;
  const auto nominal = control::ImpedanceReference::Scaled(car, 1.0, 1.0);
  const LoopMargins mp = AnalyzeLoop(car, nominal, design.synthesis.controller, paper);
  const LoopMargins mt = AnalyzeLoop(car, nominal, design.synthesis.controller, two);
  EXPECT_NEAR(mt.phase_margin_deg, mp.phase_margin_deg, 1e-6);
  EXPECT_NEAR(mt.sensitivity_peak, mp.sensitivity_peak, 1e-9);
  for (double b : {1000.0, 3000.0}) {
    for (double bs_error : {-0.2, 0.0, 0.2}) {
      for (double tau_error : {-0.2, 0.0, 0.2}) {
        LoopOptions o = two;
        o.feedforward.installed_damping_Nspm = car.suspension_damping_Nspm * (1.0 + bs_error);
        o.feedforward.actuator_time_constant_s = tau * (1.0 + tau_error);
        const LoopMargins m = AnalyzeLoop(car, {b, car.suspension_stiffness_Npm}, design.synthesis.controller, o);
        EXPECT_TRUE(m.stable) << b << ' ' << bs_error << ' ' << tau_error;
        EXPECT_GT(m.phase_margin_deg, 30.0) << b << ' ' << bs_error << ' ' << tau_error;
        EXPECT_GT(m.gain_margin_dB, 15.0) << b << ' ' << bs_error << ' ' << tau_error;
        EXPECT_LT(m.sensitivity_peak, 2.0) << b << ' ' << bs_error << ' ' << tau_error;
      }
    }
  }
}

}  // namespace
}  // namespace dampsel::sim
