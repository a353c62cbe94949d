#include "sim/ride_simulation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "common/text.h"
#include "sim/discretize.h"

namespace dampsel::sim {
namespace {

// A linear damper on a road that never lifts the tyre: RK4 against the exact
// (first-order-hold) solution of eq. (3) with Bs = c, F_c = 0.
TEST(RideSimulation, Rk4MatchesTheExactLinearSolution) {
  RideVehicle v;
  road::SamplingOptions s;
  s.speed_mps = 20.0;
  s.duration_s = 20.0;
  road::Iso8608 iso;
  iso.road_class = 'B';
  const road::RoadSignal r = road::SynthesizeIso8608(iso, s, 5);
  model::QuarterCar car = v.car;
  car.suspension_damping_Nspm = 1000.0;
  const lti::StateSpace plant =
      lti::Subsystem(model::PlantModel(car), {model::kRel, model::kSprungAccel}, {model::kRoad});
  const Eigen::MatrixXd exact = SimulateSingleInput(DiscretizeFirstOrderHold(plant, s.time_step_s), r.z_m);
  const RideTrace t = SimulateRide(v, DamperForce::Linear(1000.0), r);
  double max_rel = 0, max_acc = 0, err_rel = 0, err_acc = 0;
  for (std::size_t k = 0; k < r.size(); ++k) {
    max_rel = std::max(max_rel, std::abs(exact(0, static_cast<Eigen::Index>(k))));
    max_acc = std::max(max_acc, std::abs(exact(1, static_cast<Eigen::Index>(k))));
    err_rel = std::max(err_rel, std::abs(t.rel_m[k] - exact(0, static_cast<Eigen::Index>(k))));
    err_acc = std::max(err_acc, std::abs(t.body_accel_mps2[k] - exact(1, static_cast<Eigen::Index>(k))));
  }
  // Measured at dt = 1 ms: 4e-6 (deflection) and 2.5e-4 (body acceleration)
  // of the peaks; the difference is RK4's error plus the road's analytic
  // derivative against the first-order hold's segment slopes.
  RecordProperty("rel_error", std::to_string(err_rel / max_rel));
  RecordProperty("acc_error", std::to_string(err_acc / max_acc));
  EXPECT_LT(err_rel / max_rel, 1e-3);
  EXPECT_LT(err_acc / max_acc, 5e-3);
  for (char c : t.in_contact) EXPECT_TRUE(c);
}

// A truck's damper on the paper's car (the catalogue's KrAZ tractor rear,
// 163 kN·s/m): its overdamped mode, c·(1/Ms + 1/Mus) = 4760 s⁻¹, made RK4
// at the road's 1 ms step diverge (the ride's aw came out NaN). The step is
// split until h·λ ≤ 2, and the trace follows the exact solution again; a
// car's damper keeps one substep.
// A damper beyond any car's (a linear 1e12 N·s/m was accepted, and the ride
// asked for 1.5e7 substeps per road step: hours) is refused with its rate.
TEST(RideSimulation, ADamperTooStiffToSimulateIsRefusedWithItsRate) {
  const RideVehicle v;
  const model::QuarterCar& car = v.car;
  const double lambda = 6e8 * (1.0 / car.sprung_mass_kg + 1.0 / car.unsprung_mass_kg) +
                        car.tyre_damping_Nspm / car.unsprung_mass_kg +
                        std::sqrt((car.tyre_stiffness_Npm + car.suspension_stiffness_Npm) / car.unsprung_mass_kg);
  EXPECT_EQ(RideSubsteps(v, DamperForce::Linear(6e8), 1e-3), static_cast<int>(std::ceil(1e-3 * lambda / 2.0)));
  EXPECT_GT(RideSubsteps(v, DamperForce::Linear(6e8), 1e-3), 8000);  // near the limit
  for (const double c : {7e8, 1e12, 1e300}) {
    try {
      RideSubsteps(v, DamperForce::Linear(c), 1e-3);
      FAIL() << c << " N·s/m was accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(
          std::string(e.what()).find("too stiff to simulate: the damper's steepest rate, " + ToText(c, 3) + " N·s/m"),
          std::string::npos)
          << e.what();
      EXPECT_NE(std::string(e.what()).find("(at most 10000)"), std::string::npos) << e.what();
    }
  }
  // A body of a microgram: the masses are named (the message gave only rates, as if the springs were to blame).
  RideVehicle light = v;
  light.car.sprung_mass_kg = 1e-9;
  try {
    RideSubsteps(light, DamperForce::Linear(1000.0), 1e-3);
    FAIL() << "a 1e-9 kg body was simulated";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("1000 N·s/m, between the 1e-09 kg body and the 40 kg wheel, and the wheel's"),
              std::string::npos)
        << e.what();
  }
  road::SamplingOptions s;
  s.duration_s = 1.0;
  EXPECT_THROW(SimulateRide(v, DamperForce::Linear(1e12), road::SynthesizeIso8608(road::Iso8608{}, s, 1)),
               std::invalid_argument);
}

TEST(RideSimulation, AStiffDamperIsIntegratedInSubsteps) {
  RideVehicle v;
  v.tyre_lift_off = false;  // the linear eq. (3), which has an exact solution
  EXPECT_EQ(RideSubsteps(v, DamperForce::Linear(v.car.suspension_damping_Nspm), 1e-3), 1);
  EXPECT_EQ(RideSubsteps(v, DamperForce::Linear(20000.0), 1e-3), 1);
  const double c = 163362.818;
  EXPECT_EQ(RideSubsteps(v, DamperForce::Linear(c), 1e-3), 3);
  road::SamplingOptions s;
  s.speed_mps = 20.0;
  s.duration_s = 20.0;
  const road::RoadSignal r = road::SynthesizeIso8608(road::Iso8608{}, s, 5);
  model::QuarterCar car = v.car;
  car.suspension_damping_Nspm = c;
  const lti::StateSpace plant =
      lti::Subsystem(model::PlantModel(car), {model::kRel, model::kSprungAccel}, {model::kRoad});
  const Eigen::MatrixXd exact = SimulateSingleInput(DiscretizeFirstOrderHold(plant, s.time_step_s), r.z_m);
  const RideTrace t = SimulateRide(v, DamperForce::Linear(c), r);
  double max_acc = 0, err_acc = 0, sum_sq = 0, sum_sq_err = 0;
  for (std::size_t k = 0; k < r.size(); ++k) {
    ASSERT_TRUE(std::isfinite(t.body_accel_mps2[k])) << k;
    const double e = exact(1, static_cast<Eigen::Index>(k));
    max_acc = std::max(max_acc, std::abs(e));
    err_acc = std::max(err_acc, std::abs(t.body_accel_mps2[k] - e));
    sum_sq += e * e;
    sum_sq_err += (t.body_accel_mps2[k] - e) * (t.body_accel_mps2[k] - e);
  }
  // Measured: 1.05 % of the peak at the worst sample, 0.44 % in r.m.s.:
  // the body's acceleration is c·(relative velocity)/Ms here, the stiff
  // mode itself, which three substeps follow at h·λ = 1.6.
  RecordProperty("acc_peak_error", std::to_string(err_acc / max_acc));
  RecordProperty("acc_rms_error", std::to_string(std::sqrt(sum_sq_err / sum_sq)));
  EXPECT_LT(err_acc / max_acc, 0.02);
  EXPECT_LT(std::sqrt(sum_sq_err / sum_sq), 5e-3);
}

TEST(RideSimulation, TyreCannotPullAndBumpStopsCatchTheWheel) {
  RideVehicle v;
  v.bump_stops = true;
  v.travel_compression_m = 0.03;
  road::SamplingOptions s;
  s.speed_mps = 15.0;
  s.duration_s = 2.0;
  const road::RoadSignal bump = road::Bump(0.12, 0.6, s);  // a sharp 12 cm bump throws the wheel
  const RideTrace free = [&] {
    RideVehicle nv = v;
    nv.bump_stops = false;
    return SimulateRide(nv, DamperForce::Linear(1500.0), bump);
  }();
  const RideTrace stopped = SimulateRide(v, DamperForce::Linear(1500.0), bump);
  bool lifted = false;
  for (std::size_t k = 0; k < free.in_contact.size(); ++k) {
    if (!free.in_contact[k]) {
      lifted = true;
      EXPECT_NEAR(free.tyre_force_dyn_N[k], -v.static_tyre_load_N(), 1e-9);
    }
  }
  EXPECT_TRUE(lifted);
  double min_free = 0, min_stopped = 0;
  for (std::size_t k = 0; k < free.rel_m.size(); ++k) {
    min_free = std::min(min_free, free.rel_m[k]);
    min_stopped = std::min(min_stopped, stopped.rel_m[k]);
  }
  EXPECT_LT(min_free, -0.03);
  EXPECT_GT(min_stopped, min_free);
}

TEST(RideSimulation, CurveTableFollowsTheCurve) {
  const damper::Curve c{damper::Branch({0.05, 0.1, 0.3}, {200, 300, 500}),
                        damper::Branch({0.05, 0.1, 0.3}, {100, 200, 450})};
  const DamperForce d = DamperForce::FromCurve(c);
  for (double v : {-0.29, -0.07, -0.001, 0.0, 0.02, 0.2}) EXPECT_NEAR(d(v), c.At(v).force_N, 0.05) << v;
  EXPECT_NEAR(d(0.6), c.At(0.6).force_N, 1e-12);  // extrapolated by the curve itself
  EXPECT_THROW(DamperForce::Linear(-1.0), std::invalid_argument);
}

// AtCoordinate at the coordinate of v is the force at v: in the table,
// beyond it (the curve's own extrapolation), and for a linear rate.
TEST(RideSimulation, ForceAtATableCoordinateIsTheForceAtItsVelocity) {
  const damper::Curve c{damper::Branch({0.05, 0.1, 0.3}, {200, 300, 500}),
                        damper::Branch({0.05, 0.1, 0.3}, {100, 200, 450})};
  for (const DamperForce& d : {DamperForce::FromCurve(c), DamperForce::Linear(1500.0)}) {
    for (double v : {-0.9, -0.3, -0.07, 0.0, 0.013, 0.2999, 0.31, 2.0}) {
      const double x = (v + d.coordinate_offset()) * d.coordinate_scale();
      EXPECT_NEAR(d.AtCoordinate(x), d(v), 1e-9 * (1.0 + std::abs(d(v)))) << v << (d.is_linear() ? " linear" : "");
    }
  }
  EXPECT_TRUE(std::isnan(DamperForce::FromCurve(c).AtCoordinate(NAN)));
}

}  // namespace
}  // namespace dampsel::sim
