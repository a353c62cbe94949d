#include "cli/vehicle_options.h"

#include <cmath>
#include <fstream>
#include <stdexcept>

#include "cli/common.h"

namespace dampsel::cli {
namespace {

std::string FlagName(const char* field) {
  std::string s = field;
  for (char& c : s) c = c == '_' ? '-' : c;
  return "--" + s;
}

}  // namespace

void AddVehicleOptions(CLI::App* app, VehicleOptions* options) {
  app->add_option("--vehicle", options->file,
                  "Vehicle file (TOML, keys as the flags below with '_'; see schemas/vehicle.md)")
      ->check(CLI::ExistingFile)
      ->group("Vehicle");
  options->given.clear();
  for (auto* f = model::QuarterCarFieldsBegin(); f != model::QuarterCarFieldsEnd(); ++f) {
    CLI::Option* opt =
        app->add_option(FlagName(f->name), options->flags.*(f->member), f->description)->group("Vehicle");
    options->given.push_back(Finite(opt));
  }
}

model::QuarterCar ReadVehicleFile(const std::string& path, model::QuarterCar car) {
  ForEachConfigKey(path, "vehicle file", "vehicle", [&](const CLI::ConfigItem& item, const std::string& where) {
    const model::QuarterCarField* field = nullptr;
    for (auto* f = model::QuarterCarFieldsBegin(); f != model::QuarterCarFieldsEnd(); ++f) {
      if (item.name == f->name) field = f;
    }
    if (field == nullptr) throw std::invalid_argument(where + ": unknown key '" + item.name + "'");
    if (item.inputs.size() != 1) throw std::invalid_argument(where + ": " + item.name + " must be one number");
    const auto v = ParseDouble(item.inputs[0]);
    if (!v)
      throw std::invalid_argument(where + ": " + item.name + " = '" + item.inputs[0] + "' is not a finite number");
    car.*(field->member) = *v;
    try {
      car.Validate();
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(where + ": " + e.what());
    }
  });
  return car;
}

model::QuarterCar ResolveVehicle(const VehicleOptions& options) {
  model::QuarterCar car;
  if (!options.file.empty()) car = ReadVehicleFile(options.file, car);
  std::size_t i = 0;
  for (auto* f = model::QuarterCarFieldsBegin(); f != model::QuarterCarFieldsEnd(); ++f, ++i) {
    if (i >= options.given.size() || options.given[i]->count() == 0) continue;
    car.*(f->member) = options.flags.*(f->member);
    try {
      car.Validate();
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(FlagName(f->name) + ": " + e.what());
    }
  }
  car.Validate();
  return car;
}

}  // namespace dampsel::cli
