#include "ride/measured.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "common/text.h"
#include "common/units.h"

namespace dampsel::ride {

namespace {

// The quantity of a role's column (its units: common/units.h).
Quantity QuantityOf(const std::string& role) { return role == "acc" ? Quantity::kAcceleration : Quantity::kTime; }

// The unit a header name carries as a suffix ("acc_mps2", "az_g", "t_ms"), 0 if none.
double SuffixScale(const std::string& role, const std::string& name) {
  return UnitToSi(QuantityOf(role), UnitSuffix(name)).value_or(0.0);
}

}  // namespace

RecordColumn RecordColumn::Parse(const std::string& text) {
  const std::string what = "--column '" + text + "'";
  const auto eq = text.find('=');
  if (eq == std::string::npos) throw std::invalid_argument(what + ": expected acc=NAME[:UNIT] or t=NAME[:UNIT]");
  RecordColumn c;
  c.role = Trim(text.substr(0, eq));
  if (c.role != "acc" && c.role != "t") throw std::invalid_argument(what + ": '" + c.role + "' is not acc or t");
  c.source = Trim(text.substr(eq + 1));
  if (const auto colon = c.source.rfind(':'); colon != std::string::npos) {
    const std::string unit = Trim(c.source.substr(colon + 1));
    const auto scale = UnitToSi(QuantityOf(c.role), unit);
    if (!scale) {
      throw std::invalid_argument(what + ": unit '" + unit + "' is not one for " + c.role + " (" +
                                  UnitNames(QuantityOf(c.role)) + ")");
    }
    c.scale = *scale;
    c.source = Trim(c.source.substr(0, colon));
    if (const double named = SuffixScale(c.role, c.source); named != 0.0 && named != c.scale)
      c.note = "column '" + c.source + "' is read in " + unit + " (--column " + Trim(text) + "), not in the " +
               UnitSuffix(c.source) + " its name ends in";
  }
  if (c.source.empty()) throw std::invalid_argument(what + ": no column name");
  return c;
}

void AccelerationFileOptions::Validate() const {
  if (!(jitter_tolerance > 0.0 && jitter_tolerance < 0.5))
    throw std::invalid_argument("--jitter-tolerance must be in (0, 0.5)");
  if (!(std::isfinite(sample_rate_hz) && sample_rate_hz >= 0.0))
    throw std::invalid_argument("--sample-rate must be > 0 Hz");
  for (std::size_t i = 0; i < columns.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (columns[i].role == columns[j].role)
        throw std::invalid_argument("--column: " + columns[i].role + " given twice");
  for (const RecordColumn& c : columns)
    if (c.role == "t" && sample_rate_hz > 0.0)
      throw std::invalid_argument("--column t=… and --sample-rate: give the time column or the rate, not both");
}

AccelerationRecord ParseAccelerationFile(const std::string& path, std::istream& in, const AccelerationFileOptions& o) {
  o.Validate();
  RecordColumn acc{"acc", "acc_mps2", 0.0, ""}, time{"t", "t_s", 0.0, ""};
  bool acc_given = false, time_given = false;
  for (const RecordColumn& c : o.columns) {
    (c.role == "acc" ? acc : time) = c;
    (c.role == "acc" ? acc_given : time_given) = true;
  }
  // With --sample-rate a file has no time column to read, unless it has the
  // usual one all the same: then it is read, and the rate must agree with it.
  const bool rate_given = o.sample_rate_hz > 0.0;
  bool timed = !rate_given;
  AccelerationRecord r;
  std::vector<double> t;
  std::vector<int> line_of;
  std::vector<std::string> header;
  int iacc = -1, itime = -1;
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    if (++n == 1) line = WithoutBom(line);
    RequireTextLine(path, n, line);
    const std::string text = Trim(line);
    if (text.empty() || text[0] == '#') continue;
    const std::string where = path + ":" + std::to_string(n) + ": ";
    if (header.empty()) {
      header = SplitCsv(text);
      const auto find = [&](const std::string& name) {
        const auto it = std::find(header.begin(), header.end(), name);
        return it == header.end() ? -1 : static_cast<int>(it - header.begin());
      };
      iacc = find(acc.source);
      if (!time_given && find("t_s") < 0 && find("time_s") >= 0) time.source = "time_s";
      timed |= find(time.source) >= 0;
      itime = timed ? find(time.source) : -1;
      // A default column missing in its unit and there in another ("acc_g"): the mapping that reads it.
      auto elsewhere = [&header](const std::string& role, std::initializer_list<const char*> defaults) {
        std::string hint;
        for (const char* name : defaults) hint += InOtherUnitsHint(header, name, QuantityOf(role), role);
        return hint;
      };
      std::string missing;
      if (iacc < 0) {
        missing = "'" + acc.source + "' (acceleration; --column acc=NAME:UNIT)" +
                  (acc_given ? "" : elsewhere("acc", {"acc_mps2"}));
      }
      if (timed && itime < 0) {
        missing += (missing.empty() ? "'" : ", '") + time.source +
                   "' (time; --column t=NAME:UNIT or --sample-rate HZ)" +
                   (time_given ? "" : elsewhere("t", {"t_s", "time_s"}));
      }
      if (!missing.empty())
        throw std::invalid_argument(where + "missing column" + (missing.find(", '") == std::string::npos ? " " : "s ") +
                                    missing + "; the header has: " + QuoteCell(text) + DelimiterHint(text));
      for (RecordColumn* c : {&acc, &time}) {
        if (c->scale == 0.0) c->scale = SuffixScale(c->role, c->source);
        if (c->scale == 0.0 && (c == &acc || timed))
          throw std::invalid_argument(where + "the unit of column '" + c->source +
                                      "' is not known: give it, as in --column " + c->role + "=" + c->source +
                                      ":UNIT (" + UnitNames(QuantityOf(c->role)) + ")");
      }
      r.acc_column = acc.source;
      r.time_column = timed ? time.source : "";
      continue;
    }
    const std::vector<std::string> fields = SplitCsv(text);
    if (fields.size() != header.size())
      throw std::invalid_argument(where + Counted(static_cast<long long>(fields.size()), "field") +
                                  ", the header has " + std::to_string(header.size()));
    for (const int c : {iacc, itime}) {
      if (c < 0) continue;
      const std::string& cell = fields[static_cast<std::size_t>(c)];
      if (cell.empty())
        throw std::invalid_argument(where + "column '" + header[static_cast<std::size_t>(c)] +
                                    "' is empty: a gap in the record, which ISO 2631-1 cannot rate");
      const auto v = ParseDouble(cell);
      if (!v)
        throw std::invalid_argument(where + "column '" + header[static_cast<std::size_t>(c)] + "': " + QuoteCell(cell) +
                                    " is not a finite number" + DecimalCommaHint(cell));
      (c == iacc ? r.acc_mps2 : t).push_back(*v * (c == iacc ? acc.scale : time.scale));
    }
    if (timed && t.size() >= 2 && !(t.back() > t[t.size() - 2]))
      throw std::invalid_argument(where + "time " + ToText(t.back(), 12) + " s does not increase (previous sample " +
                                  ToText(t[t.size() - 2], 12) + " s)");
    line_of.push_back(n);
  }
  if (header.empty()) throw std::invalid_argument(path + ": no header row (the file is empty, or comments only)");
  if (r.acc_mps2.size() < 2)
    throw std::invalid_argument(path + ": " + std::to_string(r.acc_mps2.size()) + " samples, at least 2 needed");
  if (!timed) {
    r.sample_rate_hz = o.sample_rate_hz;
    return r;
  }
  std::vector<double> dt(t.size() - 1);
  for (std::size_t k = 0; k + 1 < t.size(); ++k) dt[k] = t[k + 1] - t[k];
  std::vector<double> sorted = dt;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2), sorted.end());
  const double median = sorted[sorted.size() / 2];
  for (std::size_t k = 0; k < dt.size(); ++k) {
    if (std::abs(dt[k] - median) <= o.jitter_tolerance * median) continue;
    const std::string where = path + ":" + std::to_string(line_of[k + 1]) + ": ";
    if (dt[k] > 1.5 * median)
      throw std::invalid_argument(where + "a gap of " + ToText(dt[k], 6) + " s after " + ToText(t[k], 10) +
                                  " s (the median interval is " + ToText(median, 6) +
                                  " s): ISO 2631-1 rates a continuous record; rate the parts on either side");
    throw std::invalid_argument(where + "sample interval " + ToText(dt[k], 6) + " s is off the median " +
                                ToText(median, 6) + " s by " + ToText(100.0 * std::abs(dt[k] - median) / median, 3) +
                                " % (jitter tolerance " + ToText(100.0 * o.jitter_tolerance) + " %)");
  }
  r.sample_rate_hz = 1.0 / median;
  if (rate_given && std::abs(r.sample_rate_hz - o.sample_rate_hz) > o.jitter_tolerance * o.sample_rate_hz) {
    throw std::invalid_argument(path + ": --sample-rate " + ToText(o.sample_rate_hz) +
                                " Hz contradicts the record's time column '" + time.source + "' (" +
                                ToText(r.sample_rate_hz, 6) + " Hz): give neither, and the times are read");
  }
  return r;
}

Axis AxisFromString(const std::string& text) {
  if (text == "z") return Axis::kZ;
  if (text == "x") return Axis::kX;
  if (text == "y") return Axis::kY;
  throw std::invalid_argument("--axis: '" + text + "' is not z, x or y");
}

const char* ToString(Axis a) { return a == Axis::kZ ? "z" : a == Axis::kX ? "x" : "y"; }

Weighting WeightingOf(Axis a) { return a == Axis::kZ ? Weighting::kWk : Weighting::kWd; }

MeasuredComfort RateMeasured(const AccelerationRecord& record, const MeasuredComfortOptions& o) {
  MeasuredComfort m;
  m.axis = o.axis;
  m.weighting = WeightingOf(o.axis);
  m.samples = record.acc_mps2.size();
  m.sample_rate_hz = record.sample_rate_hz;
  m.duration_s = static_cast<double>(m.samples) / m.sample_rate_hz;
  const double fs = m.sample_rate_hz;
  if (m.duration_s < o.min_duration_s)
    throw std::invalid_argument("the record lasts " + ToText(m.duration_s, 3) + " s; MTVV's running r.m.s. needs " +
                                ToText(o.min_duration_s) + " s at least");
  m.band_complete = fs >= 2.0 * kComfortBandTopHz;
  if (!m.band_complete && !o.allow_partial_band)
    throw std::invalid_argument("sampled at " + ToText(fs, 4) + " Hz, the record holds frequencies up to " +
                                ToText(fs / 2.0, 4) + " Hz, and the ISO 2631-1 band reaches " +
                                ToText(kComfortBandTopHz) +
                                " Hz: aw would omit what lies above. "
                                "--allow-partial-band rates it anyway, marked as such");
  m.weighting_deviation_pct = 100.0 * WeightingFilterDeviation(m.weighting, fs, std::min(kComfortBandTopHz, 0.45 * fs));
  // A dead or disconnected accelerometer reads a constant: rated, it would
  // pass as a perfectly smooth ride ("not uncomfortable", aw 0).
  const auto [lo, hi] = std::minmax_element(record.acc_mps2.begin(), record.acc_mps2.end());
  if (*lo == *hi)
    throw std::invalid_argument("the acceleration is constant (" + ToText(*lo) + " m/s² in all " +
                                std::to_string(m.samples) + " samples): no accelerometer signal to rate");
  double mean = 0.0;
  for (double a : record.acc_mps2) mean += a;
  mean /= static_cast<double>(m.samples);
  m.mean_removed_mps2 = mean;
  std::vector<double> centred(record.acc_mps2);
  for (double& a : centred) a -= mean;
  m.metrics = EvaluateWeighted(WeightingFilter(m.weighting, fs).Apply(centred), fs);

  if (!m.band_complete)
    m.notes.push_back("partial band: the record holds 0.5–" + ToText(fs / 2.0, 3) +
                      " Hz of the 0.5–80 Hz band, so aw, VDV and MTVV omit what lies above");
  if (m.weighting_deviation_pct > 1.0)
    m.notes.push_back("at " + ToText(fs, 4) + " Hz the discrete " + ToString(m.weighting) +
                      " deviates from ISO 2631-1 Annex A by up to " + ToText(m.weighting_deviation_pct, 2) +
                      " % near the top of the band (within 1 % from 500 Hz)");
  if (std::abs(mean) > 0.05 * 9.80665)
    m.notes.push_back("a mean of " + ToText(mean, 4) + " m/s² was removed before weighting (gravity or an offset)");
  const WeightedMetrics& w = m.metrics;
  if (w.crest_factor > 9.0)
    m.notes.push_back("crest factor " + ToText(w.crest_factor, 3) +
                      " > 9: the basic r.m.s. method may underrate shocks; judge by VDV and MTVV (ISO 2631-1 §6.2.1)");
  if (w.aw_mps2 > 0.0 && w.mtvv_mps2 / w.aw_mps2 > 1.5)
    m.notes.push_back("MTVV/aw = " + ToText(w.mtvv_mps2 / w.aw_mps2, 3) +
                      " > 1.5: occasional shocks; the basic method is not sufficient (ISO 2631-1 §6.3.3)");
  if (w.aw_mps2 > 0.0 && w.vdv_mps175 / (w.aw_mps2 * std::pow(m.duration_s, 0.25)) > 1.75)
    m.notes.push_back("VDV/(aw·T^¼) = " + ToText(w.vdv_mps175 / (w.aw_mps2 * std::pow(m.duration_s, 0.25)), 3) +
                      " > 1.75: occasional shocks; the basic method is not sufficient (ISO 2631-1 §6.3.3)");
  if (m.duration_s < o.note_duration_s)
    m.notes.push_back("the record lasts " + ToText(m.duration_s, 3) +
                      " s: ISO 2631-1 §5.5 asks for a duration with "
                      "reasonable statistical precision, and aw of a short random record varies from run to run");
  return m;
}

}  // namespace dampsel::ride
