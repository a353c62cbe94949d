#include "cli/simulate.h"

#include <fstream>
#include <stdexcept>

#include "control/impedance.h"
#include "report/json.h"

namespace dampsel::cli {
namespace {

void WriteCsv(const std::string& path, const sim::StepResponse& r) {
  std::ofstream f(path);
  if (!f) throw std::invalid_argument("--csv: cannot open '" + path + "' for writing");
  f << kSimulateCsvHeader << '\n';
  for (std::size_t k = 0; k < r.t_s.size(); ++k) {
    f << report::FormatNumber(r.t_s[k]) << ',' << report::FormatNumber(r.zr_m[k]) << ','
      << report::FormatNumber(r.rel_m[k]) << ',' << report::FormatNumber(r.acc_mps2[k]) << ','
      << report::FormatNumber(r.fc_N[k]) << ',' << report::FormatNumber(r.rel_ref_m[k]) << ','
      << report::FormatNumber(r.acc_ref_mps2[k]) << '\n';
  }
  if (!f.flush()) throw std::runtime_error("--csv: writing '" + path + "' failed");
}

}  // namespace

Command SetupSimulate(CLI::App& parent, SimulateOptions* o) {
  CLI::App* app =
      parent.add_subcommand("simulate", "Road-step response of the emulation loop against the equivalent passive car");
  AddVehicleOptions(app, &o->vehicle);
  Finite(app->add_option("--damping-scale", o->damping_scale, "Reference damping B̄/Bs to emulate"))
      ->capture_default_str();
  Finite(app->add_option("--stiffness-scale", o->stiffness_scale, "Reference stiffness K̄/Ks to emulate"))
      ->capture_default_str();
  Finite(app->add_option("--step", o->step.height_m, "Road step height [m] at t = 0"))->capture_default_str();
  Finite(app->add_option("--duration", o->step.duration_s, "Simulated time [s]"))->capture_default_str();
  Finite(app->add_option("--dt", o->step.time_step_s, "Sample time [s] (the discretization is exact)"))
      ->capture_default_str();
  app->add_option("--controller", o->controller,
                  "paper (the paper's H2 feedback) | two-dof (plus a feedforward of the reference's force)")
      ->check(CLI::IsMember({"paper", "two-dof"}))
      ->capture_default_str();
  app->add_option("--csv", o->csv_path, "Write the time series to FILE");
  app->add_flag("--json", o->json, "Print the summary as JSON");
  return {app, [o](std::ostream& out) { return RunSimulate(*o, out); }};
}

int RunSimulate(const SimulateOptions& o, std::ostream& out) {
  const model::QuarterCar car = ResolveVehicle(o.vehicle);
  o.step.Validate();
  const control::ImpedanceReference ref = control::ImpedanceReference::Scaled(car, o.damping_scale, o.stiffness_scale);
  // As in the paper: the controller is designed once, on the nominal plant.
  const control::ImpedanceDesign design =
      control::DesignImpedanceController(car, control::ImpedanceReference::Scaled(car, 1.0, 1.0));
  if (!design.synthesis.IsSolutionUsable()) {
    throw std::runtime_error("H2 design on the nominal plant failed: " + design.synthesis.message);
  }
  sim::LoopOptions loop;
  loop.kind = sim::ParseControllerKind(o.controller);
  const sim::StepResponse r = sim::SimulateStep(car, ref, design.synthesis.controller, o.step, loop);
  const sim::StepSummary s = sim::Summarize(r);
  if (!o.csv_path.empty()) WriteCsv(o.csv_path, r);

  if (o.json) {
    Json j = {{"controller", o.controller},
              {"reference_damping_Nspm", ref.damping_Nspm},
              {"reference_stiffness_Npm", ref.stiffness_Npm},
              {"step_m", o.step.height_m},
              {"duration_s", o.step.duration_s},
              {"dt_s", o.step.time_step_s},
              {"samples", r.t_s.size()},
              {"peak_fc_N", s.peak_fc_N},
              {"time_of_peak_fc_s", s.time_of_peak_fc_s},
              {"rel_match_error", s.rel_match_error},
              {"acc_match_error", s.acc_match_error}};
    if (!o.csv_path.empty()) j["csv"] = o.csv_path;
    out << j.dump() << '\n';
    return kExitOk;
  }
  out << "Road step " << ToText(o.step.height_m) << " m, " << ToText(o.step.duration_s)
      << " s at dt = " << ToText(o.step.time_step_s) << " s (" << r.t_s.size() << " samples)\n";
  out << "Emulating B̄ = " << ToText(ref.damping_Nspm) << " N·s/m, K̄ = " << ToText(ref.stiffness_Npm)
      << " N/m on the car with Bs = " << ToText(car.suspension_damping_Nspm)
      << " N·s/m, Ks = " << ToText(car.suspension_stiffness_Npm) << " N/m installed\n";
  PrintTable(out, {"quantity", "value"},
             {{"peak |F_c| [N]", ToText(s.peak_fc_N)},
              {"time of peak [s]", ToText(s.time_of_peak_fc_s)},
              {"rel matching error [%]", ToText(100.0 * s.rel_match_error, 4)},
              {"acc matching error [%]", ToText(100.0 * s.acc_match_error, 4)}});
  if (!o.csv_path.empty()) out << "Time series written to " << o.csv_path << '\n';
  return kExitOk;
}

}  // namespace dampsel::cli
