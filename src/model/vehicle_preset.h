// A shipped vehicle (db/vehicles/NAME.toml): a quarter-car corner at the
// wheel, the damper's motion ratio and the provenance of its parameters.
#pragma once

#include <string>

#include "model/quarter_car.h"

namespace dampsel::model {

struct VehiclePreset {
  std::string name, path, title, source, licence;
  QuarterCar car;
  double motion_ratio = 1.0;  // damper travel per wheel travel, for --motion-ratio ([preset] motion_ratio)
};

}  // namespace dampsel::model
