#include "sim/emulation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "control/impedance.h"
#include "sim/closed_loop.h"

namespace dampsel::sim {
namespace {

const control::StateSpace& Controller() {
  static const model::QuarterCar car;
  static const control::StateSpace k =
      control::DesignImpedanceController(car, control::ImpedanceReference::Scaled(car, 1.0, 1.0)).synthesis.controller;
  return k;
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
  const StepResponse lin = SimulateStep(v.car, control::ImpedanceReference::Scaled(v.car, 0.5, 1.0), Controller(), step);
  double worst = 0.0, scale = 0.0;
  for (std::size_t k = 0; k < lin.rel_m.size(); ++k) {
    worst = std::max(worst, std::abs(e.emulated.rel_m[k] - lin.rel_m[k]));
    scale = std::max(scale, std::abs(lin.rel_m[k]));
  }
  EXPECT_LT(worst / scale, 1e-4);
  EXPECT_NEAR(e.peak_force_N, Summarize(lin).peak_fc_N, 0.01 * 78.07);
  EXPECT_LT(e.rel_error_pct, 2.0);  // against the passive car with B̄ installed
  EXPECT_TRUE(e.emulatable);
}

TEST(Emulation, NonlinearCandidateOnARoughRoadAndTheLimits) {
  RideVehicle v;
  const damper::Curve c{damper::Branch({0.02, 0.1, 0.3}, {60, 150, 300}), damper::Branch({0.02, 0.1, 0.3}, {40, 110, 250})};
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
  const RideTrace passive = SimulateRide(v, DamperForce::Linear(v.car.suspension_damping_Nspm), bump);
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

}  // namespace
}  // namespace dampsel::sim
