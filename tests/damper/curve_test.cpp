#include "damper/curve.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace dampsel::damper {
namespace {

TEST(Pchip, ExactAtKnotsAndMonotoneBetween) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> step(0.01, 0.3), rise(0.0, 50.0);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<double> x{0.0}, y{0.0};
    for (int i = 0; i < 12; ++i) {
      x.push_back(x.back() + step(rng));
      y.push_back(y.back() + (i % 4 == 3 ? 0.0 : rise(rng)));  // flat stretches too
    }
    const Pchip p(x, y);
    for (std::size_t i = 0; i < x.size(); ++i) EXPECT_DOUBLE_EQ(p(x[i]), y[i]);
    double prev = -1.0;
    for (double t = 0.0; t <= x.back(); t += x.back() / 2000.0) {
      const double v = p(t);
      EXPECT_GE(v, prev - 1e-9) << "at " << t;
      prev = v;
    }
  }
}

TEST(Pchip, ReproducesALine) {
  const Pchip p({0.0, 1.0, 3.0, 4.0}, {1.0, 3.0, 7.0, 9.0});
  for (double t : {0.5, 2.0, 3.7}) EXPECT_NEAR(p(t), 1.0 + 2.0 * t, 1e-12);
}

TEST(Pchip, RejectsBadKnots) {
  EXPECT_THROW(Pchip({0.0, 0.0}, {1.0, 2.0}), std::invalid_argument);
  EXPECT_THROW(Pchip({0.0}, {1.0}), std::invalid_argument);
  EXPECT_THROW(Pchip({0.0, 1.0}, {1.0}), std::invalid_argument);
}

Curve LinearCurve(double c_comp, double c_reb) {
  return {Branch({0.1, 0.2, 0.3}, {0.1 * c_comp, 0.2 * c_comp, 0.3 * c_comp}),
          Branch({0.1, 0.2, 0.3}, {0.1 * c_reb, 0.2 * c_reb, 0.3 * c_reb})};
}

TEST(Curve, SignConventionAndExtrapolationFlag) {
  const Curve c = LinearCurve(1000.0, 2000.0);
  EXPECT_NEAR(c.At(-0.15).force_N, -150.0, 1e-9);  // compression: v < 0, F < 0
  EXPECT_NEAR(c.At(0.15).force_N, 300.0, 1e-9);
  EXPECT_FALSE(c.At(0.3).extrapolated);
  const Branch::Value beyond = c.At(0.5);
  EXPECT_TRUE(beyond.extrapolated);
  EXPECT_NEAR(beyond.force_N, 1000.0, 1e-9);  // the high-speed rate continued from the last point
  EXPECT_TRUE(c.At(-0.4).extrapolated);
  EXPECT_EQ(c.At(0.0).force_N, 0.0);
  EXPECT_NEAR(EquivalentDamping(c, -0.2), 1000.0, 1e-9);
}

// One extrapolation rule for every curve: the high-speed rate of the
// bilinear split past the last point, so that one noisy last interval (a
// dyno's binned curve, a digitizer's last click) neither flattens the tail
// nor steepens it. With the last-secant rule this tail was flat (a last
// point 2 N below its neighbour) for one run and steep for the next.
TEST(Curve, ExtrapolationIsTheHighSpeedRateNotTheLastSecant) {
  // Bilinear: 4000 N·s/m to 0.05 m/s, then 800 N·s/m; the last point dips.
  std::vector<double> v{0.01, 0.02, 0.05, 0.1, 0.15, 0.2, 0.25}, f;
  for (double s : v) f.push_back(s <= 0.05 ? 4000.0 * s : 200.0 + 800.0 * (s - 0.05));
  f.back() = f[f.size() - 2] - 2.0;
  const Branch b(v, f);
  const double slope = (b.At(0.35).force_N - b.At(0.3).force_N) / 0.05;
  EXPECT_NEAR(slope, BestKneeSplit(v, f).c_high_Nspm, 1e-9);
  EXPECT_NEAR(slope, 800.0,
              120.0);  // 688: the dip pulls the least squares a little; the last secant would be −40 (flat)
  EXPECT_NEAR(b.At(0.3).force_N, f.back() + slope * 0.05, 1e-9);  // continued from the last measured point
  // A one-point branch continues its secant F/v.
  EXPECT_NEAR(Branch({0.1}, {150.0}).At(0.2).force_N, 300.0, 1e-9);
}

TEST(Curve, FiguresOfABilinearCurve) {
  // 3000 N·s/m up to a knee at 0.05 m/s, then 800 N·s/m.
  std::vector<double> v, f;
  for (double s = 0.01; s <= 0.3001; s += 0.01) {
    v.push_back(s);
    f.push_back(s <= 0.05 ? 3000.0 * s : 150.0 + 800.0 * (s - 0.05));
  }
  const Curve c{Branch(v, f), Branch(v, std::vector<double>(f.size(), 0.0))};
  const CurveFigures fig = ComputeFigures(c);
  EXPECT_NEAR(fig.compression.low_speed_damping_Nspm, 3000.0, 1e-6);
  EXPECT_NEAR(fig.compression.high_speed_damping_Nspm, 800.0, 1e-6);
  EXPECT_NEAR(fig.compression.knee_speed_mps, 0.05, 1e-9);
  EXPECT_DOUBLE_EQ(fig.rebound_to_compression[0], 0.0);
}

TEST(Curve, CriticalDampingRatioThroughMotionRatio) {
  // ζ = c·MR²/(2√(k·m)): 1500·0.8²/(2·√(20000·300)) = 0.19596
  EXPECT_NEAR(CriticalDampingRatio(1500.0, 0.8, 20000.0, 300.0), 1500.0 * 0.64 / (2.0 * std::sqrt(6e6)), 1e-12);
  EXPECT_THROW(CriticalDampingRatio(1500.0, 0.0, 20000.0, 300.0), std::invalid_argument);
}

TEST(Branch, RejectsBadPoints) {
  EXPECT_THROW(Branch({}, {}), std::invalid_argument);
  EXPECT_THROW(Branch({0.0, 0.1}, {0.0, 1.0}), std::invalid_argument);
  EXPECT_THROW(Branch({0.2, 0.1}, {1.0, 2.0}), std::invalid_argument);
  EXPECT_THROW(Branch({0.1}, {-1.0}), std::invalid_argument);
}

}  // namespace
}  // namespace dampsel::damper
