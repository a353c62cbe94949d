#include "catalogue/dyno_file.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <vector>

#include "common/text.h"
#include "common/units.h"

namespace dampsel::catalogue {
namespace {

// The column `wanted` names (-2: named but absent), else the first of
// `guesses` in the header; -1 for none.
int Find(const std::vector<std::string>& header, const std::string& wanted, const std::vector<std::string>& guesses) {
  for (std::size_t j = 0; j < header.size(); ++j) {
    if (!wanted.empty() ? header[j] == wanted : false) return static_cast<int>(j);
  }
  if (!wanted.empty()) return -2;  // named but absent
  for (const std::string& g : guesses) {
    for (std::size_t j = 0; j < header.size(); ++j) {
      if (header[j] == g) return static_cast<int>(j);
    }
  }
  return -1;
}

// A column that starts with one of `words` ("Force (lbf)",
// "displacement_in"): the first whose name gives a unit `known` takes (so
// that a raw "Force (V)" beside "Force (N)" is passed over), else the first
// that gives none, else the first (whose unit ChannelUnit then refuses,
// named); -1 for none.
template <class Known>
int FindByWord(const std::vector<std::string>& header, const std::vector<std::string_view>& words, Known known) {
  int unitless = -1, other = -1;
  for (std::size_t j = 0; j < header.size(); ++j) {
    const auto unit = UnitAfterWord(header[j], words);
    if (!unit) continue;
    if (known(*unit)) return static_cast<int>(j);
    if (unit->empty() && unitless < 0) unitless = static_cast<int>(j);
    if (other < 0) other = static_cast<int>(j);
  }
  return unitless >= 0 ? unitless : other;
}

int FindByWord(const std::vector<std::string>& header, const std::vector<std::string_view>& words, Quantity quantity) {
  return FindByWord(header, words, [quantity](std::string_view u) { return UnitToSi(quantity, u).has_value(); });
}

// A channel's unit: the flag's when given, else the one the column's name
// gives after its word ("Displacement (mm)", "force_kN"; "D", "x" and "F"
// name none), looked up by `find` (a factor to SI, or a temperature unit);
// `units` lists them and `what` is "length", "force" or "temperature".
template <class Find>
auto ChannelUnit(Find find, const std::string& units, const char* what, const std::string& flag_unit,
                 const std::string& column, const std::vector<std::string_view>& words, const std::string& flag,
                 const std::string& column_flag) {
  const std::string unit = !flag_unit.empty() ? flag_unit : UnitAfterWord(column, words).value_or("");
  if (const auto k = find(unit)) return *k;
  if (!flag_unit.empty()) {
    throw std::invalid_argument(flag + ": '" + flag_unit + "' is not a " + what + " unit dampsel knows; give one of " +
                                units);
  }
  if (!unit.empty()) {
    throw std::invalid_argument("column '" + column + "': its unit '" + unit + "' is not a " + what +
                                " unit dampsel knows (" + units + "); name the channel in one of them (" + column_flag +
                                ") or give " + flag);
  }
  throw std::invalid_argument("column '" + column + "' names no unit; give " + flag + " (" + units + ")");
}

// The factor to SI of a length or force channel.
double ChannelUnit(Quantity quantity, const char* what, const std::string& flag_unit, const std::string& column,
                   const std::vector<std::string_view>& words, const std::string& flag,
                   const std::string& column_flag) {
  return ChannelUnit([quantity](std::string_view u) { return UnitToSi(quantity, u); }, UnitNames(quantity), what,
                     flag_unit, column, words, flag, column_flag);
}

const std::vector<std::string_view> kTimeWords = {"time", "t_"};

// The time column's unit: the one its name gives after its word ("time_ms",
// "Time (ms)", "t_us"), else seconds (a wall-clock "Timestamp" is read as one).
double TimeUnit(const std::string& column) {
  return UnitToSi(Quantity::kTime, UnitAfterWord(column, kTimeWords).value_or("")).value_or(1.0);
}

const std::vector<std::string_view> kDisplacementWords = {"displacement", "position"};
const std::vector<std::string_view> kForceWords = {"force", "load"};
const std::vector<std::string_view> kTemperatureWords = {"temperature", "temp"};

// Days from 1970-01-01 of a proleptic Gregorian date (H. Hinnant's algorithm).
long long DaysFromCivil(int y, int m, int d) {
  y -= m <= 2;
  const int era = (y >= 0 ? y : y - 399) / 400;
  const int yoe = y - era * 400;
  const int doy = (153 * (m + (m > 2 ? -3 : 9)) + 2) / 5 + d - 1;
  const int doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
  return static_cast<long long>(era) * 146097 + doe - 719468;
}

bool ParseTimestamp(const std::string& s, double* seconds) {
  int y, mo, d, h, mi;
  double sec;
  char tail = 0;
  if (std::sscanf(s.c_str(), "%d-%d-%d%*[ T]%d:%d:%lf%c", &y, &mo, &d, &h, &mi, &sec, &tail) != 6) return false;
  if (mo < 1 || mo > 12 || d < 1 || d > 31 || h > 23 || mi > 59 || sec < 0 || sec >= 61) return false;
  *seconds = static_cast<double>(DaysFromCivil(y, mo, d)) * 86400.0 + h * 3600.0 + mi * 60.0 + sec;
  return true;
}

}  // namespace

DynoFile ReadDynoFile(const std::string& path, const DynoFileOptions& options) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument(path + ": cannot open the file");
  return ParseDynoFile(path, in, options);
}

DynoFile ParseDynoFile(const std::string& path, std::istream& in, const DynoFileOptions& o) {
  auto fail = [&](int line, int col, const std::string& what) -> std::invalid_argument {
    std::ostringstream where;
    where << path << ':' << line;
    if (col > 0) where << ':' << col;
    where << ": " << what;
    return std::invalid_argument(where.str());
  };
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    if (++n == 1) line = WithoutBom(line);
    RequireTextLine(path, n, line);
    if (!line.empty() && line[0] != '#') break;
  }
  const std::vector<std::string> header = SplitCsv(line);
  int it = Find(header, o.time_column, {"Timestamp", "time_s", "t_s", "t", "time"});
  if (it == -1) {  // "time_ms", "Time (ms)": by its word, in a unit it names
    const int by_word = FindByWord(header, kTimeWords, Quantity::kTime);
    const auto unit =
        by_word >= 0 ? UnitAfterWord(header[static_cast<std::size_t>(by_word)], kTimeWords) : std::nullopt;
    if (unit && UnitToSi(Quantity::kTime, *unit)) it = by_word;
  }
  // A channel the options do not name: by its word, else by the short names.
  auto channel = [&header](const std::string& wanted, const std::vector<std::string_view>& words, Quantity quantity,
                           const std::vector<std::string>& guesses) {
    const int by_word = wanted.empty() ? FindByWord(header, words, quantity) : -1;
    return by_word >= 0 ? by_word : Find(header, wanted, guesses);
  };
  const int ix = channel(o.displacement_column, kDisplacementWords, Quantity::kLength, {"D", "x"});
  const int iforce = channel(o.force_column, kForceWords, Quantity::kForce, {"F"});
  const auto known_temperature = [](std::string_view u) { return FindTemperatureUnit(u) != nullptr; };
  int itemp = o.temperature_column.empty() ? FindByWord(header, kTemperatureWords, known_temperature)
                                           : Find(header, o.temperature_column, {});
  // Every missing column named at once.
  std::string missing;
  auto need = [&missing](int index, const std::string& given, const std::string& what) {
    if (index >= 0) return;
    if (!missing.empty()) missing += "; ";
    missing += given.empty() ? "no " + what : "no column '" + given + "'";
  };
  need(it, o.time_column, "time column (Timestamp, time_s, t); give --time-column");
  need(ix, o.displacement_column, "displacement column; give --displacement-column");
  need(iforce, o.force_column, "force column; give --force-column");
  if (itemp == -2) need(-1, o.temperature_column, "temperature column");
  if (!missing.empty()) throw fail(n, 0, missing + DelimiterHint(line));
  DynoFile f;
  f.path = path;
  f.time_column = header[static_cast<std::size_t>(it)];
  f.displacement_column = header[static_cast<std::size_t>(ix)];
  f.force_column = header[static_cast<std::size_t>(iforce)];
  if (itemp >= 0 && o.temperature_column.empty() && o.temperature_unit.empty()) {
    // Found by its word in no unit dampsel knows: optional, so not an error; but said, not dropped in silence (nor
    // read as °C).
    const std::string& column = header[static_cast<std::size_t>(itemp)];
    const std::string unit = UnitAfterWord(column, kTemperatureWords).value_or("");
    if (!known_temperature(unit)) {
      f.notes.push_back(
          "column '" + column + "' is not read as the run's temperature: " +
          (unit.empty() ? std::string("it names no unit") : "its unit '" + unit + "' is not one dampsel knows") +
          " (--temperature-unit " + TemperatureUnitNames() + " reads it)");
      itemp = -1;
    }
  }
  if (itemp >= 0) f.temperature_column = header[static_cast<std::size_t>(itemp)];
  const double kt = TimeUnit(f.time_column);
  double kx = 1.0, kf = 1.0;
  TemperatureUnit kc{"C", 1.0, 0.0};
  try {
    kx = ChannelUnit(Quantity::kLength, "length", o.displacement_unit, f.displacement_column, kDisplacementWords,
                     "--displacement-unit", "--displacement-column");
    kf = ChannelUnit(Quantity::kForce, "force", o.force_unit, f.force_column, kForceWords, "--force-unit",
                     "--force-column");
    // A flag is checked even with no temperature column (an unknown one was kept, and later dereferenced).
    if (itemp >= 0 || !o.temperature_unit.empty())
      kc = ChannelUnit(FindTemperatureUnit, TemperatureUnitNames(), "temperature", o.temperature_unit,
                       f.temperature_column, kTemperatureWords, "--temperature-unit", "--temperature-column");
  } catch (const std::invalid_argument& e) {
    throw fail(n, 0, e.what());
  }
  double t0 = NAN;
  while (std::getline(in, line)) {
    RequireTextLine(path, ++n, line);
    if (line.empty() || line == "\r" || line[0] == '#') continue;
    std::vector<std::string> c = SplitCsv(line);
    while (c.size() > header.size() && c.back().empty()) c.pop_back();  // trailing commas
    if (c.size() != header.size()) {
      throw fail(
          n, 0,
          Counted(static_cast<long long>(c.size()), "field") + ", the header has " + std::to_string(header.size()));
    }
    auto number = [&](int j, const char* what) {
      if (j >= static_cast<int>(c.size())) throw fail(n, j + 1, std::string("missing ") + what);
      const std::string& cell = c[static_cast<std::size_t>(j)];
      const auto v = ParseDouble(cell);
      if (!v)
        throw fail(n, j + 1,
                   std::string("column '") + header[static_cast<std::size_t>(j)] + "': " + QuoteCell(cell) +
                       " is not a finite number" + DecimalCommaHint(cell));
      return *v;
    };
    double t = 0.0;
    if (it >= static_cast<int>(c.size())) throw fail(n, it + 1, "missing time");
    const std::string& tc = c[static_cast<std::size_t>(it)];
    if (!ParseTimestamp(tc, &t)) t = kt * number(it, "time");
    if (std::isnan(t0)) t0 = t;
    if (!f.samples.time_s.empty() && !(t - t0 > f.samples.time_s.back())) {
      throw fail(n, it + 1, "time does not increase ('" + tc + "')");
    }
    f.samples.time_s.push_back(t - t0);
    f.sample_lines.push_back(n);
    f.samples.displacement_m.push_back(kx * number(ix, "displacement"));
    f.samples.force_N.push_back(kf * number(iforce, "force"));
    if (itemp >= 0) f.samples.temperature_C.push_back(kc.scale * number(itemp, "temperature") + kc.offset_C);
  }
  if (f.samples.time_s.size() < 16) throw fail(n, 0, "fewer than 16 samples");
  return f;
}

DynoImportRequest PrepareDynoImport(const std::string& path, const DynoFileOptions& fo, const damper::DynoOptions& po,
                                    DamperInfo damper, std::string setting, std::map<std::string, double> adjusters,
                                    std::optional<double> gas_pressure_psi) {
  const DynoFile f = ReadDynoFile(path, fo);
  DynoImportRequest r;
  r.path = path;
  r.sha256 = Sha256OfFile(path);
  try {
    r.result = damper::ProcessDynoRun(f.samples, po);
  } catch (const damper::DynoSampleError& e) {
    throw std::invalid_argument(path + ":" + std::to_string(f.sample_lines.at(e.sample())) + ": " + e.what());
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(path + ": " + e.what());
  }
  std::ostringstream options;
  options << "cutoff_hz=" << po.cutoff_hz << " bins=" << po.bins << " remove_gas_force=" << po.remove_gas_force
          << " time=" << f.time_column << " displacement=" << f.displacement_column << " force=" << f.force_column;
  // A unit flag changes the reading of the same bytes, so it is part of what was asked (in one spelling).
  if (!fo.displacement_unit.empty())
    options << " displacement_unit=" << CanonicalUnit(Quantity::kLength, fo.displacement_unit).value_or("");
  if (!fo.force_unit.empty()) options << " force_unit=" << CanonicalUnit(Quantity::kForce, fo.force_unit).value_or("");
  if (!fo.temperature_column.empty()) options << " temperature=" << f.temperature_column;
  if (!fo.temperature_unit.empty()) options << " temperature_unit=" << FindTemperatureUnit(fo.temperature_unit)->name;
  r.options_text = options.str();
  r.damper = std::move(damper);
  r.setting = std::move(setting);
  r.adjusters = std::move(adjusters);
  r.gas_pressure_psi = gas_pressure_psi;
  r.notes = f.notes;
  r.metadata = {{"cutoff_hz", po.cutoff_hz},
                {"filter", "2nd-order Butterworth, forward-backward"},
                {"bins", po.bins},
                {"columns", {f.time_column, f.displacement_column, f.force_column, f.temperature_column}}};
  return r;
}

}  // namespace dampsel::catalogue
