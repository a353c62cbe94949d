#include "report/ride_output.h"

#include <cmath>

#include "common/text.h"
#include "report/table.h"

namespace dampsel {
namespace ride {

// The keys that `ride` and `comfort` share.
void to_json(Json& j, const WeightedMetrics& m) {
  j = {{"aw_mps2", m.aw_mps2},
       {"vdv_mps175", m.vdv_mps175},
       {"mtvv_mps2", m.mtvv_mps2},
       {"crest_factor", m.crest_factor},
       {"comfort_label", m.comfort_label}};
}

void from_json(const Json& j, WeightedMetrics& m) {
  m.aw_mps2 = report::Num(j, "aw_mps2");
  m.vdv_mps175 = report::Num(j, "vdv_mps175");
  m.mtvv_mps2 = report::Num(j, "mtvv_mps2");
  m.crest_factor = report::Num(j, "crest_factor");
  m.comfort_label = report::Get(j, "comfort_label", std::string());
}

}  // namespace ride

namespace report {
namespace {

void PutPath(Json& j, const char* key, const std::string& path) {
  if (!path.empty()) j[key] = path;
}

}  // namespace

void to_json(Json& j, const RideOutput& r) {
  const ride::RideMetrics& m = r.metrics;
  j = {{"damper", r.damper},
       {"road", r.road},
       {"speed_mps", r.speed_mps},
       {"duration_s", r.duration_s},
       {"motion_ratio", r.motion_ratio},
       {"method", r.method}};
  if (r.seed) j["seed"] = *r.seed;
  j.update(Json(m.comfort));
  j.update({{"dlc", m.dlc},
            {"liftoff_fraction", m.liftoff_fraction},
            {"liftoff_probability_gaussian", m.liftoff_probability},
            {"rel_rms_m", m.rel_rms_m},
            {"rel_peak_m", m.rel_peak_m},
            {"travel_violation_fraction", m.travel_violation_fraction},
            {"damper_extrapolated_fraction", m.extrapolated_fraction}});
  if (r.linearization) {
    j["linearized_damping_Nspm"] = r.linearization->damper_rate_Nspm;
    j["linearization_damper_velocity_rms_mps"] = r.linearization->damper_velocity_rms_mps;
    j["linearization_iterations"] = r.linearization->iterations;
    j["linearization_converged"] = r.linearization->converged;
  }
  if (!r.vehicle_caveat.empty()) j["vehicle_caveat"] = r.vehicle_caveat;
  PutPath(j, "csv", r.csv_path);
  PutPath(j, "record", r.record_path);
  PutPath(j, "html", r.html_path);
}

void from_json(const Json& j, RideOutput& r) {
  r.damper = j.at("damper").get<std::string>();
  r.road = j.at("road").get<std::string>();
  r.speed_mps = Num(j, "speed_mps");
  r.duration_s = Num(j, "duration_s");
  r.motion_ratio = Num(j, "motion_ratio");
  r.method = j.at("method").get<std::string>();
  r.seed = Maybe<std::uint64_t>(j, "seed");
  r.vehicle_caveat = Get(j, "vehicle_caveat", std::string());
  ride::RideMetrics& m = r.metrics;
  m.comfort = j.get<ride::WeightedMetrics>();
  m.dlc = Num(j, "dlc");
  m.liftoff_fraction = Num(j, "liftoff_fraction");
  m.liftoff_probability = Num(j, "liftoff_probability_gaussian");
  m.rel_rms_m = Num(j, "rel_rms_m");
  m.rel_peak_m = Num(j, "rel_peak_m");
  m.travel_violation_fraction = Num(j, "travel_violation_fraction");
  m.extrapolated_fraction = Num(j, "damper_extrapolated_fraction");
  r.linearization.reset();
  if (j.contains("linearized_damping_Nspm")) {
    r.linearization =
        ride::LinearizationSummary{Num(j, "linearized_damping_Nspm"), Num(j, "linearization_damper_velocity_rms_mps"),
                                   Get(j, "linearization_iterations", 0), Get(j, "linearization_converged", false)};
  }
  r.csv_path = Get(j, "csv", std::string());
  r.record_path = Get(j, "record", std::string());
  r.html_path = Get(j, "html", std::string());
}

std::string RoadWithSeed(const std::string& road, const std::optional<std::uint64_t>& seed) {
  return seed ? road + " (seed " + std::to_string(*seed) + ")" : road;
}

std::vector<std::pair<std::string, std::string>> RideMetricRows(const ride::RideMetrics& m, const std::string& method) {
  auto num = [](double x, int p = 4) { return std::isfinite(x) ? ToText(x, p) : std::string("n/a"); };
  return {{"aw (Wk) [m/s²]", num(m.comfort.aw_mps2)},
          {"comfort (ISO 2631-1 Annex C)", m.comfort.comfort_label},
          {"VDV [m/s^1.75]", num(m.comfort.vdv_mps175)},
          {"MTVV [m/s²]", num(m.comfort.mtvv_mps2)},
          {"crest factor", num(m.comfort.crest_factor)},
          {"DLC", num(m.dlc)},
          {"contact lost (time fraction)", num(m.liftoff_fraction)},
          {"Gaussian lift-off Φ(−1/DLC)", num(m.liftoff_probability)},
          {"working space r.m.s. [m]", num(m.rel_rms_m)},
          {method == "exact" ? "working space 3σ [m]" : "working space peak [m]", num(m.rel_peak_m)},
          {"beyond travel (time fraction)", num(m.travel_violation_fraction)},
          {"damper beyond its curve (fraction)", num(m.extrapolated_fraction)}};
}

void WriteText(const RideOutput& r, const TextOptions&, std::ostream& out) {
  out << "Ride: " << r.damper << " on " << RoadWithSeed(r.road, r.seed) << " at " << ToText(r.speed_mps) << " m/s, "
      << ToText(r.duration_s) << " s (" << r.method << " method)\n";
  if (!r.vehicle_caveat.empty()) out << Wrap("caveat: " + r.vehicle_caveat, 120, "  ");
  if (r.linearization)
    out << "  statistical linearization: " << ToText(r.linearization->damper_rate_Nspm, 5) << " N·s/m"
        << (r.linearization->converged ? "" : " (did not converge)") << '\n';
  std::vector<std::vector<std::string>> table;
  for (const auto& [k, x] : RideMetricRows(r.metrics, r.method)) table.push_back({k, x});
  PrintTable(out, {"quantity", "value"}, table);
  if (!r.csv_path.empty()) out << "Time series written to " << r.csv_path << '\n';
  if (!r.record_path.empty()) out << "Rig record written to " << r.record_path << '\n';
  if (!r.html_path.empty()) out << "HTML report: " << r.html_path << '\n';
}

void WriteRideSeriesCsv(const road::RoadSignal& road, const sim::RideTrace& t, double dt_s, std::ostream& out) {
  out << "t_s,zr_m,rel_m,acc_mps2,tyre_force_dyn_N,in_contact\n";
  for (std::size_t k = 0; k < road.size(); ++k) {
    out << FormatNumber(static_cast<double>(k) * dt_s) << ',' << FormatNumber(road.z_m[k]) << ','
        << FormatNumber(t.rel_m[k]) << ',' << FormatNumber(t.body_accel_mps2[k]) << ','
        << FormatNumber(t.tyre_force_dyn_N[k]) << ',' << static_cast<int>(t.in_contact[k]) << '\n';
  }
}

}  // namespace report
}  // namespace dampsel
