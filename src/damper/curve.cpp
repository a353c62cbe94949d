#include "damper/curve.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "common/text.h"

namespace dampsel::damper {
namespace {

// Fritsch–Carlson end slope (three-point, shape-preserving), as in Moler's pchip.
double EndSlope(double h0, double h1, double del0, double del1) {
  double d = ((2.0 * h0 + h1) * del0 - h0 * del1) / (h0 + h1);
  if (d * del0 <= 0.0) return 0.0;
  if (del0 * del1 < 0.0 && std::abs(d) > std::abs(3.0 * del0)) return 3.0 * del0;
  return d;
}

}  // namespace

const char* ToString(BranchKind b) { return b == BranchKind::kCompression ? "compression" : "rebound"; }

BranchKind BranchKindFromString(const std::string& s) {
  if (s == "compression") return BranchKind::kCompression;
  if (s == "rebound") return BranchKind::kRebound;
  throw std::invalid_argument("branch must be 'compression' or 'rebound', got '" + s + "'");
}

Pchip::Pchip(std::vector<double> x, std::vector<double> y) : x_(std::move(x)), y_(std::move(y)) {
  const std::size_t n = x_.size();
  if (n != y_.size()) throw std::invalid_argument("Pchip: x and y differ in length");
  if (n < 2) throw std::invalid_argument("Pchip: need at least two knots");
  for (std::size_t i = 0; i + 1 < n; ++i) {
    if (!(x_[i + 1] > x_[i])) throw std::invalid_argument("Pchip: x must be strictly increasing");
  }
  std::vector<double> h(n - 1), del(n - 1);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    h[i] = x_[i + 1] - x_[i];
    del[i] = (y_[i + 1] - y_[i]) / h[i];
  }
  d_.assign(n, 0.0);
  if (n == 2) {
    d_[0] = d_[1] = del[0];
    return;
  }
  // Interior: weighted harmonic mean where the secants agree in sign, else 0.
  for (std::size_t k = 1; k + 1 < n; ++k) {
    if (del[k - 1] * del[k] > 0.0) {
      const double w1 = 2.0 * h[k] + h[k - 1], w2 = h[k] + 2.0 * h[k - 1];
      d_[k] = (w1 + w2) / (w1 / del[k - 1] + w2 / del[k]);
    }
  }
  d_[0] = EndSlope(h[0], h[1], del[0], del[1]);
  d_[n - 1] = EndSlope(h[n - 2], h[n - 3], del[n - 2], del[n - 3]);
}

double Pchip::operator()(double x) const {
  if (x <= x_.front()) return y_.front();
  if (x >= x_.back()) return y_.back();
  const auto it = std::upper_bound(x_.begin(), x_.end(), x);
  const std::size_t i = static_cast<std::size_t>(it - x_.begin()) - 1;
  const double h = x_[i + 1] - x_[i], t = (x - x_[i]) / h;
  const double t2 = t * t, t3 = t2 * t;
  const double h00 = 2 * t3 - 3 * t2 + 1, h10 = t3 - 2 * t2 + t, h01 = -2 * t3 + 3 * t2, h11 = t3 - t2;
  return h00 * y_[i] + h10 * h * d_[i] + h01 * y_[i + 1] + h11 * h * d_[i + 1];
}

Branch::Branch(std::vector<double> speed_mps, std::vector<double> force_N)
    : speed_(std::move(speed_mps)), force_(std::move(force_N)) {
  if (speed_.empty()) throw std::invalid_argument("branch: no points");
  if (speed_.size() != force_.size()) throw std::invalid_argument("branch: speed and force differ in length");
  for (std::size_t i = 0; i < speed_.size(); ++i) {
    if (!std::isfinite(speed_[i]) || !std::isfinite(force_[i])) throw std::invalid_argument("branch: non-finite value");
    if (speed_[i] <= 0.0) throw std::invalid_argument("branch: speeds must be > 0, got " + ToText(speed_[i]));
    if (force_[i] < 0.0) throw std::invalid_argument("branch: force magnitudes must be >= 0, got " + ToText(force_[i]));
    if (i > 0 && !(speed_[i] > speed_[i - 1])) {
      throw std::invalid_argument("branch: speeds must be strictly increasing (" + ToText(speed_[i - 1]) + " then " +
                                  ToText(speed_[i]) + ")");
    }
  }
  std::vector<double> x{0.0}, y{0.0};
  x.insert(x.end(), speed_.begin(), speed_.end());
  y.insert(y.end(), force_.begin(), force_.end());
  pchip_ = Pchip(x, y);
  // The one extrapolation rule (see the header): the high-speed rate of the
  // branch's bilinear split, a least-squares slope over every point past the
  // knee, so that one noisy last interval cannot make the tail flat or steep.
  tail_slope_ = speed_.size() >= 2 ? BestKneeSplit(speed_, force_).c_high_Nspm : force_[0] / speed_[0];
}

Branch::Value Branch::At(double speed) const {
  if (speed <= speed_.back()) return {pchip_(speed), false};
  return {force_.back() + tail_slope_ * (speed - speed_.back()), true};
}

Branch::Value Curve::At(double v) const {
  if (v == 0.0) return {0.0, false};
  if (v < 0.0) {
    const Branch::Value c = compression.At(-v);
    return {-c.force_N, c.extrapolated};
  }
  return rebound.At(v);
}

double EquivalentDamping(const Curve& curve, double v) {
  if (v == 0.0 || !std::isfinite(v)) throw std::invalid_argument("equivalent damping needs a finite velocity ≠ 0");
  return curve.At(v).force_N / v;
}

namespace {

BranchFigures Figures(const Branch& b) {
  const auto& v = b.speed_mps();
  const auto& f = b.force_N();
  if (v.size() == 1) return {f[0] / v[0], f[0] / v[0], v[0], f[0]};
  const KneeSplit k = BestKneeSplit(v, f);
  return {k.c_low_Nspm, k.c_high_Nspm, v[k.knee_index], k.c_low_Nspm * v[k.knee_index]};
}

}  // namespace

KneeSplit BestKneeSplit(const std::vector<double>& v, const std::vector<double>& f) {
  const std::size_t n = v.size();
  if (n < 2 || f.size() != n) throw std::invalid_argument("knee split: need at least two points");
  // Suffix sums over i > k of v, v², f, f², v·f.
  std::vector<double> sv(n + 1, 0.0), svv(n + 1, 0.0), sf(n + 1, 0.0), sff(n + 1, 0.0), svf(n + 1, 0.0);
  for (std::size_t i = n; i-- > 0;) {
    sv[i] = sv[i + 1] + v[i];
    svv[i] = svv[i + 1] + v[i] * v[i];
    sf[i] = sf[i + 1] + f[i];
    sff[i] = sff[i + 1] + f[i] * f[i];
    svf[i] = svf[i + 1] + v[i] * f[i];
  }
  KneeSplit best{0, 0.0, 0.0, INFINITY};
  double pvv = 0.0, pvf = 0.0, pff = 0.0;  // prefix sums over i <= k
  for (std::size_t k = 0; k + 1 < n; ++k) {
    pvv += v[k] * v[k];
    pvf += v[k] * f[k];
    pff += f[k] * f[k];
    const double c1 = pvf / pvv, fk = c1 * v[k], vk = v[k];
    const double m = static_cast<double>(n - k - 1);
    // With u = v − vk and g = f − fk over i > k:
    const double suu = svv[k + 1] - 2 * vk * sv[k + 1] + m * vk * vk;
    const double sug = svf[k + 1] - fk * sv[k + 1] - vk * sf[k + 1] + m * vk * fk;
    const double sgg = sff[k + 1] - 2 * fk * sf[k + 1] + m * fk * fk;
    const double c2 = suu > 0 ? std::max(0.0, sug / suu) : 0.0;
    const double sse = (pff - 2 * c1 * pvf + c1 * c1 * pvv) + (sgg - 2 * c2 * sug + c2 * c2 * suu);
    if (sse < best.sse_N2) best = {k, c1, c2, sse};
  }
  return best;
}

CurveFigures ComputeFigures(const Curve& curve, const std::vector<double>& ratio_speeds_mps) {
  CurveFigures out{Figures(curve.compression), Figures(curve.rebound), ratio_speeds_mps, {}};
  for (double s : ratio_speeds_mps) {
    const double c = curve.compression.At(s).force_N;
    out.rebound_to_compression.push_back(c > 0 ? curve.rebound.At(s).force_N / c : INFINITY);
  }
  return out;
}

double CriticalDampingRatio(double damper_damping_Nspm, double motion_ratio, double wheel_rate_Npm,
                            double sprung_mass_kg) {
  if (!(motion_ratio > 0) || !(wheel_rate_Npm > 0) || !(sprung_mass_kg > 0)) {
    throw std::invalid_argument("critical damping ratio: motion ratio, wheel rate and sprung mass must be > 0");
  }
  return damper_damping_Nspm * motion_ratio * motion_ratio / (2.0 * std::sqrt(wheel_rate_Npm * sprung_mass_kg));
}

}  // namespace dampsel::damper
