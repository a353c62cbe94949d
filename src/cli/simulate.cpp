#include "cli/simulate.h"

#include <stdexcept>

#include "common/output_file.h"
#include "control/impedance.h"
#include "report/simulate_output.h"

namespace dampsel::cli {
Command SetupSimulate(CLI::App& parent, SimulateOptions* o) {
  CLI::App* app =
      parent.add_subcommand("simulate", "Road-step response of the emulation loop against the equivalent passive car");
  AddVehicleOptions(app, &o->vehicle);
  Finite(app->add_option("--damping-scale", o->damping_scale, "Reference damping B̄/Bs to emulate"), Range::kPositive)
      ->capture_default_str();
  Finite(app->add_option("--stiffness-scale", o->stiffness_scale, "Reference stiffness K̄/Ks to emulate"),
         Range::kPositive)
      ->capture_default_str();
  Finite(app->add_option("--step", o->step.height_m, "Road step height [m] at t = 0"))->capture_default_str();
  Finite(app->add_option("--duration", o->step.duration_s, "Simulated time [s]"), Range::kPositive)
      ->capture_default_str();
  Finite(app->add_option("--dt", o->step.time_step_s, "Sample time [s] (the discretization is exact)"),
         Range::kPositive)
      ->capture_default_str();
  app->add_option("--controller", o->controller,
                  "paper (the paper's H2 feedback) | two-dof (plus a feedforward of the reference's force)")
      ->check(CLI::IsMember({"paper", "two-dof"}))
      ->capture_default_str();
  WritableFile(app->add_option("--csv", o->csv_path, "Write the time series to FILE"));
  app->add_flag("--json", o->json, "Print the summary as JSON");
  return {app, [o](std::ostream& out) { return RunSimulate(*o, out); }};
}

int RunSimulate(const SimulateOptions& o, std::ostream& out) {
  const model::QuarterCar car = ResolveVehicle(o.vehicle);
  RequireInstalledDamper(car, kDesignNeedsInstalledDamper);
  o.step.Validate();
  const control::ImpedanceReference ref = control::ImpedanceReference::Scaled(car, o.damping_scale, o.stiffness_scale);
  // As in the paper: the controller is designed once, on the nominal plant.
  const control::ImpedanceDesign design =
      control::DesignImpedanceController(car, control::ImpedanceReference::Scaled(car, 1.0, 1.0));
  if (!design.synthesis.IsSolutionUsable()) {
    // The car's values are what failed it: an input error (exit 2), as in design.
    throw std::invalid_argument("the paper's feedback, designed once on the nominal plant: " +
                                control::DesignFailure(car, design));
  }
  sim::LoopOptions loop;
  loop.kind = sim::ParseControllerKind(o.controller);
  const sim::StepResponse r = sim::SimulateStep(car, ref, design.synthesis.controller, o.step, loop);
  if (!o.csv_path.empty()) {
    WriteOutputFile("--csv", o.csv_path, [&r](std::ostream& f) { report::WriteStepResponseCsv(r, f); });
  }
  report::SimulateOutput result;
  result.controller = o.controller;
  result.reference_damping_Nspm = ref.damping_Nspm;
  result.reference_stiffness_Npm = ref.stiffness_Npm;
  result.installed_damping_Nspm = car.suspension_damping_Nspm;
  result.installed_stiffness_Npm = car.suspension_stiffness_Npm;
  result.step = o.step;
  result.samples = r.t_s.size();
  result.summary = sim::Summarize(r);
  result.csv_path = o.csv_path;
  report::Write(result, report::FormatOf(o.json), out);
  return kExitOk;
}

}  // namespace dampsel::cli
