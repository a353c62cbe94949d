#include "rig/fit.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <random>

#include "control/impedance.h"
#include "optimize/minimize.h"
#include "sim/closed_loop.h"
#include "sim/discretize.h"
#include "verify/emulation.h"

namespace dampsel::rig {
namespace {

// 30 s of ISO 8608 C at 20 m/s on the passive car with `damper`, sampled at
// 1 kHz, with 1 % sensor noise on every channel.
RigRecord PassiveRecord(const sim::DamperForce& damper, double noise = 0.01) {
  sim::RideVehicle v;
  road::Iso8608 c;
  const road::RoadSignal road = road::SynthesizeIso8608(c, {20.0, 30.0, 1e-3}, 7);
  RigRecord r = RecordFromRide(v, road, sim::SimulateRide(v, damper, road));
  AddSensorNoise(&r, noise, 11);
  return r;
}

TEST(ReferenceFit, LinearParametersRecoveredWithinTwoPercentFromNoisyRecord) {
  const double b = 1200.0, k = sim::RideVehicle{}.car.suspension_stiffness_Npm;
  const ReferenceFit f = FitReference(PassiveRecord(sim::DamperForce::Linear(b)), {ReferenceModel::kLinear});
  RecordProperty("stiffness_Npm", std::to_string(f.parameter("stiffness_Npm").value));
  RecordProperty("damping_Nspm", std::to_string(f.parameter("damping_Nspm").value));
  EXPECT_TRUE(f.Converged()) << damper::ToString(f.termination);
  EXPECT_NEAR(f.parameter("stiffness_Npm").value, k, 0.02 * k);
  EXPECT_NEAR(f.parameter("damping_Nspm").value, b, 0.02 * b);
  EXPECT_TRUE(f.covariance_available) << f.covariance_note;
  EXPECT_GT(f.parameter("damping_Nspm").stderr_value, 0.0);
  EXPECT_LT(f.parameter("damping_Nspm").stderr_value, 0.02 * b);
}

// Sensor glitches: 0.5 % of the deflection samples replaced by spikes of
// ±5 r.m.s. The Huber stage keeps the fit within 2 %; plain least squares
// (the first stage alone) is pulled further off.
TEST(ReferenceFit, RobustLossResistsGlitches) {
  const double b = 1200.0;
  RigRecord r = PassiveRecord(sim::DamperForce::Linear(b));
  double rms = 0.0;
  for (double x : r.rel_m) rms += x * x;
  rms = std::sqrt(rms / static_cast<double>(r.size()));
  std::mt19937 rng(4);
  std::uniform_int_distribution<std::size_t> at(0, r.size() - 1);
  for (int i = 0; i < 150; ++i) r.rel_m[at(rng)] += (i % 2 ? 5.0 : -5.0) * rms;
  ReferenceFitOptions robust{ReferenceModel::kLinear};
  const ReferenceFit f = FitReference(r, robust);
  EXPECT_NEAR(f.parameter("damping_Nspm").value, b, 0.02 * b);
  EXPECT_NEAR(f.parameter("stiffness_Npm").value, 14671.0, 0.02 * 14671.0);
  ReferenceFitOptions plain = robust;
  plain.huber_scale = 1e6;  // a Huber corner far beyond every residual: least squares
  const ReferenceFit g = FitReference(r, plain);
  RecordProperty("robust_B", std::to_string(f.parameter("damping_Nspm").value));
  RecordProperty("least_squares_B", std::to_string(g.parameter("damping_Nspm").value));
  EXPECT_LT(std::abs(f.parameter("damping_Nspm").value - b), std::abs(g.parameter("damping_Nspm").value - b));
}

// An asymmetric damper through a tabulated curve: compression 800, rebound
// 2000 N·s/m.
TEST(ReferenceFit, AsymmetricParametersRecoveredWithinTwoPercent) {
  damper::Curve curve{damper::Branch({0.5, 1.0, 2.0}, {400.0, 800.0, 1600.0}),
                      damper::Branch({0.5, 1.0, 2.0}, {1000.0, 2000.0, 4000.0})};
  const ReferenceFit f = FitReference(PassiveRecord(sim::DamperForce::FromCurve(curve)), {ReferenceModel::kAsymmetric});
  RecordProperty("compression_damping_Nspm", std::to_string(f.parameter("compression_damping_Nspm").value));
  RecordProperty("rebound_damping_Nspm", std::to_string(f.parameter("rebound_damping_Nspm").value));
  EXPECT_TRUE(f.Converged()) << damper::ToString(f.termination);
  EXPECT_NEAR(f.parameter("compression_damping_Nspm").value, 800.0, 16.0);
  EXPECT_NEAR(f.parameter("rebound_damping_Nspm").value, 2000.0, 40.0);
  EXPECT_NEAR(f.parameter("stiffness_Npm").value, 14671.0, 0.02 * 14671.0);
  EXPECT_GT(f.parameter("rebound_damping_Nspm").stderr_value, 0.0);
}

// A digressive bilinear damper: 3000 N·s/m to 0.08 m/s, then 800 (compression)
// and 4000 to 0.1 m/s, then 1200 (rebound). Knots every 2 mm/s, so that the
// PCHIP curve rounds the knee only within ±2 mm/s of it.
TEST(ReferenceFit, BilinearParametersRecoveredWithinTwoPercent) {
  auto branch = [](double c_ls, double knee, double c_hs) {
    std::vector<double> v, f;
    for (int i = 1; i <= 1000; ++i) {
      const double s = 0.002 * i;
      v.push_back(s), f.push_back(s <= knee ? c_ls * s : c_ls * knee + c_hs * (s - knee));
    }
    return damper::Branch(v, f);
  };
  const damper::Curve curve{branch(3000.0, 0.08, 800.0), branch(4000.0, 0.1, 1200.0)};
  const ReferenceFit f =
      FitReference(PassiveRecord(sim::DamperForce::FromCurve(curve, 40001)), {ReferenceModel::kBilinear});
  EXPECT_TRUE(f.Converged()) << damper::ToString(f.termination);
  for (const auto& [name, value] :
       std::vector<std::pair<std::string, double>>{{"compression_low_speed_damping_Nspm", 3000.0},
                                                   {"compression_high_speed_damping_Nspm", 800.0},
                                                   {"compression_knee_mps", 0.08},
                                                   {"rebound_low_speed_damping_Nspm", 4000.0},
                                                   {"rebound_high_speed_damping_Nspm", 1200.0},
                                                   {"rebound_knee_mps", 0.1}}) {
    RecordProperty(name, std::to_string(f.parameter(name).value));
    EXPECT_NEAR(f.parameter(name).value, value, 0.02 * value) << name;
  }
}

// The paper's emulation loop (issue 2: installed Bs, Ks, nominal H2
// controller, reference I1 with B̄ = 4·Bs) on 30 s of ISO C at 20 m/s. The
// loop does not achieve I1 exactly; what it achieves is its own impedance
// Z(jω) = T_force(jω)/T_rel(jω). The oracle is the (K, B) that best explains
// the loop's force→deflection response in the output-error sense over the
// road's spectrum, ∫ S_zr |T_force/(K + jωB) − T_rel|² dω, computed from the
// loop's transfer functions without any record. The fit on the record, with
// 1 % noise, must find that.
TEST(ReferenceFit, EmulationLoopRecordRecoversTheAchievedImpedance) {
  const model::QuarterCar car;
  const auto design = control::DesignImpedanceController(car, control::ImpedanceReference::Scaled(car, 1.0, 1.0));
  ASSERT_TRUE(design.synthesis.IsSolutionUsable());
  const auto reference = control::ImpedanceReference::Scaled(car, 4.0, 1.0);
  const lti::StateSpace loop = sim::ImpedanceLoop(car, reference, design.synthesis.controller);
  const double dt = 1e-3;
  road::Iso8608 c;
  const road::RoadSignal road = road::SynthesizeIso8608(c, {20.0, 30.0, dt}, 3);
  const Eigen::MatrixXd y = sim::SimulateSingleInput(sim::DiscretizeFirstOrderHold(loop, dt), road.z_m);
  RigRecord r;
  for (std::size_t k = 0; k < road.size(); ++k) {
    const auto i = static_cast<Eigen::Index>(k);
    r.t_s.push_back(static_cast<double>(k) * dt);
    r.zr_m.push_back(road.z_m[k]);
    r.rel_m.push_back(y(sim::kLoopRel, i));
    r.force_N.push_back(y(sim::kLoopForce, i));
    r.acc_mps2.push_back(y(sim::kLoopAccel, i));
  }
  r.sample_rate_hz = 1.0 / dt;
  AddSensorNoise(&r, 0.01, 5);
  const ReferenceFit f = FitReference(r, {ReferenceModel::kLinear});
  ASSERT_TRUE(f.Converged()) << damper::ToString(f.termination);

  // The oracle: the road's temporal spectrum ∝ ω⁻² over 0.011–2.83 cycles/m at 20 m/s.
  std::vector<double> omega, weight;
  for (double f_hz = 0.011 * 20.0; f_hz <= 2.83 * 20.0; f_hz *= 1.01)
    omega.push_back(2 * M_PI * f_hz), weight.push_back(f_hz / (f_hz * f_hz));
  std::vector<std::complex<double>> t_rel, t_force;
  for (double w : omega) {
    const Eigen::MatrixXcd h = lti::Evaluate(loop, {0.0, w});
    t_rel.push_back(h(sim::kLoopRel, 0)), t_force.push_back(h(sim::kLoopForce, 0));
  }
  const auto oracle = optimize::MinimizeMultistart(
      [&](const std::vector<double>& x) {
        double j = 0.0;
        for (std::size_t i = 0; i < omega.size(); ++i)
          j += weight[i] * std::norm(t_force[i] / std::complex<double>(x[0], omega[i] * x[1]) - t_rel[i]);
        return j;
      },
      {1e3, 100.0}, {1e5, 1e4}, {{reference.stiffness_Npm, reference.damping_Nspm}}, {1000, 1e-10});
  const double k_fit = f.parameter("stiffness_Npm").value, b_fit = f.parameter("damping_Nspm").value;
  RecordProperty("achieved_K", std::to_string(oracle.x[0]));
  RecordProperty("achieved_B", std::to_string(oracle.x[1]));
  RecordProperty("fit_K", std::to_string(k_fit));
  RecordProperty("fit_B", std::to_string(b_fit));
  EXPECT_NEAR(k_fit, oracle.x[0], 0.02 * oracle.x[0]);
  EXPECT_NEAR(b_fit, oracle.x[1], 0.02 * oracle.x[1]);
  // …and the loop's achieved damping is measurably not the commanded one.
  EXPECT_GT(std::abs(oracle.x[1] - reference.damping_Nspm), 0.03 * reference.damping_Nspm);
}

}  // namespace
}  // namespace dampsel::rig
