#include "verify/emulation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>

#include "control/impedance.h"
#include "sim/closed_loop.h"

namespace dampsel::verify {
namespace {

using sim::ControllerKind;
using sim::DamperForce;
using sim::RideTrace;
using sim::RideVehicle;
using sim::StepOptions;
using sim::StepResponse;

const lti::StateSpace& Feedback() {
  static const model::QuarterCar car;
  static const lti::StateSpace k =
      control::DesignImpedanceController(car, control::ImpedanceReference::Scaled(car, 1.0, 1.0)).synthesis.controller;
  return k;
}

EmulationController Controller(ControllerKind kind = ControllerKind::kPaper) {
  EmulationController c;
  c.kind = kind;
  c.feedback = Feedback();
  return c;
}

// The shape of the USC dyno's stiffest setting (t1_2_2_24_24: 430 N of
// compression within 0.02 m/s), which the lead ratio's search is tested on.
damper::Curve UscStiffestShape() {
  return {damper::Branch({0.005, 0.01, 0.02, 0.05, 0.1}, {80, 263, 426, 460, 489}),
          damper::Branch({0.005, 0.01, 0.02, 0.05, 0.1}, {53, 87, 118, 135, 156})};
}

// 10 s of ISO 8608 class D at 10 m/s, sampled at 1 kHz.
road::RoadSignal IsoDAt10(uint64_t seed) {
  road::Iso8608 d;
  d.road_class = 'D';
  return road::SynthesizeIso8608(d, {10.0, 10.0, 1e-3}, seed);
}

// A linear candidate (B̄ = 0.5·Bs, K̄ = Ks) on the 10 mm step: the nonlinear
// emulation loop with an ideal actuator is the linear loop of the paper's
// section 5, so it must give its trace and its 78.07 N peak.
TEST(Emulation, LinearCandidateAgreesWithTheLinearClosedLoop) {
  const RideVehicle v;
  road::SamplingOptions s;
  s.speed_mps = 1.0;
  s.duration_s = 2.0;
  s.time_step_s = 1e-3;
  EmulationOptions o;
  o.actuator.bandwidth_hz = 0.0;  // ideal
  const EmulationResult e = Emulate(v, DamperForce::Linear(185.0), Controller(), road::Step(0.01, s), o);
  StepOptions step;
  step.time_step_s = 1e-3;
  const StepResponse lin =
      sim::SimulateStep(v.car, control::ImpedanceReference::Scaled(v.car, 0.5, 1.0), Feedback(), step);
  double worst = 0.0, scale = 0.0;
  for (std::size_t k = 0; k < lin.rel_m.size(); ++k) {
    worst = std::max(worst, std::abs(e.emulated.rel_m[k] - lin.rel_m[k]));
    scale = std::max(scale, std::abs(lin.rel_m[k]));
  }
  EXPECT_LT(worst / scale, 1e-4);
  EXPECT_NEAR(e.peak_force_N, sim::Summarize(lin).peak_fc_N, 0.01 * 78.07);
  EXPECT_LT(e.rel_error_pct, 2.0);  // against the passive car with B̄ installed
  EXPECT_TRUE(e.emulatable);
}

TEST(Emulation, NonlinearCandidateOnARoughRoadAndTheLimits) {
  RideVehicle v;
  const damper::Curve c{damper::Branch({0.02, 0.1, 0.3}, {60, 150, 300}),
                        damper::Branch({0.02, 0.1, 0.3}, {40, 110, 250})};
  road::Iso8608 iso;
  road::SamplingOptions s;
  s.speed_mps = 20.0;
  s.duration_s = 10.0;
  const road::RoadSignal r = road::SynthesizeIso8608(iso, s, 3);
  const EmulationResult e = Emulate(v, DamperForce::FromCurve(c), Controller(), r);
  EXPECT_TRUE(e.emulatable) << e.limit_broken;
  EXPECT_LT(e.accel_error_pct, 25.0);
  EXPECT_LT(e.rel_error_pct, 10.0);
  EmulationOptions weak;
  weak.actuator.force_limit_N = 5.0;
  const EmulationResult w = Emulate(v, DamperForce::FromCurve(c), Controller(), r, weak);
  EXPECT_FALSE(w.emulatable);
  EXPECT_NE(w.limit_broken.find("force limit"), std::string::npos);
  RecordProperty("accel_error_pct", std::to_string(e.accel_error_pct));
  RecordProperty("rel_error_pct", std::to_string(e.rel_error_pct));
  RecordProperty("peak_force_N", std::to_string(e.peak_force_N));
}

// The installed damper is what the test vehicle already has: the actuator
// stays idle and the emulation error is zero, also on a 50 mm bump at
// 10 m/s where the passive car's wheel leaves the ground (the reference
// uses the plant's linear tyre, so lift-off is not counted as an emulation
// error; the passive ride judges contact).
TEST(Emulation, InstalledDamperIsEmulatedExactlyEvenWhereTheWheelLiftsOff) {
  const RideVehicle v;
  const road::RoadSignal bump = road::Bump(0.05, 1.0, {10.0, 3.0, 1e-3});
  const RideTrace passive = sim::SimulateRide(v, DamperForce::Linear(v.car.suspension_damping_Nspm), bump);
  ASSERT_NE(std::count(passive.in_contact.begin(), passive.in_contact.end(), 0), 0);  // it does lift off
  EmulationOptions o;
  o.actuator.bandwidth_hz = 0.0;
  const EmulationResult e = Emulate(v, DamperForce::Linear(v.car.suspension_damping_Nspm), Controller(), bump, o);
  EXPECT_LT(e.peak_force_N, 1e-6);
  EXPECT_LT(e.accel_error_pct, 0.01);
  EXPECT_LT(e.rel_error_pct, 0.01);
}

TEST(Emulation, InverseOfAFlatCurveStillInverts) {
  const damper::Curve flat{damper::Branch({0.1, 0.2}, {100, 100}), damper::Branch({0.1, 0.2}, {100, 100})};
  const DamperForce d = DamperForce::FromCurve(flat);
  const InverseDamper inv(d, 1.0);
  for (double f : {-80.0, -20.0, 5.0, 50.0, 99.0}) EXPECT_NEAR(d(inv.Velocity(f)), f, 0.5) << f;
  EXPECT_GT(inv.Velocity(101.0), inv.Velocity(100.5));  // the flat top still inverts, at the floor slope
}

// The hinted lookup the emulation loop uses finds the segment the plain one
// does, bit for bit, along a seeded walk of small steps (the loop's case),
// jumps, forces beyond both ends of the table, infinities and NaN.
TEST(Emulation, InverseWithAHintAgreesWithTheFreshLookup) {
  const damper::Curve c{damper::Branch({0.02, 0.1, 0.3}, {60, 150, 300}),
                        damper::Branch({0.02, 0.1, 0.3}, {40, 110, 250})};
  const InverseDamper inv(DamperForce::FromCurve(c), 1.3);
  std::mt19937_64 rng(7);
  std::normal_distribution<double> step(0.0, 2.0);
  std::uniform_real_distribution<double> jump(-3000.0, 3000.0);
  std::size_t hint = 0;
  double f = 0.0;
  for (int i = 0; i < 20000; ++i) {
    f = i % 500 == 0 ? jump(rng) : f + step(rng);
    ASSERT_EQ(inv.Velocity(f, hint), inv.Velocity(f)) << "force " << f << " at " << i;
  }
  const double inf = std::numeric_limits<double>::infinity();
  for (double g : {-1e9, 1e9, -inf, inf, 0.0, -inf, 1e-3}) {
    ASSERT_EQ(inv.Velocity(g, hint), inv.Velocity(g)) << g;
  }
  EXPECT_TRUE(std::isnan(inv.Velocity(NAN, hint)));
  EXPECT_EQ(inv.Velocity(12.5, hint), inv.Velocity(12.5));  // the hint still valid after NaN
}

}  // namespace
}  // namespace dampsel::verify

namespace dampsel::verify {
namespace {

// Issue 11's targets on linear references: ISO 8608 C at 20 m/s for 200 s,
// K̄ = Ks, the 50 Hz actuator. The paper's controller keeps its figures
// (4.41 % / 2.39 % and 19.92 % / 8.26 %, checked by an Octave model and a
// separate time-domain model); the two-dof one must reach 1 % / 0.5 % and
// 2.5 % / 1 %.
TEST(Emulation, TwoDofEmulatesLinearReferencesWithinTheTargets) {
  const RideVehicle v;
  const road::RoadSignal r = road::SynthesizeIso8608(road::Iso8608{}, {20.0, 200.0, 1e-3}, 1);
  struct Case {
    double damping_Nspm, paper_accel_pct, paper_rel_pct, accel_max_pct, rel_max_pct;
  };
  for (const Case& c : {Case{1000.0, 4.407, 2.385, 1.0, 0.5}, Case{3000.0, 19.92, 8.256, 2.5, 1.0}}) {
    const EmulationResult paper = Emulate(v, DamperForce::Linear(c.damping_Nspm), Controller(), r);
    EXPECT_NEAR(paper.accel_error_pct, c.paper_accel_pct, 0.01) << c.damping_Nspm;
    EXPECT_NEAR(paper.rel_error_pct, c.paper_rel_pct, 0.01) << c.damping_Nspm;
    const EmulationResult two = Emulate(v, DamperForce::Linear(c.damping_Nspm), Controller(ControllerKind::kTwoDof), r);
    EXPECT_EQ(two.controller, ControllerKind::kTwoDof);
    EXPECT_LT(two.accel_error_pct, c.accel_max_pct) << c.damping_Nspm;
    EXPECT_LT(two.rel_error_pct, c.rel_max_pct) << c.damping_Nspm;
    EXPECT_LT(two.accel_error_wk_pct, two.accel_error_pct) << c.damping_Nspm;
    EXPECT_TRUE(two.emulatable) << two.limit_broken;
    EXPECT_LE(two.command_saturated_fraction, EmulationController::kMaxClippedFraction);
    RecordProperty("two_dof_accel_pct_" + std::to_string(static_cast<int>(c.damping_Nspm)),
                   std::to_string(two.accel_error_pct));
    RecordProperty("lead_ratio_" + std::to_string(static_cast<int>(c.damping_Nspm)), std::to_string(two.lead_ratio));
  }
}

// With an ideal actuator and the installed damper known exactly, the
// feedforward alone makes the car the passive car with the candidate, also
// for a knee curve on a bump: what is left is the ideal actuator's force held
// over each 0.1 ms substep (the paper's loop misses by 10 % and more here).
TEST(Emulation, TwoDofWithAnIdealActuatorIsThePassiveCar) {
  const RideVehicle v;
  const damper::Curve knee{damper::Branch({0.02, 0.1, 0.3}, {300, 400, 600}),
                           damper::Branch({0.02, 0.1, 0.3}, {100, 250, 500})};
  EmulationOptions o;
  o.actuator.bandwidth_hz = 0.0;
  o.actuator.force_limit_N = o.actuator.power_limit_W = 1e5;
  const EmulationResult e = Emulate(v, DamperForce::FromCurve(knee), Controller(ControllerKind::kTwoDof),
                                    road::Bump(0.05, 1.0, {10.0, 3.0, 1e-3}), o);
  EXPECT_EQ(e.command_saturated_fraction, 0.0);
  EXPECT_LT(e.accel_error_pct, 0.3);
  EXPECT_LT(e.rel_error_pct, 0.15);
  EXPECT_DOUBLE_EQ(e.lead_ratio, 1.0);  // no actuator lag: no lead
  const EmulationResult paper =
      Emulate(v, DamperForce::FromCurve(knee), Controller(), road::Bump(0.05, 1.0, {10.0, 3.0, 1e-3}), o);
  EXPECT_GT(paper.accel_error_pct, 30.0 * e.accel_error_pct);
}

// The lead ratio falls until the force limit clips the command in at most
// 0.1 % of the samples. The curve is the shape of the USC dyno's stiffest
// setting (t1_2_2_24_24: 430 N of compression within 0.02 m/s), on ISO D at
// 10 m/s, where N = 16 clips the command too often; a 200 N actuator ends at
// N = 1 and cannot emulate it at all.
TEST(Emulation, LeadRatioFallsUntilTheCommandFitsTheForceLimit) {
  const RideVehicle v;
  const damper::Curve steep = UscStiffestShape();
  const road::RoadSignal r = IsoDAt10(1);
  const EmulationResult e = Emulate(v, DamperForce::FromCurve(steep), Controller(ControllerKind::kTwoDof), r);
  EXPECT_LT(e.lead_ratio, 16.0);
  EXPECT_GE(e.lead_ratio, 4.0);
  EXPECT_LE(e.command_saturated_fraction, EmulationController::kMaxClippedFraction);
  EXPECT_TRUE(e.emulatable) << e.limit_broken;
  // Every ratio tried is reported, largest first; the last is the one kept,
  // the ones before it clipped too often but would have followed closer.
  const std::vector<double> ladder = EmulationController{}.lead_ratios;
  ASSERT_GE(e.lead_trials.size(), 2u);
  for (std::size_t i = 0; i < e.lead_trials.size(); ++i) {
    EXPECT_DOUBLE_EQ(e.lead_trials[i].lead_ratio, ladder[i]);
    if (i + 1 < e.lead_trials.size()) {
      EXPECT_GT(e.lead_trials[i].command_saturated_fraction, EmulationController::kMaxClippedFraction);
    }
  }
  const LeadTrial& kept = e.lead_trials.back();
  EXPECT_DOUBLE_EQ(kept.lead_ratio, e.lead_ratio);
  EXPECT_DOUBLE_EQ(kept.accel_error_pct, e.accel_error_pct);
  EXPECT_DOUBLE_EQ(kept.accel_error_wk_pct, e.accel_error_wk_pct);
  EXPECT_DOUBLE_EQ(kept.rel_error_pct, e.rel_error_pct);
  EXPECT_DOUBLE_EQ(kept.peak_force_N, e.peak_force_N);
  EXPECT_LT(e.lead_trials.front().accel_error_pct, e.accel_error_pct);
  EXPECT_TRUE(Emulate(v, DamperForce::FromCurve(steep), Controller(), r).lead_trials.empty());  // paper: no lead
  EmulationOptions o;
  o.actuator.force_limit_N = 200.0;
  const EmulationResult weak = Emulate(v, DamperForce::FromCurve(steep), Controller(ControllerKind::kTwoDof), r, o);
  EXPECT_DOUBLE_EQ(weak.lead_ratio, 1.0);
  EXPECT_EQ(weak.lead_trials.size(), ladder.size());
  EXPECT_GT(weak.command_saturated_fraction, EmulationController::kMaxClippedFraction);
  EXPECT_FALSE(weak.emulatable);
  RecordProperty("lead_ratio", std::to_string(e.lead_ratio));
  RecordProperty("accel_error_pct", std::to_string(e.accel_error_pct));
}

// When the force limit clips the command, the lead's state follows what the
// actuator was given (anti-windup), so a larger lead ratio never follows the
// reference worse: it catches up at the actuator's full force. A lead that
// unwound as if it had been obeyed gave 2.66 % at N = 64 against 2.44 % at
// N = 16 on the USC run this curve is shaped after.
TEST(Emulation, AClippedLeadCatchesUpInsteadOfUnwinding) {
  const RideVehicle v;
  const damper::Curve steep = UscStiffestShape();
  const road::RoadSignal r = IsoDAt10(1);
  std::vector<EmulationResult> runs;
  for (double n : {8.0, 16.0, 64.0}) {
    EmulationController c = Controller(ControllerKind::kTwoDof);
    c.lead_ratios = {n};
    runs.push_back(Emulate(v, DamperForce::FromCurve(steep), c, r));
  }
  EXPECT_GT(runs[2].command_saturated_fraction, EmulationController::kMaxClippedFraction);  // the limit binds
  for (std::size_t i = 1; i < runs.size(); ++i) {
    EXPECT_LT(runs[i].accel_error_pct, runs[i - 1].accel_error_pct) << runs[i].lead_ratio;
    EXPECT_LT(runs[i].accel_error_wk_pct, runs[i - 1].accel_error_wk_pct) << runs[i].lead_ratio;
    EXPECT_LT(runs[i].rel_error_pct, runs[i - 1].rel_error_pct) << runs[i].lead_ratio;
  }
  for (const EmulationResult& e : runs) {
    RecordProperty("accel_error_pct_N" + std::to_string(static_cast<int>(e.lead_ratio)),
                   std::to_string(e.accel_error_pct));
  }
}

// The nonlinear loop's sensitivity to what the two-dof controller assumes
// (issue 11): with the installed damping Bs or the actuator's τ 20 % off,
// alone or together, on the USC shape at the N kept there (8), the
// Wk-weighted error stays inside the 2 % and the working space
// inside 1 %; the unweighted error rises from 2.96 % to 4.51 % at most
// (measured at a9a6494). The linear loop's margins under the same errors
// are sim/closed_loop_test's.
TEST(Emulation, TwoDofWithBsOrTauTwentyPercentOff) {
  const RideVehicle v;
  const DamperForce steep = DamperForce::FromCurve(UscStiffestShape());
  const road::RoadSignal r = IsoDAt10(1);
  const EmulationOptions o;
  double worst = 0.0;
  for (double tau_error : {-0.2, 0.0, 0.2}) {
    for (double bs_error : {-0.2, 0.0, 0.2}) {
      EmulationController c = Controller(ControllerKind::kTwoDof);
      c.lead_ratios = {8.0};
      c.feedforward.actuator_time_constant_s = o.actuator.time_constant_s() * (1.0 + tau_error);
      c.feedforward.installed_damping_Nspm = v.car.suspension_damping_Nspm * (1.0 + bs_error);
      const EmulationResult e = Emulate(v, steep, c, r, o);
      const std::string what = "tau " + std::to_string(tau_error) + ", Bs " + std::to_string(bs_error);
      EXPECT_LT(e.accel_error_wk_pct, 2.0) << what;
      EXPECT_LT(e.rel_error_pct, 1.0) << what;
      EXPECT_LT(e.accel_error_pct, 5.0) << what;
      if (tau_error == 0.0 && bs_error == 0.0) {
        EXPECT_LT(e.accel_error_pct, 3.0);
      } else {
        worst = std::max(worst, e.accel_error_pct);
      }
    }
  }
  EXPECT_GT(worst, 3.0);  // the assumptions matter: a 20 % error costs more than the nominal error
  RecordProperty("worst_accel_error_pct", std::to_string(worst));
}

// The integration step is fine enough that the errors are the loop's, not
// the integrator's: at the default 0.1 ms they stay within 0.0015
// percentage points of a 25 µs run, on the stiffest USC setting (D at
// 10 m/s, lead ratio below 16) and on a curve with a flat stretch, where
// the reference's equation is stiffest (K̄ over the 1 N·s/m floor slope).
TEST(Emulation, EmulationErrorsDoNotDependOnTheStep) {
  const RideVehicle v;
  const road::RoadSignal r = IsoDAt10(1);
  const damper::Curve steep = UscStiffestShape();
  const damper::Curve flat{damper::Branch({0.02, 0.05, 0.3}, {150, 150, 400}),
                           damper::Branch({0.02, 0.05, 0.3}, {100, 100, 300})};
  for (const damper::Curve& curve : {steep, flat}) {
    EmulationController k = Controller(ControllerKind::kTwoDof);
    const EmulationResult coarse = Emulate(v, DamperForce::FromCurve(curve), k, r);
    k.lead_ratios = {coarse.lead_ratio};
    EmulationOptions fine;
    fine.substep_s = 2.5e-5;
    const EmulationResult ref = Emulate(v, DamperForce::FromCurve(curve), k, r, fine);
    EXPECT_NEAR(coarse.accel_error_pct, ref.accel_error_pct, 1.5e-3);
    EXPECT_NEAR(coarse.accel_error_wk_pct, ref.accel_error_wk_pct, 1.5e-3);
    EXPECT_NEAR(coarse.rel_error_pct, ref.rel_error_pct, 1.5e-3);
    EXPECT_NEAR(coarse.peak_force_N, ref.peak_force_N, 0.01);
    RecordProperty("step_difference_rel_pct_N" + std::to_string(static_cast<int>(coarse.lead_ratio)),
                   std::to_string(coarse.rel_error_pct - ref.rel_error_pct));
  }
}

// A block of the loop faster than the 0.1 ms substep is integrated finer
// (h·λ ≤ 2 on the fastest). At 0.1 ms a 2 kHz actuator's lead (N = 16,
// 2·10⁵ 1/s) made RK4 diverge: the errors came out NaN and the candidate
// "emulatable"; a 500 Hz one clipped its diverging command and so fell to
// N = 8. Beyond 1000 substeps per road step the emulation is refused, and
// the message names the block.
TEST(Emulation, ABlockFasterThanTheSubstepIsIntegratedFinerOrRefused) {
  const RideVehicle v;
  const road::RoadSignal r = road::SynthesizeIso8608(road::Iso8608{}, {20.0, 10.0, 1e-3}, 1);
  const DamperForce linear = DamperForce::Linear(1000.0);
  const EmulationResult slow = Emulate(v, linear, Controller(ControllerKind::kTwoDof), r);
  for (const double bandwidth_hz : {500.0, 2000.0}) {
    EmulationOptions o;
    o.actuator.bandwidth_hz = bandwidth_hz;
    const EmulationResult e = Emulate(v, linear, Controller(ControllerKind::kTwoDof), r, o);
    EXPECT_DOUBLE_EQ(e.lead_ratio, 16.0) << bandwidth_hz;
    EXPECT_EQ(e.command_saturated_fraction, 0.0) << bandwidth_hz;
    EXPECT_TRUE(std::isfinite(e.accel_error_pct) && std::isfinite(e.peak_command_N)) << bandwidth_hz;
    EXPECT_LT(e.accel_error_pct, slow.accel_error_pct) << bandwidth_hz;  // a faster actuator follows closer
    EXPECT_LT(e.peak_command_N, o.actuator.force_limit_N) << bandwidth_hz;
    EXPECT_TRUE(e.emulatable) << bandwidth_hz;
  }
  EmulationOptions too_fast;
  too_fast.actuator.bandwidth_hz = 2e4;  // the lead at 2·10⁶ 1/s needs 1006 substeps
  try {
    Emulate(v, linear, Controller(ControllerKind::kTwoDof), r, too_fast);
    ADD_FAILURE() << "not refused";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()).rfind("emulation: too fast to simulate: the lead over the actuator lag (N = 16), "
                                          "at 2.01e+06 1/s, needs 1006 RK4 substeps",
                                          0),
              0u)
        << e.what();
  }
  too_fast.actuator.bandwidth_hz = 1e9;  // ideal would be 0; the paper's loop has the actuator lag alone
  EXPECT_THROW(Emulate(v, linear, Controller(), r, too_fast), std::invalid_argument);
  too_fast.actuator.bandwidth_hz = 0.0;
  EXPECT_TRUE(std::isfinite(Emulate(v, linear, Controller(ControllerKind::kTwoDof), r, too_fast).accel_error_pct));
}

// The errors are also rated Wk-weighted: a road sampled below 160 Hz, which
// cannot hold the comfort band, is refused.
TEST(Emulation, ARoadBelowTheComfortBandIsRefused) {
  const RideVehicle v;
  const DamperForce linear = DamperForce::Linear(1000.0);
  EXPECT_THROW(Emulate(v, linear, Controller(), road::Step(0.01, {20.0, 2.0, 0.01})), std::invalid_argument);
  EXPECT_GT(Emulate(v, linear, Controller(), road::Step(0.01, {20.0, 2.0, 0.005})).accel_error_wk_pct, 0.0);
}

// Sensor noise of 1 % of each signal's r.m.s. costs little once Wk-weighted
// (the noise is white up to the road's 500 Hz Nyquist rate, where Wk has
// fallen away), and the same seed gives the same answer.
TEST(Emulation, SensorNoiseIsSeededAndMostlyAboveTheComfortBand) {
  const RideVehicle v;
  const road::RoadSignal r = road::SynthesizeIso8608(road::Iso8608{}, {20.0, 20.0, 1e-3}, 3);
  EmulationOptions o;
  o.sensor_noise_fraction = 0.01;
  const EmulationResult a = Emulate(v, DamperForce::Linear(1000.0), Controller(ControllerKind::kTwoDof), r, o);
  const EmulationResult b = Emulate(v, DamperForce::Linear(1000.0), Controller(ControllerKind::kTwoDof), r, o);
  EXPECT_DOUBLE_EQ(a.accel_error_pct, b.accel_error_pct);
  const EmulationResult clean = Emulate(v, DamperForce::Linear(1000.0), Controller(ControllerKind::kTwoDof), r);
  EXPECT_GT(a.accel_error_pct, 2.0 * clean.accel_error_pct);
  EXPECT_LT(a.accel_error_wk_pct, 3.0);
  RecordProperty("noisy_accel_error_pct", std::to_string(a.accel_error_pct));
  RecordProperty("noisy_accel_error_wk_pct", std::to_string(a.accel_error_wk_pct));
}

}  // namespace
}  // namespace dampsel::verify
