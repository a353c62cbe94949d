#include "cli/vehicles.h"

#include <cmath>

#include "cli/vehicle_options.h"
#include "report/comfort_output.h"

namespace dampsel::cli {

Command SetupVehicles(CLI::App& parent, VehiclesOptions* o) {
  CLI::App* app =
      parent.add_subcommand("vehicles", "The vehicle presets for --vehicle NAME, with their body and wheel-hop modes");
  app->add_flag("--json", o->json, "JSON output: a list of objects with name");
  return {app, [o](std::ostream& out) { return RunVehicles(*o, out); }};
}

int RunVehicles(const VehiclesOptions& o, std::ostream& out) {
  report::Write(report::VehiclesOutput{ListVehiclePresets()}, report::FormatOf(o.json), out);
  return kExitOk;
}

}  // namespace dampsel::cli
