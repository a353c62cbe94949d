#include "road/road.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <stdexcept>
#include <string>
#include <unsupported/Eigen/FFT>

namespace dampsel::road {
namespace {

// The message of the std::invalid_argument that make() throws, or "accepted".
template <typename F>
std::string ErrorOf(F make) {
  try {
    make();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "accepted";
}

TEST(Iso8608, ClassesAndBandVariance) {
  EXPECT_DOUBLE_EQ(Iso8608Gd0('A'), 16e-6);
  EXPECT_DOUBLE_EQ(Iso8608Gd0('H'), 262144e-6);
  EXPECT_THROW(Iso8608Gd0('I'), std::invalid_argument);
  // targets.md §4: σ over 0.011–2.83 cycle/m.
  const double sigma_mm[] = {3.81, 7.61, 15.23};
  for (int i = 0; i < 3; ++i) {
    Iso8608 r;
    r.road_class = static_cast<char>('A' + i);
    EXPECT_NEAR(1e3 * std::sqrt(r.Variance()), sigma_mm[i], 0.01) << r.road_class;
  }
  Iso8608 empty;
  empty.band_high_cycpm = empty.band_low_cycpm;
  EXPECT_THROW(empty.Validate(), std::invalid_argument);
}

double Variance(const std::vector<double>& x) {
  const double m = std::accumulate(x.begin(), x.end(), 0.0) / static_cast<double>(x.size());
  double s = 0.0;
  for (double v : x) s += (v - m) * (v - m);
  return s / static_cast<double>(x.size());
}

TEST(Iso8608, SynthesisIsReproducibleAndHasTheBandVariance) {
  Iso8608 road;
  road.road_class = 'C';
  SamplingOptions s;
  s.speed_mps = 20.0;
  s.duration_s = 300.0;
  const RoadSignal a = SynthesizeIso8608(road, s, 7), b = SynthesizeIso8608(road, s, 7),
                   c = SynthesizeIso8608(road, s, 8);
  EXPECT_EQ(a.z_m, b.z_m);
  EXPECT_NE(a.z_m, c.z_m);
  EXPECT_NEAR(std::sqrt(Variance(a.z_m)) / std::sqrt(road.Variance()), 1.0, 0.01);
  // The derivative is the profile's own: Simpson's rule over two steps
  // integrates it back to the profile (error ~ (ω·dt)⁴/180 at 57 Hz).
  double worst = 0.0, scale = 0.0;
  for (std::size_t j = 1000; j < 3000; ++j) {
    const double dz = a.z_m[j + 1] - a.z_m[j - 1];
    const double simpson = s.time_step_s / 3.0 * (a.zdot_mps[j - 1] + 4.0 * a.zdot_mps[j] + a.zdot_mps[j + 1]);
    worst = std::max(worst, std::abs(dz - simpson));
    scale = std::max(scale, std::abs(dz));
  }
  EXPECT_LT(worst, 1e-3 * scale);
}

// Welch estimate (16 segments, Hann) of the temporal PSD against the target
// G_z(f) = Gd(n0)·n0²·v/f² in octave bands inside the road band.
TEST(Iso8608, SpectrumMatchesTheTargetPsd) {
  Iso8608 road;
  road.road_class = 'B';
  SamplingOptions s;
  s.speed_mps = 25.0;
  s.duration_s = 640.0;
  s.time_step_s = 1.0 / 256.0;
  const RoadSignal r = SynthesizeIso8608(road, s, 11);
  const std::size_t seg = 16384, segments = r.size() / seg;
  const double fs = 1.0 / s.time_step_s;
  std::vector<double> psd(seg / 2 + 1, 0.0), w(seg);
  double wsum = 0.0;
  for (std::size_t i = 0; i < seg; ++i) w[i] = 0.5 - 0.5 * std::cos(2.0 * M_PI * i / seg), wsum += w[i] * w[i];
  Eigen::FFT<double> fft;
  for (std::size_t k = 0; k < segments; ++k) {
    std::vector<double> x(seg);
    for (std::size_t i = 0; i < seg; ++i) x[i] = r.z_m[k * seg + i] * w[i];
    std::vector<std::complex<double>> X;
    fft.fwd(X, x);
    for (std::size_t i = 1; i <= seg / 2; ++i)
      psd[i] += 2.0 * std::norm(X[i]) / (fs * wsum) / static_cast<double>(segments);
  }
  const double df = fs / seg, g0 = Iso8608Gd0('B'), n0 = kIso8608N0;
  int bands = 0;
  for (double f = 1.0; f < 0.8 * road.band_high_cycpm * s.speed_mps; f *= 2.0) {  // 1, 2, 4, …, 32 Hz
    double measured = 0.0, target = 0.0;
    for (std::size_t i = static_cast<std::size_t>(f / df); i < static_cast<std::size_t>(2 * f / df); ++i) {
      measured += psd[i];
      target += g0 * n0 * n0 * s.speed_mps / std::pow(i * df, 2);
    }
    EXPECT_NEAR(measured / target, 1.0, 0.10) << "octave from " << f << " Hz";
    ++bands;
  }
  EXPECT_GE(bands, 5);
}

TEST(Road, DeterministicProfiles) {
  SamplingOptions s;
  s.speed_mps = 10.0;
  s.duration_s = 2.0;
  const RoadSignal bump = Bump(0.05, 2.0, s);
  EXPECT_NEAR(*std::max_element(bump.z_m.begin(), bump.z_m.end()), 0.05, 1e-6);
  EXPECT_EQ(bump.z_m[0], 0.0);
  const RoadSignal step = Step(0.01, s);
  EXPECT_EQ(step.z_m[0], 0.01);
  const RoadSignal sweep = SineSweep(0.01, 1.0, 5.0, s);
  EXPECT_NEAR(sweep.zdot_mps[0], 0.01 * 2 * M_PI * 1.0, 1e-12);
}

// A bump shorter than the sampling (bump:0.05,1e-9 gave aw 0: no sample
// fell on it), one cut off by the record's end, and a sweep beyond the
// Nyquist frequency (aliased to a lower one) are refused, each with its numbers.
TEST(Road, ProfilesTheSamplesCannotCarryAreRefused) {
  SamplingOptions s;
  s.speed_mps = 10.0;
  s.duration_s = 2.0;
  EXPECT_EQ(ErrorOf([&] { Bump(0.05, 1e-9, s); }),
            "bump: at 10 m/s the 1e-09 m bump passes in 1e-10 s, fewer than 10 time steps of 0.001 s; lengthen it or "
            "lower the speed");
  EXPECT_EQ(Bump(0.05, 0.1, s).z_m.size(), 2001u);  // 10 steps: the least accepted
  EXPECT_EQ(ErrorOf([&] { Bump(0.05, 20.0, s); }), "bump: it ends at 2.5 s, after the record's 2 s; run longer");
  // 2 s at 10 m/s hold 20.2 m (the FFT's period), not the band's 90.9 m.
  EXPECT_EQ(ErrorOf([&] { SynthesizeIso8608(Iso8608{}, s, 1); }),
            "ISO 8608 at 10 m/s: the record (20.2 m) is shorter than the band's longest wavelength, 90.9 m (0.011 "
            "cycle/m); at this speed the duration must be at least 9.09 s");
  SamplingOptions shortest = s;
  shortest.duration_s = Iso8608{}.shortest_record_s(s.speed_mps);
  EXPECT_NO_THROW(SynthesizeIso8608(Iso8608{}, shortest, 1));
  // rank has no time step to lower: the message gives the speed the step allows.
  SamplingOptions fast = shortest;
  fast.speed_mps = 200.0;
  EXPECT_EQ(ErrorOf([&] { SynthesizeIso8608(Iso8608{}, fast, 1); }),
            "ISO 8608 band reaches 566 Hz at this speed, above the Nyquist frequency 500 Hz of the time step 0.001 s: "
            "the speed must be at most 176.678 m/s");
  EXPECT_EQ(ErrorOf([&] { SineSweep(0.01, 0.1, 1e9, s); }),
            "sweep: 1e+09 Hz is above the Nyquist frequency 500 Hz of the time step 0.001 s");
  EXPECT_EQ(ErrorOf([&] { SineSweep(0.01, 600.0, 1.0, s); }).rfind("sweep: 600 Hz is above", 0), 0u);
  EXPECT_EQ(SineSweep(0.01, 1.0, 500.0, s).z_m.size(), 2001u);
  // A flat road excites nothing: every error of an emulation on it read 0 %.
  EXPECT_EQ(ErrorOf([&] { Step(0.0, s); }),
            "step height must be finite and non-zero (a flat road excites nothing), got 0 m");
  EXPECT_EQ(ErrorOf([&] { Bump(0.0, 1.0, s); }).rfind("bump height must be finite and non-zero", 0), 0u);
  EXPECT_EQ(ErrorOf([&] { SineSweep(0.0, 1.0, 5.0, s); }).rfind("sweep: the amplitude must be finite and non-zero", 0),
            0u);
  EXPECT_EQ(ErrorOf([&] { SineSweep(0.01, 1.0, INFINITY, s); }),
            "sweep: the frequencies must be finite and > 0 Hz, got 1 and inf Hz");
  EXPECT_EQ(Step(-0.01, s).z_m.back(), -0.01);  // a step down is a road
  // A height in mm given as metres, which rank's bumps refused and ride ran ("bump:50,2" was a 50 m bump).
  EXPECT_EQ(ErrorOf([&] { Bump(50.0, 2.0, s); }),
            "bump height must be within ±0.5 m, got 50 m: heights are in metres (50 mm is 0.05)");
  EXPECT_EQ(ErrorOf([&] { Step(-0.6, s); }).rfind("step height must be within ±0.5 m, got -0.6 m", 0), 0u);
  EXPECT_EQ(ErrorOf([&] { SineSweep(10.0, 1.0, 5.0, s); }).rfind("sweep: the amplitude must be within ±0.5 m", 0), 0u);
  EXPECT_EQ(Bump(-0.5, 2.0, s).z_m.size(), 2001u);  // a 0.5 m pothole is the largest accepted
}

TEST(Road, MeasuredProfileRules) {
  const std::string p = (std::filesystem::temp_directory_path() / "dampsel_profile.csv").string();
  {
    std::ofstream f(p);
    f << "distance_m,height_m\n";
    for (int i = 0; i <= 30; ++i) f << i << "," << (i <= 10 ? 0.001 * i : 0.0) << "\n";
  }
  SamplingOptions s;
  s.speed_mps = 10.0;
  s.duration_s = 2.0;
  const RoadSignal r = MeasuredProfile(p, s);
  EXPECT_NEAR(r.z_m[550], 0.0055, 1e-12);     // 5.5 m
  EXPECT_NEAR(r.zdot_mps[550], 0.01, 1e-12);  // 1 mm/m at 10 m/s
  // A survey's elevation above its datum: the car starts at rest on the first point (it was a 312 m step at t = 0).
  {
    std::ofstream f(p);
    f << "distance_m,height_m\n";
    for (int i = 0; i <= 30; ++i) f << i << "," << 312.4 + (i <= 10 ? 0.001 * i : 0.0) << "\n";
  }
  const RoadSignal surveyed = MeasuredProfile(p, s);
  EXPECT_EQ(surveyed.z_m[0], 0.0);
  EXPECT_NEAR(surveyed.z_m[550], 0.0055, 1e-12);
  EXPECT_NEAR(surveyed.zdot_mps[550], 0.01, 1e-9);
  std::ofstream(p) << "distance_m,height_m\n0,0\n1,0.01\n0.5,0\n";
  EXPECT_THROW(MeasuredProfile(p, s), std::invalid_argument);  // does not increase
  std::ofstream(p) << "distance_m,height_m\n0,0\n0.5,0\n5,0\n30,0\n";
  EXPECT_EQ(ErrorOf([&] { MeasuredProfile(p, s); }), p + ":4: gap of 4.5 m (more than 1)");
  std::ofstream(p) << "distance_m,height_m\n0,0.02\n1,0.02\n2,0.02\n";
  EXPECT_EQ(ErrorOf([&] { MeasuredProfile(p, s); }),
            p + ": the profile is flat (every height is 0.02 m): it excites nothing");
  // A spreadsheet's byte-order mark and a space after the comma, which the
  // other CSV readers take, were "header must be ..." here.
  {
    std::ofstream f(p);
    f << "\xEF\xBB\xBF"
      << "distance_m, height_m\r\n";
    for (int i = 0; i <= 30; ++i) f << ' ' << i << " , " << 0.001 * i << "\r\n";
  }
  EXPECT_NEAR(MeasuredProfile(p, s).z_m[550], 0.0055, 1e-12);
  std::ofstream(p) << "distance_m,height_m\n0,0\n1,0.01,3\n";
  EXPECT_EQ(ErrorOf([&] { MeasuredProfile(p, s); }), p + ":3: expected two columns, got 3");
  // Other units, by the header: the same profile in mm along and in height.
  {
    std::ofstream f(p);
    f << "distance_mm,height_mm\n";
    for (int i = 0; i <= 30; ++i) f << 1000 * i << "," << (i <= 10 ? 1.0 * i : 0.0) << "\n";
  }
  EXPECT_NEAR(MeasuredProfile(p, s).z_m[550], 0.0055, 1e-12);
  EXPECT_NEAR(MeasuredProfile(p, s).zdot_mps[550], 0.01, 1e-12);
  // Every length and time unit (common/units.h), also as "height (in)": inches were refused.
  {
    std::ofstream f(p);
    f.precision(17);
    f << "distance (km),height_in\n";
    for (int i = 0; i <= 30; ++i) f << 1e-3 * i << "," << (i <= 10 ? i / 25.4 : 0.0) << "\n";
  }
  EXPECT_NEAR(MeasuredProfile(p, s).z_m[550], 0.0055, 1e-12);
  std::ofstream(p) << "distance_m,height_ft\n0,0\n1,1\n";
  EXPECT_EQ(ErrorOf([&] { MeasuredProfile(p, s); }),
            p + ":1: the header 'distance_m,height_ft' is not distance_m,height_m or time_s,height_m (distance and "
                "height in any of m, mm, cm, in, km, time in s, ms, us)");
  std::ofstream(p) << "distance,height_m\n0,0\n1,1\n";  // a unit is never assumed
  EXPECT_NE(ErrorOf([&] { MeasuredProfile(p, s); }).find("is not distance_m,height_m"), std::string::npos);
  std::ofstream(p) << "distance_m;height_m\n0;0\n";
  EXPECT_NE(ErrorOf([&] { MeasuredProfile(p, s); }).find("semicolons"), std::string::npos);
  std::filesystem::remove(p);
}

TEST(Road, SpecParsing) {
  EXPECT_EQ(RoadSpec::Parse("iso8608:C").iso.road_class, 'C');
  EXPECT_EQ(RoadSpec::Parse("iso8608:d").iso.road_class, 'D');  // either case
  EXPECT_EQ(ErrorOf([] { RoadSpec::Parse("iso8608:CD"); }),
            "--road iso8608:CD: ISO 8608 class must be A to H, got 'CD'");
  EXPECT_EQ(ErrorOf([] { RoadSpec::Parse("iso8608:"); }), "--road iso8608:: ISO 8608 class must be A to H, got ''");
  EXPECT_EQ(RoadSpec::Parse("bump:0.05,2").length_m, 2.0);
  EXPECT_EQ(ErrorOf([] { RoadSpec::Parse("iso8608:Z"); }), "--road iso8608:Z: ISO 8608 class must be A to H, got 'Z'");
  EXPECT_THROW(RoadSpec::Parse("cobbles"), std::invalid_argument);
  // A known road with the wrong count says what it takes ("unknown road 'bump:0.05'" did not).
  EXPECT_EQ(ErrorOf([] { RoadSpec::Parse("bump:0.05"); }),
            "--road bump:0.05: bump:H,L takes 2 numbers (the height and the length, m), got 1");
  EXPECT_EQ(ErrorOf([] { RoadSpec::Parse("step:0.1,2"); }),
            "--road step:0.1,2: step:H takes 1 number (the height, m), got 2");
  EXPECT_EQ(
      ErrorOf([] { RoadSpec::Parse("sweep:0.01,1"); }).rfind("--road sweep:0.01,1: sweep:A,F0,F1 takes 3 numbers", 0),
      0u);
  EXPECT_EQ(ErrorOf([] { RoadSpec::Parse("file:"); }).rfind("--road file:: file:PATH takes the path of a profile", 0),
            0u);
  // What the road cannot be made from names the road, as its parse does ("bump: it ends at 2.5 s" did not).
  const SamplingOptions two_seconds{10.0, 2.0, 1e-3};
  EXPECT_EQ(ErrorOf([&] { RoadSpec::Parse("bump:0.05,20").Generate(two_seconds, 1); }),
            "--road bump:0.05,20: bump: it ends at 2.5 s, after the record's 2 s; run longer");
  SamplingOptions bad;
  bad.speed_mps = 0.0;
  EXPECT_THROW(bad.Validate(), std::invalid_argument);
  // The figures that give too many samples, not only the rule.
  SamplingOptions is_long{20.0, 1e6, 1e-3};
  EXPECT_EQ(ErrorOf([&] { is_long.Validate(); }),
            "a duration of 1e+06 s at a time step of 0.001 s gives 1e+09 samples, more than 5e7");
}

}  // namespace
}  // namespace dampsel::road
