#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "catalogue/catalogue.h"
#include "cli/catalogue_access.h"
#include "cli/catalogue_commands.h"
#include "damper/curve.h"
#include "report/damper_report.h"
#include "report/html.h"
#include "report/json.h"

namespace dampsel::cli {
namespace {

// [[v, F], ...] signed (compression negative).
Json JsonBranch(const catalogue::ParsedBranch& b, double sign) {
  Json a = Json::array();
  for (std::size_t i = 0; i < b.speed_mps.size(); ++i) a.push_back({sign * b.speed_mps[i], sign * b.force_N[i]});
  return a;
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
double Zeta(const damper::Curve& c, const ShowOptions& o) {
  const double rate = 0.5 * (damper::EquivalentDamping(c, -0.1) + damper::EquivalentDamping(c, 0.1));
  return damper::CriticalDampingRatio(rate, o.motion_ratio, o.wheel_rate_Npm, o.sprung_mass_kg);
}

// The points at the given speeds (both forces as magnitudes), or at a
// standard set when none is given.
std::vector<double> SpeedsOrDefault(const ShowOptions& o) {
  return o.speeds_mps.empty() ? std::vector<double>{0.01, 0.025, 0.05, 0.1, 0.15, 0.2, 0.25} : o.speeds_mps;
}

// [{speed_mps, compression_N, rebound_N, extrapolated}], both forces as magnitudes.
Json JsonPoints(const damper::Curve& c, const std::vector<double>& speeds) {
  Json a = Json::array();
  for (double v : speeds) {
    const auto fc = c.At(-v), fr = c.At(v);
    a.push_back({{"speed_mps", v},
                 {"compression_N", -fc.force_N},
                 {"rebound_N", fr.force_N},
                 {"extrapolated", fc.extrapolated || fr.extrapolated}});
  }
  return a;
}

int PrintAt(catalogue::Database& db, const catalogue::DamperRow& d, const ShowOptions& o, std::ostream& out) {
  if (!d.info.adjustable) throw std::invalid_argument("--at: damper " + std::to_string(o.id) + " is not adjustable");
  const auto adj = catalogue::LoadAdjustable(d.info, catalogue::MeasuredSettings(db, d.id));
  if (!adj)
    throw std::invalid_argument("--at: the settings of damper " + std::to_string(o.id) +
                                " do not form one sweep per adjuster");
  const damper::AdjusterPosition position = ParseAssignments(o.at, "--at");
  const damper::Curve c = adj->At(position);
  const bool extrapolation = adj->IsAdjusterExtrapolation(position);
  const std::vector<double> speeds = SpeedsOrDefault(o);
  if (o.json) {
    const Json j = {{"id", o.id},
                    {"damper", d.info.DisplayName()},
                    {"position", position},
                    {"position_text", damper::FormatPosition(position, adj->ranges())},
                    {"adjuster_extrapolation", extrapolation},
                    {"envelope_excursion", adj->EnvelopeExcursion(c)},
                    {"points", JsonPoints(c, speeds)}};
    out << j.dump() << '\n';
    return kExitOk;
  }
  out << d.info.DisplayName() << " at " << damper::FormatPosition(position, adj->ranges())
      << " (between measured settings; * = beyond the measured speeds)\n";
  if (extrapolation) {
    out << "Adjuster extrapolation: at this position the curve leaves the envelope of the measured settings (by up to "
        << ToText(100.0 * std::expm1(adj->EnvelopeExcursion(c)), 3) << " %); no measurement supports it.\n";
  }
  std::vector<std::vector<std::string>> t;
  for (double v : speeds) {
    const auto fc = c.At(-v), fr = c.At(v);
    t.push_back({ToText(v), ToText(-fc.force_N, 5) + (fc.extrapolated ? "*" : ""),
                 ToText(fr.force_N, 5) + (fr.extrapolated ? "*" : "")});
  }
  PrintTable(out, {"speed [m/s]", "compression |F| [N]", "rebound F [N]"}, t);
  return kExitOk;
}

Json JsonAdjusters(const catalogue::DamperInfo& info, const std::optional<damper::AdjustableDamper>& adj) {
  Json list = Json::array();
  for (const auto& a : info.adjusters) {
    Json j = {{"name", a.name}, {"unit", a.unit}, {"meaning", a.meaning}};
    const damper::AdjusterRange* r = nullptr;
    if (adj) {
      for (const auto& x : adj->ranges())
        if (x.name == a.name) r = &x;
    }
    if (r) {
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

}  // namespace

Command SetupShow(CLI::App& parent, ShowOptions* o) {
  CLI::App* app = parent.add_subcommand("show", "Show a damper: provenance, settings, derived figures, points");
  app->add_option("id", o->id, "Damper id (see dampsel list)")->required();
  app->add_option("--db", o->db, "Catalogue (default: the shipped one)");
  app->add_option("--setting", o->setting, "Only this setting, with its points");
  Finite(app->add_option("--motion-ratio", o->motion_ratio, "Damper travel per wheel travel, for ζ"))
      ->capture_default_str();
  Finite(app->add_option("--wheel-rate-Npm", o->wheel_rate_Npm, "Wheel rate, for ζ"))->capture_default_str();
  Finite(app->add_option("--sprung-mass-kg", o->sprung_mass_kg, "Sprung (corner) mass, for ζ"))->capture_default_str();
  Finite(
      app->add_option("--speeds", o->speeds_mps, "Force and equivalent damping at these speeds [m/s], both branches"));
  app->add_flag("--validate", o->validate, "Leave-one-out check of the adjuster interpolation (adjustable dampers)");
  app->add_option("--at", o->at, "Interpolated curve at an adjuster position, e.g. LS=3,HS=4.3 (adjustable dampers)");
  auto* json = app->add_flag("--json", o->json, "JSON output (all points)");
  app->add_flag("--csv", o->csv, "CSV of the points: setting,branch,velocity_mps,force_N")->excludes(json);
  app->add_flag("--wide", o->wide, "Every column and line in full (the default fits 120 columns)");
  app->add_option("--html", o->html, "Also write the damper's report as one self-contained HTML file (plots in SVG)");
  return {app, [o](std::ostream& out) { return RunShow(*o, out); }};
}

int RunShow(const ShowOptions& o, std::ostream& out) {
  catalogue::Database db = OpenCatalogueForReading(o.db.empty() ? DefaultCatalogue() : o.db);
  const auto damper = catalogue::FindDamper(db, catalogue::DamperId{o.id});
  if (!damper) throw std::invalid_argument("show: no damper with id " + std::to_string(o.id) + " (see dampsel list)");
  std::vector<catalogue::SettingRow> settings = catalogue::LoadSettings(db, damper->id);
  if (!o.setting.empty()) {
    std::erase_if(settings, [&](const auto& s) { return s.label != o.setting; });
    if (settings.empty())
      throw std::invalid_argument("--setting: damper " + std::to_string(o.id) + " has no setting '" + o.setting + "'");
  }
  for (double v : o.speeds_mps) {
    if (!(v > 0.0)) throw std::invalid_argument("--speeds: speeds must be > 0, got " + ToText(v));
  }
  const auto& info = damper->info;
  if (!o.html.empty()) {
    report::DamperReportInputs in;
    in.name = info.DisplayName();
    in.facts = {{"id", std::to_string(o.id)},
                {"kind", info.kind},
                {"source", info.source_repository + " @ " + info.source_commit},
                {"licence", info.licence},
                {"notes", info.notes}};
    for (const auto& a : info.adjusters) in.facts.push_back({"adjuster " + a.name + " [" + a.unit + "]", a.meaning});
    in.settings = catalogue::MeasuredSettings(settings);
    const auto adj = o.setting.empty() ? catalogue::LoadAdjustable(info, in.settings) : std::nullopt;
    if (adj) in.adjustable = &*adj;
    for (auto& r : catalogue::LoadDynoRuns(db, damper->id)) {
      if (!o.setting.empty() && r.setting != o.setting) continue;
      in.dyno_runs.push_back(
          {r.setting, std::move(r.loop_displacement_m), std::move(r.loop_velocity_mps), std::move(r.loop_force_N)});
    }
    report::WriteHtmlFile(o.html, [&in](std::ostream& file) { report::WriteDamperHtml(in, file); });
  }
  if (!o.at.empty()) return PrintAt(db, *damper, o, out);
  if (o.json && !o.setting.empty() && !o.speeds_mps.empty()) {
    // One measured setting at exactly the speeds asked.
    const auto& s = settings.front();
    if (!s.complete()) throw std::invalid_argument("--speeds: setting '" + s.label + "' lacks a branch");
    const Json j = {{"id", o.id},
                    {"damper", damper->info.DisplayName()},
                    {"setting", s.label},
                    {"position", s.adjusters},
                    {"adjuster_extrapolation", false},
                    {"points", JsonPoints(s.ToCurve(), o.speeds_mps)}};
    out << j.dump() << '\n';
    return kExitOk;
  }
  if (o.csv) {
    out << "setting,branch,velocity_mps,force_N\n";
    for (const auto& s : settings) {
      for (std::size_t i = 0; i < s.compression.speed_mps.size(); ++i)
        out << s.label << ",compression," << report::FormatNumber(-s.compression.speed_mps[i]) << ','
            << report::FormatNumber(-s.compression.force_N[i]) << '\n';
      for (std::size_t i = 0; i < s.rebound.speed_mps.size(); ++i)
        out << s.label << ",rebound," << report::FormatNumber(s.rebound.speed_mps[i]) << ','
            << report::FormatNumber(s.rebound.force_N[i]) << '\n';
    }
    return kExitOk;
  }
  const auto checks = catalogue::LoadCrossChecks(db, damper->id);
  auto fits = catalogue::LoadFits(db, damper->id);
  if (!o.setting.empty()) std::erase_if(fits, [&](const auto& f) { return f.setting != o.setting; });
  const auto repairs = catalogue::LoadRepairs(db, damper->id);
  if (o.json) {
    Json j = {
        {"id", o.id},
        {"make", info.make},
        {"model", info.model},
        {"valving", info.valving},
        {"adjustable", info.adjustable},
        {"kind", info.kind},
        {"source_repository", info.source_repository},
        {"source_commit", info.source_commit},
        {"licence", info.licence},
        {"notes", info.notes},
        {"adjusters", JsonAdjusters(info, catalogue::LoadAdjustable(info, catalogue::MeasuredSettings(settings)))}};
    Json& list = j["settings"] = Json::array();
    for (const auto& s : settings) {
      Json x = {{"label", s.label},
                {"adjusters", s.adjusters},
                {"compression", JsonBranch(s.compression, -1.0)},
                {"rebound", JsonBranch(s.rebound, 1.0)}};
      if (s.complete()) {
        const damper::Curve curve = s.ToCurve();
        const damper::CurveFigures f = damper::ComputeFigures(curve);
        Json& fig = x["figures"] = {{"compression", JsonFigures(f.compression)},
                                    {"rebound", JsonFigures(f.rebound)},
                                    {"critical_damping_ratio_at_0.1mps", Zeta(curve, o)}};
        Json& at = fig["at_speeds"] = Json::array();
        for (double v : o.speeds_mps) {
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
      list.push_back(std::move(x));
    }
    Json& cross = j["cross_checks"] = Json::array();
    for (const auto& c : checks) {
      cross.push_back({{"setting", c.setting},
                       {"source", c.source},
                       {"branch", c.branch},
                       {"points", c.points},
                       {"max_diff_N", c.max_diff_N},
                       {"max_diff_pct", c.max_diff_pct},
                       {"rms_diff_N", c.rms_diff_N}});
    }
    Json& dyno = j["dyno_runs"] = Json::array();
    for (const auto& r : catalogue::LoadDynoRuns(db, damper->id)) {
      dyno.push_back({{"setting", r.setting},
                      {"sample_rate_hz", r.sample_rate_hz},
                      {"cycles", r.cycles},
                      {"peak_speed_mps", r.peak_speed_mps},
                      {"metadata", Embedded(r.metadata)}});
    }
    Json& fit_list = j["fits"] = Json::array();
    for (const auto& f : fits) {
      fit_list.push_back({{"setting", f.setting},
                          {"branch", f.branch},
                          {"model", f.model},
                          {"parameters", Embedded(f.parameters)},
                          {"rms_residual_N", f.rms_residual_N},
                          {"termination", f.termination}});
    }
    Json& rep = j["repairs"] = Json::array();
    for (const auto& r : repairs) rep.push_back({{"file", r.file_name}, {"rule", r.rule}, {"detail", r.detail}});
    out << j.dump() << '\n';
    return kExitOk;
  }
  // Prose lines wrap at 120 columns and long table cells are shortened,
  // unless --wide; --json and --csv always carry everything.
  auto line = [&](const std::string& text) { out << "  " << (o.wide ? text + "\n" : Wrap(text, 118, "    ")); };
  auto table = [&](const std::vector<std::string>& header, std::vector<std::vector<std::string>> rows,
                   std::size_t shrink) {
    if (!o.wide) FitColumn(header, &rows, shrink);
    PrintTable(out, header, rows);
  };
  out << "Damper " << o.id << ": " << info.DisplayName() << (info.adjustable ? " (adjustable)" : "") << '\n';
  line("kind: " + info.kind);
  line("source: " + info.source_repository + " @ " + info.source_commit);
  line("licence: " + info.licence);
  line("notes: " + info.notes);
  const auto adj = info.adjustable && o.setting.empty()
                       ? catalogue::LoadAdjustable(info, catalogue::MeasuredSettings(settings))
                       : std::nullopt;
  for (const auto& a : info.adjusters) {
    std::string text = "adjuster " + a.name + " [" + a.unit + "]: " + a.meaning;
    if (adj) {
      for (const auto& r : adj->ranges()) {
        if (r.name != a.name) continue;
        text += "; " + ToText(r.min) + " to " + ToText(r.max) + " in steps of " + ToText(r.step) +
                (r.step_from_measured
                     ? " (the manufacturer's step is not known: the coarsest step that holds every measured value)"
                     : "") +
                ", softer " + (r.softer == damper::Softer::kIncreasing ? "upwards" : "downwards") +
                (r.softer_from_data ? " (from the data)" : "");
      }
    }
    line(text);
  }
  out << "\nSettings (force carries the sign of the velocity; figures from the measured points; R/C and ζ at "
         "0.1 m/s):\n";
  const AdjusterColumn adjusters = o.wide ? AdjusterColumn{"adjusters", {}} : AdjusterCells(info, settings);
  std::vector<std::vector<std::string>> rows;
  for (std::size_t i = 0; i < settings.size(); ++i) {
    const catalogue::SettingRow& s = settings[i];
    std::vector<std::string> row{
        s.label, o.wide ? Adjusters(s) : adjusters.cells[i],
        std::to_string(s.compression.speed_mps.size()) + "/" + std::to_string(s.rebound.speed_mps.size())};
    if (s.complete()) {
      const damper::Curve curve = s.ToCurve();
      const damper::CurveFigures f = damper::ComputeFigures(curve);
      row.insert(row.end(),
                 {ToText(f.compression.low_speed_damping_Nspm, 5), ToText(f.compression.high_speed_damping_Nspm, 4),
                  ToText(f.compression.knee_speed_mps, 3), ToText(f.rebound.low_speed_damping_Nspm, 5),
                  ToText(f.rebound.high_speed_damping_Nspm, 4), ToText(f.rebound.knee_speed_mps, 3),
                  ToText(f.rebound_to_compression[1], 3), ToText(Zeta(curve, o), 3)});
    } else {
      row.insert(row.end(), {"incomplete", "", "", "", "", "", "", ""});
    }
    rows.push_back(row);
  }
  // Each setting label stays whole: it is what --setting takes.
  table({"setting", adjusters.header, "points\nC/R", "C low\n[N·s/m]", "C high\n[N·s/m]", "C knee\n[m/s]",
         "R low\n[N·s/m]", "R high\n[N·s/m]", "R knee\n[m/s]", "R/C", "ζ"},
        rows, 1);
  if (!o.speeds_mps.empty()) {
    out << "\nAt given speeds (* = extrapolated past the measured range):\n";
    std::vector<std::vector<std::string>> t;
    for (const auto& s : settings) {
      if (!s.complete()) continue;
      const damper::Curve c = s.ToCurve();
      for (double v : o.speeds_mps) {
        const auto fc = c.At(-v), fr = c.At(v);
        t.push_back({s.label, ToText(v), ToText(fc.force_N, 5) + (fc.extrapolated ? "*" : ""),
                     ToText(fc.force_N / -v, 5), ToText(fr.force_N, 5) + (fr.extrapolated ? "*" : ""),
                     ToText(fr.force_N / v, 5)});
      }
    }
    PrintTable(out, {"setting", "speed [m/s]", "compression F [N]", "c_eq [N·s/m]", "rebound F [N]", "c_eq [N·s/m]"},
               t);
  }
  if (!o.setting.empty()) {
    const auto& s = settings.front();
    out << "\nPoints of setting " << s.label << " (velocity_mps, force_N):\n";
    for (std::size_t i = s.compression.speed_mps.size(); i-- > 0;)
      out << "  " << ToText(-s.compression.speed_mps[i]) << "  " << ToText(-s.compression.force_N[i]) << '\n';
    for (std::size_t i = 0; i < s.rebound.speed_mps.size(); ++i)
      out << "  " << ToText(s.rebound.speed_mps[i]) << "  " << ToText(s.rebound.force_N[i]) << '\n';
  }
  if (!checks.empty()) {
    out << "\nCross-checks against independent digitizations:\n";
    std::vector<std::vector<std::string>> c;
    c.reserve(checks.size());
    for (const auto& x : checks) {
      c.push_back({x.setting, x.branch, x.source, std::to_string(x.points), ToText(x.max_diff_N, 4),
                   ToText(x.max_diff_pct, 3), ToText(x.rms_diff_N, 4)});
    }
    table({"setting", "branch", "other source", "points", "max diff [N]", "at [%]", "rms [N]"}, c, 2);
  }
  if (const auto runs = catalogue::LoadDynoRuns(db, damper->id); !runs.empty()) {
    out << "\nDyno runs (binned median curves; peak-velocity points in --json):\n";
    std::vector<std::vector<std::string>> t;
    for (const auto& r : runs) {
      auto opt = [](const std::optional<double>& x) { return x ? ToText(*x, 4) : std::string("-"); };
      t.push_back({r.setting, ToText(r.sample_rate_hz, 4), ToText(r.duration_s, 4), std::to_string(r.cycles),
                   ToText(r.peak_speed_mps, 3), opt(r.gas_pressure_psi),
                   opt(r.temperature_min_C) + "–" + opt(r.temperature_max_C)});
    }
    PrintTable(out,
               {"setting", "rate [Hz]", "duration [s]", "cycles", "peak speed [m/s]", "gas [psi]", "temperature [°C]"},
               t);
  }
  if (!fits.empty()) {
    // Narrow, a termination column that only says CONVERGENCE goes into the title.
    const bool all_converged =
        std::all_of(fits.begin(), fits.end(), [](const auto& f) { return f.termination == "CONVERGENCE"; });
    const bool terminations = o.wide || !all_converged;
    out << "\nParametric fits (Ceres; SI units in the names; rms residual in N; --json has every digit"
        << (terminations ? "" : "; every fit converged") << "):\n";
    std::vector<std::vector<std::string>> t;
    t.reserve(fits.size());
    for (const auto& f : fits) {
      t.push_back({f.setting, f.branch, f.model, o.wide ? f.parameters : ParameterText(f.parameters),
                   ToText(f.rms_residual_N, 4)});
      if (terminations) t.back().push_back(f.termination);
    }
    std::vector<std::string> header{"setting", "branch", "model", "parameters", "rms [N]"};
    if (terminations) header.emplace_back("termination");
    table(header, t, 3);
  }
  if (o.validate && info.adjustable && o.setting.empty() && !adj) {
    out << '\n'
        << Wrap(
               "No leave-one-out check: the settings do not form one sweep per adjuster (for example two runs at "
               "the same adjusters), so each is used on its own and none is interpolated.");
  } else if (o.validate && adj) {
    const auto measured = catalogue::MeasuredSettings(settings);
    out << "\nAdjuster interpolation, leave-one-out (each inner sweep setting predicted from the others):\n";
    std::vector<std::vector<std::string>> t;
    for (const auto& r : damper::LeaveOneOut(measured, info.AdjusterSpecs())) {
      t.push_back(
          {r.label, r.adjuster, ToText(r.max_error_N, 4), ToText(r.rms_error_N, 4), ToText(r.max_error_pct, 3)});
    }
    PrintTable(out, {"setting", "sweep", "max error [N]", "rms [N]", "max [%]"}, t);
  }
  if (!repairs.empty()) out << "\n" << repairs.size() << " repair-rule applications logged (--json lists them)\n";
  return kExitOk;
}

}  // namespace dampsel::cli
