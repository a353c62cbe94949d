#include <cmath>
#include <sstream>
#include <stdexcept>

#include "catalogue/catalogue.h"
#include "cli/catalogue_access.h"
#include "cli/catalogue_commands.h"
#include "common/output_file.h"
#include "damper/curve.h"
#include "report/damper_report.h"
#include "report/html.h"
#include "report/show_output.h"

namespace dampsel::cli {
namespace {

// The points at the given speeds (both forces as magnitudes), or at a
// standard set when none is given.
std::vector<double> SpeedsOrDefault(const ShowOptions& o) {
  return o.speeds_mps.empty() ? std::vector<double>{0.01, 0.025, 0.05, 0.1, 0.15, 0.2, 0.25} : o.speeds_mps;
}

// `adj`: the sweep model of every measured setting of `d`, if they form one,
// else `why_not` says why.
int PrintAt(const catalogue::DamperRow& d, const std::optional<damper::AdjustableDamper>& adj,
            const std::string& why_not, const ShowOptions& o, std::ostream& out) {
  if (!d.info.adjustable) throw std::invalid_argument("--at: damper " + std::to_string(o.id) + " is not adjustable");
  if (!adj) throw std::invalid_argument("--at: damper " + std::to_string(o.id) + " has no adjuster model: " + why_not);
  report::CurvePointsOutput result;
  result.id = o.id;
  result.damper = d.info.DisplayName();
  result.position = ParseSettablePosition(o.at, *adj);
  result.position_text = damper::FormatPosition(result.position, adj->ranges());
  const damper::Curve c = adj->At(result.position);
  result.adjuster_extrapolation = adj->IsAdjusterExtrapolation(result.position);
  result.envelope_excursion = adj->EnvelopeExcursion(c);
  result.points = report::PointsAt(c, SpeedsOrDefault(o));
  report::Write(result, report::FormatOf(o.json), out, {o.wide});
  return kExitOk;
}

}  // namespace

Command SetupShow(CLI::App& parent, ShowOptions* o) {
  CLI::App* app = parent.add_subcommand("show", "Show a damper: provenance, settings, derived figures, points");
  Id(app->add_option("id", o->id, "Damper id (see dampsel list)"), "damper (dampsel list)")->required();
  app->add_option("--db", o->db, "Catalogue (default: the shipped one)");
  app->add_option("--setting", o->setting, "Only this setting, with its points");
  Finite(app->add_option("--motion-ratio", o->motion_ratio, "Damper travel per wheel travel, for ζ"), Range::kPositive)
      ->capture_default_str();
  Finite(app->add_option("--wheel-rate-Npm", o->wheel_rate_Npm, "Wheel rate, for ζ"), Range::kPositive)
      ->capture_default_str();
  Finite(app->add_option("--sprung-mass-kg", o->sprung_mass_kg, "Sprung (corner) mass, for ζ"), Range::kPositive)
      ->capture_default_str();
  Finite(app->add_option("--speeds", o->speeds_mps,
                         "Force and equivalent damping at these speeds [m/s], both branches (0.05 0.3, or 0.05,0.3)")
             ->delimiter(','),
         Range::kPositive);
  app->add_flag("--validate", o->validate, "Leave-one-out check of the adjuster interpolation (adjustable dampers)");
  app->add_option("--at", o->at, "Interpolated curve at an adjuster position, e.g. LS=3,HS=4.3 (adjustable dampers)")
      ->excludes("--setting");  // a measured setting or a position: with both, --setting was ignored
  auto* json = app->add_flag("--json", o->json, "JSON output (all points)");
  app->add_flag("--csv", o->csv, "CSV of the points: setting,branch,velocity_mps,force_N")->excludes(json);
  app->add_flag("--wide", o->wide, "Every column and line in full (the default fits 120 columns)");
  WritableFile(app->add_option("--html", o->html,
                               "Also write the damper's report as one self-contained HTML file (plots in SVG)"));
  return {app, [o](std::ostream& out) { return RunShow(*o, out); }};
}

int RunShow(const ShowOptions& o, std::ostream& out) {
  // The check predicts each setting from the others: one setting has none (it printed nothing).
  if (o.validate && !o.setting.empty())
    throw std::invalid_argument(
        "--validate: the leave-one-out check predicts each setting from the others; leave out "
        "--setting");
  catalogue::Database db = OpenCatalogueForReading(o.db.empty() ? DefaultCatalogue() : o.db);
  const auto damper = catalogue::FindDamper(db, catalogue::DamperId{o.id});
  if (!damper) throw std::invalid_argument("show: no damper with id " + std::to_string(o.id) + " (see dampsel list)");
  std::vector<catalogue::SettingRow> settings = catalogue::LoadSettings(db, damper->id);
  if (!o.setting.empty()) {
    const std::vector<catalogue::SettingRow> all = settings;
    std::erase_if(settings, [&](const auto& s) { return s.label != o.setting; });
    if (settings.empty()) throw NoSuchSetting(o.id, o.setting, all);
  }
  const auto& info = damper->info;
  // One sweep model of every setting, for the report, --at and the output.
  const auto measured = catalogue::MeasuredSettings(settings);
  std::string no_model;  // why the settings form no adjuster model, when they do not
  const auto adj = o.setting.empty() ? catalogue::LoadAdjustable(info, measured, &no_model) : std::nullopt;
  if (!o.html.empty()) {
    report::DamperReportInputs in;
    in.name = info.DisplayName();
    in.facts = {{"id", std::to_string(o.id)},
                {"kind", info.kind},
                {"source", report::SourceOf(info, settings)},
                {"licence", info.licence},
                {"notes", info.notes}};
    for (const auto& a : info.adjusters) in.facts.push_back({"adjuster " + a.name + " [" + a.unit + "]", a.meaning});
    in.settings = measured;
    if (adj) in.adjustable = &*adj;
    for (auto& r : catalogue::LoadDynoRuns(db, damper->id)) {
      if (!o.setting.empty() && r.setting != o.setting) continue;
      in.dyno_runs.push_back(
          {r.setting, std::move(r.loop_displacement_m), std::move(r.loop_velocity_mps), std::move(r.loop_force_N)});
    }
    WriteOutputFile("--html", o.html, [&in](std::ostream& file) { report::WriteDamperHtml(in, file); });
  }
  if (!o.at.empty()) {         // every measured setting, also with --setting
    if (!o.setting.empty()) {  // the model of every setting, not only the one listed
      const auto all = catalogue::LoadAdjustable(info, catalogue::MeasuredSettings(db, damper->id), &no_model);
      return PrintAt(*damper, all, no_model, o, out);
    }
    return PrintAt(*damper, adj, no_model, o, out);
  }
  if (o.json && !o.setting.empty() && !o.speeds_mps.empty()) {
    // One measured setting at exactly the speeds asked.
    const auto& s = settings.front();
    if (!s.complete()) throw std::invalid_argument("--speeds: setting '" + s.label + "' lacks a branch");
    report::CurvePointsOutput result;
    result.id = o.id;
    result.damper = info.DisplayName();
    result.setting = s.label;
    result.position = s.adjusters;
    result.points = report::PointsAt(s.ToCurve(), o.speeds_mps);
    report::Write(result, report::Format::kJson, out);
    return kExitOk;
  }
  report::ShowOutput result;
  result.id = o.id;
  result.info = info;
  result.setting_filter = o.setting;
  result.speeds_mps = o.speeds_mps;
  result.corner = {o.motion_ratio, o.wheel_rate_Npm, o.sprung_mass_kg};
  if (adj) result.ranges = adj->ranges();
  if (!adj && info.adjustable) result.no_adjuster_model = no_model;
  result.validate = o.validate;
  if (o.validate && adj) {
    result.leave_one_out = damper::LeaveOneOut(measured, info.AdjusterSpecs());
    result.representation = damper::RepresentationError(*adj);
  }
  result.settings = std::move(settings);
  result.cross_checks = catalogue::LoadCrossChecks(db, damper->id);
  result.dyno_runs = catalogue::LoadDynoRuns(db, damper->id);
  result.fits = catalogue::LoadFits(db, damper->id);
  if (!o.setting.empty()) std::erase_if(result.fits, [&](const auto& f) { return f.setting != o.setting; });
  result.repairs = catalogue::LoadRepairs(db, damper->id);
  report::Write(result, report::FormatOf(o.json, o.csv), out, {o.wide});
  return kExitOk;
}

}  // namespace dampsel::cli
