#include "report/simulate_output.h"

#include "common/text.h"
#include "report/table.h"

namespace dampsel::report {

void to_json(Json& j, const SimulateOutput& s) {
  j = {{"controller", s.controller},
       {"reference_damping_Nspm", s.reference_damping_Nspm},
       {"reference_stiffness_Npm", s.reference_stiffness_Npm},
       {"installed_damping_Nspm", s.installed_damping_Nspm},
       {"installed_stiffness_Npm", s.installed_stiffness_Npm},
       {"step_m", s.step.height_m},
       {"duration_s", s.step.duration_s},
       {"dt_s", s.step.time_step_s},
       {"samples", s.samples},
       {"peak_fc_N", s.summary.peak_fc_N},
       {"time_of_peak_fc_s", s.summary.time_of_peak_fc_s},
       {"rel_match_error", s.summary.rel_match_error},
       {"acc_match_error", s.summary.acc_match_error}};
  if (!s.csv_path.empty()) j["csv"] = s.csv_path;
}

void from_json(const Json& j, SimulateOutput& s) {
  s.controller = j.at("controller").get<std::string>();
  s.reference_damping_Nspm = Num(j, "reference_damping_Nspm");
  s.reference_stiffness_Npm = Num(j, "reference_stiffness_Npm");
  s.installed_damping_Nspm = Num(j, "installed_damping_Nspm");
  s.installed_stiffness_Npm = Num(j, "installed_stiffness_Npm");
  s.step = {Num(j, "step_m"), Num(j, "duration_s"), Num(j, "dt_s")};
  s.samples = j.at("samples").get<std::size_t>();
  s.summary = {Num(j, "peak_fc_N"), Num(j, "time_of_peak_fc_s"), Num(j, "rel_match_error"), Num(j, "acc_match_error")};
  s.csv_path = Get(j, "csv", std::string());
}

void WriteText(const SimulateOutput& s, const TextOptions&, std::ostream& out) {
  out << "Road step " << ToText(s.step.height_m) << " m, " << ToText(s.step.duration_s)
      << " s at dt = " << ToText(s.step.time_step_s) << " s (" << s.samples << " samples)\n";
  out << "Emulating B̄ = " << ToText(s.reference_damping_Nspm) << " N·s/m, K̄ = " << ToText(s.reference_stiffness_Npm)
      << " N/m on the car with Bs = " << ToText(s.installed_damping_Nspm)
      << " N·s/m, Ks = " << ToText(s.installed_stiffness_Npm) << " N/m installed (" << s.controller << " controller)\n";
  PrintTable(out, {"quantity", "value"},
             {{"peak |F_c| [N]", ToText(s.summary.peak_fc_N)},
              {"time of peak [s]", ToText(s.summary.time_of_peak_fc_s)},
              {"rel matching error [%]", ToText(100.0 * s.summary.rel_match_error, 4)},
              {"acc matching error [%]", ToText(100.0 * s.summary.acc_match_error, 4)}});
  if (!s.csv_path.empty()) out << "Time series written to " << s.csv_path << '\n';
}

void WriteStepResponseCsv(const sim::StepResponse& r, std::ostream& out) {
  out << kSimulateCsvHeader << '\n';
  for (std::size_t k = 0; k < r.t_s.size(); ++k) {
    out << FormatNumber(r.t_s[k]) << ',' << FormatNumber(r.zr_m[k]) << ',' << FormatNumber(r.rel_m[k]) << ','
        << FormatNumber(r.acc_mps2[k]) << ',' << FormatNumber(r.fc_N[k]) << ',' << FormatNumber(r.rel_ref_m[k]) << ','
        << FormatNumber(r.acc_ref_mps2[k]) << '\n';
  }
}

}  // namespace dampsel::report
