#include "catalogue/dyno_file.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "common/text.h"

namespace dampsel::catalogue {
namespace {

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

double LengthUnit(const std::string& unit, const std::string& column) {
  const std::string u = !unit.empty()                                                                         ? unit
                        : column.find("(mm)") != std::string::npos || column.find("_mm") != std::string::npos ? "mm"
                        : column.find("(cm)") != std::string::npos || column.find("_cm") != std::string::npos ? "cm"
                        : column.find("(in)") != std::string::npos || column.find("_in") != std::string::npos ? "in"
                        : column.find("_m") != std::string::npos || column.find("(m)") != std::string::npos   ? "m"
                                                                                                              : "";
  if (u == "m") return 1.0;
  if (u == "mm") return 1e-3;
  if (u == "cm") return 1e-2;
  if (u == "in") return 0.0254;
  if (!unit.empty())
    throw std::invalid_argument("--displacement-unit: '" + unit +
                                "' is not a length unit dampsel knows; give m, mm, cm or in");
  throw std::invalid_argument("--displacement-unit: column '" + column + "' names no unit; give m, mm, cm or in");
}

double ForceUnit(const std::string& unit, const std::string& column) {
  const std::string u = !unit.empty()                                                                       ? unit
                        : column.find("(N)") != std::string::npos || column.find("_N") != std::string::npos ? "N"
                        : column.find("lbf") != std::string::npos                                           ? "lbf"
                                                                                                            : "";
  if (u == "N") return 1.0;
  if (u == "lbf") return 4.4482216152605;
  if (!unit.empty())
    throw std::invalid_argument("--force-unit: '" + unit + "' is not a force unit dampsel knows; give N or lbf");
  throw std::invalid_argument("--force-unit: column '" + column + "' names no unit; give N or lbf");
}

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
  const int it = Find(header, o.time_column, {"Timestamp", "time_s", "t_s", "t", "time"});
  const int ix =
      Find(header, o.displacement_column, {"Displacement (mm)", "displacement_m", "displacement_mm", "D", "x"});
  const int iforce = Find(header, o.force_column, {"Force (N)", "force_N", "F"});
  const int itemp = Find(header, o.temperature_column, {"Temperature (C)", "temperature_C"});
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
  if (itemp >= 0) f.temperature_column = header[static_cast<std::size_t>(itemp)];
  const double kx = LengthUnit(o.displacement_unit, f.displacement_column),
               kf = ForceUnit(o.force_unit, f.force_column);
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
    if (!ParseTimestamp(tc, &t)) t = number(it, "time");
    if (std::isnan(t0)) t0 = t;
    if (!f.samples.time_s.empty() && !(t - t0 > f.samples.time_s.back())) {
      throw fail(n, it + 1, "time does not increase ('" + tc + "')");
    }
    f.samples.time_s.push_back(t - t0);
    f.sample_lines.push_back(n);
    f.samples.displacement_m.push_back(kx * number(ix, "displacement"));
    f.samples.force_N.push_back(kf * number(iforce, "force"));
    if (itemp >= 0) f.samples.temperature_C.push_back(number(itemp, "temperature"));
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
  r.options_text = options.str();
  r.damper = std::move(damper);
  r.setting = std::move(setting);
  r.adjusters = std::move(adjusters);
  r.gas_pressure_psi = gas_pressure_psi;
  r.metadata = {{"cutoff_hz", po.cutoff_hz},
                {"filter", "2nd-order Butterworth, forward-backward"},
                {"bins", po.bins},
                {"columns", {f.time_column, f.displacement_column, f.force_column, f.temperature_column}}};
  return r;
}

}  // namespace dampsel::catalogue
