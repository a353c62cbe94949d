#include "report/show_output.h"

#include <algorithm>
#include <cmath>

#include "common/text.h"
#include "damper/curve.h"
#include "report/table.h"

namespace dampsel::report {
namespace {

// [[v, F], ...] signed (compression negative).
Json JsonBranch(const catalogue::ParsedBranch& b, double sign) {
  Json a = Json::array();
  for (std::size_t i = 0; i < b.speed_mps.size(); ++i) a.push_back({sign * b.speed_mps[i], sign * b.force_N[i]});
  return a;
}

catalogue::ParsedBranch BranchFrom(const Json& j, double sign) {
  catalogue::ParsedBranch b;
  for (const Json& p : j) {
    b.speed_mps.push_back(sign * p.at(0).get<double>());
    b.force_N.push_back(sign * p.at(1).get<double>());
  }
  return b;
}

Json JsonFigures(const damper::BranchFigures& f) {
  return {{"low_speed_damping_Nspm", f.low_speed_damping_Nspm},
          {"high_speed_damping_Nspm", f.high_speed_damping_Nspm},
          {"knee_speed_mps", f.knee_speed_mps},
          {"knee_force_N", f.knee_force_N}};
}

// A JSON document stored as text (fit parameters, dyno metadata), embedded as
// JSON; text that is not JSON stays a string.
Json Embedded(const std::string& text) {
  Json j = Json::parse(text, nullptr, false);
  return j.is_discarded() ? Json(text) : j;
}
std::string Unembedded(const Json& j) { return j.is_string() ? j.get<std::string>() : j.dump(); }

Json Optional(const std::optional<double>& x) { return x ? Json(*x) : Json(nullptr); }
std::optional<double> OptionalFrom(const Json& j, const char* key) {
  const double x = Num(j, key);
  return std::isnan(x) ? std::nullopt : std::optional<double>(x);
}

// Stored fit parameters {"c_low_Nspm": 4006.563…, …} as "c_low_Nspm=4007 …"
// (4 significant figures; --json keeps them whole).
std::string ParameterText(const std::string& text) {
  const Json j = Embedded(text);
  if (!j.is_object()) return text;
  std::string out;
  for (const auto& [k, v] : j.items())
    out += (out.empty() ? "" : " ") + k + "=" + (v.is_number() ? ToText(v.get<double>(), 4) : v.dump());
  return out;
}

std::string Adjusters(const catalogue::SettingRow& s) {
  std::string a;
  for (const auto& [k, v] : s.adjusters) a += (a.empty() ? "" : " ") + k + "=" + ToText(v);
  return a;
}

// The settings table's adjuster column: "adjusters" over "HS=4.3 LS=10", or,
// when every setting has the same adjusters, their names in the
// manufacturer's order over the values ("LS/HS" over "10/4.3").
struct AdjusterColumn {
  std::string header = "adjusters";
  std::vector<std::string> cells;
};
AdjusterColumn AdjusterCells(const catalogue::DamperInfo& info, const std::vector<catalogue::SettingRow>& settings) {
  AdjusterColumn col;
  std::vector<std::string> names;
  for (const auto& a : info.adjusters) names.push_back(a.name);
  auto has_names = [&](const catalogue::SettingRow& s) {
    return s.adjusters.size() == names.size() &&
           std::all_of(names.begin(), names.end(), [&](const std::string& n) { return s.adjusters.count(n) > 0; });
  };
  const bool same = !names.empty() && std::all_of(settings.begin(), settings.end(), has_names);
  if (same) {
    col.header.clear();
    for (const std::string& n : names) {
      if (!col.header.empty()) col.header += '/';
      col.header += n;
    }
  }
  for (const auto& s : settings) {
    if (!same) {
      col.cells.push_back(Adjusters(s));
      continue;
    }
    std::string a;
    for (const std::string& n : names) {
      if (!a.empty()) a += '/';
      a += ToText(s.adjusters.at(n));
    }
    col.cells.push_back(a);
  }
  return col;
}

// ζ at the wheel of the mean equivalent damping of both branches at 0.1 m/s.
double Zeta(const damper::Curve& c, const CornerForZeta& corner) {
  const double rate = 0.5 * (damper::EquivalentDamping(c, -0.1) + damper::EquivalentDamping(c, 0.1));
  return damper::CriticalDampingRatio(rate, corner.motion_ratio, corner.wheel_rate_Npm, corner.sprung_mass_kg);
}

const damper::AdjusterRange* RangeOf(const ShowOutput& s, const std::string& name) {
  for (const auto& r : s.ranges)
    if (r.name == name) return &r;
  return nullptr;
}

Json JsonAdjusters(const ShowOutput& s) {
  Json list = Json::array();
  for (const auto& a : s.info.adjusters) {
    Json j = {{"name", a.name}, {"unit", a.unit}, {"meaning", a.meaning}};
    if (const damper::AdjusterRange* r = RangeOf(s, a.name)) {
      j["min"] = r->min;
      j["max"] = r->max;
      j["step"] = r->step;
      j["step_from_measured"] = r->step_from_measured;
      j["softer"] = damper::ToString(r->softer);
      j["softer_from_data"] = r->softer_from_data;
      j["measured"] = r->measured;
    } else {
      // No sweep model (the settings do not form one): what the catalogue says.
      j["step"] = a.step ? *a.step : NAN;
      j["softer"] = a.softer ? damper::ToString(*a.softer) : "unknown";
    }
    list.push_back(std::move(j));
  }
  return list;
}

void AdjustersFrom(const Json& list, ShowOutput& s) {
  s.info.adjusters.clear();
  s.ranges.clear();
  for (const Json& j : list) {
    catalogue::AdjusterInfo a;
    a.name = j.at("name").get<std::string>();
    a.unit = j.at("unit").get<std::string>();
    a.meaning = j.at("meaning").get<std::string>();
    const std::string softer = j.at("softer").get<std::string>();
    if (j.contains("min")) {
      damper::AdjusterRange r;
      r.name = a.name;
      r.unit = a.unit;
      r.min = Num(j, "min");
      r.max = Num(j, "max");
      r.step = Num(j, "step");
      r.step_from_measured = j.at("step_from_measured").get<bool>();
      r.softer = damper::SofterFromString(softer);
      r.softer_from_data = j.at("softer_from_data").get<bool>();
      r.measured = j.at("measured").get<std::vector<double>>();
      s.ranges.push_back(std::move(r));
    } else {
      a.step = OptionalFrom(j, "step");
      if (softer != "unknown") a.softer = damper::SofterFromString(softer);
    }
    s.info.adjusters.push_back(std::move(a));
  }
}

}  // namespace

void to_json(Json& j, const ShowOutput& s) {
  const catalogue::DamperInfo& info = s.info;
  j = {{"id", s.id},
       {"make", info.make},
       {"model", info.model},
       {"valving", info.valving},
       {"adjustable", info.adjustable},
       {"kind", info.kind},
       {"source_repository", info.source_repository},
       {"source_commit", info.source_commit},
       {"licence", info.licence},
       {"notes", info.notes},
       {"adjusters", JsonAdjusters(s)}};
  if (!s.setting_filter.empty()) j["setting_filter"] = s.setting_filter;
  j["speeds_mps"] = s.speeds_mps;
  j["zeta_corner"] = {{"motion_ratio", s.corner.motion_ratio},
                      {"wheel_rate_Npm", s.corner.wheel_rate_Npm},
                      {"sprung_mass_kg", s.corner.sprung_mass_kg}};
  Json& list = j["settings"] = Json::array();
  for (const auto& x : s.settings) {
    Json e = {{"label", x.label},
              {"source_file", x.source_file},
              {"adjusters", x.adjusters},
              {"compression", JsonBranch(x.compression, -1.0)},
              {"rebound", JsonBranch(x.rebound, 1.0)}};
    if (x.complete()) {
      const damper::Curve curve = x.ToCurve();
      const damper::CurveFigures f = damper::ComputeFigures(curve);
      Json& fig = e["figures"] = {{"compression", JsonFigures(f.compression)},
                                  {"rebound", JsonFigures(f.rebound)},
                                  {"critical_damping_ratio_at_0.1mps", Zeta(curve, s.corner)}};
      Json& at = fig["at_speeds"] = Json::array();
      for (double v : s.speeds_mps) {
        const auto fc = curve.At(-v), fr = curve.At(v);
        at.push_back({{"speed_mps", v},
                      {"compression_force_N", fc.force_N},
                      {"rebound_force_N", fr.force_N},
                      {"compression_damping_Nspm", fc.force_N / -v},
                      {"rebound_damping_Nspm", fr.force_N / v},
                      {"extrapolated", fc.extrapolated || fr.extrapolated}});
      }
      Json& ratio = fig["rebound_to_compression"] = Json::array();
      for (std::size_t i = 0; i < f.speeds_mps.size(); ++i)
        ratio.push_back({f.speeds_mps[i], f.rebound_to_compression[i]});
    }
    list.push_back(std::move(e));
  }
  Json& cross = j["cross_checks"] = Json::array();
  for (const auto& c : s.cross_checks) {
    cross.push_back({{"setting", c.setting},
                     {"source", c.source},
                     {"branch", c.branch},
                     {"points", c.points},
                     {"max_diff_N", c.max_diff_N},
                     {"max_diff_pct", c.max_diff_pct},
                     {"rms_diff_N", c.rms_diff_N}});
  }
  Json& dyno = j["dyno_runs"] = Json::array();
  for (const auto& r : s.dyno_runs) {
    dyno.push_back({{"setting", r.setting},
                    {"sample_rate_hz", r.sample_rate_hz},
                    {"duration_s", r.duration_s},
                    {"cycles", r.cycles},
                    {"peak_speed_mps", r.peak_speed_mps},
                    {"gas_pressure_psi", Optional(r.gas_pressure_psi)},
                    {"temperature_min_C", Optional(r.temperature_min_C)},
                    {"temperature_max_C", Optional(r.temperature_max_C)},
                    {"metadata", Embedded(r.metadata)}});
  }
  Json& fit_list = j["fits"] = Json::array();
  for (const auto& f : s.fits) {
    fit_list.push_back({{"setting", f.setting},
                        {"branch", f.branch},
                        {"model", f.model},
                        {"parameters", Embedded(f.parameters)},
                        {"rms_residual_N", f.rms_residual_N},
                        {"termination", f.termination}});
  }
  Json& rep = j["repairs"] = Json::array();
  for (const auto& r : s.repairs) rep.push_back({{"file", r.file_name}, {"rule", r.rule}, {"detail", r.detail}});
  j["validate"] = s.validate;
  if (!s.no_adjuster_model.empty()) j["no_adjuster_model"] = s.no_adjuster_model;
  if (s.validate) {
    Json& loo = j["leave_one_out"] = Json::array();
    for (const auto& r : s.leave_one_out) {
      loo.push_back({{"setting", r.label},
                     {"adjuster", r.adjuster},
                     {"value", r.value},
                     {"max_error_N", r.max_error_N},
                     {"rms_error_N", r.rms_error_N},
                     {"max_error_pct", r.max_error_pct}});
    }
    Json& rep_err = j["representation"] = Json::array();
    for (const auto& r : s.representation) {
      rep_err.push_back({{"setting", r.label},
                         {"branch", damper::ToString(r.branch)},
                         {"max_error_pct", r.max_error_pct},
                         {"max_error_N", r.max_error_N},
                         {"at_speed_mps", r.at_speed_mps},
                         {"points", r.points},
                         {"beyond_model_range", r.beyond_model_range}});
    }
  }
}

void from_json(const Json& j, ShowOutput& s) {
  s = ShowOutput{};
  s.id = j.at("id").get<int64_t>();
  catalogue::DamperInfo& info = s.info;
  info.make = j.at("make").get<std::string>();
  info.model = j.at("model").get<std::string>();
  info.valving = j.at("valving").get<std::string>();
  info.adjustable = j.at("adjustable").get<bool>();
  info.kind = j.at("kind").get<std::string>();
  info.source_repository = j.at("source_repository").get<std::string>();
  info.source_commit = j.at("source_commit").get<std::string>();
  info.licence = j.at("licence").get<std::string>();
  info.notes = j.at("notes").get<std::string>();
  AdjustersFrom(j.at("adjusters"), s);
  s.setting_filter = Get(j, "setting_filter", std::string());
  s.speeds_mps = j.at("speeds_mps").get<std::vector<double>>();
  const Json& corner = j.at("zeta_corner");
  s.corner = {Num(corner, "motion_ratio"), Num(corner, "wheel_rate_Npm"), Num(corner, "sprung_mass_kg")};
  for (const Json& e : j.at("settings")) {
    catalogue::SettingRow x;
    x.label = e.at("label").get<std::string>();
    x.source_file = e.at("source_file").get<std::string>();
    x.adjusters = e.at("adjusters").get<std::map<std::string, double>>();
    x.compression = BranchFrom(e.at("compression"), -1.0);
    x.rebound = BranchFrom(e.at("rebound"), 1.0);
    s.settings.push_back(std::move(x));
  }
  for (const Json& c : j.at("cross_checks")) {
    s.cross_checks.push_back({c.at("setting").get<std::string>(), c.at("source").get<std::string>(),
                              c.at("branch").get<std::string>(), c.at("points").get<int>(), Num(c, "max_diff_N"),
                              Num(c, "max_diff_pct"), Num(c, "rms_diff_N")});
  }
  for (const Json& r : j.at("dyno_runs")) {
    catalogue::StoredDynoRun d;
    d.setting = r.at("setting").get<std::string>();
    d.sample_rate_hz = Num(r, "sample_rate_hz");
    d.duration_s = Num(r, "duration_s");
    d.cycles = r.at("cycles").get<int>();
    d.peak_speed_mps = Num(r, "peak_speed_mps");
    d.gas_pressure_psi = OptionalFrom(r, "gas_pressure_psi");
    d.temperature_min_C = OptionalFrom(r, "temperature_min_C");
    d.temperature_max_C = OptionalFrom(r, "temperature_max_C");
    d.metadata = Unembedded(r.at("metadata"));
    s.dyno_runs.push_back(std::move(d));
  }
  for (const Json& f : j.at("fits")) {
    s.fits.push_back({f.at("setting").get<std::string>(), f.at("branch").get<std::string>(),
                      f.at("model").get<std::string>(), Unembedded(f.at("parameters")), Num(f, "rms_residual_N"),
                      f.at("termination").get<std::string>()});
  }
  for (const Json& r : j.at("repairs"))
    s.repairs.push_back(
        {r.at("file").get<std::string>(), r.at("rule").get<std::string>(), r.at("detail").get<std::string>()});
  s.validate = j.at("validate").get<bool>();
  s.no_adjuster_model = Get(j, "no_adjuster_model", std::string());
  if (j.contains("representation")) {
    for (const Json& r : j.at("representation")) {
      s.representation.push_back({r.at("setting").get<std::string>(),
                                  damper::BranchKindFromString(r.at("branch").get<std::string>()),
                                  Num(r, "max_error_pct"), Num(r, "max_error_N"), Num(r, "at_speed_mps"),
                                  Get(r, "points", 0), Get(r, "beyond_model_range", 0)});
    }
  }
  if (j.contains("leave_one_out")) {
    for (const Json& r : j.at("leave_one_out")) {
      s.leave_one_out.push_back({r.at("setting").get<std::string>(), r.at("adjuster").get<std::string>(),
                                 Num(r, "value"), Num(r, "max_error_N"), Num(r, "rms_error_N"),
                                 Num(r, "max_error_pct")});
    }
  }
}

void WriteCsv(const ShowOutput& s, std::ostream& out) {
  out << "setting,branch,velocity_mps,force_N\n";
  for (const auto& x : s.settings) {
    for (std::size_t i = 0; i < x.compression.speed_mps.size(); ++i)
      out << CsvField(x.label) << ",compression," << FormatNumber(-x.compression.speed_mps[i]) << ','
          << FormatNumber(-x.compression.force_N[i]) << '\n';
    for (std::size_t i = 0; i < x.rebound.speed_mps.size(); ++i)
      out << CsvField(x.label) << ",rebound," << FormatNumber(x.rebound.speed_mps[i]) << ','
          << FormatNumber(x.rebound.force_N[i]) << '\n';
  }
}

std::string SourceOf(const catalogue::DamperInfo& info, const std::vector<catalogue::SettingRow>& settings) {
  if (!info.source_repository.empty()) {
    return info.source_repository + (info.source_commit.empty() ? "" : " @ " + info.source_commit);
  }
  std::vector<std::string> files;
  for (const catalogue::SettingRow& x : settings) {
    if (!x.source_file.empty() && std::find(files.begin(), files.end(), x.source_file) == files.end())
      files.push_back(x.source_file);
  }
  if (files.empty()) return "not recorded";
  std::string text = "imported from " + files.front();
  for (std::size_t i = 1; i < files.size(); ++i) text += ", " + files[i];
  return text;
}

void WriteText(const ShowOutput& s, const TextOptions& text, std::ostream& out) {
  const catalogue::DamperInfo& info = s.info;
  // Prose lines wrap at 120 columns and long table cells are shortened,
  // unless --wide; --json and --csv always carry everything.
  auto line = [&](const std::string& t) { out << "  " << (text.wide ? t + "\n" : Wrap(t, 118, "    ")); };
  auto table = [&](const std::vector<std::string>& header, std::vector<std::vector<std::string>> rows,
                   std::size_t shrink) {
    if (!text.wide) FitColumn(header, &rows, shrink);
    PrintTable(out, header, rows);
  };
  out << "Damper " << s.id << ": " << info.DisplayName() << (info.adjustable ? " (adjustable)" : "") << '\n';
  line("kind: " + info.kind);
  line("source: " + SourceOf(info, s.settings));
  line("licence: " + info.licence);
  line("notes: " + info.notes);
  for (const auto& a : info.adjusters) {
    std::string t = "adjuster " + WithUnit(a.name, a.unit) + ": " + a.meaning;
    if (const damper::AdjusterRange* r = RangeOf(s, a.name)) {
      t += "; " + ToText(r->min) + " to " + ToText(r->max) + " in steps of " + ToText(r->step) +
           (r->step_from_measured
                ? " (the manufacturer's step is not known: the coarsest step that holds every measured value)"
                : "") +
           ", softer " + (r->softer == damper::Softer::kIncreasing ? "upwards" : "downwards") +
           (r->softer_from_data ? " (from the data)" : "");
    }
    line(t);
  }
  out << "\nSettings (force carries the sign of the velocity; figures from the measured points; R/C and ζ at "
         "0.1 m/s):\n";
  const AdjusterColumn adjusters = text.wide ? AdjusterColumn{"adjusters", {}} : AdjusterCells(info, s.settings);
  std::vector<std::vector<std::string>> rows;
  for (std::size_t i = 0; i < s.settings.size(); ++i) {
    const catalogue::SettingRow& x = s.settings[i];
    std::vector<std::string> row{
        x.label, text.wide ? Adjusters(x) : adjusters.cells[i],
        std::to_string(x.compression.speed_mps.size()) + "/" + std::to_string(x.rebound.speed_mps.size())};
    if (x.complete()) {
      const damper::Curve curve = x.ToCurve();
      const damper::CurveFigures f = damper::ComputeFigures(curve);
      row.insert(row.end(),
                 {ToText(f.compression.low_speed_damping_Nspm, 5), ToText(f.compression.high_speed_damping_Nspm, 4),
                  ToText(f.compression.knee_speed_mps, 3), ToText(f.rebound.low_speed_damping_Nspm, 5),
                  ToText(f.rebound.high_speed_damping_Nspm, 4), ToText(f.rebound.knee_speed_mps, 3),
                  ToText(f.rebound_to_compression[1], 3), ToText(Zeta(curve, s.corner), 3)});
    } else {
      row.insert(row.end(), {"incomplete", "", "", "", "", "", "", ""});
    }
    rows.push_back(row);
  }
  // Each setting label stays whole: it is what --setting takes.
  table({"setting", adjusters.header, "points\nC/R", "C low\n[N·s/m]", "C high\n[N·s/m]", "C knee\n[m/s]",
         "R low\n[N·s/m]", "R high\n[N·s/m]", "R knee\n[m/s]", "R/C", "ζ"},
        rows, 1);
  if (!s.speeds_mps.empty()) {
    out << "\nAt given speeds (* = extrapolated past the measured range):\n";
    std::vector<std::vector<std::string>> t;
    for (const auto& x : s.settings) {
      if (!x.complete()) continue;
      const damper::Curve c = x.ToCurve();
      for (double v : s.speeds_mps) {
        const auto fc = c.At(-v), fr = c.At(v);
        t.push_back({x.label, ToText(v), ToText(fc.force_N, 5) + (fc.extrapolated ? "*" : ""),
                     ToText(fc.force_N / -v, 5), ToText(fr.force_N, 5) + (fr.extrapolated ? "*" : ""),
                     ToText(fr.force_N / v, 5)});
      }
    }
    PrintTable(out, {"setting", "speed [m/s]", "compression F [N]", "c_eq [N·s/m]", "rebound F [N]", "c_eq [N·s/m]"},
               t);
  }
  if (!s.setting_filter.empty() && !s.settings.empty()) {
    const auto& x = s.settings.front();
    out << "\nPoints of setting " << x.label << " (velocity_mps, force_N):\n";
    for (std::size_t i = x.compression.speed_mps.size(); i-- > 0;)
      out << "  " << ToText(-x.compression.speed_mps[i]) << "  " << ToText(-x.compression.force_N[i]) << '\n';
    for (std::size_t i = 0; i < x.rebound.speed_mps.size(); ++i)
      out << "  " << ToText(x.rebound.speed_mps[i]) << "  " << ToText(x.rebound.force_N[i]) << '\n';
  }
  if (!s.cross_checks.empty()) {
    out << "\nCross-checks against independent digitizations:\n";
    std::vector<std::vector<std::string>> c;
    c.reserve(s.cross_checks.size());
    for (const auto& x : s.cross_checks) {
      c.push_back({x.setting, x.branch, x.source, std::to_string(x.points), ToText(x.max_diff_N, 4),
                   ToText(x.max_diff_pct, 3), ToText(x.rms_diff_N, 4)});
    }
    table({"setting", "branch", "other source", "points", "max diff [N]", "at [%]", "rms [N]"}, c, 2);
  }
  if (!s.dyno_runs.empty()) {
    out << "\nDyno runs (binned median curves; peak-velocity points in --json):\n";
    std::vector<std::vector<std::string>> t;
    for (const auto& r : s.dyno_runs) {
      auto opt = [](const std::optional<double>& x) { return x ? ToText(*x, 4) : std::string("-"); };
      t.push_back({r.setting, ToText(r.sample_rate_hz, 4), ToText(r.duration_s, 4), std::to_string(r.cycles),
                   ToText(r.peak_speed_mps, 3), opt(r.gas_pressure_psi),
                   r.temperature_min_C ? opt(r.temperature_min_C) + "–" + opt(r.temperature_max_C) : "-"});
    }
    PrintTable(out,
               {"setting", "rate [Hz]", "duration [s]", "cycles", "peak speed [m/s]", "gas [psi]", "temperature [°C]"},
               t);
  }
  if (!s.fits.empty()) {
    // Narrow, a termination column that only says CONVERGENCE goes into the title.
    const bool all_converged = std::all_of(s.fits.begin(), s.fits.end(), [](const auto& f) {
      return f.termination == damper::ToString(damper::CeresTermination::kConvergence);
    });
    const bool terminations = text.wide || !all_converged;
    out << "\nParametric fits (Ceres; SI units in the names; rms residual in N; --json has every digit"
        << (terminations ? "" : "; every fit converged") << "):\n";
    std::vector<std::vector<std::string>> t;
    t.reserve(s.fits.size());
    for (const auto& f : s.fits) {
      t.push_back({f.setting, f.branch, f.model, text.wide ? f.parameters : ParameterText(f.parameters),
                   ToText(f.rms_residual_N, 4)});
      if (terminations) t.back().push_back(f.termination);
    }
    std::vector<std::string> header{"setting", "branch", "model", "parameters", "rms [N]"};
    if (terminations) header.emplace_back("termination");
    table(header, t, 3);
  }
  if (s.validate && !info.adjustable) {
    out << '\n'
        << Wrap(
               "No leave-one-out check: the damper is not adjustable, so its settings are used one by one and none "
               "is interpolated.");
  } else if (s.validate && s.ranges.empty()) {
    out << '\n'
        << Wrap("No leave-one-out check: the settings form no model of the adjusters (" +
                (s.no_adjuster_model.empty() ? std::string("they do not form one sweep per adjuster")
                                             : s.no_adjuster_model) +
                "), so each is used on its own and none is interpolated.");
  } else if (s.validate && !s.ranges.empty()) {
    out << "\nAdjuster interpolation, leave-one-out (each inner sweep setting predicted from the others):\n";
    std::vector<std::vector<std::string>> t;
    for (const auto& r : s.leave_one_out) {
      t.push_back(
          {r.label, r.adjuster, ToText(r.max_error_N, 4), ToText(r.rms_error_N, 4), ToText(r.max_error_pct, 3)});
    }
    PrintTable(out, {"setting", "sweep", "max error [N]", "rms [N]", "max [%]"}, t);
    out << '\n'
        << Wrap("The model at each measured setting against its own points (at or above " +
                ToText(100.0 * damper::RepresentationRow::kSignificantShare) +
                " % of the branch's largest force; points faster than the speed every setting reaches are past "
                "the model's range and counted):");
    t.clear();
    for (const auto& r : s.representation) {
      t.push_back({r.label, damper::ToString(r.branch), ToText(r.max_error_pct, 3), ToText(r.max_error_N, 4),
                   ToText(r.at_speed_mps, 3), std::to_string(r.points), std::to_string(r.beyond_model_range)});
    }
    PrintTable(out, {"setting", "branch", "max [%]", "max [N]", "at [m/s]", "points", "past range"}, t);
  }
  if (!s.repairs.empty()) out << "\n" << s.repairs.size() << " repair-rule applications logged (--json lists them)\n";
}

std::vector<CurvePointsOutput::Point> PointsAt(const damper::Curve& curve, const std::vector<double>& speeds_mps) {
  std::vector<CurvePointsOutput::Point> points;
  points.reserve(speeds_mps.size());
  for (double v : speeds_mps) {
    const auto fc = curve.At(-v), fr = curve.At(v);
    points.push_back({v, -fc.force_N, fr.force_N, fc.extrapolated, fr.extrapolated});
  }
  return points;
}

void to_json(Json& j, const CurvePointsOutput& c) {
  j = {{"id", c.id}, {"damper", c.damper}};
  if (!c.setting.empty()) j["setting"] = c.setting;
  j["position"] = c.position;
  if (c.setting.empty()) j["position_text"] = c.position_text;
  j["adjuster_extrapolation"] = c.adjuster_extrapolation;
  if (c.setting.empty()) j["envelope_excursion"] = c.envelope_excursion;
  Json& a = j["points"] = Json::array();
  for (const auto& p : c.points) {
    a.push_back({{"speed_mps", p.speed_mps},
                 {"compression_N", p.compression_N},
                 {"rebound_N", p.rebound_N},
                 {"extrapolated", p.compression_extrapolated || p.rebound_extrapolated},
                 {"compression_extrapolated", p.compression_extrapolated},
                 {"rebound_extrapolated", p.rebound_extrapolated}});
  }
}

void from_json(const Json& j, CurvePointsOutput& c) {
  c.id = j.at("id").get<int64_t>();
  c.damper = j.at("damper").get<std::string>();
  c.setting = Get(j, "setting", std::string());
  c.position = j.at("position").get<std::map<std::string, double>>();
  c.position_text = Get(j, "position_text", std::string());
  c.adjuster_extrapolation = j.at("adjuster_extrapolation").get<bool>();
  c.envelope_excursion = Get(j, "envelope_excursion", 0.0);
  c.points.clear();
  for (const Json& p : j.at("points")) {
    c.points.push_back({Num(p, "speed_mps"), Num(p, "compression_N"), Num(p, "rebound_N"),
                        p.at("compression_extrapolated").get<bool>(), p.at("rebound_extrapolated").get<bool>()});
  }
}

void WriteText(const CurvePointsOutput& c, const TextOptions&, std::ostream& out) {
  if (c.setting.empty()) {
    out << c.damper << " at " << c.position_text << " (between measured settings; * = beyond the measured speeds)\n";
  } else {
    out << c.damper << ", setting " << c.setting << " (* = beyond the measured speeds)\n";
  }
  if (c.adjuster_extrapolation) {
    out << "Adjuster extrapolation: at this position the curve leaves the envelope of the measured settings (by up to "
        << ToText(100.0 * std::expm1(c.envelope_excursion), 3) << " %); no measurement supports it.\n";
  }
  std::vector<std::vector<std::string>> t;
  for (const auto& p : c.points) {
    t.push_back({ToText(p.speed_mps), ToText(p.compression_N, 5) + (p.compression_extrapolated ? "*" : ""),
                 ToText(p.rebound_N, 5) + (p.rebound_extrapolated ? "*" : "")});
  }
  PrintTable(out, {"speed [m/s]", "compression |F| [N]", "rebound F [N]"}, t);
}

}  // namespace dampsel::report
