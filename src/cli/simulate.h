#pragma once

#include <ostream>
#include <string>

#include "cli/common.h"
#include "cli/vehicle_options.h"
#include "sim/closed_loop.h"

namespace dampsel::cli {

/// `dampsel simulate`: the paper's step test for one reference.
struct SimulateOptions {
  VehicleOptions vehicle;
  double damping_scale = 1.0;
  double stiffness_scale = 1.0;
  sim::StepOptions step;
  std::string controller = "paper";  // paper | two-dof (ideal actuator: the paper's loop has none)
  std::string csv_path;
  bool json = false;
};

Command SetupSimulate(CLI::App& parent, SimulateOptions* options);
int RunSimulate(const SimulateOptions& options, std::ostream& out);

/// The exact CSV header of `simulate --csv`.

}  // namespace dampsel::cli
