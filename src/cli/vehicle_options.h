// Vehicle parameters for every command: the paper's car by default, a
// vehicle file (TOML, see schemas/vehicle.md), then individual flags, each
// overriding the one before.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "model/quarter_car.h"
#include "model/vehicle_preset.h"
#include "verify/emulation.h"

namespace dampsel::cli {

struct VehicleOptions {
  std::string file;                                // --vehicle FILE or preset name
  model::QuarterCar flags;                         // values bound to the flags
  std::vector<const CLI::Option*> given;           // one per field, in field order
  const CLI::Option* motion_ratio_flag = nullptr;  // AddMotionRatioOption
};

/// Adds --vehicle and one --<field-name> flag per QuarterCar field.
void AddVehicleOptions(CLI::App* app, VehicleOptions* options);

/// Defaults ← file ← flags, then Validate(). Throws std::invalid_argument
/// naming the file and line, or the flag, that broke a rule.
model::QuarterCar ResolveVehicle(const VehicleOptions& options);

/// Throws std::invalid_argument, naming the field and `why`, when the car has
/// no installed damper (Bs = 0) and the command needs one.
void RequireInstalledDamper(const model::QuarterCar& car, const std::string& why);
/// design's and simulate's `why`.
inline constexpr const char* kDesignNeedsInstalledDamper =
    "the controller is designed on the reference I1 = 1/(s·B̄ + K̄) with B̄ a multiple of Bs (eq. 23), which needs Bs > 0";

/// Adds --motion-ratio (damper travel per wheel travel) bound to `value`,
/// for commands that put a catalogue damper on the car.
void AddMotionRatioOption(CLI::App* app, VehicleOptions* vehicle, double* value);

/// The damper's motion ratio: --motion-ratio when given, else the vehicle
/// file's [preset] motion_ratio (a preset whose rates are along a strut),
/// else 1 (rates at the wheel).
double ResolveMotionRatio(const VehicleOptions& vehicle, double flag_value);

/// --force-limit, --power-limit and --actuator-bandwidth: the test rig's actuator (emulate, rank --verify).
void AddActuatorOptions(CLI::App* app, verify::ActuatorLimits* actuator);
/// "2000 N, 2000 W, 50 Hz", for a report's settings.
std::string DescribeActuator(const verify::ActuatorLimits& actuator);

/// Reads a vehicle file on top of `base`. Keys are QuarterCar field names,
/// at the top level or in a [vehicle] table; a [preset] table describes it.
model::QuarterCar ReadVehicleFile(const std::string& path, const model::QuarterCar& base);

/// A shipped vehicle (db/vehicles/NAME.toml): its car and its [preset]
/// table (title, source, licence).
using model::VehiclePreset;
/// Every preset, by name.
std::vector<VehiclePreset> ListVehiclePresets();
/// A vehicle file read as a preset is (its [preset] table, its leading
/// comment), named by its path, for `dampsel vehicles FILE`.
VehiclePreset DescribeVehicleFile(const std::string& path);
/// The line every output on this vehicle carries when its preset (or file)
/// flags values as placeholders ([preset] placeholders) that no flag
/// overrides, or `car` (the resolved vehicle) is outside the ranges of road
/// and race vehicles (model::OutsideVehicleRanges); empty otherwise.
std::string VehicleCaveat(const VehicleOptions& options, const model::QuarterCar& car);
/// The file --vehicle names: an existing file, else the preset of that
/// name; throws std::invalid_argument listing the presets otherwise.
std::string VehicleFileOf(const std::string& file_or_preset);
/// The presets' names, comma-separated, for messages.
std::string PresetNames();

}  // namespace dampsel::cli
