#include "ride/iso2631.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "common/text.h"
#include "control/rational.h"
#include "sim/discretize.h"

namespace dampsel::ride {
namespace {

struct Parameters {
  double f1, f2, f3, f4, q4, f5, q5, f6, q6;  // f5 = f6 = 0: no Hs
};

Parameters Of(Weighting w) {
  if (w == Weighting::kWk) return {0.4, 100.0, 12.5, 12.5, 0.63, 2.37, 0.91, 3.35, 0.91};
  return {0.4, 100.0, 2.0, 2.0, 0.63, 0.0, 0.0, 0.0, 0.0};
}

constexpr double kTwoPi = 2.0 * std::numbers::pi;

}  // namespace

const char* ToString(Weighting w) { return w == Weighting::kWk ? "Wk" : "Wd"; }

std::complex<double> WeightingResponse(Weighting w, double f) {
  const Parameters k = Of(w);
  const std::complex<double> p(0.0, kTwoPi * f);
  const double w1 = kTwoPi * k.f1, w2 = kTwoPi * k.f2, w3 = kTwoPi * k.f3, w4 = kTwoPi * k.f4;
  const double r2 = std::numbers::sqrt2;
  std::complex<double> h = 1.0 / (1.0 + r2 * w1 / p + (w1 / p) * (w1 / p));
  h *= 1.0 / (1.0 + r2 * p / w2 + (p / w2) * (p / w2));
  h *= (1.0 + p / w3) / (1.0 + p / (k.q4 * w4) + (p / w4) * (p / w4));
  if (k.f5 > 0.0) {
    const double w5 = kTwoPi * k.f5, w6 = kTwoPi * k.f6;
    h *= (w5 / w6) * (w5 / w6) * (1.0 + p / (k.q5 * w5) + (p / w5) * (p / w5)) /
         (1.0 + p / (k.q6 * w6) + (p / w6) * (p / w6));
  }
  return h;
}

lti::StateSpace WeightingSystem(Weighting w) {
  const Parameters k = Of(w);
  const double w1 = kTwoPi * k.f1, w2 = kTwoPi * k.f2, w3 = kTwoPi * k.f3, w4 = kTwoPi * k.f4;
  const double r2 = std::numbers::sqrt2;
  using control::Rational;
  std::vector<Rational> sections = {
      {{1.0, 0.0, 0.0}, {1.0, r2 * w1, w1 * w1}},            // Hh = s²/(s² + √2ω1 s + ω1²)
      {{w2 * w2}, {1.0, r2 * w2, w2 * w2}},                  // Hl
      {{w4 * w4 / w3, w4 * w4}, {1.0, w4 / k.q4, w4 * w4}},  // Ht = (ω4²/ω3)(s + ω3)/(s² + ω4/Q4 s + ω4²)
  };
  if (k.f5 > 0.0) {
    const double w5 = kTwoPi * k.f5, w6 = kTwoPi * k.f6;
    sections.push_back({{1.0, w5 / k.q5, w5 * w5}, {1.0, w6 / k.q6, w6 * w6}});  // Hs
  }
  lti::StateSpace sys = control::Realize(sections[0]);
  for (std::size_t i = 1; i < sections.size(); ++i) sys = lti::Series(sys, control::Realize(sections[i]));
  return sys;
}

WeightingFilter::WeightingFilter(Weighting w, double fs) {
  if (!(fs > 0.0) || !std::isfinite(fs)) throw std::invalid_argument("weighting filter: sample rate must be > 0");
  const sim::DiscreteLti d = sim::DiscretizeFirstOrderHold(WeightingSystem(w), 1.0 / fs);
  phi_ = d.phi, gamma0_ = d.gamma0, gamma1_ = d.gamma1, c_ = d.c, d_ = d.d;
}

namespace {

// The filter's recursion x⁺ = Φx + Γ0·u[k] + Γ1·u[k+1], y = Cx + D·u[k],
// with matrices of N states (Eigen::Dynamic for another order): Wk has 8
// states and Wd 6, and at a fixed size the step is unrolled (the ride and
// the emulation weight every trace they rate).
template <int N>
std::vector<double> Recurse(const Eigen::MatrixXd& phi_in, const Eigen::MatrixXd& g0_in, const Eigen::MatrixXd& g1_in,
                            const Eigen::MatrixXd& c_in, double d, const std::vector<double>& u) {
  // The copy converts to a fixed size.
  // NOLINTNEXTLINE(performance-unnecessary-copy-initialization)
  const Eigen::Matrix<double, N, N> phi = phi_in;
  const Eigen::Matrix<double, N, 1> g0 = g0_in.col(0), g1 = g1_in.col(0);
  const Eigen::Matrix<double, 1, N> c = c_in.row(0);
  const std::size_t n = u.size();
  std::vector<double> y(n);
  Eigen::Matrix<double, N, 1> x = Eigen::Matrix<double, N, 1>::Zero(phi.rows());
  for (std::size_t k = 0; k < n; ++k) {
    y[k] = c.dot(x) + d * u[k];
    if (k + 1 < n) {
      // lazyProduct: unrolled at a fixed size (the plain product calls a
      // general matrix-vector kernel); it reads x, so not into x itself.
      const Eigen::Matrix<double, N, 1> next = phi.lazyProduct(x) + g0 * u[k] + g1 * u[k + 1];
      x = next;
    }
  }
  return y;
}

}  // namespace

std::vector<double> WeightingFilter::Apply(const std::vector<double>& a) const {
  const std::size_t n = a.size();
  // Pre-emphasis [−1/12, 7/6, −1/12] (centred; ends use the nearest sample).
  std::vector<double> u(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double prev = a[i == 0 ? 0 : i - 1], next = a[i + 1 < n ? i + 1 : n - 1];
    u[i] = (7.0 / 6.0) * a[i] - (prev + next) / 12.0;
  }
  switch (phi_.rows()) {
    case 8:
      return Recurse<8>(phi_, gamma0_, gamma1_, c_, d_(0, 0), u);
    case 6:
      return Recurse<6>(phi_, gamma0_, gamma1_, c_, d_(0, 0), u);
    default:
      return Recurse<Eigen::Dynamic>(phi_, gamma0_, gamma1_, c_, d_(0, 0), u);
  }
}

void RequireComfortBand(double time_step_s) {
  const double most_s = 0.5 / kComfortBandTopHz;
  if (!(time_step_s <= most_s)) {
    throw std::invalid_argument("time step " + ToText(time_step_s) + " s: sampled at " + ToText(1.0 / time_step_s, 4) +
                                " Hz, a trace holds frequencies up to " + ToText(0.5 / time_step_s, 4) +
                                " Hz, and the ISO 2631-1 band reaches " + ToText(kComfortBandTopHz) +
                                " Hz: the Wk-weighted figures would omit what lies above; the time step must be at "
                                "most " +
                                ToText(most_s) + " s");
  }
}

double WeightingFilterDeviation(Weighting w, double sample_rate_hz, double up_to_hz) {
  const WeightingFilter filter(w, sample_rate_hz);
  double worst = 0.0;
  for (double f : {0.5, 1.0, 2.0, 4.0, 8.0, 16.0, 31.5, 63.0, 80.0}) {
    if (f > up_to_hz) break;
    // 40 s or 40 periods, the first half left for the filter to settle.
    const auto n = static_cast<std::size_t>(sample_rate_hz * std::max(40.0, 40.0 / f));
    std::vector<double> x(n);
    for (std::size_t i = 0; i < n; ++i)
      x[i] = std::sin(2.0 * std::numbers::pi * f * static_cast<double>(i) / sample_rate_hz);
    const std::vector<double> y = filter.Apply(x);
    const std::size_t settled = n / 2;  // the samples after the first half
    double power = 0.0;
    for (std::size_t i = settled; i < n; ++i) power += y[i] * y[i];
    const double gain = std::sqrt(2.0 * power / static_cast<double>(n - settled));
    worst = std::max(worst, std::abs(gain / std::abs(WeightingResponse(w, f)) - 1.0));
  }
  return worst;
}

std::string ComfortLabel(double aw) {
  if (aw > 2.0) return "extremely uncomfortable";
  if (aw >= 1.25) return "very uncomfortable";
  if (aw >= 0.8) return "uncomfortable";
  if (aw >= 0.5) return "fairly uncomfortable";
  if (aw >= 0.315) return "a little uncomfortable";
  return "not uncomfortable";
}

WeightedMetrics EvaluateWeighted(const std::vector<double>& y, double fs, double tau_s) {
  if (y.size() < 2) throw std::invalid_argument("ride metrics: need at least two samples");
  if (!(fs > 0.0) || !(tau_s > 0.0)) throw std::invalid_argument("ride metrics: sample rate and tau must be > 0");
  const double dt = 1.0 / fs;
  double sum2 = 0.0, sum4 = 0.0, peak = 0.0;
  for (double v : y) {
    sum2 += v * v;
    sum4 += v * v * v * v;
    peak = std::max(peak, std::abs(v));
  }
  WeightedMetrics m;
  m.aw_mps2 = std::sqrt(sum2 / static_cast<double>(y.size()));
  m.vdv_mps175 = std::pow(sum4 * dt, 0.25);
  m.crest_factor = m.aw_mps2 > 0.0 ? peak / m.aw_mps2 : 0.0;
  // Running r.m.s. with linear integration over the last τ (ISO 2631-1, 6.3.1).
  const auto window = std::max<std::size_t>(1, static_cast<std::size_t>(std::llround(tau_s * fs)));
  double acc = 0.0, best = 0.0;
  for (std::size_t i = 0; i < y.size(); ++i) {
    acc += y[i] * y[i];
    if (i >= window) acc -= y[i - window] * y[i - window];
    if (i + 1 >= window) best = std::max(best, acc / static_cast<double>(window));
  }
  if (y.size() < window) best = acc / static_cast<double>(y.size());
  m.mtvv_mps2 = std::sqrt(std::max(0.0, best));
  m.comfort_label = ComfortLabel(m.aw_mps2);
  return m;
}

}  // namespace dampsel::ride
