// The results of `dampsel comfort` (a measured acceleration record) and of
// `dampsel vehicles` (the presets), with their text and JSON
// (report/output.h).
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "model/vehicle_preset.h"
#include "report/json.h"
#include "report/output.h"
#include "ride/measured.h"

namespace dampsel::report {

struct ComfortOutput {
  std::string file, column, time_column;  ///< time_column empty for --sample-rate
  ride::MeasuredComfort comfort;
};

void to_json(Json& j, const ComfortOutput& c);
void from_json(const Json& j, ComfortOutput& c);
void WriteText(const ComfortOutput& c, const TextOptions& text, std::ostream& out);

/// Each preset with its natural modes (model::NaturalModes).
struct VehiclesOutput {
  std::vector<model::VehiclePreset> presets;
  bool in_full = false;  // text: each preset described in full (dampsel vehicles NAME), not a table row
};

void to_json(Json& j, const VehiclesOutput& v);  // a list of objects with name
void from_json(const Json& j, VehiclesOutput& v);
void WriteText(const VehiclesOutput& v, const TextOptions& text, std::ostream& out);

}  // namespace dampsel::report
