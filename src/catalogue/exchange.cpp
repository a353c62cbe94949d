#include "catalogue/exchange.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <tuple>

#include "common/text.h"

namespace dampsel::catalogue {

namespace {

using json = nlohmann::json;

// ASCII case change; a byte outside ASCII is kept (std::toupper of a
// negative char would be undefined).
std::string Cased(std::string text, bool upper) {
  for (char& c : text)
    if (static_cast<unsigned char>(c) < 0x80) c = static_cast<char>(upper ? std::toupper(c) : std::tolower(c));
  return text;
}

[[noreturn]] void Fail(const std::string& where, const std::string& what) {
  throw std::invalid_argument(where + ": " + what);
}

// Sorted by velocity; the origin dropped (with a note) when its force is 0,
// an error otherwise; repeated velocities are an error.
ExchangeCurve Finish(const std::string& path, std::vector<std::pair<double, double>> points, ExchangeCurve c) {
  std::stable_sort(points.begin(), points.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto [v, f] = points[i];
    if (!std::isfinite(v) || !std::isfinite(f)) Fail(path, "a point is not finite");
    if (i > 0 && v == points[i - 1].first) Fail(path, "velocity " + ToText(v) + " m/s appears twice");
    if (v == 0.0) {
      if (f != 0.0) Fail(path, "the point at 0 m/s has a force of " + ToText(f) + " N (a damper has none at rest)");
      c.notes.push_back("dropped the point (0, 0), which dampsel's curves pass through anyway");
      continue;
    }
    c.velocity_mps.push_back(v);
    c.force_N.push_back(f);
  }
  if (c.velocity_mps.empty()) Fail(path, "the damper has no points");
  return c;
}

// Every object under a key named "Shock" (suspension files), or the
// document itself when it holds a damping law.
bool HoldsDampingLaw(const json& j) {
  return j.is_object() &&
         (j.contains("Damping Curve Data") || j.contains("Damping Coefficient") || j.contains("Map Data"));
}
void FindShocks(const json& j, const std::string& pointer, std::vector<std::pair<std::string, const json*>>* out) {
  if (j.is_object()) {
    for (const auto& [k, v] : j.items()) {
      const std::string p = pointer + "/" + k;
      if (k.find("Shock") != std::string::npos && HoldsDampingLaw(v))
        out->push_back({p, &v});
      else
        FindShocks(v, p, out);
    }
  } else if (j.is_array()) {
    for (std::size_t i = 0; i < j.size(); ++i) FindShocks(j[i], pointer + "/" + std::to_string(i), out);
  }
}

double NumberAt(const std::string& path, const json& j, const std::string& key, const std::string& at) {
  if (!j.contains(key) || !j[key].is_number()) Fail(path, at + "/" + key + " must be a number");
  const double v = j[key].get<double>();
  if (!std::isfinite(v)) Fail(path, at + "/" + key + " must be finite");
  return v;
}

std::vector<std::pair<double, double>> PairsAt(const std::string& path, const json& a, const std::string& at) {
  if (!a.is_array() || a.empty()) Fail(path, at + " must be a non-empty array of [velocity, force]");
  std::vector<std::pair<double, double>> out;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const json& p = a[i];
    if (!p.is_array() || p.size() < 2 || !p[0].is_number() || !p[1].is_number())
      Fail(path, at + "/" + std::to_string(i) + " must be [velocity_mps, force_N]");
    out.push_back({p[0].get<double>(), p[1].get<double>()});
  }
  return out;
}

// Chrono's damping law F = c·v/(1 + d·|v|) (linear when d = 0), per
// direction, at ChronoSampleSpeeds(); compression at negative velocity.
std::vector<std::pair<double, double>> SampleChronoLaw(double c_comp, double d_comp, double c_reb, double d_reb) {
  std::vector<std::pair<double, double>> points;
  for (double v : ChronoSampleSpeeds()) {
    points.push_back({-v, -c_comp * v / (1.0 + d_comp * v)});
    points.push_back({v, c_reb * v / (1.0 + d_reb * v)});
  }
  return points;
}

std::string SampledAt() {
  return " sampled at " + std::to_string(ChronoSampleSpeeds().size()) + " speeds up to " +
         ToText(ChronoSampleSpeeds().back()) + " m/s each way";
}

}  // namespace

const std::vector<double>& ChronoSampleSpeeds() {
  static const std::vector<double> speeds = {0.01, 0.025, 0.05, 0.1, 0.15, 0.2, 0.3, 0.4,
                                             0.5,  0.6,   0.8,  1.0, 1.2,  1.5, 2.0};
  return speeds;
}

bool LooksLikeChronoJson(const std::string& text) {
  return text.find("\"Damping Curve Data\"") != std::string::npos ||
         text.find("\"Damping Coefficient\"") != std::string::npos || text.find("\"Map Data\"") != std::string::npos;
}

bool LooksLikeAdamsDpr(const std::string& text) {
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return false;
  if (text[first] == '$' || text.compare(first, 12, "[MDI_HEADER]") == 0) return true;
  // A TeimOrbit file cut to its blocks (no header, no [UNITS]) still has its
  // [CURVE] block header on a line of its own; it was read as a long CSV.
  for (std::size_t at = text.find("[CURVE]"); at != std::string::npos; at = text.find("[CURVE]", at + 1)) {
    const std::size_t line = text.rfind('\n', at);
    if (text.find_first_not_of(" \t", line == std::string::npos ? 0 : line + 1) == at) return true;
  }
  return false;
}

ExchangeCurve ParseChronoJson(const std::string& path, const std::string& text) {
  json doc;
  try {
    doc = json::parse(text, nullptr, true, /*ignore_comments=*/true);
  } catch (const json::exception& e) {
    Fail(path, std::string("not valid JSON: ") + e.what());
  }
  std::vector<std::pair<std::string, const json*>> found;
  if (HoldsDampingLaw(doc))
    found.push_back({"", &doc});
  else
    FindShocks(doc, "", &found);
  if (found.empty())
    Fail(path,
         "no Chrono damper: expected \"Damping Curve Data\", \"Damping Coefficient\" or \"Map Data\", "
         "at the top level or in a \"Shock\" object");
  if (found.size() > 1) {
    std::string list;
    for (const auto& [p, j] : found) list += (list.empty() ? "" : ", ") + p;
    Fail(path, "several dampers (" + list + "): import one file per damper");
  }
  const auto& [at, shock_ptr] = found.front();
  const json& s = *shock_ptr;
  ExchangeCurve c;
  if (doc.is_object() && doc.contains("Name") && doc["Name"].is_string()) c.name = doc["Name"].get<std::string>();
  if (!at.empty()) c.notes.push_back("the damper of " + at);
  if (s.contains("Spring Coefficient") || s.contains("Spring Curve Data"))
    c.notes.push_back("the spring of this spring-damper element is not imported");
  std::vector<std::pair<double, double>> points;
  if (s.contains("Map Data")) {
    if (!s.contains("Deformation") || !s["Deformation"].is_array() || s["Deformation"].empty())
      Fail(path, at + "/Deformation must be a non-empty array (the map's shock lengths)");
    std::vector<double> def;
    for (const json& d : s["Deformation"]) {
      if (!d.is_number()) Fail(path, at + "/Deformation must hold numbers");
      def.push_back(d.get<double>());
    }
    const double mid = 0.5 * (def.front() + def.back());
    std::size_t col = 0;
    for (std::size_t k = 1; k < def.size(); ++k)
      if (std::abs(def[k] - mid) < std::abs(def[col] - mid)) col = k;
    const json& map = s["Map Data"];
    if (!map.is_array() || map.empty()) Fail(path, at + "/Map Data must be a non-empty array");
    for (std::size_t i = 0; i < map.size(); ++i) {
      const json& row = map[i];
      if (!row.is_array() || row.size() != def.size() + 1)
        Fail(path, at + "/Map Data/" + std::to_string(i) + " must hold a velocity and " + std::to_string(def.size()) +
                       " forces, one per deformation");
      for (const json& x : row)
        if (!x.is_number()) Fail(path, at + "/Map Data/" + std::to_string(i) + " must hold numbers");
      points.push_back({row[0].get<double>(), row[col + 1].get<double>()});
    }
    c.notes.push_back("from the 2-D map, the column at deformation " + ToText(def[col], 6) +
                      " m (nearest mid-stroke of " + ToText(def.front(), 6) + "–" + ToText(def.back(), 6) +
                      " m); the map's dependence on shock length (its end-stop zones) is not carried");
  } else if (s.contains("Damping Curve Data")) {
    points = PairsAt(path, s["Damping Curve Data"], at + "/Damping Curve Data");
  } else {
    const double coefficient = NumberAt(path, s, "Damping Coefficient", at);
    if (!(coefficient > 0.0)) Fail(path, at + "/Damping Coefficient must be > 0 N·s/m");
    const bool degressive = s.contains("Degressivity Compression") && s.contains("Degressivity Expansion");
    const double dc = degressive ? NumberAt(path, s, "Degressivity Compression", at) : 0.0;
    const double de = degressive ? NumberAt(path, s, "Degressivity Expansion", at) : 0.0;
    if (dc < 0.0 || de < 0.0) Fail(path, at + ": a degressivity must be >= 0 s/m");
    points = SampleChronoLaw(coefficient, dc, coefficient, de);
    c.notes.push_back(
        std::string(degressive ? "Chrono's degressive law F = c·v/(1 + d·|v|), c = " + ToText(coefficient) +
                                     " N·s/m, d = " + ToText(dc) + " (compression), " + ToText(de) + " (extension) s/m,"
                               : "Chrono's linear law F = c·v, c = " + ToText(coefficient) + " N·s/m,") +
        SampledAt());
  }
  return Finish(path, std::move(points), std::move(c));
}

bool LooksLikeChronoModelTable(const std::string& text) {
  const std::string header = text.substr(0, text.find('\n'));
  return header.rfind("id,", 0) == 0 && header.find("c_comp_Ns_per_m") != std::string::npos;
}

ExchangeCurve ParseChronoModelRow(const std::string& path, const std::string& text, const std::string& id) {
  static const std::vector<std::string> kColumns = {
      "id", "model", "c_comp_Ns_per_m", "degr_comp_s_per_m", "c_reb_Ns_per_m", "degr_reb_s_per_m"};
  std::istringstream in(text);
  std::string line;
  std::vector<std::string> header;
  std::map<std::string, std::size_t> column;
  std::vector<std::string> ids;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (Trim(line).empty()) continue;
    const std::string where = path + ":" + std::to_string(n);
    std::vector<std::string> f;
    try {
      f = SplitQuotedCsv(line);
    } catch (const std::invalid_argument& e) {
      Fail(where, e.what());
    }
    if (header.empty()) {
      header = f;
      for (std::size_t k = 0; k < header.size(); ++k) column[header[k]] = k;
      for (const std::string& name : kColumns)
        if (!column.contains(name)) Fail(where, "the header has no column '" + name + "'");
      continue;
    }
    if (f.size() != header.size())
      Fail(where, Counted(static_cast<long long>(f.size()), "field") + " where the header has " +
                      std::to_string(header.size()));
    ids.push_back(f[column["id"]]);
    if (f[column["id"]] != id) continue;
    const auto number = [&](const std::string& name) {
      const std::optional<double> v = ParseNumber(f[column[name]]);
      if (!v || !std::isfinite(*v) || *v < 0.0)
        Fail(where, name + " must be a number >= 0, got " + QuoteCell(f[column[name]]));
      return *v;
    };
    const double cc = number("c_comp_Ns_per_m"), dc = number("degr_comp_s_per_m");
    const double cr = number("c_reb_Ns_per_m"), dr = number("degr_reb_s_per_m");
    if (!(cc > 0.0) || !(cr > 0.0)) Fail(where, "the damping coefficients must be > 0 N·s/m");
    const std::string model = f[column["model"]];
    ExchangeCurve c;
    c.name = column.contains("vehicle") ? f[column["vehicle"]] : id;
    if (model == "linear" || model == "bilinear_midstroke") {
      if (dc != 0.0 || dr != 0.0)
        Fail(where, "a " + model + " model has no degressivity, got " + ToText(dc) + ", " + ToText(dr));
    } else if (model != "degressive") {
      Fail(where, "model must be linear, degressive or bilinear_midstroke, got " + QuoteCell(model));
    }
    std::string law = "Chrono's " + model + " law F = c·v" + (model == "degressive" ? "/(1 + d·|v|)" : "") +
                      ", c = " + ToText(cc) + " (compression), " + ToText(cr) + " (extension) N·s/m";
    if (model == "degressive") law += ", d = " + ToText(dc) + " (compression), " + ToText(dr) + " (extension) s/m";
    c.notes.push_back("row " + id + " (" + where + "): " + law + "," + SampledAt());
    if (model == "bilinear_midstroke")
      c.notes.push_back(
          "the mid-stroke rates only: the model's position-dependent end zones (hydraulic bump stops) "
          "are not carried");
    return Finish(where, SampleChronoLaw(cc, dc, cr, dr), std::move(c));
  }
  if (header.empty()) Fail(path, "the file holds no header");
  std::string list;
  for (const std::string& x : ids) list += (list.empty() ? "" : ", ") + x;
  Fail(path, "no row with id " + QuoteCell(id) + " (the rows: " + list + ")");
}

ExchangeCurve ParseAdamsDpr(const std::string& path, const std::string& text) {
  static const std::map<std::string, double> kLength = {
      {"mm", 1e-3}, {"millimeter", 1e-3}, {"cm", 1e-2},   {"centimeter", 1e-2}, {"m", 1.0},     {"meter", 1.0},
      {"km", 1e3},  {"kilometer", 1e3},   {"in", 0.0254}, {"inch", 0.0254},     {"ft", 0.3048}, {"foot", 0.3048}};
  static const std::map<std::string, double> kForce = {{"newton", 1.0},
                                                       {"n", 1.0},
                                                       {"kilonewton", 1e3},
                                                       {"kn", 1e3},
                                                       {"millinewton", 1e-3},
                                                       {"pound_force", 4.4482216152605},
                                                       {"lbf", 4.4482216152605},
                                                       {"kilogram_force", 9.80665},
                                                       {"kg_force", 9.80665},
                                                       {"ounce_force", 0.27801385095378},
                                                       {"dyne", 1e-5}};
  static const std::map<std::string, double> kTime = {{"second", 1.0},       {"sec", 1.0}, {"s", 1.0},
                                                      {"millisecond", 1e-3}, {"ms", 1e-3}, {"minute", 60.0},
                                                      {"hour", 3600.0}};
  std::istringstream in(WithoutBom(text));
  std::string line, section;
  std::map<std::string, std::pair<double, int>> units;  // LENGTH/FORCE/TIME: scale, line
  std::vector<std::pair<double, double>> raw;
  std::vector<int> raw_line;
  bool in_table = false;
  ExchangeCurve c;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    const std::string where = path + ":" + std::to_string(n);
    std::string t = Trim(line);
    if (t.empty() || t[0] == '$' || t[0] == '!') continue;
    if (t[0] == '[') {
      const auto close = t.find(']');
      if (close == std::string::npos) Fail(where, "malformed block header " + QuoteCell(t));
      section = Cased(Trim(t.substr(1, close - 1)), true);
      in_table = false;
      continue;
    }
    if (t[0] == '(' || t[0] == '{') {  // "(COMMENTS)", "{ vel force }": a sub-block or the table's header
      in_table = section == "CURVE" && t[0] == '{';
      continue;
    }
    if (section == "UNITS") {
      const auto eq = t.find('=');
      if (eq == std::string::npos) Fail(where, "expected KEY = 'unit' in [UNITS]");
      const std::string key = Cased(Trim(t.substr(0, eq)), true);
      std::string value = Trim(t.substr(eq + 1));
      value.erase(std::remove(value.begin(), value.end(), '\''), value.end());
      const std::string unit = Cased(Trim(value.substr(0, value.find_first_of(" \t$"))), false);
      const std::map<std::string, double>* table = key == "LENGTH"  ? &kLength
                                                   : key == "FORCE" ? &kForce
                                                   : key == "TIME"  ? &kTime
                                                                    : nullptr;
      if (table == nullptr) continue;  // ANGLE, MASS: not needed for a damper curve
      const auto it = table->find(unit);
      if (it == table->end()) {
        std::string list;
        for (const auto& [u, s] : *table) list += (list.empty() ? "" : ", ") + u;
        Fail(where, "[UNITS] " + key + " = '" + unit + "' is not a unit dampsel knows (" + list + ")");
      }
      units[key] = {it->second, n};
      continue;
    }
    if (section == "CURVE" && in_table) {
      std::istringstream row(t);
      std::string a, b, extra;
      row >> a >> b;
      const auto v = ParseDouble(a), f = ParseDouble(b);
      if (!v || !f || (row >> extra && extra[0] != '$'))
        Fail(where, "expected 'velocity force' in [CURVE], got " + QuoteCell(t));
      raw.push_back({*v, *f});
      raw_line.push_back(n);
      continue;
    }
    if (section == "MDI_HEADER" || section.empty()) {
      const auto eq = t.find('=');
      if (eq != std::string::npos && Trim(t.substr(0, eq)) == "FILE_TYPE") {
        std::string type = Trim(t.substr(eq + 1));
        type.erase(std::remove(type.begin(), type.end(), '\''), type.end());
        if (type != "dpr") Fail(where, "FILE_TYPE is '" + type + "', not 'dpr' (a damper property file)");
      }
    }
  }
  for (const char* key : {"LENGTH", "FORCE", "TIME"})
    if (!units.count(key))
      Fail(path, std::string("[UNITS] gives no ") + key +
                     ": the curve's units are unknown (a .dpr states them; dampsel does not assume Adams' defaults)");
  if (raw.empty()) Fail(path, "no [CURVE] table of velocity and force");
  const double kv = units["LENGTH"].first / units["TIME"].first, kf = units["FORCE"].first;
  for (auto& [v, f] : raw) v *= kv, f *= kf;
  if (kv != 1.0 || kf != 1.0)
    c.notes.push_back("converted from [UNITS] to m/s and N (velocity ×" + ToText(kv) + ", force ×" + ToText(kf) + ")");
  return Finish(path, std::move(raw), std::move(c));
}

ExchangeCurve FromCurve(const damper::Curve& curve, std::string name) {
  ExchangeCurve c;
  c.name = std::move(name);
  const auto& cs = curve.compression.speed_mps();
  const auto& cf = curve.compression.force_N();
  for (std::size_t i = cs.size(); i-- > 0;) c.velocity_mps.push_back(-cs[i]), c.force_N.push_back(-cf[i]);
  for (std::size_t i = 0; i < curve.rebound.speed_mps().size(); ++i)
    c.velocity_mps.push_back(curve.rebound.speed_mps()[i]), c.force_N.push_back(curve.rebound.force_N()[i]);
  return c;
}

std::string WriteChronoJson(const ExchangeCurve& c, const std::string& comment) {
  // One [v, F] pair per line, as Chrono's own files are laid out.
  std::string s = "{\n  \"Name\": " + json(c.name).dump() + ",\n  \"Comment\": " +
                  json(comment + "; velocity m/s (> 0 extension), force N (> 0 resisting extension)").dump() +
                  ",\n  \"Damping Curve Data\": [\n";
  for (std::size_t i = 0; i < c.velocity_mps.size(); ++i) {
    if (i > 0 && c.velocity_mps[i - 1] < 0.0 && c.velocity_mps[i] > 0.0) s += "    [0, 0],\n";  // Chrono's origin
    s += "    [" + json(c.velocity_mps[i]).dump() + ", " + json(c.force_N[i]).dump() + "]";
    s += i + 1 < c.velocity_mps.size() ? ",\n" : "\n";
  }
  return s + "  ]\n}\n";
}

std::string WriteAdamsDpr(const ExchangeCurve& c, const std::string& comment) {
  std::ostringstream s;
  s.precision(12);
  s << "$---------------------------------------------------------------------MDI_HEADER\n"
    << "[MDI_HEADER]\n FILE_TYPE     =  'dpr'\n FILE_VERSION  =  4.0\n FILE_FORMAT   =  'ASCII'\n(COMMENTS)\n"
    << "{comment_string}\n'" << c.name << "'\n'" << comment << "'\n"
    << "$--------------------------------------------------------------------------UNITS\n"
    << "[UNITS]\n LENGTH  =  'mm'\n FORCE   =  'newton'\n ANGLE   =  'degrees'\n MASS    =  'kg'\n"
    << " TIME    =  'second'\n"
    << "$--------------------------------------------------------------------------CURVE\n"
    << "[CURVE]\n{ vel  force }\n";
  for (std::size_t i = 0; i < c.velocity_mps.size(); ++i)
    s << ' ' << c.velocity_mps[i] * 1e3 << "  " << c.force_N[i] << '\n';
  return s.str();
}

std::string WriteSignedCsv(const ExchangeCurve& c, const std::string& comment) {
  std::ostringstream s;
  s.precision(17);
  s << "# " << c.name << "\n# " << comment
    << "\n# velocity > 0 is extension (rebound); the force has the sign of the velocity\nvelocity_mps,force_N\n";
  for (std::size_t i = 0; i < c.velocity_mps.size(); ++i) s << c.velocity_mps[i] << ',' << c.force_N[i] << '\n';
  return s.str();
}

std::string WriteCurvesJson(const DamperInfo& d, const std::vector<SettingRow>& settings, const std::string& comment) {
  // In the order schemas/curve-files.md gives them.
  nlohmann::ordered_json damper = {{"make", d.make}, {"model", d.model}};
  if (!d.valving.empty()) damper["valving"] = d.valving;
  damper["adjustable"] = d.adjustable;
  if (d.stroke_m) damper["stroke_m"] = *d.stroke_m;
  damper["kind"] = d.kind;
  damper["licence"] = d.licence;
  if (!d.notes.empty()) damper["notes"] = d.notes;
  if (!d.adjusters.empty()) {
    nlohmann::ordered_json adjusters = nlohmann::ordered_json::array();
    for (const AdjusterInfo& a : d.adjusters) {
      nlohmann::ordered_json x = {{"name", a.name}, {"unit", a.unit}, {"meaning", a.meaning}};
      if (a.step) x["step"] = *a.step;
      if (a.softer) x["softer"] = damper::ToString(*a.softer);
      adjusters.push_back(std::move(x));
    }
    damper["adjusters"] = std::move(adjusters);
  }
  // The record indented, the points one pair per line.
  std::string record = damper.dump(2);
  for (std::size_t at = record.find('\n'); at != std::string::npos; at = record.find('\n', at + 1))
    record.insert(at + 1, "  ");
  std::string s = "{\n  \"format\": \"dampsel-curves/1\",\n  \"comment\": " + json(comment).dump() +
                  ",\n  \"damper\": " + record + ",\n  \"settings\": [";
  for (std::size_t i = 0; i < settings.size(); ++i) {
    const SettingRow& row = settings[i];
    s += std::string(i == 0 ? "" : ",") + "\n    {\"label\": " + json(row.label).dump() +
         ", \"adjusters\": " + json(row.adjusters).dump();
    for (const auto& [name, branch, sign] :
         {std::tuple{"compression", &row.compression, -1.0}, std::tuple{"rebound", &row.rebound, 1.0}}) {
      if (branch->empty()) continue;
      s += std::string(",\n     \"") + name + "\": [";
      // Points in order of signed velocity: compression from its fastest.
      const std::size_t n = branch->speed_mps.size();
      for (std::size_t k = 0; k < n; ++k) {
        const std::size_t j = sign < 0 ? n - 1 - k : k;
        s += std::string(k == 0 ? "\n       " : ",\n       ") + "[" + json(sign * branch->speed_mps[j]).dump() + ", " +
             json(sign * branch->force_N[j]).dump() + "]";
      }
      s += "\n     ]";
    }
    s += "}";
  }
  return s + "\n  ]\n}\n";
}

}  // namespace dampsel::catalogue
