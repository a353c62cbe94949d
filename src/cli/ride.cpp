#include "cli/ride.h"

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "catalogue/catalogue.h"
#include "cli/catalogue_access.h"
#include "cli/catalogue_commands.h"
#include "common/output_file.h"
#include "report/html.h"
#include "report/ride_output.h"
#include "report/ride_report.h"
#include "ride/iso2631.h"
#include "ride/metrics.h"
#include "ride/stochastic.h"
#include "rig/record.h"

namespace dampsel::cli {

Command SetupRide(CLI::App& parent, RideOptions* o) {
  CLI::App* app = parent.add_subcommand("ride", "Comfort (ISO 2631-1) and road holding of one damper on one road");
  AddVehicleOptions(app, &o->vehicle);
  AddDamperChoiceOptions(app, &o->damper);
  Finite(app->add_option("--stiffness", o->stiffness_Npm, "Spring rate at the wheel [N/m] (default: the vehicle's)"),
         Range::kPositive);
  AddMotionRatioOption(app, &o->vehicle, &o->motion_ratio);
  Finite(app->add_option("--travel", o->travel_m, "Wheel travel from static to either limit [m]"), Range::kTravel)
      ->capture_default_str();
  app->add_flag("--bump-stops", o->bump_stops, "Stiff bump stops beyond the travel limits");
  app->add_option("--road", o->road, "iso8608:A-H | step:H | bump:H,L | sweep:A,F0,F1 | file:PATH")
      ->capture_default_str();
  app->add_option("--band", o->band, "ISO 8608 band LOW,HIGH [cycle/m]")->capture_default_str();
  Finite(app->add_option("--speed", o->speed_mps, "Vehicle speed [m/s]"), Range::kPositive)->capture_default_str();
  Finite(app->add_option("--duration", o->duration_s, "Record length [s]"), Range::kPositive)->capture_default_str();
  Finite(app->add_option("--dt", o->dt_s, "Time step [s]"), Range::kPositive)->capture_default_str();
  Finite(app->add_option("--lead-in", o->lead_in_s,
                         "Seconds left out of the metrics (default: 10 % of a random road, else 0)"),
         Range::kNonNegative);
  NotNegative(app->add_option("--seed", o->seed, "Seed of the random road"))->capture_default_str();
  app->add_option("--method", o->method, "time (simulate) | exact (ISO 8608 roads; nonlinear dampers linearized)")
      ->check(CLI::IsMember({"time", "exact"}))
      ->capture_default_str();
  WritableFile(app->add_option("--csv", o->csv_path, "Write the time series (time method)"));
  CLI::Option* record = WritableFile(app->add_option(
      "--record", o->record_path, "Write a rig record of the ride (schemas/rig-records.md; time method)"));
  WritableFile(
      app->add_option("--html", o->html,
                      "Also write the report (metrics and time traces; time method) as one self-contained HTML file"));
  Finite(app->add_option("--noise", o->noise,
                         "Sensor noise of the record, fraction of each channel's r.m.s. (seeded by --seed)"),
         Range::kNonNegative)
      ->needs(record)  // it was ignored without one
      ->capture_default_str();
  app->add_flag("--json", o->json, "JSON output");
  return {app, [o](std::ostream& out) { return RunRide(*o, out); }};
}

int RunRide(const RideOptions& o, std::ostream& out) {
  sim::RideVehicle v;
  v.car = ResolveVehicle(o.vehicle);
  if (!std::isnan(o.stiffness_Npm)) v.car.suspension_stiffness_Npm = o.stiffness_Npm;
  v.motion_ratio = ResolveMotionRatio(o.vehicle, o.motion_ratio);
  v.travel_compression_m = v.travel_extension_m = o.travel_m;
  v.bump_stops = o.bump_stops;
  v.Validate();
  road::RoadSpec spec = road::RoadSpec::Parse(o.road);
  {
    const auto comma = o.band.find(',');
    const auto low = ParseDouble(Trim(o.band.substr(0, comma)));
    const auto high = comma == std::string::npos ? std::nullopt : ParseDouble(Trim(o.band.substr(comma + 1)));
    if (!low || !high) throw std::invalid_argument("--band: expected LOW,HIGH in cycle/m, got '" + o.band + "'");
    spec.iso.band_low_cycpm = *low;
    spec.iso.band_high_cycpm = *high;
    try {
      spec.iso.Validate();
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(std::string("--band: ") + e.what());
    }
  }
  road::SamplingOptions sampling{o.speed_mps, o.duration_s, o.dt_s};
  sampling.Validate();
  const ChosenDamper chosen = ChooseDamper(o.damper);
  const bool random = spec.kind == road::RoadSpec::Kind::kIso8608;
  report::RideOutput result;
  result.vehicle_caveat = VehicleCaveat(o.vehicle, v.car);
  result.damper = chosen.description;
  result.road = spec.ToString();
  result.speed_mps = o.speed_mps;
  result.duration_s = o.duration_s;
  result.motion_ratio = v.motion_ratio;
  result.method = o.method;
  if ((random && o.method == "time") || (!o.record_path.empty() && o.noise > 0.0)) result.seed = o.seed;
  result.csv_path = o.csv_path;
  result.record_path = o.record_path;
  result.html_path = o.html;
  ride::RideMetrics& m = result.metrics;
  if (o.method == "exact") {
    if (!random) throw std::invalid_argument("--method exact needs an ISO 8608 road (--road iso8608:CLASS)");
    if (!o.record_path.empty()) throw std::invalid_argument("--record needs --method time (a record is a time series)");
    if (!o.csv_path.empty()) throw std::invalid_argument("--csv needs --method time (it writes the time series)");
    if (!o.html.empty()) throw std::invalid_argument("--html needs --method time (the report draws the time traces)");
    const ride::ExactRidePath path(v, spec.iso, o.speed_mps);
    result.linearization = ride::Linearize(path, chosen.force);
    m = path.EvaluateOver(result.linearization->damper_rate_Nspm, o.duration_s);
  } else {
    const double lead = !std::isnan(o.lead_in_s) ? o.lead_in_s : (random ? 0.1 * o.duration_s : 0.0);
    // ISO 2631-1 figures need a record to rate (MTVV's window, as comfort asks): the lead-in is left out of it.
    if (!(o.duration_s - lead >= ride::kMtvvWindow_s))
      throw std::invalid_argument(std::string(std::isnan(o.lead_in_s) ? "--duration: " : "--lead-in: ") + ToText(lead) +
                                  " s of lead-in in the --duration " + ToText(o.duration_s) + " s leave " +
                                  ToText(std::max(0.0, o.duration_s - lead)) +
                                  " s to rate; the metrics need at least " + ToText(ride::kMtvvWindow_s) + " s");
    const road::RoadSignal r = spec.Generate(sampling, o.seed);
    const sim::RideTrace t = sim::SimulateRide(v, chosen.force, r);
    m = ride::EvaluateRide(v, t, lead);
    if (!o.html.empty()) {
      report::RideReportInputs in;
      in.title = chosen.description + " on " + spec.ToString() + " at " + ToText(o.speed_mps) + " m/s";
      in.rows = {{"damper", chosen.description},
                 {"road", spec.ToString() + ", seed " + std::to_string(o.seed)},
                 {"speed [m/s]", ToText(o.speed_mps)},
                 {"duration [s]", ToText(o.duration_s) + " (metrics after " + ToText(lead) + " s of lead-in)"},
                 {"vehicle", "Ms " + ToText(v.car.sprung_mass_kg) + " kg, Mus " + ToText(v.car.unsprung_mass_kg) +
                                 " kg, Ks " + ToText(v.car.suspension_stiffness_Npm) + " N/m, Kt " +
                                 ToText(v.car.tyre_stiffness_Npm) + " N/m, motion ratio " + ToText(v.motion_ratio)},
                 {"dampsel version", DAMPSEL_VERSION}};
      for (auto& row : report::RideMetricRows(m, o.method)) in.rows.push_back(std::move(row));
      in.weighted_accel_mps2 = ride::WeightingFilter(ride::Weighting::kWk, 1.0 / o.dt_s).Apply(t.body_accel_mps2);
      in.travel_m = o.travel_m;
      in.static_load_N = v.static_tyre_load_N();
      in.start_s = lead;
      WriteOutputFile("--html", o.html, [&](std::ostream& f) { report::WriteRideHtml(t, in, f); });
    }
    if (!o.record_path.empty()) {
      rig::RigRecord record = rig::RecordFromRide(v, r, t);
      record.metadata["damper"] = chosen.description;
      record.metadata["road"] = spec.ToString();
      record.metadata["speed_mps"] = ToText(o.speed_mps);
      rig::AddSensorNoise(&record, o.noise, o.seed + 1);
      WriteOutputFile("--record", o.record_path, [&record](std::ostream& f) { rig::WriteRigRecord(f, record); });
    }
    if (!o.csv_path.empty()) {
      WriteOutputFile("--csv", o.csv_path, [&](std::ostream& f) { report::WriteRideSeriesCsv(r, t, o.dt_s, f); });
    }
  }
  report::Write(result, report::FormatOf(o.json), out);
  return kExitOk;
}

}  // namespace dampsel::cli
