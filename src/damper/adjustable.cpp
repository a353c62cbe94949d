#include "damper/adjustable.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "common/text.h"
#include "common/units.h"

namespace dampsel::damper {
namespace {

// Relative round-off allowed before a curve counts as outside the envelope
// (ln-space; the measured settings come back to within about 1e-15).
constexpr double kEnvelopeTolerance = 1e-9;
// Grid values closer than this fraction of the step are the same value.
constexpr double kSameValue = 1e-6;

std::vector<double> LogGrid(double lo, double hi, int n) {
  std::vector<double> g(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) g[static_cast<std::size_t>(i)] = lo * std::pow(hi / lo, static_cast<double>(i) / (n - 1));
  g.back() = hi;
  return g;
}

// Index of the settings that differ from `base` in adjuster `name` only.
std::vector<std::size_t> SweepThrough(const std::vector<MeasuredSetting>& s, std::size_t base,
                                      const std::string& name) {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    bool same_elsewhere = true;
    for (const auto& [k, v] : s[base].position) {
      if (k != name && s[i].position.at(k) != v) same_elsewhere = false;
    }
    if (same_elsewhere) out.push_back(i);
  }
  std::sort(out.begin(), out.end(),
            [&](std::size_t a, std::size_t b) { return s[a].position.at(name) < s[b].position.at(name); });
  return out;
}

// The coarsest step of 10^k·{1, 0.5, 0.25, 0.2} on which every value lies
// (measured from the smallest).
double StepOfValues(const std::vector<double>& values) {
  for (int k = 0; k > -6; --k) {
    for (double m : {1.0, 0.5, 0.25, 0.2}) {
      const double step = m * std::pow(10.0, k);
      const bool fits = std::all_of(values.begin(), values.end(), [&](double v) {
        const double q = (v - values.front()) / step;
        return std::abs(q - std::round(q)) < kSameValue;
      });
      if (fits) return step;
    }
  }
  return 1e-6;
}

int StepDecimals(double step) {
  for (int d = 0; d < 6; ++d) {
    const double q = step * std::pow(10.0, d);
    if (std::abs(q - std::round(q)) < 1e-9) return d;
  }
  return 6;
}

double SafeLog(double force_N) { return std::log(std::max(force_N, 1e-9)); }

}  // namespace

const char* ToString(Softer s) { return s == Softer::kIncreasing ? "increasing" : "decreasing"; }

Softer SofterFromString(const std::string& s) {
  if (s == "increasing") return Softer::kIncreasing;
  if (s == "decreasing") return Softer::kDecreasing;
  throw std::invalid_argument(
      "softer must be 'increasing' or 'decreasing' (the direction of the value that gives less force), got '" + s +
      "'");
}

std::vector<double> AdjusterRange::Neighbours(double x) const {
  const auto it = std::lower_bound(grid.begin(), grid.end(), x - kSameValue * step);
  if (it == grid.end()) return {grid.back()};
  if (std::abs(*it - x) <= kSameValue * step || it == grid.begin()) return {*it};
  return {*(it - 1), *it};
}

std::string FormatPosition(const AdjusterPosition& position, const std::vector<AdjusterRange>& ranges) {
  std::string s;
  for (const AdjusterRange& r : ranges) {
    const auto it = position.find(r.name);
    if (it == position.end()) continue;
    if (!s.empty()) s += " / ";
    const double x = it->second;
    auto on_grid = [&](double value) {
      return std::any_of(r.grid.begin(), r.grid.end(),
                         [&](double g) { return std::abs(g - value) <= kSameValue * r.step; });
    };
    auto rounds_onto_grid = [&](int decimals) {
      const double scale = std::pow(10.0, decimals);
      return on_grid(std::round(x * scale) / scale);
    };
    // On the grid: the step's decimals. Off it: two more, and more still
    // while the text would read as a grid value ("HS 4.300" for 4.3004,
    // which is not a position one can set).
    int decimals = StepDecimals(r.step);
    if (!on_grid(x)) {
      decimals += 2;
      while (decimals < StepDecimals(r.step) + 6 && rounds_onto_grid(decimals)) ++decimals;
    }
    std::ostringstream v;
    v << std::fixed << std::setprecision(decimals) << x;
    s += r.name + " " + v.str();
  }
  return s;
}

AdjustableDamper::AdjustableDamper(std::vector<MeasuredSetting> settings, const std::vector<AdjusterSpec>& specs,
                                   int grid_points)
    : settings_(std::move(settings)) {
  if (settings_.size() < 2) throw std::invalid_argument("adjustable damper: need at least two measured settings");
  if (grid_points < 4) throw std::invalid_argument("adjustable damper: grid_points must be >= 4");
  const AdjusterPosition& first = settings_[0].position;
  if (first.empty()) throw std::invalid_argument("adjustable damper: the settings carry no adjuster values");
  for (const MeasuredSetting& s : settings_) {
    if (s.position.size() != first.size() || !std::equal(first.begin(), first.end(), s.position.begin(),
                                                         [](auto& a, auto& b) { return a.first == b.first; })) {
      throw std::invalid_argument("adjustable damper: setting '" + s.label + "' has other adjusters than '" +
                                  settings_[0].label + "'");
    }
  }
  // Two runs at one position (a dyno's runs at other gas pressures or
  // speeds) are two curves where the model has room for one.
  for (std::size_t i = 0; i < settings_.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (settings_[i].position != settings_[j].position) continue;
      std::string at;
      for (const auto& [name, v] : settings_[i].position) at += (at.empty() ? "" : ", ") + name + " " + ToText(v);
      throw std::invalid_argument("adjustable damper: settings '" + settings_[j].label + "' and '" +
                                  settings_[i].label + "' are at the same position (" + at +
                                  "): two curves where the model has room for one");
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
    throw std::invalid_argument(
        "adjustable damper: the settings do not form one sweep per adjuster through a common base");
  }
  // The speed grid, log-spaced: from the slowest measured point of any
  // setting, so that a setting measured to lower speeds than the others is
  // reproduced there (below a setting's own first point its force is its
  // own curve's, towards the origin, as for the setting alone), to the
  // fastest speed every setting reaches. Above that the model's curve ends
  // and the extrapolation rule takes over (damper/curve.h), so that no
  // position claims data some of its settings lack. The envelope is judged
  // where every setting was measured only.
  double clo = INFINITY, chi = INFINITY, rlo = INFINITY, rhi = INFINITY, clo_common = 0, rlo_common = 0;
  for (const MeasuredSetting& s : settings_) {
    clo = std::min(clo, s.curve.compression.speed_mps().front());
    clo_common = std::max(clo_common, s.curve.compression.speed_mps().front());
    chi = std::min(chi, s.curve.compression.max_speed_mps());
    rlo = std::min(rlo, s.curve.rebound.speed_mps().front());
    rlo_common = std::max(rlo_common, s.curve.rebound.speed_mps().front());
    rhi = std::min(rhi, s.curve.rebound.max_speed_mps());
  }
  if (!(chi > clo_common) || !(rhi > rlo_common))
    throw std::invalid_argument("adjustable damper: the settings share no speed range");
  comp_grid_ = LogGrid(clo, chi, grid_points);
  reb_grid_ = LogGrid(rlo, rhi, grid_points);
  comp_common_ = static_cast<std::size_t>(
      std::lower_bound(comp_grid_.begin(), comp_grid_.end(), clo_common * (1.0 - 1e-12)) - comp_grid_.begin());
  reb_common_ = static_cast<std::size_t>(
      std::lower_bound(reb_grid_.begin(), reb_grid_.end(), rlo_common * (1.0 - 1e-12)) - reb_grid_.begin());
  // Every force the model combines must be positive (a ln).
  for (const MeasuredSetting& s : settings_) {
    for (int b = 0; b < 2; ++b) {
      const Branch& br = b == 0 ? s.curve.compression : s.curve.rebound;
      for (double v : b == 0 ? comp_grid_ : reb_grid_) {
        if (!(br.At(v).force_N > 0.0)) {
          throw std::invalid_argument("adjustable damper: setting '" + s.label + "' has no force in " +
                                      (b == 0 ? "compression" : "rebound") + " at " + ToText(v, 3) +
                                      " m/s, inside the model's speed range");
        }
      }
    }
  }
  env_comp_lo_.assign(comp_grid_.size(), INFINITY);
  env_comp_hi_.assign(comp_grid_.size(), 0.0);
  env_reb_lo_.assign(reb_grid_.size(), INFINITY);
  env_reb_hi_.assign(reb_grid_.size(), 0.0);
  for (const MeasuredSetting& s : settings_) {
    for (std::size_t g = 0; g < comp_grid_.size(); ++g) {
      const double f = s.curve.compression.At(comp_grid_[g]).force_N;
      env_comp_lo_[g] = std::min(env_comp_lo_[g], f), env_comp_hi_[g] = std::max(env_comp_hi_[g], f);
    }
    for (std::size_t g = 0; g < reb_grid_.size(); ++g) {
      const double f = s.curve.rebound.At(reb_grid_[g]).force_N;
      env_reb_lo_[g] = std::min(env_reb_lo_[g], f), env_reb_hi_[g] = std::max(env_reb_hi_[g], f);
    }
  }
  for (double g : comp_grid_) base_comp_.push_back(SafeLog(settings_[base_].curve.compression.At(g).force_N));
  for (double g : reb_grid_) base_reb_.push_back(SafeLog(settings_[base_].curve.rebound.At(g).force_N));
  // The adjusters in the manufacturer's order: those the specs name first.
  std::vector<std::string> names;
  for (const AdjusterSpec& sp : specs)
    if (first.count(sp.name)) names.push_back(sp.name);
  for (const auto& [name, v] : first)
    if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
  for (const std::string& name : names) {
    const auto spec = std::find_if(specs.begin(), specs.end(), [&](const AdjusterSpec& sp) { return sp.name == name; });
    Sweep sw;
    AdjusterRange range;
    range.name = name;
    range.unit = spec != specs.end() ? spec->unit : "";
    std::vector<std::vector<double>> comp(comp_grid_.size()), reb(reb_grid_.size());  // [grid][setting]
    for (std::size_t i : SweepThrough(settings_, base_, name)) {
      range.measured.push_back(settings_[i].position.at(name));
      for (std::size_t g = 0; g < comp_grid_.size(); ++g)
        comp[g].push_back(SafeLog(settings_[i].curve.compression.At(comp_grid_[g]).force_N));
      for (std::size_t g = 0; g < reb_grid_.size(); ++g)
        reb[g].push_back(SafeLog(settings_[i].curve.rebound.At(reb_grid_[g]).force_N));
    }
    range.min = range.measured.front();
    range.max = range.measured.back();
    for (auto& y : comp) sw.comp.emplace_back(range.measured, std::move(y));
    for (auto& y : reb) sw.reb.emplace_back(range.measured, std::move(y));
    if (spec != specs.end() && spec->step) {
      if (!(*spec->step > 0.0)) throw std::invalid_argument("adjuster " + name + ": step must be > 0");
      range.step = *spec->step;
    } else {
      range.step = StepOfValues(range.measured);
      range.step_from_measured = true;
    }
    for (double x = range.min; x <= range.max + kSameValue * range.step; x += range.step)
      range.grid.push_back(std::min(x, range.max));
    range.grid.insert(range.grid.end(), range.measured.begin(), range.measured.end());
    std::sort(range.grid.begin(), range.grid.end());
    range.grid.erase(std::unique(range.grid.begin(), range.grid.end(),
                                 [&](double a, double b) { return std::abs(a - b) <= kSameValue * range.step; }),
                     range.grid.end());
    // The softer direction as the data show it: the force at the middle grid
    // speed (both branches) from the sweep's first to its last value.
    const std::size_t mc = comp_grid_.size() / 2, mr = reb_grid_.size() / 2;
    const double change =
        (sw.comp[mc].y().back() - sw.comp[mc].y().front()) + (sw.reb[mr].y().back() - sw.reb[mr].y().front());
    const Softer observed = change < 0.0 ? Softer::kIncreasing : Softer::kDecreasing;
    if (spec != specs.end() && spec->softer) {
      range.softer = *spec->softer;
    } else {
      range.softer = observed;
      range.softer_from_data = true;
    }
    sweeps_.push_back(std::move(sw));
    ranges_.push_back(std::move(range));
  }
}

void AdjustableDamper::CheckPosition(const AdjusterPosition& position) const {
  auto names = [&] {  // only for a message: At is on the optimizer's path
    std::string s;
    for (const AdjusterRange& r : ranges_) s += (s.empty() ? "" : ", ") + r.name;
    return s;
  };
  for (const auto& given : position) {
    if (std::none_of(ranges_.begin(), ranges_.end(), [&](const AdjusterRange& r) { return r.name == given.first; })) {
      // Names are the manufacturer's notation, so not matched in any case; but "ls" for "LS" is said.
      const auto cased = std::find_if(ranges_.begin(), ranges_.end(),
                                      [&](const AdjusterRange& r) { return SameIgnoringCase(r.name, given.first); });
      throw std::invalid_argument("adjuster position: no adjuster '" + given.first + "' (the adjusters: " + names() +
                                  (cased == ranges_.end() ? "" : "; '" + cased->name + "' differs in case only") + ")");
    }
  }
  for (const AdjusterRange& r : ranges_) {
    const auto it = position.find(r.name);
    if (it == position.end())
      throw std::invalid_argument("adjuster position: " + r.name + " is not given (the adjusters: " + names() + ")");
    if (!(it->second >= r.min && it->second <= r.max)) {
      throw std::invalid_argument("adjuster position: " + r.name + " = " + ToText(it->second) +
                                  " is outside the measured range [" + ToText(r.min) + ", " + ToText(r.max) + "]");
    }
  }
}

void AdjustableDamper::RequireSettable(const AdjusterPosition& position) const {
  CheckPosition(position);
  for (const AdjusterRange& r : ranges_) {
    const double x = position.at(r.name);
    const std::vector<double> near = r.Neighbours(x);
    if (near.size() == 1) continue;
    const std::string unit = r.unit.empty() ? "" : " " + r.unit;
    throw std::invalid_argument(
        "adjuster position: " + r.name + " = " + ToText(x) + " cannot be set: " + r.name + " moves from " +
        ToText(r.min) + " to " + ToText(r.max) + unit + " in steps of " + ToText(r.step) +
        (r.step_from_measured ? " (the manufacturer's step is not known: the coarsest step that holds every measured "
                                "value)"
                              : "") +
        "; the nearest values are " + ToText(near[0]) + " and " + ToText(near[1]));
  }
}

Curve AdjustableDamper::At(const AdjusterPosition& position) const {
  CheckPosition(position);
  std::vector<double> comp = base_comp_, reb = base_reb_;
  for (std::size_t k = 0; k < sweeps_.size(); ++k) {
    const double value = position.at(ranges_[k].name);
    for (std::size_t g = 0; g < comp.size(); ++g) comp[g] += sweeps_[k].comp[g](value) - base_comp_[g];
    for (std::size_t g = 0; g < reb.size(); ++g) reb[g] += sweeps_[k].reb[g](value) - base_reb_[g];
  }
  for (double& f : comp) f = std::exp(f);
  for (double& f : reb) f = std::exp(f);
  return {Branch(comp_grid_, comp), Branch(reb_grid_, reb)};
}

double AdjustableDamper::EnvelopeExcursion(const Curve& curve) const {
  double worst = 0.0;
  auto check = [&](const Branch& b, const std::vector<double>& grid, const std::vector<double>& lo,
                   const std::vector<double>& hi, std::size_t from) {
    for (std::size_t g = from; g < grid.size(); ++g) {
      const double f = std::max(b.At(grid[g]).force_N, 1e-9);
      worst = std::max({worst, std::log(lo[g] / f), std::log(f / hi[g])});
    }
  };
  check(curve.compression, comp_grid_, env_comp_lo_, env_comp_hi_, comp_common_);
  check(curve.rebound, reb_grid_, env_reb_lo_, env_reb_hi_, reb_common_);
  return worst;
}

bool AdjustableDamper::LeavesEnvelope(const Curve& curve) const {
  return EnvelopeExcursion(curve) > kEnvelopeTolerance;
}

bool AdjustableDamper::OnMeasuredSweep(const AdjusterPosition& position) const {
  int off = 0;
  for (const auto& [name, value] : base()) off += position.at(name) != value ? 1 : 0;
  return off <= 1;
}

const MeasuredSetting* AdjustableDamper::MeasuredAt(const AdjusterPosition& position) const {
  for (const MeasuredSetting& s : settings_) {
    bool same = s.position.size() == position.size();
    for (const AdjusterRange& r : ranges_) {
      const auto it = position.find(r.name);
      same = same && it != position.end() && std::abs(it->second - s.position.at(r.name)) <= kSameValue * r.step;
    }
    if (same) return &s;
  }
  return nullptr;
}

namespace {

// The product of one list of values per adjuster.
std::vector<AdjusterPosition> Product(const std::vector<AdjusterRange>& ranges,
                                      const std::vector<std::vector<double>>& values) {
  std::vector<AdjusterPosition> out{{}};
  for (std::size_t k = 0; k < ranges.size(); ++k) {
    std::vector<AdjusterPosition> next;
    next.reserve(out.size() * values[k].size());
    for (const AdjusterPosition& p : out) {
      for (double v : values[k]) {
        AdjusterPosition q = p;
        q[ranges[k].name] = v;
        next.push_back(std::move(q));
      }
    }
    out = std::move(next);
  }
  return out;
}

}  // namespace

std::vector<AdjusterPosition> AdjustableDamper::RealizablePositions() const {
  std::vector<std::vector<double>> values;
  for (const AdjusterRange& r : ranges_) values.push_back(r.grid);
  return Product(ranges_, values);
}

std::vector<AdjusterPosition> AdjustableDamper::RealizableNeighbours(const AdjusterPosition& position) const {
  std::vector<std::vector<double>> values;
  for (const AdjusterRange& r : ranges_) values.push_back(r.Neighbours(position.at(r.name)));
  return Product(ranges_, values);
}

std::vector<LeaveOneOutRow> LeaveOneOut(const std::vector<MeasuredSetting>& settings,
                                        const std::vector<AdjusterSpec>& specs, int grid_points) {
  const AdjustableDamper all(settings, specs, grid_points);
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
      const Curve predicted = AdjustableDamper(rest, specs, grid_points).At(s.position);
      LeaveOneOutRow row{s.label, r.name, a};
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

std::vector<RepresentationRow> RepresentationError(const AdjustableDamper& damper) {
  std::vector<RepresentationRow> rows;
  for (const MeasuredSetting& s : damper.settings()) {
    const Curve model = damper.At(s.position);
    for (const BranchKind kind : {BranchKind::kCompression, BranchKind::kRebound}) {
      const Branch& measured = s.curve.branch(kind);
      const Branch& m = model.branch(kind);
      RepresentationRow row{s.label, kind};
      const double fmax = *std::max_element(measured.force_N().begin(), measured.force_N().end());
      for (std::size_t i = 0; i < measured.speed_mps().size(); ++i) {
        const double v = measured.speed_mps()[i], f = measured.force_N()[i];
        if (v > m.max_speed_mps() * (1.0 + 1e-12)) {
          ++row.beyond_model_range;
          continue;
        }
        if (f < RepresentationRow::kSignificantShare * fmax) continue;
        ++row.points;
        const double err = std::abs(m.At(v).force_N - f);
        if (100.0 * err / f > row.max_error_pct) row.max_error_pct = 100.0 * err / f, row.at_speed_mps = v;
        row.max_error_N = std::max(row.max_error_N, err);
      }
      rows.push_back(row);
    }
  }
  return rows;
}

double InterpolationErrorPct(const AdjustableDamper& damper, const std::vector<LeaveOneOutRow>& leave_one_out,
                             const AdjusterPosition& position) {
  if (damper.MeasuredAt(position)) return 0.0;
  double total = 0.0;
  for (const AdjusterRange& r : damper.ranges()) {
    const double x = position.at(r.name);
    const auto hi = std::lower_bound(r.measured.begin(), r.measured.end(), x - kSameValue * r.step);
    if (hi == r.measured.end() || (hi == r.measured.begin() && std::abs(*hi - x) > kSameValue * r.step)) {
      throw std::invalid_argument("adjuster position: " + r.name + " = " + ToText(x) +
                                  " is outside the measured range");
    }
    if (std::abs(*hi - x) <= kSameValue * r.step) continue;  // a measured value of this adjuster
    // x lies in (lo, hi): the inner settings at either end estimate it.
    double worst = NAN;
    for (const double bound : {*(hi - 1), *hi}) {
      for (const LeaveOneOutRow& row : leave_one_out) {
        if (row.adjuster == r.name && std::abs(row.value - bound) <= kSameValue * r.step) {
          worst = std::isnan(worst) ? row.max_error_pct : std::max(worst, row.max_error_pct);
        }
      }
    }
    total += worst;  // NaN stays NaN: no estimate
  }
  return total;
}

}  // namespace dampsel::damper
