// Road inputs as sampled time series at a vehicle speed: ISO 8608 random
// roads synthesized reproducibly from a seed, and deterministic profiles.
// Every road gives the height z_r and its exact time derivative ż_r at the
// samples (the derivative of the synthesized or interpolated profile, never a
// numerical difference of noisy data).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace dampsel::road {

/// ISO 8608 classes A–H: Gd(n0) = 16·4^k ·10⁻⁶ m³, n0 = 0.1 cycle/m, w = 2.
double Iso8608Gd0(char road_class);        // throws std::invalid_argument for another letter
inline constexpr double kIso8608N0 = 0.1;  // cycle/m
/// The class that `letter` names, as typed in a road or scenario: one letter
/// A–H in either case ("c" is class C). Throws std::invalid_argument, quoting
/// it, for anything else.
char ParseIso8608Class(const std::string& letter);

struct Iso8608 {
  char road_class = 'C';
  double band_low_cycpm = 0.011, band_high_cycpm = 2.83;
  double waviness = 2.0;
  void Validate() const;
  /// One-sided displacement PSD Gd(n) [m³] inside the band, 0 outside.
  double Psd(double n_cycpm) const;
  /// Profile variance over the band [m²] (closed form).
  double Variance() const;
  /// The shortest record [s] at this speed that holds the band's longest
  /// wavelength, 1/band_low (SynthesizeIso8608 refuses a shorter one).
  double shortest_record_s(double speed_mps) const { return 1.0 / (band_low_cycpm * speed_mps); }
};

struct RoadSignal {
  double time_step_s = 0.0;
  /// The car starts at rest with the road at 0, so a road whose first height
  /// is not 0 steps there at t = 0; that step's derivative is an impulse the
  /// simulators apply as a jump (zdot_mps holds only the smooth part).
  std::vector<double> z_m, zdot_mps;
  std::size_t size() const { return z_m.size(); }
};

/// The most samples a run may take (a record of 5e7 doubles is 400 MB).
/// Throws std::invalid_argument quoting the duration, the time step and the
/// count when `duration_s` / `time_step_s` exceeds it.
inline constexpr double kMaxSamples = 5e7;
void RequireSampleCount(double duration_s, double time_step_s);

struct SamplingOptions {
  double speed_mps = 20.0;
  double duration_s = 120.0;
  double time_step_s = 1e-3;
  void Validate() const;  // names the field
};

/// Sum of cosines on the grid n_k = k/L, random phases from the seed,
/// evaluated by one inverse FFT. L = speed·N·dt with N the smallest
/// 2^a·3^b·5^c at least the record's sample count (the profile is periodic
/// over N samples and truncated to the record); the band variance equals
/// Iso8608::Variance() up to the discretization of the band.
RoadSignal SynthesizeIso8608(const Iso8608& road, const SamplingOptions& sampling, uint64_t seed);

/// The largest step, bump or sweep height: rank's bump scenarios' 0.5 m, and
/// what a 50 mm bump given as "50" breaks.
inline constexpr double kMaxRoadHeight_m = 0.5;
/// The rule of every deterministic road's height: finite, non-zero (a flat
/// road excites nothing, and every emulation error on it reads 0 %) and at
/// most kMaxRoadHeight_m either way. Throws std::invalid_argument naming
/// `what` ("step height") and the value.
void RequireExcitingHeight(double height_m, const std::string& what);
RoadSignal Step(double height_m, const SamplingOptions& sampling);
/// Half-sine (1 − cos) bump of height and length, starting at t = lead_in_s.
/// Throws std::invalid_argument if it passes in fewer than kMinBumpSteps
/// time steps (the samples would miss it) or ends after the record.
inline constexpr int kMinBumpSteps = 10;
RoadSignal Bump(double height_m, double length_m, const SamplingOptions& sampling, double lead_in_s = 0.5);
/// Sine of amplitude with frequency swept linearly f0 → f1 over the duration
/// (both at most the Nyquist frequency of the time step).
RoadSignal SineSweep(double amplitude_m, double f0_hz, double f1_hz, const SamplingOptions& sampling);
/// A measured profile CSV (schemas/road-profiles.md) with a header: distance_m
/// (or time_s) and height_m columns, or those quantities in another unit the
/// header names (distance_mm, height_mm, …); linear between points. Distance/time must increase strictly and
/// consecutive points may not be more than max_gap apart (distance: 1 m,
/// time: 0.1 s). Heights are taken from the first point's (the car starts at
/// rest on the profile, whatever its datum). Throws std::invalid_argument
/// with file:line.
RoadSignal MeasuredProfile(const std::string& path, const SamplingOptions& sampling);

/// Parses "iso8608:C", "step:H", "bump:H,L", "sweep:A,F0,F1", "file:PATH".
struct RoadSpec {
  enum class Kind { kIso8608, kStep, kBump, kSweep, kFile } kind = Kind::kIso8608;
  Iso8608 iso;
  double height_m = 0.01, length_m = 1.0, f0_hz = 0.5, f1_hz = 20.0;
  std::string path;
  static RoadSpec Parse(const std::string& text);  // throws std::invalid_argument
  RoadSignal Generate(const SamplingOptions& sampling, uint64_t seed) const;
  std::string ToString() const;
};

}  // namespace dampsel::road
