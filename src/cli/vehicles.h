#pragma once

#include <ostream>
#include <string>

#include "cli/common.h"

namespace dampsel::cli {

/// `dampsel vehicles [NAME]`: the shipped vehicle presets (db/vehicles), with
/// the natural frequency and damping ratio of each corner's body and
/// wheel-hop modes (installed damper); NAME: that one in full, with what its
/// file says of its sources, reduction and caveats.
struct VehiclesOptions {
  std::string name;  // one preset, described in full; empty: the table of all
  bool json = false;
};

Command SetupVehicles(CLI::App& parent, VehiclesOptions* options);
int RunVehicles(const VehiclesOptions& options, std::ostream& out);

}  // namespace dampsel::cli
