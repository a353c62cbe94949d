// Damper dyno runs (time, displacement, force) turned into force–velocity
// curves, as a dyno's own software does:
//  1. zero-phase low-pass (2nd-order Butterworth, forward and backward) of
//     displacement and force; the velocity is the central difference of the
//     filtered displacement (no raw signal is differentiated);
//  2. the sign: displacement increasing is extension (the file's axis is
//     trusted); a passive damper dissipates, so force and velocity must
//     correlate positively, and if they do not the load cell's sign is
//     reversed (reported). The gas force then has to push the ends apart
//     (negative in dampsel's convention); a run where it pulls is flagged;
//  3. the gas force (the static force of the charged reservoir) is the median
//     force at speeds below 5 % of the peak, and is removed (reported);
//  4. half-cycles between crossings of ±10 % of the 95th-percentile speed
//     (hysteresis, so noise at rest makes no cycles); spin-up and spin-down
//     half-cycles (peak speed below 80 % of the median peak) are trimmed;
//  5. per branch, the peak-velocity/peak-force points (one per half-cycle)
//     and a binned continuous curve (median force per speed bin).
// A cutoff so low that the low-pass attenuates the stroke itself (its
// fundamental, from the used half-cycles) by more than
// kMaxStrokeAttenuation is refused: the velocities and forces would come
// out that much low.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace dampsel::damper {

struct DynoSamples {
  std::vector<double> time_s, displacement_m, force_N, temperature_C;  // temperature optional (empty)
};

/// The most the low-pass may attenuate the stroke's fundamental (1 %).
inline constexpr double kMaxStrokeAttenuation = 0.01;

struct DynoOptions {
  double cutoff_hz = 15.0;  // the USC team's own filter
  int bins = 12;            // per branch
  bool remove_gas_force = true;
  double max_jitter = 0.05;  // allowed relative deviation of a sample interval from the median
  void Validate() const;     // throws std::invalid_argument
};

struct DynoPoint {
  double speed_mps, force_N;  // magnitudes
};

struct DynoResult {
  double sample_rate_hz = 0.0;
  double duration_s = 0.0;
  int half_cycles_used = 0;
  int half_cycles_trimmed = 0;
  double peak_speed_mps = 0.0;  // median over the half-cycles used
  double stroke_hz = 0.0;       // the stroke's frequency, over the half-cycles used
  double gas_force_N = 0.0;     // removed from the force (0 if not removed)
  bool force_reversed = false;
  bool gas_force_pulls = false;  // inconsistent sign: check the displacement axis
  double temperature_min_C = 0.0, temperature_max_C = 0.0;
  bool has_temperature = false;
  std::vector<DynoPoint> peak_compression, peak_rebound;      // one per half-cycle
  std::vector<DynoPoint> binned_compression, binned_rebound;  // increasing speed, above 0
  /// The used half-cycles as processed, for the F–x and F–v loops: the
  /// filtered displacement (from the mean of these samples), velocity and
  /// force (sign fixed, gas force removed), one entry per sample, with a NaN
  /// in all three between half-cycles that are not contiguous.
  std::vector<double> loop_displacement_m, loop_velocity_mps, loop_force_N;
};

/// ProcessDynoRun's error for a rule that one sample breaks: `sample` is its
/// index in DynoSamples (0-based), so that a file reader can name its line.
class DynoSampleError : public std::invalid_argument {
 public:
  DynoSampleError(const std::string& what, std::size_t sample) : std::invalid_argument(what), sample_(sample) {}
  std::size_t sample() const { return sample_; }

 private:
  std::size_t sample_;
};

/// Throws std::invalid_argument for too short, non-monotone or jittery time,
/// non-finite samples, or a run with fewer than two full cycles.
DynoResult ProcessDynoRun(const DynoSamples& samples, const DynoOptions& options = {});

/// Zero-phase 2nd-order Butterworth low-pass (odd-reflection padding).
std::vector<double> FiltFiltButterworth2(const std::vector<double>& x, double cutoff_hz, double sample_rate_hz);
/// FiltFiltButterworth2's gain at `frequency_hz`: |H|² = 1/(1 + r⁴), with
/// r = tan(π·f/fs)/tan(π·fc/fs) (the prewarped bilinear transform).
double FiltFiltButterworth2Gain(double frequency_hz, double cutoff_hz, double sample_rate_hz);

}  // namespace dampsel::damper
