#include "ride/iso2631.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

namespace dampsel::ride {
namespace {

TEST(Iso2631, WeightingTestVectors) {
  const double f[] = {0.5, 1, 2, 4, 8, 16, 31.5, 80};
  const double wk[] = {0.41825, 0.48247, 0.53141, 0.96718, 1.03637, 0.76870, 0.40475, 0.13237};
  for (int i = 0; i < 8; ++i)
    EXPECT_NEAR(std::abs(WeightingResponse(Weighting::kWk, f[i])), wk[i], 5e-6) << f[i] << " Hz";
  const double fd[] = {1, 4, 10};
  const double wd[] = {1.01102, 0.51191, 0.20171};
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(std::abs(WeightingResponse(Weighting::kWd, fd[i])), wd[i], 5e-6) << fd[i] << " Hz";
}

TEST(Iso2631, StateSpaceEqualsTheFormula) {
  for (Weighting w : {Weighting::kWk, Weighting::kWd}) {
    const lti::StateSpace sys = WeightingSystem(w);
    for (double f : {0.1, 0.5, 2.0, 8.0, 50.0, 400.0}) {
      const auto ss = lti::Evaluate(sys, {0.0, 2.0 * std::numbers::pi * f})(0, 0);
      const auto formula = WeightingResponse(w, f);
      EXPECT_NEAR(std::abs(ss - formula) / std::abs(formula), 0.0, 1e-9) << ToString(w) << " " << f;
    }
  }
}

// The sampled filter at 1 kHz against the analog weighting: the amplitude of
// the steady response to a sampled sine, 0.5 to 80 Hz.
TEST(Iso2631, DiscreteFilterMatchesTheAnalogWeightingWithinOnePercentTo80Hz) {
  const double fs = 1000.0;
  const WeightingFilter filter(Weighting::kWk, fs);
  double worst = 0.0;
  for (double f : {0.5, 1.0, 4.0, 8.0, 16.0, 31.5, 50.0, 63.0, 80.0}) {
    const int n = static_cast<int>(fs * (40.0 + 40.0 / f));
    std::vector<double> u(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) u[static_cast<std::size_t>(i)] = std::sin(2.0 * std::numbers::pi * f * i / fs);
    const std::vector<double> y = filter.Apply(u);
    // Amplitude by projection on sin and cos over whole periods at the end.
    const int periods = static_cast<int>(std::floor(20.0 * f)), m = static_cast<int>(std::llround(periods * fs / f));
    double s = 0, c = 0;
    for (int i = n - m; i < n; ++i) {
      s += y[static_cast<std::size_t>(i)] * std::sin(2.0 * std::numbers::pi * f * i / fs);
      c += y[static_cast<std::size_t>(i)] * std::cos(2.0 * std::numbers::pi * f * i / fs);
    }
    const double amplitude = 2.0 * std::hypot(s, c) / m;
    const double expected = std::abs(WeightingResponse(Weighting::kWk, f));
    EXPECT_NEAR(amplitude / expected, 1.0, 0.01) << f << " Hz";
    worst = std::max(worst, std::abs(amplitude / expected - 1.0));
  }
  RecordProperty("worst_relative_error", std::to_string(worst));
  EXPECT_LT(worst, 0.002);  // measured 0.07 % at 80 Hz; without the 3-tap compensation it is 2.1 %
}

TEST(Iso2631, SineOfUnitAmplitudeForTenSeconds) {
  const double fs = 1000.0, f = 5.0;  // 200 samples a period: the peaks are sampled
  std::vector<double> a;
  a.reserve(10000);
  for (int i = 0; i < 10000; ++i) a.push_back(std::sin(2.0 * std::numbers::pi * f * i / fs));
  const WeightedMetrics m = EvaluateWeighted(a, fs);
  EXPECT_NEAR(m.aw_mps2, 0.70711, 1e-5);
  EXPECT_NEAR(m.crest_factor, 1.41421, 1e-4);
  EXPECT_NEAR(m.vdv_mps175, 1.39158, 1e-5);
  EXPECT_NEAR(m.mtvv_mps2, 0.70711, 1e-4);
  EXPECT_EQ(m.comfort_label, "fairly uncomfortable");
}

// A simulated trace must hold the band to 80 Hz: at 10 Hz a ride on a step
// was rated by a Wk that saw 5 Hz of it, unsaid.
TEST(Iso2631, ASimulatedTraceMustHoldTheComfortBand) {
  EXPECT_NO_THROW(RequireComfortBand(1e-3));
  EXPECT_NO_THROW(RequireComfortBand(0.5 / kComfortBandTopHz));  // 160 Hz: the least
  try {
    RequireComfortBand(0.1);
    ADD_FAILURE() << "accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(),
                 "time step 0.1 s: sampled at 10 Hz, a trace holds frequencies up to 5 Hz, and the ISO 2631-1 band "
                 "reaches 80 Hz: the Wk-weighted figures would omit what lies above; the time step must be at most "
                 "0.00625 s");
  }
  EXPECT_THROW(RequireComfortBand(NAN), std::invalid_argument);
}

TEST(Iso2631, ComfortBands) {
  EXPECT_EQ(ComfortLabel(0.2), "not uncomfortable");
  EXPECT_EQ(ComfortLabel(0.4), "a little uncomfortable");
  EXPECT_EQ(ComfortLabel(0.9), "uncomfortable");
  EXPECT_EQ(ComfortLabel(1.3), "very uncomfortable");
  EXPECT_EQ(ComfortLabel(2.5), "extremely uncomfortable");
  EXPECT_THROW(EvaluateWeighted({1.0}, 1000.0), std::invalid_argument);
}

}  // namespace
}  // namespace dampsel::ride
