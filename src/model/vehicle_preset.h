// A shipped vehicle (db/vehicles/NAME.toml): a quarter-car corner at the
// wheel, the damper's motion ratio and the provenance of its parameters.
#pragma once

#include <string>
#include <vector>

#include "model/quarter_car.h"

namespace dampsel::model {

struct VehiclePreset {
  std::string name, path, title, source, licence;
  QuarterCar car;
  double motion_ratio = 1.0;  // damper travel per wheel travel, for --motion-ratio ([preset] motion_ratio)
  /// QuarterCar field names whose values are placeholders in the source,
  /// not vehicle data ([preset] placeholders); the file says why.
  std::vector<std::string> placeholders;
  /// The file's leading comment, "# " taken off each line: where the values
  /// come from, how they were reduced to a corner, and their caveats.
  std::string notes;
};

}  // namespace dampsel::model
