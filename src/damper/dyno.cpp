#include "damper/dyno.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <stdexcept>
#include <string>

#include "common/text.h"

namespace dampsel::damper {
namespace {

double Median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

struct Biquad {
  double b0, b1, b2, a1, a2;
};

std::vector<double> Run(const Biquad& q, const std::vector<double>& x) {
  std::vector<double> y(x.size());
  const double x0 = x.front();  // start at rest on the first value
  double x1 = x0, x2 = x0, y1 = x0, y2 = x0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    y[i] = q.b0 * x[i] + q.b1 * x1 + q.b2 * x2 - q.a1 * y1 - q.a2 * y2;
    x2 = x1, x1 = x[i], y2 = y1, y1 = y[i];
  }
  return y;
}

}  // namespace

void DynoOptions::Validate() const {
  if (!(cutoff_hz > 0.0)) throw std::invalid_argument("dyno: cutoff frequency must be > 0 Hz");
  if (bins < 2) throw std::invalid_argument("dyno: bins must be >= 2, got " + std::to_string(bins));
  if (!(max_jitter > 0.0 && max_jitter < 1.0)) throw std::invalid_argument("dyno: max_jitter must be in (0, 1)");
}

std::vector<double> FiltFiltButterworth2(const std::vector<double>& x, double fc, double fs) {
  if (!(fc > 0.0 && fc < 0.5 * fs)) {
    throw std::invalid_argument("filter: cutoff " + ToText(fc) + " Hz must be below the Nyquist frequency " +
                                ToText(0.5 * fs) + " Hz");
  }
  // Bilinear transform with prewarping: K = tan(π·fc/fs).
  const double k = std::tan(std::numbers::pi * fc / fs), k2 = k * k, s2 = std::numbers::sqrt2;
  const double norm = 1.0 / (1.0 + s2 * k + k2);
  const Biquad q{k2 * norm, 2.0 * k2 * norm, k2 * norm, 2.0 * (k2 - 1.0) * norm, (1.0 - s2 * k + k2) * norm};
  // Odd reflection at both ends over about three filter time constants.
  const std::size_t n = x.size();
  const std::size_t pad = std::min<std::size_t>(n - 1, static_cast<std::size_t>(std::ceil(3.0 * fs / fc)));
  std::vector<double> ext;
  ext.reserve(n + 2 * pad);
  for (std::size_t i = pad; i >= 1; --i) ext.push_back(2.0 * x.front() - x[i]);
  ext.insert(ext.end(), x.begin(), x.end());
  for (std::size_t i = 1; i <= pad; ++i) ext.push_back(2.0 * x.back() - x[n - 1 - i]);
  std::vector<double> y = Run(q, ext);
  std::reverse(y.begin(), y.end());
  y = Run(q, y);
  std::reverse(y.begin(), y.end());
  return {y.begin() + static_cast<std::ptrdiff_t>(pad), y.begin() + static_cast<std::ptrdiff_t>(pad + n)};
}

double FiltFiltButterworth2Gain(double f, double fc, double fs) {
  const double r = std::tan(std::numbers::pi * f / fs) / std::tan(std::numbers::pi * fc / fs);
  return 1.0 / (1.0 + r * r * r * r);
}

DynoResult ProcessDynoRun(const DynoSamples& s, const DynoOptions& o) {
  o.Validate();
  const std::size_t n = s.time_s.size();
  if (n < 16 || s.displacement_m.size() != n || s.force_N.size() != n) {
    throw std::invalid_argument("dyno: need at least 16 samples of time, displacement and force");
  }
  std::vector<double> dt(n - 1);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    dt[i] = s.time_s[i + 1] - s.time_s[i];
    if (!(dt[i] > 0.0)) throw DynoSampleError("dyno: time is not increasing at sample " + std::to_string(i + 2), i + 1);
  }
  const double h = Median(dt);
  for (std::size_t i = 0; i < dt.size(); ++i) {
    if (std::abs(dt[i] - h) > o.max_jitter * h) {
      throw DynoSampleError("dyno: sample interval " + ToText(dt[i]) + " s at sample " + std::to_string(i + 2) +
                                " deviates from the median " + ToText(h) + " s by more than " +
                                ToText(100 * o.max_jitter) + " %",
                            i + 1);
    }
  }
  DynoResult r;
  r.sample_rate_hz = 1.0 / h;
  r.duration_s = s.time_s.back() - s.time_s.front();
  if (!(o.cutoff_hz < 0.5 * r.sample_rate_hz)) {  // the filter's own rule, with the likely cause
    throw std::invalid_argument("dyno: sampled at " + ToText(r.sample_rate_hz, 4) + " Hz, too slowly for the " +
                                ToText(o.cutoff_hz) + " Hz low-pass cutoff (it must be below the Nyquist frequency " +
                                ToText(0.5 * r.sample_rate_hz, 4) +
                                " Hz): is the time column in seconds? A name such as time_ms gives its unit; "
                                "--cutoff-hz sets the cutoff");
  }
  const std::vector<double> x = FiltFiltButterworth2(s.displacement_m, o.cutoff_hz, r.sample_rate_hz);
  std::vector<double> f = FiltFiltButterworth2(s.force_N, o.cutoff_hz, r.sample_rate_hz);
  std::vector<double> v(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t a = i == 0 ? 0 : i - 1, b = i + 1 == n ? n - 1 : i + 1;
    v[i] = (x[b] - x[a]) / (s.time_s[b] - s.time_s[a]);
  }
  // Sign: dissipation means ⟨F·v⟩ > 0 about the mean force.
  const double fmean = std::accumulate(f.begin(), f.end(), 0.0) / static_cast<double>(n);
  double power = 0.0;
  for (std::size_t i = 0; i < n; ++i) power += (f[i] - fmean) * v[i];
  if (power < 0.0) {
    r.force_reversed = true;
    for (double& fi : f) fi = -fi;
  }
  // Half-cycles with hysteresis: a new one starts when v crosses ±threshold.
  std::vector<double> speeds(v.size());
  for (std::size_t i = 0; i < n; ++i) speeds[i] = std::abs(v[i]);
  std::nth_element(speeds.begin(), speeds.begin() + static_cast<std::ptrdiff_t>(0.95 * static_cast<double>(n)),
                   speeds.end());
  const double threshold = 0.1 * speeds[static_cast<std::size_t>(0.95 * static_cast<double>(n))];
  struct Half {
    std::size_t begin, end;
    double peak;
  };
  std::vector<Half> halves;
  int state = 0;  // +1 rebound, −1 compression, 0 not yet moving
  std::size_t start = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const int now = v[i] > threshold ? 1 : v[i] < -threshold ? -1 : state;
    if (now != state) {
      if (state != 0) {
        // The previous half-cycle ends at the last zero crossing before i.
        std::size_t end = i;
        while (end > start && (v[end - 1] > 0.0) != (state > 0)) --end;
        double peak = 0.0;
        for (std::size_t k = start; k < end; ++k) peak = std::max(peak, std::abs(v[k]));
        halves.push_back({start, end, peak});
        start = end;
      } else {
        start = i;
        while (start > 0 && (v[start - 1] > 0.0) == (now > 0)) --start;
      }
      state = now;
    }
  }
  if (!halves.empty()) halves.erase(halves.begin());  // the first may be cut by the start of the record
  std::vector<double> peaks;
  peaks.reserve(halves.size());
  for (const Half& hc : halves) peaks.push_back(hc.peak);
  const double median_peak = Median(peaks);
  std::vector<Half> used;
  for (const Half& hc : halves) {
    if (hc.peak >= 0.8 * median_peak) used.push_back(hc);
  }
  if (used.size() < 4) throw std::invalid_argument("dyno: fewer than two full cycles at the run's speed");
  r.half_cycles_used = static_cast<int>(used.size());
  r.half_cycles_trimmed = static_cast<int>(halves.size() - used.size());
  r.peak_speed_mps = median_peak;
  // The stroke: each used half-cycle is half a period. The low-pass must
  // pass it (a cutoff of 1 Hz on a 1 Hz stroke halved every velocity).
  double half_cycles_s = 0.0;
  for (const Half& hc : used) half_cycles_s += s.time_s[hc.end] - s.time_s[hc.begin];
  r.stroke_hz = static_cast<double>(used.size()) / (2.0 * half_cycles_s);
  const double attenuation = 1.0 - FiltFiltButterworth2Gain(r.stroke_hz, o.cutoff_hz, r.sample_rate_hz);
  if (attenuation > kMaxStrokeAttenuation) {
    // The cutoff at which the gain is 1 − kMaxStrokeAttenuation: r⁴ = a/(1 − a).
    const double r_max = std::pow(kMaxStrokeAttenuation / (1.0 - kMaxStrokeAttenuation), 0.25);
    const double lowest_hz = r.sample_rate_hz / std::numbers::pi *
                             std::atan(std::tan(std::numbers::pi * r.stroke_hz / r.sample_rate_hz) / r_max);
    throw std::invalid_argument("dyno: the " + ToText(o.cutoff_hz) + " Hz low-pass attenuates the run's stroke (" +
                                ToText(r.stroke_hz, 3) + " Hz) by " + ToText(100.0 * attenuation, 2) +
                                " %, and its velocities and forces with it; the cutoff must be at least " +
                                ToText(std::ceil(lowest_hz * 10.0) / 10.0) + " Hz (at most " +
                                ToText(100.0 * kMaxStrokeAttenuation) + " % attenuation)");
  }
  // Gas force: the median force near rest, inside the used half-cycles.
  if (o.remove_gas_force) {
    std::vector<double> rest;
    for (const Half& hc : used) {
      for (std::size_t k = hc.begin; k < hc.end; ++k) {
        if (std::abs(v[k]) < 0.05 * median_peak) rest.push_back(f[k]);
      }
    }
    r.gas_force_N = Median(rest);
    r.gas_force_pulls = r.gas_force_N > 0.0;
    for (double& fi : f) fi -= r.gas_force_N;
  }
  // The loops: the used half-cycles, displacement about their mean.
  double x_sum = 0.0, x_count = 0.0;
  for (const Half& hc : used) {
    for (std::size_t k = hc.begin; k < hc.end; ++k) x_sum += x[k], x_count += 1.0;
  }
  const double x_mean = x_sum / x_count;
  for (std::size_t h = 0; h < used.size(); ++h) {
    if (h > 0 && used[h].begin != used[h - 1].end) {
      for (auto* loop : {&r.loop_displacement_m, &r.loop_velocity_mps, &r.loop_force_N}) loop->push_back(NAN);
    }
    for (std::size_t k = used[h].begin; k < used[h].end; ++k) {
      r.loop_displacement_m.push_back(x[k] - x_mean);
      r.loop_velocity_mps.push_back(v[k]);
      r.loop_force_N.push_back(f[k]);
    }
  }
  // Peak-velocity/peak-force points and the binned curve.
  std::vector<std::vector<double>> comp_bins(static_cast<std::size_t>(o.bins)),
      reb_bins(static_cast<std::size_t>(o.bins));
  std::vector<std::vector<double>> comp_speed(static_cast<std::size_t>(o.bins)),
      reb_speed(static_cast<std::size_t>(o.bins));
  for (const Half& hc : used) {
    std::size_t at = hc.begin;
    for (std::size_t k = hc.begin; k < hc.end; ++k) {
      if (std::abs(v[k]) > std::abs(v[at])) at = k;
    }
    const bool rebound = v[at] > 0.0;
    (rebound ? r.peak_rebound : r.peak_compression).push_back({std::abs(v[at]), rebound ? f[at] : -f[at]});
    for (std::size_t k = hc.begin; k < hc.end; ++k) {
      const double sp = std::abs(v[k]);
      const auto b = std::min<std::size_t>(static_cast<std::size_t>(o.bins) - 1,
                                           static_cast<std::size_t>(sp / median_peak * o.bins));
      (rebound ? reb_bins : comp_bins)[b].push_back(rebound ? f[k] : -f[k]);
      (rebound ? reb_speed : comp_speed)[b].push_back(sp);
    }
  }
  auto binned = [](const std::vector<std::vector<double>>& force, const std::vector<std::vector<double>>& speed) {
    std::vector<DynoPoint> out;
    for (std::size_t b = 0; b < force.size(); ++b) {
      if (force[b].size() < 3) continue;
      const DynoPoint p{Median(speed[b]), std::max(0.0, Median(force[b]))};
      // Above the bin before, and above rest: a bin of the turning points
      // can have a median speed of exactly 0, which is no point of a curve.
      if (p.speed_mps > (out.empty() ? 0.0 : out.back().speed_mps)) out.push_back(p);
    }
    return out;
  };
  r.binned_compression = binned(comp_bins, comp_speed);
  r.binned_rebound = binned(reb_bins, reb_speed);
  if (!s.temperature_C.empty()) {
    r.has_temperature = true;
    r.temperature_min_C = *std::min_element(s.temperature_C.begin(), s.temperature_C.end());
    r.temperature_max_C = *std::max_element(s.temperature_C.begin(), s.temperature_C.end());
  }
  return r;
}

}  // namespace dampsel::damper
