// Vehicle parameters for every command: the paper's car by default, a
// vehicle file (TOML, see schemas/vehicle.md), then individual flags, each
// overriding the one before.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "model/quarter_car.h"

namespace dampsel::cli {

struct VehicleOptions {
  std::string file;                       // --vehicle FILE
  model::QuarterCar flags;                // values bound to the flags
  std::vector<const CLI::Option*> given;  // one per field, in field order
};

/// Adds --vehicle and one --<field-name> flag per QuarterCar field.
void AddVehicleOptions(CLI::App* app, VehicleOptions* options);

/// Defaults ← file ← flags, then Validate(). Throws std::invalid_argument
/// naming the file and line, or the flag, that broke a rule.
model::QuarterCar ResolveVehicle(const VehicleOptions& options);

/// Reads a vehicle file on top of `base`. Keys are QuarterCar field names,
/// at the top level or in a [vehicle] table.
model::QuarterCar ReadVehicleFile(const std::string& path, model::QuarterCar base);

}  // namespace dampsel::cli
