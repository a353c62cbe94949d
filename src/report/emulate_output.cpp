#include "report/emulate_output.h"

#include "common/text.h"
#include "report/ride_output.h"
#include "report/table.h"

namespace dampsel::report {

void to_json(Json& j, const EmulateOutput& o) {
  const verify::EmulationResult& e = o.emulation;
  j = {{"damper", o.damper},
       {"reference_stiffness_Npm", o.reference_stiffness_Npm},
       {"road", o.road},
       {"speed_mps", o.speed_mps},
       {"duration_s", o.duration_s},
       {"controller", sim::ToString(e.controller)},
       {"accel_error_pct", e.accel_error_pct},
       {"accel_error_wk_pct", e.accel_error_wk_pct},
       {"rel_error_pct", e.rel_error_pct},
       {"peak_actuator_force_N", e.peak_force_N},
       {"rms_actuator_force_N", e.rms_force_N},
       {"peak_actuator_power_W", e.peak_power_W},
       {"peak_command_N", e.peak_command_N},
       {"command_saturated_fraction", e.command_saturated_fraction},
       {"emulatable", e.emulatable}};
  if (!e.emulatable) j["limit_broken"] = e.limit_broken;
  j["actuator"] = {{"force_limit_N", o.actuator.force_limit_N},
                   {"power_limit_W", o.actuator.power_limit_W},
                   {"bandwidth_hz", o.actuator.bandwidth_hz}};
  j["sensor_noise"] = o.sensor_noise;
  if (o.seed) j["seed"] = *o.seed;
  if (e.controller == sim::ControllerKind::kTwoDof) {
    j["lead_ratio"] = e.lead_ratio;
    j["assumed_damping_Nspm"] = o.assumed_damping_Nspm;
    j["assumed_bandwidth_hz"] = o.assumed_bandwidth_hz;
    j["feedback_gain"] = o.feedback_gain;
  }
  if (!e.lead_trials.empty()) {
    Json trials = Json::array();
    for (const verify::LeadTrial& t : e.lead_trials) {
      trials.push_back({{"lead_ratio", t.lead_ratio},
                        {"command_saturated_fraction", t.command_saturated_fraction},
                        {"accel_error_pct", t.accel_error_pct},
                        {"accel_error_wk_pct", t.accel_error_wk_pct},
                        {"rel_error_pct", t.rel_error_pct},
                        {"peak_actuator_force_N", t.peak_force_N},
                        {"peak_actuator_power_W", t.peak_power_W}});
    }
    j["lead_trials"] = trials;
  }
  j["installed_damping_Nspm"] = o.installed_damping_Nspm;
  j["installed_stiffness_Npm"] = o.installed_stiffness_Npm;
  if (!o.vehicle_caveat.empty()) j["vehicle_caveat"] = o.vehicle_caveat;
  if (!o.csv_path.empty()) j["csv"] = o.csv_path;
  if (!o.html_path.empty()) j["html"] = o.html_path;
}

void from_json(const Json& j, EmulateOutput& o) {
  verify::EmulationResult& e = o.emulation;
  o.damper = j.at("damper").get<std::string>();
  o.reference_stiffness_Npm = Num(j, "reference_stiffness_Npm");
  o.road = j.at("road").get<std::string>();
  o.speed_mps = Num(j, "speed_mps");
  o.duration_s = Num(j, "duration_s");
  e.controller = sim::ParseControllerKind(j.at("controller").get<std::string>());
  e.accel_error_pct = Num(j, "accel_error_pct");
  e.accel_error_wk_pct = Num(j, "accel_error_wk_pct");
  e.rel_error_pct = Num(j, "rel_error_pct");
  e.peak_force_N = Num(j, "peak_actuator_force_N");
  e.rms_force_N = Num(j, "rms_actuator_force_N");
  e.peak_power_W = Num(j, "peak_actuator_power_W");
  e.peak_command_N = Num(j, "peak_command_N");
  e.command_saturated_fraction = Num(j, "command_saturated_fraction");
  e.emulatable = j.at("emulatable").get<bool>();
  e.limit_broken = Get(j, "limit_broken", std::string());
  const Json& a = j.at("actuator");
  o.actuator = {Num(a, "force_limit_N"), Num(a, "power_limit_W"), Num(a, "bandwidth_hz")};
  o.sensor_noise = Num(j, "sensor_noise");
  o.seed = Maybe<std::uint64_t>(j, "seed");
  e.lead_ratio = Get(j, "lead_ratio", 1.0);
  o.assumed_damping_Nspm = Get(j, "assumed_damping_Nspm", double{NAN});
  o.assumed_bandwidth_hz = Get(j, "assumed_bandwidth_hz", double{NAN});
  o.feedback_gain = Get(j, "feedback_gain", 1.0);
  e.lead_trials.clear();
  if (j.contains("lead_trials")) {
    for (const Json& t : j.at("lead_trials")) {
      e.lead_trials.push_back({Num(t, "lead_ratio"), Num(t, "command_saturated_fraction"), Num(t, "accel_error_pct"),
                               Num(t, "accel_error_wk_pct"), Num(t, "rel_error_pct"), Num(t, "peak_actuator_force_N"),
                               Num(t, "peak_actuator_power_W")});
    }
  }
  o.installed_damping_Nspm = Num(j, "installed_damping_Nspm");
  o.installed_stiffness_Npm = Num(j, "installed_stiffness_Npm");
  o.vehicle_caveat = Get(j, "vehicle_caveat", std::string());
  o.csv_path = Get(j, "csv", std::string());
  o.html_path = Get(j, "html", std::string());
}

void WriteText(const EmulateOutput& o, const TextOptions&, std::ostream& out) {
  const verify::EmulationResult& e = o.emulation;
  const bool two_dof = e.controller == sim::ControllerKind::kTwoDof;
  out << Wrap("Emulation: " + o.damper + " (K̄ = " + ToText(o.reference_stiffness_Npm) + " N/m) on " +
              RoadWithSeed(o.road, o.seed) + " at " + ToText(o.speed_mps) + " m/s, " + ToText(o.duration_s) +
              " s; the test vehicle with Bs = " + ToText(o.installed_damping_Nspm) +
              " N·s/m, Ks = " + ToText(o.installed_stiffness_Npm) + " N/m installed, " + sim::ToString(e.controller) +
              " controller, actuator " + ToText(o.actuator.force_limit_N) + " N, " + ToText(o.actuator.power_limit_W) +
              " W, " + ToText(o.actuator.bandwidth_hz) + " Hz");
  if (!o.vehicle_caveat.empty()) out << Wrap("caveat: " + o.vehicle_caveat);
  if (two_dof && (o.assumed_damping_Nspm != o.installed_damping_Nspm ||
                  o.assumed_bandwidth_hz != o.actuator.bandwidth_hz || o.feedback_gain != 1.0)) {
    out << Wrap("two-dof controller assuming Bs = " + ToText(o.assumed_damping_Nspm) + " N·s/m and a " +
                ToText(o.assumed_bandwidth_hz) + " Hz actuator, feedback gain " + ToText(o.feedback_gain));
  }
  PrintTable(out, {"quantity", "value"},
             {{"body acceleration error [%]", ToText(e.accel_error_pct, 3)},
              {"body acceleration error, Wk-weighted [%]", ToText(e.accel_error_wk_pct, 3)},
              {"working-space error [%]", ToText(e.rel_error_pct, 3)},
              {"actuator force peak / r.m.s. [N]", ToText(e.peak_force_N, 4) + " / " + ToText(e.rms_force_N, 4)},
              {"actuator power peak [W]", ToText(e.peak_power_W, 4)},
              {"command peak [N]", ToText(e.peak_command_N, 4)},
              {"lead ratio N (two-dof)", two_dof ? ToText(e.lead_ratio) : "-"},
              {"command clipped by the force limit [% of time]", ToText(100.0 * e.command_saturated_fraction, 3)}});
  out << Wrap("Errors: r.m.s. difference against the passive car with the damper installed, relative to its r.m.s.");
  if (const std::string trials = LeadTrialsText(e); !trials.empty()) {
    out << Wrap(trials);
    PrintTable(out, LeadTrialsHeader(), LeadTrialsRows(e));
  }
  out << Wrap(e.emulatable ? "Emulatable on this rig."
                           : "Not emulatable on this rig: the " + e.limit_broken + " is reached.");
  if (!o.csv_path.empty()) out << "Traces written to " << o.csv_path << '\n';
  if (!o.html_path.empty()) out << "HTML report: " << o.html_path << '\n';
}

std::string LeadTrialsText(const verify::EmulationResult& e) {
  if (e.lead_trials.size() < 2) return "";
  const std::string limit = ToText(100.0 * verify::EmulationController::kMaxClippedFraction) + " % of the samples";
  const bool none = !verify::EmulationController::ClippingAllowed(e.lead_trials.back().command_saturated_fraction);
  return "Lead ratios tried: " + ToText(e.lead_ratio) +
         (none ? " was kept, the smallest; each ratio's command is clipped by the force limit in more than " + limit
               : " was kept, the largest whose command the force limit clips in at most " + limit) +
         " (--lead-ratio N runs another).";
}

std::vector<std::string> LeadTrialsHeader() {
  return {"N",
          "command\nclipped [%]",
          "accel error\n[%]",
          "Wk error\n[%]",
          "working space\nerror [%]",
          "actuator force\npeak [N]",
          "actuator power\npeak [W]"};
}

std::vector<std::vector<std::string>> LeadTrialsRows(const verify::EmulationResult& e) {
  std::vector<std::vector<std::string>> rows;
  for (const verify::LeadTrial& t : e.lead_trials) {
    rows.push_back({ToText(t.lead_ratio), ToText(100.0 * t.command_saturated_fraction, 2), ToText(t.accel_error_pct, 3),
                    ToText(t.accel_error_wk_pct, 3), ToText(t.rel_error_pct, 3), ToText(t.peak_force_N, 4),
                    ToText(t.peak_power_W, 4)});
  }
  return rows;
}

void WriteEmulationSeriesCsv(const road::RoadSignal& road, const verify::EmulationResult& e, std::ostream& out) {
  out << kEmulateCsvHeader << '\n';
  for (std::size_t k = 0; k < road.size(); ++k) {
    out << FormatNumber(static_cast<double>(k) * road.time_step_s) << ',' << FormatNumber(road.z_m[k]) << ','
        << FormatNumber(e.emulated.body_accel_mps2[k]) << ',' << FormatNumber(e.reference.body_accel_mps2[k]) << ','
        << FormatNumber(e.emulated.rel_m[k]) << ',' << FormatNumber(e.reference.rel_m[k]) << ','
        << FormatNumber(e.emulated.actuator_force_N[k]) << '\n';
  }
}

}  // namespace dampsel::report
