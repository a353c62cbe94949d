#include "lti/state_space.h"

#include <gtest/gtest.h>

#include <cmath>

#include "common/errors.h"
#include "control/rational.h"

namespace dampsel::lti {
namespace {

// Test systems are built from transfer functions (control/rational.h).
using control::Rational;
using control::Realize;

StateSpace FirstOrder(double pole, double gain) {  // gain/(s − pole)
  return Realize(Rational{{gain}, {1.0, -pole}});
}

TEST(StateSpace, SeriesAndParallelMultiplyAndAdd) {
  const StateSpace g1 = FirstOrder(-1.0, 2.0), g2 = Realize(Rational{{1.0, 3.0}, {1.0, 5.0}});
  const StateSpace ser = Series(g1, g2), par = Parallel(g1, g2);
  for (double w : {0.1, 1.0, 10.0}) {
    const std::complex<double> s(0.0, w);
    const auto a = Evaluate(g1, s)(0, 0), b = Evaluate(g2, s)(0, 0);
    EXPECT_NEAR(std::abs(Evaluate(ser, s)(0, 0) - a * b), 0.0, 1e-12);
    EXPECT_NEAR(std::abs(Evaluate(par, s)(0, 0) - (a + b)), 0.0, 1e-12);
    EXPECT_NEAR(std::abs(Evaluate(Scaled(g1, -3.0), s)(0, 0) + 3.0 * a), 0.0, 1e-12);
  }
}

TEST(StateSpace, MinimalRealizationRemovesDuplicatedAndCancelledModes) {
  const StateSpace g = FirstOrder(-2.0, 1.0);
  // g + g has a duplicated mode; g − g has none at all.
  EXPECT_EQ(MinimalRealization(Parallel(g, g)).states(), 1);
  EXPECT_EQ(MinimalRealization(Parallel(g, Scaled(g, -1.0))).states(), 0);
  // (s+2)/(s+3) · 1/(s+2): the pole at −2 cancels.
  const StateSpace cancel = Series(Realize(Rational{{1.0, 2.0}, {1.0, 3.0}}), g);
  const StateSpace m = MinimalRealization(cancel);
  ASSERT_EQ(m.states(), 1);
  EXPECT_NEAR(m.a(0, 0), -3.0, 1e-12);
}

TEST(StateSpace, ZeroPoleGainOfAKnownTransferFunction) {
  // 5(s + 1)/((s + 2)(s + 10)) = (5s + 5)/(s² + 12s + 20)
  const ZeroPoleGain z = ToZeroPoleGain(Realize(Rational{{5.0, 5.0}, {1.0, 12.0, 20.0}}));
  ASSERT_EQ(z.zeros.size(), 1);
  ASSERT_EQ(z.poles.size(), 2);
  EXPECT_NEAR(z.zeros(0).real(), -1.0, 1e-10);
  EXPECT_NEAR(z.gain, 5.0, 1e-10);
  const double p0 = std::min(z.poles(0).real(), z.poles(1).real());
  const double p1 = std::max(z.poles(0).real(), z.poles(1).real());
  EXPECT_NEAR(p0, -10.0, 1e-10);
  EXPECT_NEAR(p1, -2.0, 1e-10);
  const StateSpace two_inputs{Eigen::MatrixXd::Constant(1, 1, -1.0), Eigen::MatrixXd::Ones(1, 2),
                              Eigen::MatrixXd::Ones(1, 1), Eigen::MatrixXd::Zero(1, 2)};
  // A block of the wrong shape is a defect of the code that built it, not a bad input.
  EXPECT_THROW(ToZeroPoleGain(two_inputs), InternalError);
}

TEST(StateSpace, H2NormOfFirstOrderSystem) {
  // ‖k/(s + a)‖₂ = k/√(2a)
  EXPECT_NEAR(H2Norm(FirstOrder(-4.0, 3.0)), 3.0 / std::sqrt(8.0), 1e-12);
  EXPECT_TRUE(std::isinf(H2Norm(FirstOrder(1.0, 1.0))));                       // unstable
  EXPECT_TRUE(std::isinf(H2Norm(Realize(Rational{{1.0, 0.0}, {1.0, 1.0}}))));  // D ≠ 0
}

TEST(StateSpace, LowerLftClosesUnityFeedback) {
  // The regulator z = y = w − G·u closed by u = 4·y gives S = 1/(1 + 4·G).
  const StateSpace g = FirstOrder(-1.0, 1.0);
  StateSpace p{g.a, Eigen::MatrixXd(1, 2), Eigen::MatrixXd(2, 1), Eigen::MatrixXd(2, 2)};
  p.b << 0.0, g.b(0, 0);
  p.c << -g.c(0, 0), -g.c(0, 0);
  p.d << 1.0, 0.0, 1.0, 0.0;
  const StateSpace s = LowerLft(p, StaticGain(4.0), 1, 1);  // S = 1/(1 + 4/(s+1)) = (s+1)/(s+5)
  for (double w : {0.0, 1.0, 10.0}) {
    const std::complex<double> jw(0.0, w);
    EXPECT_NEAR(std::abs(Evaluate(s, jw)(0, 0) - (jw + 1.0) / (jw + 5.0)), 0.0, 1e-12);
  }
}

TEST(StateSpace, PbhTests) {
  Eigen::MatrixXd a(2, 2), b(2, 1), c(1, 2);
  a << 1.0, 0.0, 0.0, -1.0;  // unstable mode 1, stable mode −1
  b << 0.0, 1.0;             // only the stable mode is driven
  c << 1.0, 0.0;
  EXPECT_FALSE(IsStabilizable(a, b));
  EXPECT_TRUE(IsDetectable(c, a));
  b << 1.0, 0.0;
  c << 0.0, 1.0;
  EXPECT_TRUE(IsStabilizable(a, b));
  EXPECT_FALSE(IsDetectable(c, a));
}

TEST(StateSpace, CheckShapeNamesTheDimensions) {
  const StateSpace bad{Eigen::MatrixXd::Zero(2, 2), Eigen::MatrixXd::Zero(3, 1), Eigen::MatrixXd::Zero(1, 2),
                       Eigen::MatrixXd::Zero(1, 1)};
  try {
    bad.CheckShape();
    FAIL();
  } catch (const InternalError& e) {
    EXPECT_NE(std::string(e.what()).find("B 3x1"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace dampsel::lti
