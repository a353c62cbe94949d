#include "road/road.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <complex>
#include <fstream>
#include <map>
#include <numbers>
#include <optional>
#include <random>
#include <sstream>
#include <stdexcept>
#include <unsupported/Eigen/FFT>

#include "common/text.h"
#include "common/units.h"

namespace dampsel::road {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

std::size_t Samples(const SamplingOptions& s) {
  return static_cast<std::size_t>(std::floor(s.duration_s / s.time_step_s + 1e-9)) + 1;
}

double ParseNumber(const std::string& text, const std::string& what) {
  const auto v = ParseDouble(text);
  if (!v) throw std::invalid_argument(what + ": '" + text + "' is not a number");
  return *v;
}

// The smallest 2^a·3^b·5^c >= n: kissfft is O(n log n) only for small factors.
std::size_t FftFriendly(std::size_t n) {
  for (std::size_t m = n;; ++m) {
    std::size_t r = m;
    for (std::size_t p : {2u, 3u, 5u}) {
      while (r % p == 0) r /= p;
    }
    if (r == 1) return m;
  }
}

}  // namespace

double Iso8608Gd0(char c) {
  if (c < 'A' || c > 'H') throw std::invalid_argument(std::string("ISO 8608 class must be A to H, got '") + c + "'");
  return 16e-6 * std::pow(4.0, c - 'A');
}

char ParseIso8608Class(const std::string& letter) {
  const char c = letter.size() == 1 ? static_cast<char>(std::toupper(static_cast<unsigned char>(letter[0]))) : '?';
  if (c < 'A' || c > 'H') throw std::invalid_argument("ISO 8608 class must be A to H, got '" + letter + "'");
  return c;
}

void Iso8608::Validate() const {
  Iso8608Gd0(road_class);
  if (!(band_low_cycpm > 0.0) || !std::isfinite(band_high_cycpm) || !(band_high_cycpm > band_low_cycpm)) {
    // "(empty band)" only when it is: a low end of 0 is a wavelength without end.
    const char* why = !(band_low_cycpm > 0.0)
                          ? " (the low end sets the longest wavelength, 1/low, so it must be above 0)"
                      : !(band_high_cycpm > band_low_cycpm) ? " (empty band)"
                                                            : "";
    throw std::invalid_argument("ISO 8608 band: need 0 < low < high, got " + ToText(band_low_cycpm) + " to " +
                                ToText(band_high_cycpm) + " cycle/m" + why);
  }
  if (!(waviness > 0.0 && waviness < 5.0)) throw std::invalid_argument("ISO 8608 waviness must be in (0, 5)");
}

double Iso8608::Psd(double n) const {
  if (n < band_low_cycpm || n > band_high_cycpm) return 0.0;
  return Iso8608Gd0(road_class) * std::pow(n / kIso8608N0, -waviness);
}

double Iso8608::Variance() const {
  const double g0 = Iso8608Gd0(road_class), n0 = kIso8608N0, w = waviness;
  if (std::abs(w - 1.0) < 1e-12) return g0 * n0 * std::log(band_high_cycpm / band_low_cycpm);
  return g0 * std::pow(n0, w) * (std::pow(band_high_cycpm, 1.0 - w) - std::pow(band_low_cycpm, 1.0 - w)) / (1.0 - w);
}

void SamplingOptions::Validate() const {
  if (!(speed_mps > 0.0) || !std::isfinite(speed_mps))
    throw std::invalid_argument("speed must be finite and > 0, got " + ToText(speed_mps) + " m/s");
  if (!(duration_s > 0.0) || !std::isfinite(duration_s))
    throw std::invalid_argument("duration must be finite and > 0, got " + ToText(duration_s) + " s");
  if (!(time_step_s > 0.0) || !std::isfinite(time_step_s))
    throw std::invalid_argument("time step must be finite and > 0, got " + ToText(time_step_s) + " s");
  RequireSampleCount(duration_s, time_step_s);
}

void RequireSampleCount(double duration_s, double time_step_s) {
  static_assert(kMaxSamples == 5e7, "the message below quotes it");
  if (duration_s / time_step_s > kMaxSamples) {
    throw std::invalid_argument("a duration of " + ToText(duration_s, 4) + " s at a time step of " +
                                ToText(time_step_s) + " s gives " + ToText(duration_s / time_step_s, 3) +
                                " samples, more than 5e7");
  }
}

RoadSignal SynthesizeIso8608(const Iso8608& road, const SamplingOptions& s, uint64_t seed) {
  road.Validate();
  s.Validate();
  const std::size_t samples = Samples(s), n = FftFriendly(samples);  // periodic over n ≥ samples
  const double period_s = static_cast<double>(n) * s.time_step_s, length_m = s.speed_mps * period_s;
  if (road.band_high_cycpm * s.speed_mps > 0.5 / s.time_step_s) {
    throw std::invalid_argument("ISO 8608 band reaches " + ToText(road.band_high_cycpm * s.speed_mps) +
                                " Hz at this speed, above the Nyquist frequency " + ToText(0.5 / s.time_step_s) +
                                " Hz of the time step " + ToText(s.time_step_s) + " s: the speed must be at most " +
                                ToText(0.5 / (s.time_step_s * road.band_high_cycpm)) + " m/s");
  }
  if (road.band_low_cycpm * length_m < 1.0) {
    throw std::invalid_argument("ISO 8608 at " + ToText(s.speed_mps) + " m/s: the record (" + ToText(length_m, 3) +
                                " m) is shorter than the band's longest wavelength, " +
                                ToText(1.0 / road.band_low_cycpm, 3) + " m (" + ToText(road.band_low_cycpm) +
                                " cycle/m); at this speed the duration must be at least " +
                                ToText(road.shortest_record_s(s.speed_mps), 3) + " s");
  }
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> phase(0.0, kTwoPi);
  std::vector<std::complex<double>> z(n), zdot(n);
  const auto k0 = static_cast<std::size_t>(std::ceil(road.band_low_cycpm * length_m));
  const auto k1 = std::min(n / 2, static_cast<std::size_t>(std::floor(road.band_high_cycpm * length_m)));
  for (std::size_t k = k0; k <= k1; ++k) {
    const double nk = static_cast<double>(k) / length_m, fk = static_cast<double>(k) / period_s;
    const double amplitude = std::sqrt(2.0 * road.Psd(nk) / length_m);  // variance A²/2 = G·Δn
    const std::complex<double> c = std::polar(amplitude * static_cast<double>(n), phase(rng));
    z[k] = c;
    zdot[k] = std::complex<double>(0.0, kTwoPi * fk) * c;
  }
  Eigen::FFT<double> fft;
  std::vector<std::complex<double>> tz, tv;
  fft.inv(tz, z);
  fft.inv(tv, zdot);
  RoadSignal r;
  r.time_step_s = s.time_step_s;
  r.z_m.resize(samples);
  r.zdot_mps.resize(samples);
  for (std::size_t j = 0; j < samples; ++j) r.z_m[j] = tz[j].real(), r.zdot_mps[j] = tv[j].real();
  return r;
}

void RequireExcitingHeight(double height_m, const std::string& what) {
  if (!std::isfinite(height_m) || height_m == 0.0) {
    throw std::invalid_argument(what + " must be finite and non-zero (a flat road excites nothing), got " +
                                ToText(height_m) + " m");
  }
  if (std::abs(height_m) > kMaxRoadHeight_m) {  // as rank's bumps: a height in mm given as metres
    throw std::invalid_argument(what + " must be within ±" + ToText(kMaxRoadHeight_m) + " m, got " + ToText(height_m) +
                                " m: heights are in metres (50 mm is 0.05)");
  }
}

RoadSignal Step(double height_m, const SamplingOptions& s) {
  s.Validate();
  RequireExcitingHeight(height_m, "step height");
  RoadSignal r;
  r.time_step_s = s.time_step_s;
  r.z_m.assign(Samples(s), height_m);
  r.zdot_mps.assign(Samples(s), 0.0);
  return r;
}

RoadSignal Bump(double h, double length, const SamplingOptions& s, double lead_in_s) {
  s.Validate();
  RequireExcitingHeight(h, "bump height");
  if (!(length > 0.0) || !std::isfinite(length))
    throw std::invalid_argument("bump length must be finite and > 0, got " + ToText(length) + " m");
  const double passage_s = length / s.speed_mps;
  if (passage_s < kMinBumpSteps * s.time_step_s) {  // sampled more coarsely, the bump is missed or shapeless
    throw std::invalid_argument("bump: at " + ToText(s.speed_mps) + " m/s the " + ToText(length) +
                                " m bump passes in " + ToText(passage_s) + " s, fewer than " + ToText(kMinBumpSteps) +
                                " time steps of " + ToText(s.time_step_s) + " s; lengthen it or lower the speed");
  }
  if (lead_in_s + passage_s > s.duration_s) {
    throw std::invalid_argument("bump: it ends at " + ToText(lead_in_s + passage_s) + " s, after the record's " +
                                ToText(s.duration_s) + " s; run longer");
  }
  RoadSignal r;
  r.time_step_s = s.time_step_s;
  const std::size_t n = Samples(s);
  r.z_m.resize(n);
  r.zdot_mps.resize(n);
  for (std::size_t j = 0; j < n; ++j) {
    const double x = s.speed_mps * (static_cast<double>(j) * s.time_step_s - lead_in_s);
    const bool on = x >= 0.0 && x <= length;
    r.z_m[j] = on ? 0.5 * h * (1.0 - std::cos(kTwoPi * x / length)) : 0.0;
    r.zdot_mps[j] = on ? 0.5 * h * kTwoPi * s.speed_mps / length * std::sin(kTwoPi * x / length) : 0.0;
  }
  return r;
}

RoadSignal SineSweep(double a, double f0, double f1, const SamplingOptions& s) {
  s.Validate();
  RequireExcitingHeight(a, "sweep: the amplitude");
  if (!(f0 > 0.0) || !(f1 > 0.0) || !std::isfinite(f0) || !std::isfinite(f1))
    throw std::invalid_argument("sweep: the frequencies must be finite and > 0 Hz, got " + ToText(f0) + " and " +
                                ToText(f1) + " Hz");
  if (std::max(f0, f1) > 0.5 / s.time_step_s) {  // beyond it the samples alias to a lower frequency
    throw std::invalid_argument("sweep: " + ToText(std::max(f0, f1)) + " Hz is above the Nyquist frequency " +
                                ToText(0.5 / s.time_step_s) + " Hz of the time step " + ToText(s.time_step_s) + " s");
  }
  RoadSignal r;
  r.time_step_s = s.time_step_s;
  const std::size_t n = Samples(s);
  for (std::size_t j = 0; j < n; ++j) {
    const double t = static_cast<double>(j) * s.time_step_s;
    const double phase = kTwoPi * (f0 * t + 0.5 * (f1 - f0) * t * t / s.duration_s);
    r.z_m.push_back(a * std::sin(phase));
    r.zdot_mps.push_back(a * std::cos(phase) * kTwoPi * (f0 + (f1 - f0) * t / s.duration_s));
  }
  return r;
}

RoadSignal MeasuredProfile(const std::string& path, const SamplingOptions& s) {
  s.Validate();
  std::ifstream in(path);
  if (!in) throw std::invalid_argument(path + ": cannot open the profile");
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    if (++n == 1) line = WithoutBom(line);
    RequireTextLine(path, n, line);
    line = Trim(line);
    if (!line.empty() && line[0] != '#') break;
  }
  // The header: distance or time, then height, each with its unit.
  const std::vector<std::string> header = SplitCsv(line);
  const std::optional<std::string> distance = UnitAfterWord(header.empty() ? "" : header[0], {"distance"}),
                                   time = UnitAfterWord(header.empty() ? "" : header[0], {"time"}),
                                   height = UnitAfterWord(header.size() < 2 ? "" : header[1], {"height"});
  const std::optional<double> x_unit = distance ? UnitToSi(Quantity::kLength, *distance)
                                       : time   ? UnitToSi(Quantity::kTime, *time)
                                                : std::nullopt,
                              z_unit = height ? UnitToSi(Quantity::kLength, *height) : std::nullopt;
  if (header.size() != 2 || !x_unit || !z_unit) {
    throw std::invalid_argument(path + ":" + std::to_string(n) + ": the header " + QuoteCell(line) +
                                " is not distance_m,height_m or time_s,height_m (distance and height in any of " +
                                UnitNames(Quantity::kLength) + ", time in " + UnitNames(Quantity::kTime) + ")" +
                                DelimiterHint(line));
  }
  const bool by_distance = distance.has_value();
  const double x_scale = *x_unit, z_scale = *z_unit;
  const double max_gap = by_distance ? 1.0 : 0.1;
  std::vector<double> x, z;
  while (std::getline(in, line)) {
    RequireTextLine(path, ++n, line);
    line = Trim(line);
    if (line.empty() || line[0] == '#') continue;
    const std::vector<std::string> cells = SplitCsv(line);
    if (cells.size() != 2)
      throw std::invalid_argument(path + ":" + std::to_string(n) + ": expected two columns, got " +
                                  std::to_string(cells.size()));
    double xv = 0.0, zv = 0.0;
    try {
      xv = ParseNumber(cells[0], header[0]) * x_scale;
      zv = ParseNumber(cells[1], header[1]) * z_scale;
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(path + ":" + std::to_string(n) + ": " + e.what());
    }
    if (!x.empty() && !(xv > x.back())) {
      throw std::invalid_argument(path + ":" + std::to_string(n) + ": " + header[0] + " " + Trim(cells[0]) +
                                  " does not increase");
    }
    // With a relative slack for the unit's rounding: a 1 m gap written in km (0.008 to 0.009) is 1.0000000000000018 m.
    if (!x.empty() && xv - x.back() > max_gap * (1.0 + 1e-9)) {
      throw std::invalid_argument(path + ":" + std::to_string(n) + ": gap of " + ToText(xv - x.back()) +
                                  (by_distance ? " m" : " s") + " (more than " + ToText(max_gap) + ")");
    }
    x.push_back(xv);
    z.push_back(zv);
  }
  if (x.size() < 2) throw std::invalid_argument(path + ": the profile needs at least two points");
  if (std::all_of(z.begin(), z.end(), [&](double h) { return h == z.front(); })) {
    throw std::invalid_argument(path + ": the profile is flat (every height is " + ToText(z.front()) +
                                " m): it excites nothing");
  }
  // The car starts at rest on the profile's first point: a survey's elevation
  // (312.4 m above its datum) was a 312 m step at t = 0, and an offset is no
  // excitation (the flat-profile rule above says so too).
  const double z0 = z.front();
  for (double& h : z) h -= z0;
  const double rate = by_distance ? s.speed_mps : 1.0;  // d(x)/dt
  const double needed = rate * s.duration_s + x.front();
  if (x.back() < needed - 1e-9) {
    throw std::invalid_argument(path + ": the profile covers " + ToText(x.back() - x.front()) +
                                (by_distance ? " m" : " s") + ", the run needs " + ToText(needed - x.front()));
  }
  RoadSignal r;
  r.time_step_s = s.time_step_s;
  std::size_t seg = 0;
  for (std::size_t j = 0; j < Samples(s); ++j) {
    const double at = x.front() + rate * static_cast<double>(j) * s.time_step_s;
    while (seg + 2 < x.size() && at > x[seg + 1]) ++seg;
    const double slope = (z[seg + 1] - z[seg]) / (x[seg + 1] - x[seg]);
    r.z_m.push_back(z[seg] + slope * (at - x[seg]));
    r.zdot_mps.push_back(slope * rate);
  }
  return r;
}

RoadSpec RoadSpec::Parse(const std::string& text) {
  const auto colon = text.find(':');
  const std::string kind = text.substr(0, colon), arg = colon == std::string::npos ? "" : text.substr(colon + 1);
  std::vector<std::string> parts;
  {
    std::stringstream ss(arg);
    std::string p;
    while (std::getline(ss, p, ',')) parts.push_back(p);
  }
  RoadSpec r;
  if (kind == "iso8608") {
    r.kind = Kind::kIso8608;
    try {
      r.iso.road_class = ParseIso8608Class(arg);
      r.iso.Validate();
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument("--road " + text + ": " + e.what());
    }
  } else if (kind == "step" && parts.size() == 1) {
    r.kind = Kind::kStep;
    r.height_m = ParseNumber(parts[0], "--road step:H");
  } else if (kind == "bump" && parts.size() == 2) {
    r.kind = Kind::kBump;
    r.height_m = ParseNumber(parts[0], "--road bump:H,L height");
    r.length_m = ParseNumber(parts[1], "--road bump:H,L length");
    if (!(r.length_m > 0.0)) throw std::invalid_argument("--road bump:H,L: the length must be > 0");
  } else if (kind == "sweep" && parts.size() == 3) {
    r.kind = Kind::kSweep;
    r.height_m = ParseNumber(parts[0], "--road sweep:A,F0,F1 amplitude");
    r.f0_hz = ParseNumber(parts[1], "--road sweep:A,F0,F1 f0");
    r.f1_hz = ParseNumber(parts[2], "--road sweep:A,F0,F1 f1");
  } else if (kind == "file" && !arg.empty()) {
    r.kind = Kind::kFile;
    r.path = arg;
  } else {
    // A known kind with the wrong number of values, or an unknown kind.
    const std::map<std::string, std::pair<std::size_t, std::string>> forms = {
        {"step", {1, "step:H takes 1 number (the height, m)"}},
        {"bump", {2, "bump:H,L takes 2 numbers (the height and the length, m)"}},
        {"sweep", {3, "sweep:A,F0,F1 takes 3 numbers (the amplitude, m, and the start and end frequencies, Hz)"}},
        {"file", {1, "file:PATH takes the path of a profile (schemas/road-profiles.md)"}}};
    if (const auto form = forms.find(kind); form != forms.end())
      throw std::invalid_argument("--road " + text + ": " + form->second.second + ", got " +
                                  (kind == "file" ? "none" : std::to_string(parts.size())));
    throw std::invalid_argument("--road: unknown road '" + text +
                                "' (iso8608:A-H, step:H, bump:H,L, sweep:A,F0,F1, file:PATH)");
  }
  return r;
}

RoadSignal RoadSpec::Generate(const SamplingOptions& s, uint64_t seed) const {
  if (kind == Kind::kFile) return MeasuredProfile(path, s);  // its messages name the file, and the line
  try {
    switch (kind) {
      case Kind::kIso8608:
        return SynthesizeIso8608(iso, s, seed);
      case Kind::kStep:
        return Step(height_m, s);
      case Kind::kBump:
        return Bump(height_m, length_m, s);
      case Kind::kSweep:
        return SineSweep(height_m, f0_hz, f1_hz, s);
      case Kind::kFile:
        break;
    }
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument("--road " + ToString() + ": " + e.what());
  }
  throw std::logic_error("road kind");
}

std::string RoadSpec::ToString() const {
  switch (kind) {
    case Kind::kIso8608:
      return std::string("iso8608:") + iso.road_class;
    case Kind::kStep:
      return "step:" + ToText(height_m);
    case Kind::kBump:
      return "bump:" + ToText(height_m) + "," + ToText(length_m);
    case Kind::kSweep:
      return "sweep:" + ToText(height_m) + "," + ToText(f0_hz) + "," + ToText(f1_hz);
    case Kind::kFile:
      return "file:" + path;
  }
  return "?";
}

}  // namespace dampsel::road
