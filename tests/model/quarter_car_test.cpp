#include "model/quarter_car.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace dampsel::model {
namespace {

TEST(QuarterCar, DefaultsAreThePapers) {
  const QuarterCar car;
  EXPECT_EQ(car.sprung_mass_kg, 243.0);
  EXPECT_EQ(car.unsprung_mass_kg, 40.0);
  EXPECT_EQ(car.suspension_damping_Nspm, 370.0);
  EXPECT_EQ(car.tyre_damping_Nspm, 414.0);
  EXPECT_EQ(car.suspension_stiffness_Npm, 14671.0);
  EXPECT_EQ(car.tyre_stiffness_Npm, 124660.0);
}

TEST(QuarterCar, StaticDeflectionSolvesKxEqualsWeight) {
  const QuarterCar car;
  const double g = 9.80665;
  const StaticDeflection sd = StaticDeflectionUnderGravity(car, g);
  // By hand: the spring carries the body, the tyre carries body and wheel.
  EXPECT_NEAR(sd.suspension_m, 243.0 * g / 14671.0, 1e-12);
  EXPECT_NEAR(sd.tyre_m, 283.0 * g / 124660.0, 1e-12);
  // And the same from eq. (6): K·x = −M·g·[1, 1].
  const SecondOrderForm f = MatricesOf(car);
  const Eigen::Vector2d x = f.k.lu().solve(-f.m * Eigen::Vector2d(g, g));
  EXPECT_NEAR(x(0) - x(1), -sd.suspension_m, 1e-12);
  EXPECT_NEAR(x(1), -sd.tyre_m, 1e-12);
}

TEST(QuarterCar, UndampedNaturalFrequenciesSolveTheCharacteristicQuartic) {
  const QuarterCar car;
  const double ms = car.sprung_mass_kg, mu = car.unsprung_mass_kg;
  const double ks = car.suspension_stiffness_Npm, kt = car.tyre_stiffness_Npm;
  // det(K − ω²M) = Ms·Mus·ω⁴ − (Ms·(Ks + Kus) + Mus·Ks)·ω² + Ks·Kus = 0
  const double a = ms * mu, b = -(ms * (ks + kt) + mu * ks), c = ks * kt;
  const double disc = std::sqrt(b * b - 4 * a * c);
  const Eigen::Vector2d w = UndampedNaturalFrequencies(car);
  EXPECT_NEAR(w(0), std::sqrt((-b - disc) / (2 * a)), 1e-9);
  EXPECT_NEAR(w(1), std::sqrt((-b + disc) / (2 * a)), 1e-9);
  EXPECT_NEAR(w(0), 7.3, 0.1);   // body ≈ 1.17 Hz
  EXPECT_NEAR(w(1), 59.0, 1.0);  // wheel hop ≈ 9.4 Hz
}

TEST(QuarterCar, EigenvaluesOfThePapersCar) {
  const Eigen::VectorXcd p = lti::Poles(PlantModel(QuarterCar{}));
  std::vector<std::complex<double>> upper;
  for (Eigen::Index i = 0; i < p.size(); ++i) {
    if (p(i).imag() > 0) upper.push_back(p(i));
  }
  ASSERT_EQ(upper.size(), 2u);
  std::sort(upper.begin(), upper.end(), [](auto x, auto y) { return x.imag() < y.imag(); });
  EXPECT_NEAR(upper[0].real(), -0.6170, 1e-3);
  EXPECT_NEAR(upper[0].imag(), 7.3263, 1e-3);
  EXPECT_NEAR(upper[1].real(), -9.9444, 1e-3);
  EXPECT_NEAR(upper[1].imag(), 58.1543, 1e-3);
}

TEST(QuarterCar, TransferMatrixEqualsStateSpaceAtManyFrequencies) {
  const QuarterCar car;
  const lti::StateSpace h = lti::Subsystem(PlantModel(car), {kRel, kPassiveForce}, {kRoad, kActuator});
  for (double w : {0.0, 0.3, 1.0, 7.3, 20.0, 58.0, 200.0, 3000.0}) {
    const std::complex<double> s(0.0, w);
    const Eigen::Matrix2cd direct = TransferMatrix(car, s);
    const Eigen::MatrixXcd ss = lti::Evaluate(h, s);
    for (int i = 0; i < 2; ++i) {
      for (int j = 0; j < 2; ++j) {
        EXPECT_NEAR(std::abs(ss(i, j) - direct(i, j)), 0.0, 1e-10 * std::max(1.0, std::abs(direct(i, j))))
            << "entry " << i << "," << j << " at w = " << w;
      }
    }
  }
}

TEST(QuarterCar, RoadFeedthroughIsTheExactTyreDampingImpulse) {
  // A road step of h makes ż_us jump by Bus·h/Mus (N·u̇ integrated once), so
  // the deflection velocity jumps by −Bus·h/Mus; the body acceleration
  // jumps by Bs·Bus·h/(Ms·Mus). No road derivative is taken anywhere.
  const QuarterCar car;
  const lti::StateSpace p = PlantModel(car);
  EXPECT_NEAR(p.d(kRelVelocity, kRoad), -414.0 / 40.0, 1e-12);
  EXPECT_NEAR(p.d(kSprungAccel, kRoad), 370.0 * 414.0 / (243.0 * 40.0), 1e-12);
  EXPECT_NEAR(p.d(kSprungAccel, kActuator), -1.0 / 243.0, 1e-15);  // eq. (1)
  EXPECT_EQ(p.d(kRel, kRoad), 0.0);
}

TEST(QuarterCar, DcGainsFollowFromStatics) {
  const QuarterCar car;
  const Eigen::MatrixXd dc = lti::DcGain(PlantModel(car));
  EXPECT_NEAR(dc(kRel, kActuator), -1.0 / car.suspension_stiffness_Npm, 1e-15);  // F_c pulls the masses together
  EXPECT_NEAR(dc(kRel, kRoad), 0.0, 1e-12);
  EXPECT_NEAR(dc(kTyreDeflection, kRoad), 0.0, 1e-12);
  EXPECT_NEAR(dc(kPassiveForce, kActuator), -1.0, 1e-12);  // the spring balances F_c
}

struct BadField {
  double QuarterCar::*member;
  double value;
  const char* expected;
};

class QuarterCarValidate : public ::testing::TestWithParam<BadField> {};

TEST_P(QuarterCarValidate, NamesTheFieldAndTheRule) {
  QuarterCar car;
  car.*(GetParam().member) = GetParam().value;
  try {
    car.Validate();
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(GetParam().expected), std::string::npos) << e.what();
  }
  EXPECT_THROW(PlantModel(car), std::invalid_argument);
}

INSTANTIATE_TEST_SUITE_P(
    BadInputs, QuarterCarValidate,
    ::testing::Values(BadField{&QuarterCar::sprung_mass_kg, 0.0, "sprung_mass_kg must be > 0"},
                      BadField{&QuarterCar::unsprung_mass_kg, -1.0, "unsprung_mass_kg must be > 0"},
                      BadField{&QuarterCar::suspension_stiffness_Npm, -5.0, "suspension_stiffness_Npm must be > 0"},
                      BadField{&QuarterCar::tyre_stiffness_Npm, 0.0, "tyre_stiffness_Npm must be > 0"},
                      BadField{&QuarterCar::tyre_damping_Nspm, -1.0, "tyre_damping_Nspm must be >= 0"},
                      BadField{&QuarterCar::suspension_damping_Nspm, std::numeric_limits<double>::quiet_NaN(),
                               "suspension_damping_Nspm must be finite"},
                      BadField{&QuarterCar::sprung_mass_kg, std::numeric_limits<double>::infinity(),
                               "sprung_mass_kg must be finite"}));

}  // namespace
}  // namespace dampsel::model

namespace dampsel::model {
namespace {

// Without damping the modes are the undamped natural frequencies with ζ = 0;
// a single mass-spring-damper limit (stiff tyre) gives the textbook ζ.
// A value in another unit (grams, N/mm, kN·s/m) gave figures that looked
// like any other car's, without a word.
TEST(QuarterCar, OutsideVehicleRangesNamesTheModeAndTheValuesItRestsOn) {
  EXPECT_TRUE(OutsideVehicleRanges(QuarterCar{}).empty());  // the paper's car: 1.17 Hz body, 9.4 Hz hop
  QuarterCar grams;
  grams.sprung_mass_kg = 243000.0;
  const std::vector<std::string> heavy = OutsideVehicleRanges(grams);
  ASSERT_EQ(heavy.size(), 1u);
  EXPECT_EQ(heavy[0],
            "the body mode (undamped) is at 0.037 Hz, below the 0.3–8 Hz of road and race vehicles: check "
            "sprung_mass_kg 243000 kg, suspension_stiffness_Npm 14671 N/m and tyre_stiffness_Npm 124660 N/m, and "
            "their units");
  QuarterCar stiff;
  stiff.suspension_stiffness_Npm = 14671e3;  // N/mm typed as N/m the other way round
  const std::vector<std::string> hop = OutsideVehicleRanges(stiff);
  ASSERT_EQ(hop.size(), 1u);
  EXPECT_EQ(hop[0].rfind("the wheel-hop mode (undamped) is at 104 Hz, above the 3–50 Hz", 0), 0u) << hop[0];
  QuarterCar damped;
  damped.suspension_damping_Nspm = 370e3;
  damped.tyre_damping_Nspm = 414e3;
  const std::vector<std::string> ratios = OutsideVehicleRanges(damped);
  ASSERT_EQ(ratios.size(), 2u);
  EXPECT_EQ(ratios[0],
            "the body's damping ratio is 98, above the 3 of road and race vehicles: check suspension_damping_Nspm "
            "370000 N·s/m, and its unit");
  EXPECT_EQ(ratios[1].rfind("the tyre's damping ratio is 92.7, above the 3", 0), 0u) << ratios[1];
  // At the ranges' edges: inside.
  QuarterCar race;
  race.suspension_stiffness_Npm = 243.0 * std::pow(2.0 * M_PI * 4.0, 2);  // a 4 Hz body on its spring
  EXPECT_TRUE(OutsideVehicleRanges(race).empty());
}

TEST(NaturalModes, UndampedLimitAndTheTextbookRatio) {
  QuarterCar car;
  car.suspension_damping_Nspm = car.tyre_damping_Nspm = 0.0;
  const Modes m = NaturalModes(car);
  const Eigen::Vector2d w = UndampedNaturalFrequencies(car);
  EXPECT_NEAR(m.body.frequency_hz, w(0) / (2 * M_PI), 1e-9 * w(0));
  EXPECT_NEAR(m.wheel_hop.frequency_hz, w(1) / (2 * M_PI), 1e-9 * w(1));
  EXPECT_NEAR(m.body.damping_ratio, 0.0, 1e-9);
  QuarterCar stiff;
  stiff.tyre_stiffness_Npm = 1e10;
  stiff.tyre_damping_Nspm = 0.0;
  const Modes s = NaturalModes(stiff);
  const double wn = std::sqrt(stiff.suspension_stiffness_Npm / stiff.sprung_mass_kg);
  EXPECT_NEAR(s.body.frequency_hz, wn / (2 * M_PI), 1e-4 * wn);
  EXPECT_NEAR(s.body.damping_ratio, stiff.suspension_damping_Nspm / (2 * stiff.sprung_mass_kg * wn), 1e-4);
}

}  // namespace
}  // namespace dampsel::model
