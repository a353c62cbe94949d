// Vehicle files (TOML, schemas/vehicle.md), read through the same code as
// job files (cli/common.h ForEachConfigKey). The reader takes a path, so
// each input is written to a file of this process first.
#include <unistd.h>

#include <fstream>
#include <stdexcept>

#include "cli/vehicle_options.h"
#include "fuzz.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  using namespace dampsel;
  static const std::string path = "/tmp/dampsel-fuzz-" + std::to_string(getpid()) + ".toml";
  std::ofstream(path, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  try {
    const model::QuarterCar car = cli::ReadVehicleFile(path, model::QuarterCar{});
    try {
      car.Validate();
    } catch (const std::invalid_argument&) {
      fuzz::Require(false, "an accepted vehicle is valid");
    }
    // The [preset] table as --vehicle FILE reads it: the motion ratio and the placeholders.
    cli::VehicleOptions options;
    options.file = path;
    fuzz::Require(cli::ResolveMotionRatio(options, 1.0) > 0.0, "an accepted motion ratio is > 0");
    const std::string caveat = cli::VehicleCaveat(options, car);
    fuzz::Require(caveat.empty() || caveat.find("placeholder") != std::string::npos ||
                      caveat.find(" of road and race vehicles: check ") != std::string::npos,
                  "a caveat names placeholders or the range a value is outside");
  } catch (const std::invalid_argument& e) {
    fuzz::RequireMessage(e.what(), path);
  }
  return 0;
}
