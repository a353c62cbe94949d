#include "cli/vehicles.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <utility>

#include "cli/vehicle_options.h"
#include "report/comfort_output.h"

namespace dampsel::cli {

Command SetupVehicles(CLI::App& parent, VehiclesOptions* o) {
  CLI::App* app =
      parent.add_subcommand("vehicles", "The vehicle presets for --vehicle NAME, with their body and wheel-hop modes");
  app->add_option("NAME", o->name,
                  "One preset, or a vehicle file (as --vehicle takes it), in full: its parameters, modes, whether it "
                  "is inside the ranges of road and race vehicles, and what its file says of its sources, reduction "
                  "and caveats");
  app->add_flag("--json", o->json, "JSON output: a list of objects with name (of one, with NAME)");
  return {app, [o](std::ostream& out) { return RunVehicles(*o, out); }};
}

int RunVehicles(const VehiclesOptions& o, std::ostream& out) {
  // A file first, as --vehicle takes it (and then no preset file is read).
  const bool file = !o.name.empty() && std::filesystem::is_regular_file(o.name);
  std::vector<model::VehiclePreset> presets = file ? std::vector{DescribeVehicleFile(o.name)} : ListVehiclePresets();
  if (!o.name.empty() && !file) {
    const auto it =
        std::find_if(presets.begin(), presets.end(), [&](const model::VehiclePreset& p) { return p.name == o.name; });
    if (it == presets.end())
      throw std::invalid_argument("NAME: no vehicle preset or file '" + o.name + "' (presets: " + PresetNames() + ")");
    presets = {*it};
  }
  report::Write(report::VehiclesOutput{std::move(presets), !o.name.empty()}, report::FormatOf(o.json), out);
  return kExitOk;
}

}  // namespace dampsel::cli
