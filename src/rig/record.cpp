#include "rig/record.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <random>
#include <sstream>
#include <stdexcept>

#include "common/output_file.h"
#include "common/text.h"
#include "common/units.h"

namespace dampsel::rig {

const std::vector<double>& RigRecord::channel(const std::string& name) const {
  if (name == "t_s") return t_s;
  if (name == "zr_m") return zr_m;
  if (name == "rel_m") return rel_m;
  if (name == "force_N") return force_N;
  if (name == "acc_mps2") return acc_mps2;
  throw std::out_of_range("no channel '" + name + "'");
}

std::vector<double>& RigRecord::channel(const std::string& name) {
  return const_cast<std::vector<double>&>(static_cast<const RigRecord&>(*this).channel(name));
}

namespace {

// The quantity of a canonical channel (its units: common/units.h).
Quantity QuantityOf(const std::string& canonical) {
  if (canonical == "t_s") return Quantity::kTime;
  if (canonical == "zr_m" || canonical == "rel_m") return Quantity::kLength;
  if (canonical == "force_N") return Quantity::kForce;
  if (canonical == "acc_mps2") return Quantity::kAcceleration;
  throw std::out_of_range("no channel '" + canonical + "'");
}

// The unit a source name ends in ("stroke_mm", "az_g") if it is one of the
// canonical channel's, else empty.
std::string SuffixUnit(const std::string& canonical, const std::string& source) {
  const std::string unit = UnitSuffix(source);
  return UnitToSi(QuantityOf(canonical), unit) ? unit : std::string();
}

// Scale to SI of a unit for a canonical channel.
double UnitScale(const std::string& canonical, const std::string& unit, const std::string& what) {
  if (const auto k = UnitToSi(QuantityOf(canonical), unit)) return *k;
  throw std::invalid_argument(what + ": unit '" + unit + "' is not one for " + canonical + " (" +
                              UnitNames(QuantityOf(canonical)) + ")");
}

}  // namespace

ColumnMapping ColumnMapping::Parse(const std::string& text) {
  const std::string what = "--column '" + text + "'";
  const auto eq = text.find('=');
  if (eq == std::string::npos) throw std::invalid_argument(what + ": expected CANONICAL=[-]SOURCE[:UNIT]");
  ColumnMapping m;
  m.canonical = Trim(text.substr(0, eq));
  const auto& req = RequiredChannels();
  if (std::find(req.begin(), req.end(), m.canonical) == req.end()) {
    throw std::invalid_argument(what + ": '" + m.canonical + "' is not one of t_s, zr_m, rel_m, force_N, acc_mps2");
  }
  std::string source = Trim(text.substr(eq + 1));
  if (!source.empty() && source[0] == '-') m.scale = -1.0, source = source.substr(1);
  const auto colon = source.rfind(':');
  const std::string unit = colon == std::string::npos ? "" : Trim(source.substr(colon + 1));
  source = Trim(source.substr(0, colon));
  if (source.empty()) throw std::invalid_argument(what + ": no source column");
  // Without :UNIT, the unit the name ends in, else the canonical's own (SI).
  const std::string named = SuffixUnit(m.canonical, source);
  const bool given = colon != std::string::npos;
  // A name that ends in another quantity's unit holds that quantity (comfort refuses the same).
  if (!given) {
    if (const auto other = OtherQuantityOf(UnitSuffix(source), QuantityOf(m.canonical))) {
      throw std::invalid_argument(what + ": column '" + source + "' is named in " + UnitSuffix(source) +
                                  ", a unit of " + ToString(*other) + ", not of " + ToString(QuantityOf(m.canonical)) +
                                  " (" + m.canonical +
                                  "); map a column that holds it, or give its unit with :UNIT if the name misleads");
    }
  }
  if (given || !named.empty()) m.scale *= UnitScale(m.canonical, given ? unit : named, what);
  if (given && !named.empty() && UnitScale(m.canonical, named, what) != std::abs(m.scale))
    m.note = "column '" + source + "' is read in " + unit + " (--column " + Trim(text) + "), not in the " + named +
             " its name ends in";
  m.source = source;
  return m;
}

void RigReadOptions::Validate() const {
  if (!(jitter_tolerance > 0.0 && jitter_tolerance < 0.5))
    throw std::invalid_argument("--jitter-tolerance must be in (0, 0.5)");
  if (min_samples < 2) throw std::invalid_argument("a record needs at least 2 samples");
  for (std::size_t i = 0; i < columns.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (columns[i].canonical == columns[j].canonical)
        throw std::invalid_argument("--column: " + columns[i].canonical + " mapped twice");
}

namespace {

// What a quarter-car rig record must look like to carry the suspension's
// response (schemas/rig-records.md, "Plausibility"): a record in the wrong
// units or with a dead channel fails here, named, rather than as a fit that
// explains nothing.
void CheckPlausible(const RigRecord& r, const std::string& path, const RigReadOptions& o) {
  const auto peak = [](const std::vector<double>& x) {
    double m = 0.0;
    for (double v : x) m = std::max(m, std::abs(v));
    return m;
  };
  const auto spread = [](const std::vector<double>& x) {
    const auto [lo, hi] = std::minmax_element(x.begin(), x.end());
    return *hi - *lo;
  };
  if (r.sample_rate_hz < o.min_sample_rate_hz) {
    throw std::invalid_argument(path + ": sampled at " + ToText(r.sample_rate_hz, 4) +
                                " Hz; a quarter car's response reaches its wheel hop "
                                "(10–15 Hz), which needs at least " +
                                ToText(o.min_sample_rate_hz) + " Hz (is the time column in seconds?)");
  }
  if (r.sample_rate_hz > o.max_sample_rate_hz) {
    throw std::invalid_argument(path + ": sampled at " + ToText(r.sample_rate_hz, 4) + " Hz, above " +
                                ToText(o.max_sample_rate_hz) +
                                " Hz: is the time column in seconds (--column t_s=NAME:ms)?");
  }
  if (peak(r.rel_m) > o.max_deflection_m) {
    throw std::invalid_argument(path + ": rel_m reaches " + ToText(peak(r.rel_m), 4) +
                                " m; a suspension deflects by centimetres (limit " + ToText(o.max_deflection_m) +
                                " m): is it in mm (--column rel_m=NAME:mm)?");
  }
  if (peak(r.zr_m) > o.max_road_m) {
    throw std::invalid_argument(path + ": zr_m reaches " + ToText(peak(r.zr_m), 4) + " m (limit " +
                                ToText(o.max_road_m) + " m): is it in mm (--column zr_m=NAME:mm)?");
  }
  if (!(spread(r.force_N) > 0.0))
    throw std::invalid_argument(path + ": force_N is constant (" + ToText(r.force_N.front()) +
                                " N): no load cell signal");
  if (!(spread(r.rel_m) > 0.0)) throw std::invalid_argument(path + ": rel_m is constant: no deflection signal");
}

}  // namespace

RigRecord ReadRigRecord(const std::string& path, const RigReadOptions& options) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument(path + ": cannot open the rig record");
  return ParseRigRecord(path, in, options);
}

RigRecord ParseRigRecord(const std::string& path, std::istream& in, const RigReadOptions& options) {
  options.Validate();
  RigRecord r;
  std::vector<std::string> header;
  std::vector<double> scale;                 // per column, to SI
  std::vector<std::vector<double>*> target;  // per column
  std::vector<int> line_of_row;
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    if (++n == 1) line = WithoutBom(line);
    RequireTextLine(path, n, line);
    const std::string t = Trim(line);
    if (t.empty()) continue;
    const std::string where = path + ":" + std::to_string(n) + ": ";
    if (t[0] == '#') {
      const std::string body = Trim(t.substr(1));
      const auto eq = body.find('=');
      const std::string key = eq == std::string::npos ? std::string() : Trim(body.substr(0, eq));
      if (!key.empty() && key.find_first_of(" \t") == std::string::npos) r.metadata[key] = Trim(body.substr(eq + 1));
      continue;
    }
    if (header.empty()) {
      header = SplitCsv(t);
      std::map<std::string, int> seen;
      for (std::size_t c = 0; c < header.size(); ++c) {
        if (header[c].empty())
          throw std::invalid_argument(where + "column " + std::to_string(c + 1) + " of the header has no name");
        if (seen.count(header[c]))
          throw std::invalid_argument(where + "column '" + header[c] + "' appears twice in the header");
        seen[header[c]] = static_cast<int>(c);
      }
      scale.assign(header.size(), 1.0);
      target.assign(header.size(), nullptr);
      std::string missing;  // every missing column named at once
      for (const std::string& name : RequiredChannels()) {
        std::string source = name;
        for (const ColumnMapping& m : options.columns)
          if (m.canonical == name) source = m.source;
        if (seen.count(source)) continue;
        missing += missing.empty() ? "'" : ", '";
        missing += source + "'" + (source == name ? "" : " (mapped to " + name + ")");
        if (source != name) continue;
        // The quantity in another of its units ("rel_mm"), which a mapping reads by its name.
        missing += InOtherUnitsHint(header, name, QuantityOf(name), name);
      }
      if (!missing.empty()) {
        throw std::invalid_argument(where + "missing column" + (missing.find(", '") == std::string::npos ? " " : "s ") +
                                    missing + "; the header has: " + QuoteCell(t) + DelimiterHint(t));
      }
      for (const std::string& name : RequiredChannels()) {
        std::string source = name;
        double s = 1.0;
        for (const ColumnMapping& m : options.columns)
          if (m.canonical == name) source = m.source, s = m.scale;
        const auto it = seen.find(source);
        if (target[static_cast<std::size_t>(it->second)] != nullptr) {
          throw std::invalid_argument(where + "column '" + source + "' is mapped to two channels");
        }
        target[static_cast<std::size_t>(it->second)] = &r.channel(name);
        scale[static_cast<std::size_t>(it->second)] = s;
      }
      for (std::size_t c = 0; c < header.size(); ++c)
        if (target[c] == nullptr) target[c] = &r.extra[header[c]];
      continue;
    }
    const std::vector<std::string> fields = SplitCsv(t);
    if (fields.size() != header.size()) {
      throw std::invalid_argument(where + Counted(static_cast<long long>(fields.size()), "field") +
                                  ", the header has " + std::to_string(header.size()));
    }
    for (std::size_t c = 0; c < fields.size(); ++c) {
      const auto v = ParseDouble(fields[c]);
      if (!v)
        throw std::invalid_argument(where + "column '" + header[c] + "': " + QuoteCell(fields[c]) +
                                    " is not a finite number" + DecimalCommaHint(fields[c]));
      target[c]->push_back(scale[c] * *v);
    }
    const auto& ts = r.t_s;
    if (ts.size() >= 2 && !(ts.back() > ts[ts.size() - 2])) {
      throw std::invalid_argument(where + "time " + ToText(ts.back(), 12) + " s does not increase (previous sample " +
                                  ToText(ts[ts.size() - 2], 12) + " s)" +
                                  (ts.back() == ts[ts.size() - 2] ? ": a duplicated time" : ": time goes back"));
    }
    line_of_row.push_back(n);
  }
  if (header.empty()) throw std::invalid_argument(path + ": no header row (the file is empty, or comments only)");
  if (r.size() < options.min_samples) {
    throw std::invalid_argument(path + ":" + std::to_string(n) + ": " + std::to_string(r.size()) +
                                " samples, at least " + std::to_string(options.min_samples) + " needed");
  }
  std::vector<double> dt(r.size() - 1);
  for (std::size_t k = 0; k + 1 < r.size(); ++k) dt[k] = r.t_s[k + 1] - r.t_s[k];
  std::vector<double> sorted = dt;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2), sorted.end());
  const double median = sorted[sorted.size() / 2];
  for (std::size_t k = 0; k < dt.size(); ++k) {
    if (std::abs(dt[k] - median) > options.jitter_tolerance * median) {
      throw std::invalid_argument(path + ":" + std::to_string(line_of_row[k + 1]) + ": sample interval " +
                                  ToText(dt[k], 6) + " s is off the median " + ToText(median, 6) + " s by " +
                                  ToText(100.0 * std::abs(dt[k] - median) / median, 3) + " % (jitter tolerance " +
                                  ToText(100.0 * options.jitter_tolerance) + " %)");
    }
  }
  r.sample_rate_hz = 1.0 / median;
  if (const auto it = r.metadata.find("sample_rate_hz"); it != r.metadata.end()) {
    const auto fs = ParseDouble(it->second);
    if (!fs || std::abs(*fs - r.sample_rate_hz) > options.jitter_tolerance * r.sample_rate_hz) {
      throw std::invalid_argument(path + ": metadata sample_rate_hz=" + it->second +
                                  " does not match the time column (" + ToText(r.sample_rate_hz, 8) + " Hz)");
    }
  }
  CheckPlausible(r, path, options);
  return r;
}

void WriteRigRecord(const std::string& path, const RigRecord& r) {
  WriteOutputFile("rig record", path, [&r](std::ostream& f) { WriteRigRecord(f, r); });
}

void WriteRigRecord(std::ostream& f, const RigRecord& r) {
  f << "# dampsel rig record (schemas/rig-records.md)\n";
  for (const auto& [k, v] : r.metadata) f << "# " << k << "=" << v << '\n';
  f << "t_s,zr_m,rel_m,force_N,acc_mps2";
  for (const auto& [name, values] : r.extra) f << ',' << name;
  f << '\n' << std::setprecision(17);
  for (std::size_t k = 0; k < r.size(); ++k) {
    f << r.t_s[k] << ',' << r.zr_m[k] << ',' << r.rel_m[k] << ',' << r.force_N[k] << ',' << r.acc_mps2[k];
    for (const auto& [name, values] : r.extra) f << ',' << values.at(k);
    f << '\n';
  }
}

RigRecord RecordFromRide(const sim::RideVehicle& vehicle, const road::RoadSignal& road, const sim::RideTrace& trace) {
  if (trace.rel_m.size() != road.size()) throw std::invalid_argument("record: the trace and the road differ in length");
  RigRecord r;
  r.sample_rate_hz = 1.0 / trace.time_step_s;
  r.metadata["sample_rate_hz"] = ToText(r.sample_rate_hz, 12);
  r.metadata["source"] = "dampsel passive quarter-car simulation";
  r.metadata["sprung_mass_kg"] = ToText(vehicle.car.sprung_mass_kg, 12);
  for (std::size_t k = 0; k < road.size(); ++k) {
    r.t_s.push_back(static_cast<double>(k) * trace.time_step_s);
    r.zr_m.push_back(road.z_m[k]);
    r.rel_m.push_back(trace.rel_m[k]);
    r.acc_mps2.push_back(trace.body_accel_mps2[k]);
    r.force_N.push_back(-vehicle.car.sprung_mass_kg * trace.body_accel_mps2[k]);
  }
  return r;
}

void AddSensorNoise(RigRecord* record, double fraction, uint64_t seed) {
  if (!(fraction >= 0.0) || !std::isfinite(fraction)) throw std::invalid_argument("--noise must be finite and >= 0");
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n(0.0, 1.0);
  for (const char* c : {"zr_m", "rel_m", "force_N", "acc_mps2"}) {
    std::vector<double>& v = record->channel(c);
    double rms = 0.0;
    for (double x : v) rms += x * x;
    rms = std::sqrt(rms / static_cast<double>(std::max<std::size_t>(v.size(), 1)));
    for (double& x : v) x += fraction * rms * n(rng);
  }
  record->metadata["sensor_noise_fraction"] = ToText(fraction);
}

}  // namespace dampsel::rig
