#include "control/rational.h"

#include <gtest/gtest.h>

namespace dampsel::control {
namespace {

std::complex<double> Eval(const Rational& r, std::complex<double> s) {
  auto poly = [s](const std::vector<double>& p) {
    std::complex<double> v = 0.0;
    for (double c : p) v = v * s + c;
    return v;
  };
  return poly(r.num) / poly(r.den);
}

TEST(Rational, RealizeMatchesTheRationalFunction) {
  for (const Rational& r : {Rational{{1e3}, {0.01, 1.0}}, Rational{{2.0, 3.0, 4.0}, {1.0, 5.0, 6.0}},
                            Rational{{0.0, 0.0, 7.0}, {2.0, 1.0}}, Rational{{3.0}, {1.0}}}) {
    const lti::StateSpace g = Realize(r);
    for (double w : {0.0, 0.5, 3.0, 100.0}) {
      const std::complex<double> s(0.0, w);
      EXPECT_NEAR(std::abs(lti::Evaluate(g, s)(0, 0) - Eval(r, s)), 0.0, 1e-10 * std::max(1.0, std::abs(Eval(r, s))))
          << r.ToString() << " at " << w;
    }
  }
  EXPECT_THROW(Realize(Rational{{1.0, 0.0}, {1.0}}), std::invalid_argument);
}

TEST(Rational, ImproperWeightTimesStrictlyProperPlantIsOneProperSystem) {
  const Rational w3{{0.01, 1.0}, {1.0}};           // the paper's W3
  const Rational plant{{-1.0}, {370.0, 14671.0}};  // −1/(Bs·s + Ks)
  const lti::StateSpace g = Realize(plant);
  const lti::StateSpace wg = WeightTimesPlant(w3, g, "W3");
  EXPECT_EQ(wg.states(), g.states());  // shares the plant's state
  for (double w : {0.0, 1.0, 40.0, 1e4}) {
    const std::complex<double> s(0.0, w);
    EXPECT_NEAR(std::abs(lti::Evaluate(wg, s)(0, 0) - Eval(w3, s) * Eval(plant, s)), 0.0, 1e-12);
  }
  EXPECT_NEAR(wg.d(0, 0), -0.01 / 370.0, 1e-15);  // D12 of targets.md
}

TEST(Rational, SecondOrderImproperWeightNeedsRelativeDegreeTwo) {
  const Rational w{{1.0, 0.0, 1.0}, {1.0}};  // s² + 1
  const Rational rd2{{1.0}, {1.0, 2.0, 1.0}}, rd1{{1.0, 1.0}, {1.0, 3.0, 2.0}};
  const lti::StateSpace wg = WeightTimesPlant(w, Realize(rd2), "W3");
  for (double x : {0.5, 2.0}) {
    const std::complex<double> s(0.0, x);
    EXPECT_NEAR(std::abs(lti::Evaluate(wg, s)(0, 0) - Eval(w, s) * Eval(rd2, s)), 0.0, 1e-12);
  }
  EXPECT_THROW(WeightTimesPlant(w, Realize(rd1), "W3"), std::invalid_argument);
  // A plant with a feedthrough cannot take any improper weight.
  EXPECT_THROW(WeightTimesPlant(Rational{{1.0, 1.0}, {1.0}}, Realize(Rational{{1.0, 2.0}, {1.0, 1.0}}), "W3"),
               std::invalid_argument);
}

TEST(Rational, ValidateRejectsBadCoefficients) {
  EXPECT_THROW(Rational({{1.0}, {0.0, 0.0}}).Validate("W1"), std::invalid_argument);
  EXPECT_THROW(Rational({{NAN}, {1.0}}).Validate("W1"), std::invalid_argument);
  EXPECT_THROW(Rational({{}, {1.0}}).Validate("W1"), std::invalid_argument);
  EXPECT_EQ(Rational({{0.0, 2.0}, {1.0, 1.0}}).NumeratorDegree(), 0);
}

}  // namespace
}  // namespace dampsel::control
