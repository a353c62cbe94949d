#pragma once

#include <cmath>
#include <cstdint>
#include <ostream>
#include <string>

#include "cli/catalogue_access.h"
#include "cli/common.h"
#include "cli/vehicle_options.h"

namespace dampsel::cli {

/// `dampsel emulate`: one emulation of the paper's experiment. The test
/// vehicle (its installed Bs, Ks) emulates a catalogue damper or a linear
/// reference on one road; reports the emulation errors and the actuator's
/// demand, and whether this rig can emulate it.
struct EmulateOptions {
  VehicleOptions vehicle;
  DamperChoice damper;
  double linear_stiffness_Npm = NAN;  // K̄ of the reference (NaN: the installed Ks)
  double motion_ratio = 1.0;
  std::string road = "iso8608:C";
  double speed_mps = 20.0, duration_s = 60.0, dt_s = 1e-3;
  uint64_t seed = 1;
  std::string controller = "two-dof";
  verify::ActuatorLimits actuator;  // --force-limit, --power-limit, --actuator-bandwidth
  double sensor_noise = 0.0;
  double lead_ratio = NAN;  // two-dof: N of the lead (τs + 1)/(τs/N + 1); NaN: chosen (EmulationController)
  // two-dof: what the controller assumes, to study an error in it (NaN: the
  // vehicle's Bs and the actuator's bandwidth), and the feedback's gain.
  double assumed_damping_Nspm = NAN, assumed_bandwidth_hz = NAN;
  double feedback_gain = NAN;  // NaN: 1
  bool json = false;
  std::string csv_path;
  std::string html;  // the report with the time traces
};

Command SetupEmulate(CLI::App& parent, EmulateOptions* options);
int RunEmulate(const EmulateOptions& options, std::ostream& out);

}  // namespace dampsel::cli
