#include "damper/adjustable.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "common/text.h"

namespace dampsel::damper {

std::string FormatPosition(const AdjusterPosition& position) {
  std::string s;
  for (const auto& [name, value] : position) {
    if (!s.empty()) s += ',';
    s += name;
    s += '=';
    s += ToText(value, 3);
  }
  return s;
}
namespace {

std::vector<double> LogGrid(double lo, double hi, int n) {
  std::vector<double> g(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) g[static_cast<std::size_t>(i)] = lo * std::pow(hi / lo, static_cast<double>(i) / (n - 1));
  g.back() = hi;
  return g;
}

// Index of the settings that differ from `base` in adjuster `name` only.
std::vector<std::size_t> SweepThrough(const std::vector<MeasuredSetting>& s, std::size_t base, const std::string& name) {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    bool same_elsewhere = true;
    for (const auto& [k, v] : s[base].position) {
      if (k != name && s[i].position.at(k) != v) same_elsewhere = false;
    }
    if (same_elsewhere) out.push_back(i);
  }
  std::sort(out.begin(), out.end(), [&](std::size_t a, std::size_t b) { return s[a].position.at(name) < s[b].position.at(name); });
  return out;
}

}  // namespace

AdjustableDamper::AdjustableDamper(std::vector<MeasuredSetting> settings, int grid_points) : settings_(std::move(settings)) {
  if (settings_.size() < 2) throw std::invalid_argument("adjustable damper: need at least two measured settings");
  if (grid_points < 4) throw std::invalid_argument("adjustable damper: grid_points must be >= 4");
  const AdjusterPosition& first = settings_[0].position;
  if (first.empty()) throw std::invalid_argument("adjustable damper: the settings carry no adjuster values");
  for (const MeasuredSetting& s : settings_) {
    if (s.position.size() != first.size() ||
        !std::equal(first.begin(), first.end(), s.position.begin(), [](auto& a, auto& b) { return a.first == b.first; })) {
      throw std::invalid_argument("adjustable damper: setting '" + s.label + "' has other adjusters than '" + settings_[0].label + "'");
    }
  }
  // The base: the setting every sweep passes through (most sweep members).
  std::size_t best_count = 0;
  for (std::size_t b = 0; b < settings_.size(); ++b) {
    std::size_t count = 0;
    bool all = true;
    for (const auto& [name, v] : first) {
      const std::size_t n = SweepThrough(settings_, b, name).size();
      all = all && n >= 2;
      count += n;
    }
    if (all && count > best_count) best_count = count, base_ = b;
  }
  if (best_count == 0) {
    throw std::invalid_argument("adjustable damper: the settings do not form one sweep per adjuster through a common base");
  }
  // Common speed grid: where every setting was measured.
  double clo = 0, chi = INFINITY, rlo = 0, rhi = INFINITY;
  for (const MeasuredSetting& s : settings_) {
    clo = std::max(clo, s.curve.compression.speed_mps().front());
    chi = std::min(chi, s.curve.compression.max_speed_mps());
    rlo = std::max(rlo, s.curve.rebound.speed_mps().front());
    rhi = std::min(rhi, s.curve.rebound.max_speed_mps());
  }
  if (!(chi > clo) || !(rhi > rlo)) throw std::invalid_argument("adjustable damper: the settings share no speed range");
  comp_grid_ = LogGrid(clo, chi, grid_points);
  reb_grid_ = LogGrid(rlo, rhi, grid_points);
  for (const auto& [name, v] : first) {
    Sweep sw;
    AdjusterRange range{name, INFINITY, -INFINITY, {}};
    std::vector<std::vector<double>> comp(comp_grid_.size()), reb(reb_grid_.size());  // [grid][setting]
    for (std::size_t i : SweepThrough(settings_, base_, name)) {
      const double a = settings_[i].position.at(name);
      sw.values.push_back(a);
      range.measured.push_back(a);
      range.min = std::min(range.min, a);
      range.max = std::max(range.max, a);
      for (std::size_t g = 0; g < comp_grid_.size(); ++g) comp[g].push_back(settings_[i].curve.compression.At(comp_grid_[g]).force_N);
      for (std::size_t g = 0; g < reb_grid_.size(); ++g) reb[g].push_back(settings_[i].curve.rebound.At(reb_grid_[g]).force_N);
    }
    for (auto& y : comp) sw.comp.emplace_back(sw.values, std::move(y));
    for (auto& y : reb) sw.reb.emplace_back(sw.values, std::move(y));
    sweeps_.push_back(std::move(sw));
    ranges_.push_back(std::move(range));
  }
}

std::vector<double> AdjustableDamper::Along(const std::vector<Pchip>& per_speed, double value) {
  std::vector<double> out;
  out.reserve(per_speed.size());
  for (const Pchip& p : per_speed) out.push_back(p(value));
  return out;
}

Curve AdjustableDamper::At(const AdjusterPosition& position) const {
  for (const AdjusterRange& r : ranges_) {
    const auto it = position.find(r.name);
    if (it == position.end()) throw std::invalid_argument("adjuster position: " + r.name + " is not given");
    if (!(it->second >= r.min && it->second <= r.max)) {
      throw std::invalid_argument("adjuster position: " + r.name + " = " + ToText(it->second) + " is outside the measured range [" +
                                  ToText(r.min) + ", " + ToText(r.max) + "]");
    }
  }
  if (position.size() != ranges_.size()) throw std::invalid_argument("adjuster position: unknown adjuster given");
  const std::size_t nc = comp_grid_.size(), nr = reb_grid_.size();
  std::vector<double> comp(nc, 0.0), reb(nr, 0.0);
  std::vector<double> base_c, base_r;
  for (double g : comp_grid_) base_c.push_back(settings_[base_].curve.compression.At(g).force_N);
  for (double g : reb_grid_) base_r.push_back(settings_[base_].curve.rebound.At(g).force_N);
  for (std::size_t k = 0; k < sweeps_.size(); ++k) {
    const double value = position.at(ranges_[k].name);
    const std::vector<double> c = Along(sweeps_[k].comp, value), r = Along(sweeps_[k].reb, value);
    for (std::size_t g = 0; g < nc; ++g) comp[g] += c[g] - base_c[g];
    for (std::size_t g = 0; g < nr; ++g) reb[g] += r[g] - base_r[g];
  }
  for (std::size_t g = 0; g < nc; ++g) comp[g] = std::max(0.0, comp[g] + base_c[g]);
  for (std::size_t g = 0; g < nr; ++g) reb[g] = std::max(0.0, reb[g] + base_r[g]);
  return {Branch(comp_grid_, comp), Branch(reb_grid_, reb)};
}

std::vector<LeaveOneOutRow> LeaveOneOut(const std::vector<MeasuredSetting>& settings, int grid_points) {
  const AdjustableDamper all(settings, grid_points);
  std::vector<LeaveOneOutRow> rows;
  for (const AdjusterRange& r : all.ranges()) {
    for (std::size_t i = 0; i < settings.size(); ++i) {
      const MeasuredSetting& s = settings[i];
      const double a = s.position.at(r.name);
      if (s.position == all.base() || a == r.min || a == r.max) continue;
      if (std::find(r.measured.begin(), r.measured.end(), a) == r.measured.end()) continue;
      bool on_sweep = true;  // differs from the base in this adjuster only
      for (const auto& [k, v] : all.base()) on_sweep = on_sweep && (k == r.name || s.position.at(k) == v);
      if (!on_sweep) continue;
      std::vector<MeasuredSetting> rest = settings;
      rest.erase(rest.begin() + static_cast<std::ptrdiff_t>(i));
      const Curve predicted = AdjustableDamper(rest, grid_points).At(s.position);
      LeaveOneOutRow row{s.label, r.name};
      double sum2 = 0.0;
      int n = 0;
      for (int b = 0; b < 2; ++b) {
        const Branch& p = b == 0 ? predicted.compression : predicted.rebound;
        const Branch& m = b == 0 ? s.curve.compression : s.curve.rebound;
        const double fmax = *std::max_element(m.force_N().begin(), m.force_N().end());
        for (double v : p.speed_mps()) {
          if (v < m.speed_mps().front() || v > m.max_speed_mps()) continue;
          const double fm = m.At(v).force_N, e = std::abs(p.At(v).force_N - fm);
          row.max_error_N = std::max(row.max_error_N, e);
          if (fm >= 0.1 * fmax) row.max_error_pct = std::max(row.max_error_pct, 100.0 * e / fm);
          sum2 += e * e;
          ++n;
        }
      }
      row.rms_error_N = std::sqrt(sum2 / n);
      rows.push_back(row);
    }
  }
  return rows;
}

}  // namespace dampsel::damper
