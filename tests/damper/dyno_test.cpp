#include "damper/dyno.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <string>

namespace dampsel::damper {
namespace {

// A crank dyno: x = A·sin(ωt), v = A·ω·cos(ωt); the damper makes 1500·v in
// compression and 900·v in rebound (dampsel's sign: F has the sign of v),
// the gas pushes the ends apart with 60 N, the load cell reads the opposite
// sign, and there is sensor noise. 300 Hz, 10 cycles plus a spin-up.
DynoSamples Synthetic(double speed_mps) {
  const double a = 0.019, w = speed_mps / a, fs = 300.0;
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 2.0);
  DynoSamples s;
  const double t_end = 11.0 * 2.0 * std::numbers::pi / w;
  for (double t = 0.0; t < t_end; t += 1.0 / fs) {
    const double ramp = std::min(1.0, t / (2.0 * std::numbers::pi / w));  // the first cycle spins up
    const double x = a * std::sin(w * t), v = ramp * a * w * std::cos(w * t);
    const double force = (v < 0 ? 1500.0 : 900.0) * v - 60.0;
    s.time_s.push_back(t);
    s.displacement_m.push_back(ramp * x);
    s.force_N.push_back(-force + noise(rng));
    s.temperature_C.push_back(25.0 + t / t_end);
  }
  return s;
}

TEST(Dyno, RecoversTheDampingOfASyntheticRun) {
  const DynoResult r = ProcessDynoRun(Synthetic(0.127));
  EXPECT_NEAR(r.sample_rate_hz, 300.0, 1e-6);
  EXPECT_TRUE(r.force_reversed);
  EXPECT_NEAR(r.gas_force_N, -60.0, 6.0);  // pushes apart: negative in dampsel's convention
  EXPECT_FALSE(r.gas_force_pulls);
  EXPECT_NEAR(r.peak_speed_mps, 0.127, 0.005);
  EXPECT_GE(r.half_cycles_used, 18);
  EXPECT_GE(r.half_cycles_trimmed, 1);  // the spin-up
  ASSERT_GE(r.binned_compression.size(), 8u);
  for (const DynoPoint& p : r.binned_compression) {
    if (p.speed_mps > 0.03) {
      EXPECT_NEAR(p.force_N, 1500.0 * p.speed_mps, 0.05 * 1500.0 * p.speed_mps + 4.0) << p.speed_mps;
    }
  }
  for (const DynoPoint& p : r.binned_rebound) {
    if (p.speed_mps > 0.03) {
      EXPECT_NEAR(p.force_N, 900.0 * p.speed_mps, 0.05 * 900.0 * p.speed_mps + 4.0) << p.speed_mps;
    }
  }
  for (const DynoPoint& p : r.peak_compression) EXPECT_NEAR(p.force_N, 1500.0 * p.speed_mps, 12.0);
  EXPECT_NEAR(r.temperature_min_C, 25.0, 1e-9);
  EXPECT_NEAR(r.temperature_max_C, 26.0, 0.01);
}

// The loops keep the used half-cycles as processed: the displacement about
// its mean with the stroke's amplitude, and a force whose work over the
// samples, ∮F dx, is the energy the synthetic damper dissipates: c·π·A²·ω/2
// per half-cycle, 1500 N·s/m in compression and 900 in rebound.
TEST(Dyno, KeepsTheLoopsOfTheUsedHalfCycles) {
  const double a = 0.019, speed = 0.127, w = speed / a;
  const DynoResult r = ProcessDynoRun(Synthetic(speed));
  const auto n = r.loop_force_N.size();
  ASSERT_GT(n, 100u);
  ASSERT_EQ(r.loop_displacement_m.size(), n);
  ASSERT_EQ(r.loop_velocity_mps.size(), n);
  double x_max = 0.0, work = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    if (std::isnan(r.loop_force_N[k])) continue;
    x_max = std::max(x_max, std::abs(r.loop_displacement_m[k]));
    if (k + 1 < n && !std::isnan(r.loop_force_N[k + 1]))
      work +=
          0.5 * (r.loop_force_N[k] + r.loop_force_N[k + 1]) * (r.loop_displacement_m[k + 1] - r.loop_displacement_m[k]);
  }
  EXPECT_NEAR(x_max, a, 0.03 * a);
  const double expected =
      (static_cast<double>(r.peak_compression.size()) * 1500.0 + static_cast<double>(r.peak_rebound.size()) * 900.0) *
      std::numbers::pi * a * a * w / 2.0;
  EXPECT_NEAR(std::abs(work), expected, 0.05 * expected);
}

TEST(Dyno, FilterPassesTheStrokeAndStopsNoise) {
  const double fs = 300.0;
  std::vector<double> slow, fast;
  for (int i = 0; i < 3000; ++i) {
    slow.push_back(std::sin(2.0 * std::numbers::pi * 1.0 * i / fs));
    fast.push_back(std::sin(2.0 * std::numbers::pi * 60.0 * i / fs));
  }
  const auto ys = FiltFiltButterworth2(slow, 15.0, fs), yf = FiltFiltButterworth2(fast, 15.0, fs);
  double es = 0, af = 0;
  for (int i = 300; i < 2700; ++i) es = std::max(es, std::abs(ys[i] - slow[i])), af = std::max(af, std::abs(yf[i]));
  EXPECT_LT(es, 2e-3);  // |H(1 Hz)|² ≈ 1, no phase lag
  EXPECT_LT(af, 0.01);  // |H(60 Hz)|² = 1/(1 + 4⁴) ≈ 0.0039
  // The gain the cutoff check uses is the filter's own: at 25 Hz, sampled at
  // its peaks (12 samples a period), 0.109 against 0.115 unwarped.
  std::vector<double> mid;
  mid.reserve(3000);
  for (int i = 0; i < 3000; ++i) mid.push_back(std::sin(2.0 * std::numbers::pi * 25.0 * i / fs));
  const auto ym = FiltFiltButterworth2(mid, 15.0, fs);
  double am = 0;
  for (int i = 300; i < 2700; ++i) am = std::max(am, std::abs(ym[i]));
  EXPECT_NEAR(am, FiltFiltButterworth2Gain(25.0, 15.0, fs), 1e-4);
  EXPECT_NEAR(FiltFiltButterworth2Gain(15.0, 15.0, fs), 0.5, 1e-12);
  EXPECT_THROW(FiltFiltButterworth2(slow, 200.0, fs), std::invalid_argument);
}

// A cutoff that attenuates the stroke itself is refused: at 2 Hz on this
// 1.06 Hz stroke every velocity came out 7.5 % low, without a word.
TEST(Dyno, ACutoffThatAttenuatesTheStrokeIsRefused) {
  const double stroke_hz = 0.127 / 0.019 / (2.0 * std::numbers::pi);
  EXPECT_NEAR(ProcessDynoRun(Synthetic(0.127)).stroke_hz, stroke_hz, 0.01 * stroke_hz);
  DynoOptions o;
  o.cutoff_hz = 2.0;
  try {
    ProcessDynoRun(Synthetic(0.127), o);
    ADD_FAILURE() << "a 2 Hz cutoff on a 1.06 Hz stroke was taken";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()).rfind("dyno: the 2 Hz low-pass attenuates the run's stroke (1.0", 0), 0u)
        << e.what();
    EXPECT_NE(std::string(e.what()).find(" Hz) by 7."), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("the cutoff must be at least 3.4 Hz (at most 1 % attenuation)"),
              std::string::npos)
        << e.what();
  }
  o.cutoff_hz = 3.4;  // just passes: 1 % at most
  const DynoResult r = ProcessDynoRun(Synthetic(0.127), o);
  EXPECT_NEAR(r.peak_speed_mps, 0.127, 0.015 * 0.127);
}

TEST(Dyno, RejectsBadTimeAndShortRuns) {
  DynoSamples s = Synthetic(0.127);
  s.time_s[100] = s.time_s[99];
  EXPECT_THROW(ProcessDynoRun(s), std::invalid_argument);
  s = Synthetic(0.127);
  for (std::size_t i = 200; i < s.time_s.size(); ++i) s.time_s[i] += 0.002;  // one 0.0053 s gap: jitter
  EXPECT_THROW(ProcessDynoRun(s), std::invalid_argument);
  s = Synthetic(0.127);
  s.time_s.resize(400), s.displacement_m.resize(400), s.force_N.resize(400);
  EXPECT_THROW(ProcessDynoRun(s), std::invalid_argument);  // under two cycles
  // Milliseconds read as seconds: the refusal names the likely cause (it gave only the filter's Nyquist rule).
  s = Synthetic(0.127);
  for (double& t : s.time_s) t *= 1000.0;
  try {
    ProcessDynoRun(s);
    ADD_FAILURE() << "a run sampled at 0.3 Hz was processed";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()),
              "dyno: sampled at 0.3 Hz, too slowly for the 15 Hz low-pass cutoff (it must be below the Nyquist "
              "frequency 0.15 Hz): is the time column in seconds? A name such as time_ms gives its unit; --cutoff-hz "
              "sets the cutoff");
  }
}

}  // namespace
}  // namespace dampsel::damper
