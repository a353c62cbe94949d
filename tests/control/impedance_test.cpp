#include "control/impedance.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace dampsel::control {
namespace {

const model::QuarterCar kCar;

TEST(Impedance, NominalDesignPlantIsMinusI1) {
  const ImpedanceReference nominal = ImpedanceReference::Scaled(kCar, 1.0, 1.0);
  const lti::StateSpace pp = DesignPlant(kCar, nominal);
  ASSERT_EQ(pp.states(), 1);
  EXPECT_NEAR(pp.a(0, 0), -14671.0 / 370.0, 1e-9);  // pole at −Ks/Bs = −39.6514
  for (double w : {0.0, 1.0, 39.65, 500.0}) {
    const std::complex<double> s(0.0, w);
    const std::complex<double> expected = -1.0 / (370.0 * s + 14671.0);
    EXPECT_NEAR(std::abs(lti::Evaluate(pp, s)(0, 0) - expected) / std::abs(expected), 0.0, 1e-9);
  }
  EXPECT_EQ(DisturbancePath(kCar, nominal).states(), 0);  // RR = 0: f_d vanishes
  EXPECT_NEAR(lti::DcGain(DisturbancePath(kCar, nominal))(0, 0), 0.0, 1e-12);
}

TEST(Impedance, DesignPlantAndDisturbanceMatchEquations24And25) {
  for (auto [bs, ks] : {std::pair{0.5, 1.0}, {1.5, 1.0}, {1.5, 1.5}}) {
    const ImpedanceReference ref = ImpedanceReference::Scaled(kCar, bs, ks);
    const lti::StateSpace pp = DesignPlant(kCar, ref), rr = DisturbancePath(kCar, ref);
    EXPECT_GE(pp.states(), 5);
    EXPECT_LE(pp.states(), 8);
    for (double w : {0.5, 7.0, 60.0, 400.0}) {
      const std::complex<double> s(0.0, w);
      const Eigen::Matrix2cd h = model::TransferMatrix(kCar, s);  // [[R1, P1], [R2, P2]]
      const std::complex<double> i1 = 1.0 / (s * ref.damping_Nspm + ref.stiffness_Npm);
      const std::complex<double> pp_direct = h(0, 1) - h(1, 1) * i1 - i1;
      const std::complex<double> rr_direct = h(1, 0) * i1 - h(0, 0);
      EXPECT_NEAR(std::abs(lti::Evaluate(pp, s)(0, 0) - pp_direct) / std::abs(pp_direct), 0.0, 1e-8);
      EXPECT_NEAR(std::abs(lti::Evaluate(rr, s)(0, 0) - rr_direct) / std::abs(rr_direct), 0.0, 1e-8);
    }
  }
}

TEST(Impedance, ThePapersControllerMatchesTheIndependentDesign) {
  const ImpedanceDesign d = DesignImpedanceController(kCar, ImpedanceReference::Scaled(kCar, 1.0, 1.0));
  ASSERT_TRUE(d.synthesis.IsSolutionUsable()) << d.synthesis.message;
  const lti::ZeroPoleGain zpk = lti::ToZeroPoleGain(d.synthesis.controller);
  ASSERT_EQ(d.synthesis.controller.states(), 2);
  std::vector<double> poles = {zpk.poles(0).real(), zpk.poles(1).real()};
  std::sort(poles.begin(), poles.end());
  EXPECT_NEAR(poles[0], -4374.37, 4374.37 * 1e-3);
  EXPECT_NEAR(poles[1], -100.000, 100.0 * 1e-3);
  EXPECT_EQ(zpk.poles(0).imag(), 0.0);
  ASSERT_EQ(zpk.zeros.size(), 1);
  EXPECT_NEAR(zpk.zeros(0).real(), -39.6514, 1e-3);  // not the paper's −56.6: it cancels PP's pole
  EXPECT_NEAR(std::abs(lti::DcGain(d.synthesis.controller)(0, 0)), 3.207144e5, 3.207144e5 * 1e-3);
  EXPECT_LT(lti::DcGain(d.synthesis.controller)(0, 0), 0.0);  // F_c = −F·e with PP(0) < 0
  EXPECT_NEAR(d.synthesis.closed_loop_h2_norm, 2068.49, 2068.49 * 1e-3);
  const double omega[] = {1, 10, 50, 100, 200, 500, 1000};
  const double db[] = {-27.181, -27.138, -26.212, -24.169, -20.183, -12.979, -6.961};
  for (int i = 0; i < 7; ++i) {
    EXPECT_NEAR(20.0 * std::log10(std::abs(Sensitivity(d, omega[i]))), db[i], 0.05) << "at " << omega[i] << " rad/s";
  }
}

TEST(Impedance, ReferenceMustBePositiveAndFinite) {
  EXPECT_THROW(ReferenceImpedance({0.0, 1.0}), std::invalid_argument);
  EXPECT_THROW(ReferenceImpedance({1.0, -1.0}), std::invalid_argument);
  EXPECT_THROW(ImpedanceReference::Scaled(kCar, NAN, 1.0), std::invalid_argument);
  EXPECT_THROW(ImpedanceReference::Scaled(kCar, 1.0, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace dampsel::control
