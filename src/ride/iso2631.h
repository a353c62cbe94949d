// ISO 2631-1:1997 frequency weightings (Annex A) and the evaluation of a
// weighted acceleration (section 6 and Annex C).
//
//   W(p) = Hh·Hl·Ht·Hs,  p = j·2π·f, ωi = 2π·fi
//   Hh = 1/(1 + √2·ω1/p + (ω1/p)²)           high-pass (band limit)
//   Hl = 1/(1 + √2·p/ω2 + (p/ω2)²)           low-pass (band limit)
//   Ht = (1 + p/ω3)/(1 + p/(Q4·ω4) + (p/ω4)²)  acceleration–velocity transition
//   Hs = (ω5/ω6)²·(1 + p/(Q5·ω5) + (p/ω5)²)/(1 + p/(Q6·ω6) + (p/ω6)²)  upward step
#pragma once

#include <complex>
#include <string>
#include <vector>

#include "lti/state_space.h"

namespace dampsel::ride {

enum class Weighting { kWk, kWd };
const char* ToString(Weighting w);

/// W(j·2π·f) from the Annex A formula, band-limiting included.
std::complex<double> WeightingResponse(Weighting w, double frequency_hz);

/// W(s) as one state-space system (a series of second-order sections).
lti::StateSpace WeightingSystem(Weighting w);

/// W applied to a signal sampled at sample_rate_hz. The analog filter is
/// discretized exactly for a piecewise-linear input (first-order hold), and
/// the hold's sinc² roll-off is compensated by the symmetric 3-tap filter
/// [−1/12, 7/6, −1/12] (one sample of delay, irrelevant to the metrics), so
/// the response matches W within 0.1 % up to 80 Hz at 1 kHz (tested).
class WeightingFilter {
 public:
  WeightingFilter(Weighting w, double sample_rate_hz);
  std::vector<double> Apply(const std::vector<double>& acceleration_mps2) const;

 private:
  Eigen::MatrixXd phi_, gamma0_, gamma1_, c_, d_;
};

/// The top of the comfort band [Hz] (ISO 2631-1 §6.4.1): a record sampled
/// below twice this cannot hold all of it.
inline constexpr double kComfortBandTopHz = 80.0;

/// Throws std::invalid_argument when a simulated trace sampled every
/// `time_step_s` cannot hold the comfort band up to kComfortBandTopHz: its
/// Wk-weighted figures would leave out what lies above, unsaid.
void RequireComfortBand(double time_step_s);

/// The worst |gain/|W| − 1| of WeightingFilter at `sample_rate_hz` over the
/// octave frequencies 0.5 Hz … 63 Hz and 80 Hz, up to `up_to_hz`, measured with sines
/// (0.07 % at 1 kHz and 1.0 % at 500 Hz up to 80 Hz).
double WeightingFilterDeviation(Weighting w, double sample_rate_hz, double up_to_hz);

/// Annex C comfort reactions (bands overlap by design; the label is the
/// highest band whose lower limit aw reaches).
std::string ComfortLabel(double aw_mps2);

/// τ of MTVV's running r.m.s. (ISO 2631-1, 6.3.1), and so the shortest record rated.
inline constexpr double kMtvvWindow_s = 1.0;

struct WeightedMetrics {
  double aw_mps2 = 0;       // r.m.s. of the weighted acceleration
  double mtvv_mps2 = 0;     // maximum of the running r.m.s. (τ = 1 s, linear integration)
  double vdv_mps175 = 0;    // (∫ aw⁴ dt)^(1/4)
  double crest_factor = 0;  // max|aw(t)| / aw
  std::string comfort_label;
};

/// Metrics of an already weighted signal. Throws std::invalid_argument for
/// fewer than two samples or a non-positive rate.
WeightedMetrics EvaluateWeighted(const std::vector<double>& weighted_mps2, double sample_rate_hz,
                                 double tau_s = kMtvvWindow_s);

}  // namespace dampsel::ride
