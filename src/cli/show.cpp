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

void JsonBranch(report::JsonWriter& j, const catalogue::ParsedBranch& b, double sign) {
  j.BeginArray();
  for (std::size_t i = 0; i < b.speed_mps.size(); ++i) j.Pair(sign * b.speed_mps[i], sign * b.force_N[i]);
  j.EndArray();
}

void JsonFigures(report::JsonWriter& j, const damper::BranchFigures& f) {
  j.BeginObject();
  j.Key("low_speed_damping_Nspm").Value(f.low_speed_damping_Nspm);
  j.Key("high_speed_damping_Nspm").Value(f.high_speed_damping_Nspm);
  j.Key("knee_speed_mps").Value(f.knee_speed_mps);
  j.Key("knee_force_N").Value(f.knee_force_N);
  j.EndObject();
}

std::string Adjusters(const catalogue::SettingRow& s) {
  std::string a;
  for (const auto& [k, v] : s.adjusters) a += (a.empty() ? "" : " ") + k + "=" + ToText(v);
  return a;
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

// points: [{speed_mps, compression_N, rebound_N, extrapolated}], both forces as magnitudes.
void JsonPoints(report::JsonWriter& j, const damper::Curve& c, const std::vector<double>& speeds) {
  j.Key("points").BeginArray();
  for (double v : speeds) {
    const auto fc = c.At(-v), fr = c.At(v);
    j.BeginObject()
        .Key("speed_mps")
        .Value(v)
        .Key("compression_N")
        .Value(-fc.force_N)
        .Key("rebound_N")
        .Value(fr.force_N);
    j.Key("extrapolated").Value(fc.extrapolated || fr.extrapolated).EndObject();
  }
  j.EndArray();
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
    report::JsonWriter j(out);
    j.BeginObject().Key("id").Value(static_cast<double>(o.id)).Key("damper").Value(d.info.DisplayName());
    j.Key("position").BeginObject();
    for (const auto& [k, v] : position) j.Key(k).Value(v);
    j.EndObject();
    j.Key("position_text").Value(damper::FormatPosition(position, adj->ranges()));
    j.Key("adjuster_extrapolation").Value(extrapolation);
    j.Key("envelope_excursion").Value(adj->EnvelopeExcursion(c));
    JsonPoints(j, c, speeds);
    j.EndObject();
    out << '\n';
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

void JsonAdjusters(report::JsonWriter& j, const catalogue::DamperInfo& info,
                   const std::optional<damper::AdjustableDamper>& adj) {
  j.Key("adjusters").BeginArray();
  for (const auto& a : info.adjusters) {
    j.BeginObject().Key("name").Value(a.name).Key("unit").Value(a.unit).Key("meaning").Value(a.meaning);
    const damper::AdjusterRange* r = nullptr;
    if (adj) {
      for (const auto& x : adj->ranges())
        if (x.name == a.name) r = &x;
    }
    if (r) {
      j.Key("min").Value(r->min).Key("max").Value(r->max).Key("step").Value(r->step);
      j.Key("step_from_measured").Value(r->step_from_measured);
      j.Key("softer").Value(damper::ToString(r->softer)).Key("softer_from_data").Value(r->softer_from_data);
      j.Key("measured").BeginArray();
      for (double v : r->measured) j.Value(v);
      j.EndArray();
    } else {
      // No sweep model (the settings do not form one): what the catalogue says.
      j.Key("step")
          .Value(a.step ? *a.step : NAN)
          .Key("softer")
          .Value(a.softer ? damper::ToString(*a.softer) : "unknown");
    }
    j.EndObject();
  }
  j.EndArray();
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
    report::WriteHtmlFile(o.html, [&in](std::ostream& file) { report::WriteDamperHtml(in, file); });
  }
  if (!o.at.empty()) return PrintAt(db, *damper, o, out);
  if (o.json && !o.setting.empty() && !o.speeds_mps.empty()) {
    // One measured setting at exactly the speeds asked.
    const auto& s = settings.front();
    if (!s.complete()) throw std::invalid_argument("--speeds: setting '" + s.label + "' lacks a branch");
    report::JsonWriter j(out);
    j.BeginObject()
        .Key("id")
        .Value(static_cast<double>(o.id))
        .Key("damper")
        .Value(damper->info.DisplayName())
        .Key("setting")
        .Value(s.label);
    j.Key("position").BeginObject();
    for (const auto& [k, v] : s.adjusters) j.Key(k).Value(v);
    j.EndObject().Key("adjuster_extrapolation").Value(false);
    JsonPoints(j, s.ToCurve(), o.speeds_mps);
    j.EndObject();
    out << '\n';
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
    report::JsonWriter j(out);
    j.BeginObject();
    j.Key("id").Value(static_cast<double>(o.id));
    j.Key("make").Value(info.make);
    j.Key("model").Value(info.model);
    j.Key("valving").Value(info.valving);
    j.Key("adjustable").Value(info.adjustable);
    j.Key("kind").Value(info.kind);
    j.Key("source_repository").Value(info.source_repository);
    j.Key("source_commit").Value(info.source_commit);
    j.Key("licence").Value(info.licence);
    j.Key("notes").Value(info.notes);
    JsonAdjusters(j, info, catalogue::LoadAdjustable(info, catalogue::MeasuredSettings(settings)));
    j.Key("settings").BeginArray();
    for (const auto& s : settings) {
      j.BeginObject();
      j.Key("label").Value(s.label);
      j.Key("adjusters").BeginObject();
      for (const auto& [k, v] : s.adjusters) j.Key(k).Value(v);
      j.EndObject();
      j.Key("compression");
      JsonBranch(j, s.compression, -1.0);
      j.Key("rebound");
      JsonBranch(j, s.rebound, 1.0);
      if (s.complete()) {
        const damper::Curve curve = s.ToCurve();
        const damper::CurveFigures f = damper::ComputeFigures(curve);
        j.Key("figures").BeginObject();
        j.Key("compression");
        JsonFigures(j, f.compression);
        j.Key("rebound");
        JsonFigures(j, f.rebound);
        j.Key("critical_damping_ratio_at_0.1mps").Value(Zeta(curve, o));
        j.Key("at_speeds").BeginArray();
        for (double v : o.speeds_mps) {
          const auto fc = curve.At(-v), fr = curve.At(v);
          j.BeginObject().Key("speed_mps").Value(v).Key("compression_force_N").Value(fc.force_N);
          j.Key("rebound_force_N").Value(fr.force_N).Key("compression_damping_Nspm").Value(fc.force_N / -v);
          j.Key("rebound_damping_Nspm")
              .Value(fr.force_N / v)
              .Key("extrapolated")
              .Value(fc.extrapolated || fr.extrapolated)
              .EndObject();
        }
        j.EndArray();
        j.Key("rebound_to_compression").BeginArray();
        for (std::size_t i = 0; i < f.speeds_mps.size(); ++i) j.Pair(f.speeds_mps[i], f.rebound_to_compression[i]);
        j.EndArray();
        j.EndObject();
      }
      j.EndObject();
    }
    j.EndArray();
    j.Key("cross_checks").BeginArray();
    for (const auto& c : checks) {
      j.BeginObject().Key("setting").Value(c.setting).Key("source").Value(c.source).Key("branch").Value(c.branch);
      j.Key("points").Value(c.points).Key("max_diff_N").Value(c.max_diff_N).Key("max_diff_pct").Value(c.max_diff_pct);
      j.Key("rms_diff_N").Value(c.rms_diff_N).EndObject();
    }
    j.EndArray();
    j.Key("dyno_runs").BeginArray();
    for (const auto& r : catalogue::LoadDynoRuns(db, damper->id)) {
      j.BeginObject().Key("setting").Value(r.setting).Key("sample_rate_hz").Value(r.sample_rate_hz);
      j.Key("cycles")
          .Value(r.cycles)
          .Key("peak_speed_mps")
          .Value(r.peak_speed_mps)
          .Key("metadata")
          .Value(r.metadata)
          .EndObject();
    }
    j.EndArray();
    j.Key("fits").BeginArray();
    for (const auto& f : fits) {
      j.BeginObject().Key("setting").Value(f.setting).Key("branch").Value(f.branch).Key("model").Value(f.model);
      j.Key("parameters").Value(f.parameters).Key("rms_residual_N").Value(f.rms_residual_N);
      j.Key("termination").Value(f.termination).EndObject();
    }
    j.EndArray();
    j.Key("repairs").BeginArray();
    for (const auto& r : repairs)
      j.BeginObject()
          .Key("file")
          .Value(r.file_name)
          .Key("rule")
          .Value(r.rule)
          .Key("detail")
          .Value(r.detail)
          .EndObject();
    j.EndArray();
    j.EndObject();
    out << '\n';
    return kExitOk;
  }
  out << "Damper " << o.id << ": " << info.make << " " << info.model << (info.valving.empty() ? "" : " " + info.valving)
      << (info.adjustable ? " (adjustable)" : "") << "\n  kind: " << info.kind
      << "\n  source: " << info.source_repository << " @ " << info.source_commit << "\n  licence: " << info.licence
      << "\n  notes: " << info.notes << '\n';
  const auto adj = info.adjustable && o.setting.empty()
                       ? catalogue::LoadAdjustable(info, catalogue::MeasuredSettings(settings))
                       : std::nullopt;
  for (const auto& a : info.adjusters) {
    out << "  adjuster " << a.name << " [" << a.unit << "]: " << a.meaning;
    if (adj) {
      for (const auto& r : adj->ranges()) {
        if (r.name != a.name) continue;
        out << "; " << ToText(r.min) << " to " << ToText(r.max) << " in steps of " << ToText(r.step)
            << (r.step_from_measured
                    ? " (the manufacturer's step is not known: the coarsest step that holds every measured value)"
                    : "")
            << ", softer " << (r.softer == damper::Softer::kIncreasing ? "upwards" : "downwards")
            << (r.softer_from_data ? " (from the data)" : "");
      }
    }
    out << '\n';
  }
  out << "\nSettings (force carries the sign of the velocity; figures from the measured points):\n";
  std::vector<std::vector<std::string>> rows;
  for (const auto& s : settings) {
    std::vector<std::string> row{
        s.label, Adjusters(s),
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
  PrintTable(out,
             {"setting", "adjusters", "points C/R", "C low [N·s/m]", "C high", "C knee [m/s]", "R low [N·s/m]",
              "R high", "R knee [m/s]", "R/C @0.1 m/s", "ζ @0.1 m/s"},
             rows);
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
    PrintTable(out, {"setting", "branch", "other source", "points", "max diff [N]", "at [%]", "rms [N]"}, c);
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
    out << "\nParametric fits (Ceres; parameters in SI units):\n";
    std::vector<std::vector<std::string>> t;
    t.reserve(fits.size());
    for (const auto& f : fits)
      t.push_back({f.setting, f.branch, f.model, f.parameters, ToText(f.rms_residual_N, 4), f.termination});
    PrintTable(out, {"setting", "branch", "model", "parameters", "rms residual [N]", "termination"}, t);
  }
  if (o.validate && info.adjustable && o.setting.empty()) {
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
