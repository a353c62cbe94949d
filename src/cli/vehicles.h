#pragma once

#include <ostream>

#include "cli/common.h"

namespace dampsel::cli {

/// `dampsel vehicles`: the shipped vehicle presets (db/vehicles), with the
/// natural frequency and damping ratio of each corner's body and wheel-hop
/// modes (installed damper).
struct VehiclesOptions {
  bool json = false;
};

Command SetupVehicles(CLI::App& parent, VehiclesOptions* options);
int RunVehicles(const VehiclesOptions& options, std::ostream& out);

}  // namespace dampsel::cli
