#include "cli/emulate.h"

#include <stdexcept>

#include "common/output_file.h"
#include "control/impedance.h"
#include "report/emulate_output.h"
#include "report/emulation_report.h"
#include "report/html.h"
#include "verify/emulation.h"

namespace dampsel::cli {
Command SetupEmulate(CLI::App& parent, EmulateOptions* o) {
  CLI::App* app = parent.add_subcommand(
      "emulate", "The test vehicle emulates one damper on one road: emulation errors and the actuator's demand");
  AddVehicleOptions(app, &o->vehicle);
  AddDamperChoiceOptions(app, &o->damper);
  Finite(app->add_option("--linear-stiffness", o->linear_stiffness_Npm,
                         "Reference stiffness K̄ at the wheel [N/m] (default: the installed spring)"),
         Range::kPositive);
  AddMotionRatioOption(app, &o->vehicle, &o->motion_ratio);
  app->add_option("--road", o->road, "iso8608:A-H | step:H | bump:H,L | sweep:A,F0,F1 | file:PATH")
      ->capture_default_str();
  Finite(app->add_option("--speed", o->speed_mps, "Vehicle speed [m/s]"), Range::kPositive)->capture_default_str();
  Finite(app->add_option("--duration", o->duration_s, "Emulated time [s]"), Range::kPositive)->capture_default_str();
  Finite(app->add_option("--dt", o->dt_s, "Sample time of the road and the traces [s]"), Range::kPositive)
      ->capture_default_str();
  NotNegative(app->add_option("--seed", o->seed, "Seed of the random road and of the sensor noise"))
      ->capture_default_str();
  app->add_option("--controller", o->controller,
                  "two-dof (the paper's feedback plus a feedforward of the reference's force) | paper (the paper's H2 "
                  "feedback alone)")
      ->check(CLI::IsMember({"two-dof", "paper"}))
      ->capture_default_str();
  AddActuatorOptions(app, &o->actuator);
  Finite(app->add_option("--lead-ratio", o->lead_ratio,
                         "two-dof: the lead (τs + 1)/(τs/N + 1) over the actuator lag raises its bandwidth N-fold "
                         "(1: no lead; default: the largest of 16, 12, 8, 6, 4, 3, 2, 1 whose command the force limit "
                         "clips in at most 0.1 % of the samples)"),
         Range::kAtLeastOne);
  Finite(app->add_option("--assumed-damping", o->assumed_damping_Nspm,
                         "two-dof: the installed damping Bs the feedforward's velocity estimate assumes [N·s/m at the "
                         "wheel] (default: the vehicle's), to see what an error in it costs"),
         Range::kPositive);
  Finite(app->add_option("--assumed-bandwidth", o->assumed_bandwidth_hz,
                         "two-dof: the actuator bandwidth the lead compensates [Hz] (default: --actuator-bandwidth), "
                         "to see what an error in it costs"),
         Range::kPositive);
  Finite(
      app->add_option("--feedback-gain", o->feedback_gain,
                      "two-dof: the paper's feedback F(s) scaled by this (default 1; 0: the feedforward alone); lower "
                      "passes less sensor noise but corrects less of an error in the assumptions"),
      Range::kNonNegative);
  Finite(app->add_option("--sensor-noise", o->sensor_noise,
                         "White noise on the measured rel and f_r, as a fraction of each one's r.m.s."),
         Range::kFraction)
      ->capture_default_str();
  app->add_flag("--json", o->json, "JSON output");
  WritableFile(app->add_option("--csv", o->csv_path, "Write the traces to FILE"));
  WritableFile(
      app->add_option("--html", o->html,
                      "Also write the report (inputs, errors, demand, time traces) as one self-contained HTML file"));
  return {app, [o](std::ostream& out) { return RunEmulate(*o, out); }};
}

int RunEmulate(const EmulateOptions& o, std::ostream& out) {
  sim::RideVehicle v;
  v.car = ResolveVehicle(o.vehicle);
  RequireInstalledDamper(v.car,
                         "the test vehicle's controller is designed on its installed damper (I1 = 1/(s·Bs + Ks), eq. "
                         "23), and the two-dof one estimates the velocity through it");
  v.motion_ratio = ResolveMotionRatio(o.vehicle, o.motion_ratio);
  v.Validate();
  if (!std::isnan(o.linear_stiffness_Npm) && std::isnan(o.damper.linear_damping_Nspm)) {
    throw std::invalid_argument("--linear-stiffness goes with --linear-damping (a catalogue damper has no spring)");
  }
  if (o.controller == "paper") {
    RefuseGiven({{"--lead-ratio", o.lead_ratio},
                 {"--assumed-damping", o.assumed_damping_Nspm},
                 {"--assumed-bandwidth", o.assumed_bandwidth_hz},
                 {"--feedback-gain", o.feedback_gain}},
                "the two-dof controller; --controller paper is the paper's H2 feedback alone, with no feedforward");
  }
  const road::RoadSpec spec = road::RoadSpec::Parse(o.road);
  const road::SamplingOptions sampling{o.speed_mps, o.duration_s, o.dt_s};
  sampling.Validate();
  const ChosenDamper chosen = ChooseDamper(o.damper);
  verify::EmulationOptions eo;
  eo.actuator = o.actuator;
  eo.sensor_noise_fraction = o.sensor_noise;
  eo.noise_seed = o.seed + 1;
  eo.reference_stiffness_Npm = o.linear_stiffness_Npm;
  eo.Validate();
  // As in the paper: the feedback is designed once, on the nominal plant.
  const control::ImpedanceDesign design =
      control::DesignImpedanceController(v.car, control::ImpedanceReference::Scaled(v.car, 1.0, 1.0));
  if (!design.synthesis.IsSolutionUsable()) {
    // The car's values are what failed it: an input error (exit 2), as in design.
    throw std::invalid_argument("the paper's feedback, designed once on the nominal plant: " +
                                control::DesignFailure(v.car, design));
  }
  verify::EmulationController controller;
  controller.kind = sim::ParseControllerKind(o.controller);
  const double feedback_gain = std::isnan(o.feedback_gain) ? 1.0 : o.feedback_gain;
  controller.feedback = lti::Scaled(design.synthesis.controller, feedback_gain);
  if (!std::isnan(o.lead_ratio)) {
    controller.lead_ratios = {o.lead_ratio};
  }
  controller.feedforward.installed_damping_Nspm = o.assumed_damping_Nspm;
  if (!(o.actuator.bandwidth_hz > 0.0)) {
    RefuseGiven({{"--lead-ratio", o.lead_ratio}, {"--assumed-bandwidth", o.assumed_bandwidth_hz}},
                "an actuator lag, which the ideal actuator (--actuator-bandwidth 0) does not have");
  }
  if (!std::isnan(o.assumed_bandwidth_hz)) {
    controller.feedforward.actuator_time_constant_s =
        verify::ActuatorLimits{0.0, 0.0, o.assumed_bandwidth_hz}.time_constant_s();
  }
  const road::RoadSignal road = spec.Generate(sampling, o.seed);
  report::EmulateOutput output;
  output.vehicle_caveat = VehicleCaveat(o.vehicle, v.car);
  output.emulation = verify::Emulate(v, chosen.force, controller, road, eo);
  const verify::EmulationResult& e = output.emulation;
  if (!o.csv_path.empty()) {
    WriteOutputFile("--csv", o.csv_path, [&](std::ostream& f) { report::WriteEmulationSeriesCsv(road, e, f); });
  }
  const double kbar = eo.reference_stiffness(v.car);
  if (!o.html.empty()) {
    report::EmulationReportInputs in;
    in.title = chosen.description + " on " + spec.ToString() + " at " + ToText(o.speed_mps) + " m/s";
    in.rows = {
        {"damper", chosen.description},
        {"reference stiffness K̄ [N/m]", ToText(kbar)},
        {"road", spec.ToString() + ", seed " + std::to_string(o.seed)},
        {"speed [m/s]", ToText(o.speed_mps)},
        {"duration [s]", ToText(o.duration_s)},
        {"test vehicle", "Ms " + ToText(v.car.sprung_mass_kg) + " kg, Mus " + ToText(v.car.unsprung_mass_kg) +
                             " kg, Bs " + ToText(v.car.suspension_damping_Nspm) + " N·s/m, Ks " +
                             ToText(v.car.suspension_stiffness_Npm) + " N/m installed"},
        {"controller", o.controller + (controller.kind == sim::ControllerKind::kTwoDof
                                           ? ", assuming Bs = " + ToText(controller.feedforward.damping_Nspm(v.car)) +
                                                 " N·s/m, feedback gain " + ToText(feedback_gain)
                                           : std::string())},
        {"actuator", DescribeActuator(o.actuator)},
        {"sensor noise", ToText(o.sensor_noise)},
        {"dampsel version", DAMPSEL_VERSION}};
    in.force_limit_N = o.actuator.force_limit_N;
    WriteOutputFile("--html", o.html, [&](std::ostream& f) { report::WriteEmulationHtml(e, in, f); });
  }

  output.damper = chosen.description;
  output.road = spec.ToString();
  if (spec.kind == road::RoadSpec::Kind::kIso8608 || o.sensor_noise > 0.0) output.seed = o.seed;
  output.reference_stiffness_Npm = kbar;
  output.speed_mps = o.speed_mps;
  output.duration_s = o.duration_s;
  output.installed_damping_Nspm = v.car.suspension_damping_Nspm;
  output.installed_stiffness_Npm = v.car.suspension_stiffness_Npm;
  output.actuator = eo.actuator;
  output.assumed_damping_Nspm = controller.feedforward.damping_Nspm(v.car);
  output.assumed_bandwidth_hz = std::isnan(o.assumed_bandwidth_hz) ? o.actuator.bandwidth_hz : o.assumed_bandwidth_hz;
  output.feedback_gain = feedback_gain;
  output.sensor_noise = o.sensor_noise;
  output.csv_path = o.csv_path;
  output.html_path = o.html;
  output.emulation.emulated = output.emulation.reference = {};  // written above; not part of the output
  report::Write(output, report::FormatOf(o.json), out);
  return kExitOk;
}

}  // namespace dampsel::cli
