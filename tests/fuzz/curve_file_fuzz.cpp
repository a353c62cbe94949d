// Curve files in every layout (catalogue/curve_file.h). The first byte picks
// the layout (bits 0-5; bit 6: --row r, for a chrono-models-csv table; bit 7:
// velocities in mm/s), the second the repair rules; the rest is the file.
#include <stdexcept>

#include "catalogue/curve_file.h"
#include "fuzz.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  using namespace dampsel;
  if (size < 2) return 0;
  catalogue::CurveFileOptions options;
  const catalogue::CurveFormat formats[] = {catalogue::CurveFormat::kAuto,     catalogue::CurveFormat::kTwoColumn,
                                            catalogue::CurveFormat::kWide,     catalogue::CurveFormat::kLong,
                                            catalogue::CurveFormat::kJson,     catalogue::CurveFormat::kChronoJson,
                                            catalogue::CurveFormat::kAdamsDpr, catalogue::CurveFormat::kChronoModels};
  options.format = formats[(data[0] & 0x3FU) % 8];
  if ((data[0] & 0x40U) != 0) options.row = "r";
  if ((data[0] & 0x80U) != 0) options.velocity_to_mps = 1e-3;
  const std::vector<std::string> rules = catalogue::AllRepairRuleNames();
  for (std::size_t i = 0; i < rules.size() && i < 8; ++i)
    if ((data[1] >> i) & 1U) options.repairs.insert(catalogue::RepairRuleFromString(rules[i]));
  options.setting = "fuzz";
  const std::string name = "fuzz.csv";
  try {
    const catalogue::ParsedCurveFile file = catalogue::ParseCurveFile(name, fuzz::Text(data + 2, size - 2), options);
    fuzz::Require(!file.settings.empty(), "a parsed file has a setting");
    for (const catalogue::ParsedSetting& s : file.settings) {
      for (const catalogue::ParsedBranch* b : {&s.compression, &s.rebound}) {
        fuzz::Require(b->speed_mps.size() == b->force_N.size(), "one force per speed");
        fuzz::Require(fuzz::AllFinite(b->speed_mps) && fuzz::AllFinite(b->force_N), "finite points");
        for (std::size_t i = 0; i < b->speed_mps.size(); ++i) {
          fuzz::Require(b->speed_mps[i] > 0.0 && b->force_N[i] >= 0.0, "speed > 0 and force >= 0");
          if (i > 0) fuzz::Require(b->speed_mps[i] > b->speed_mps[i - 1], "speeds increase");
        }
      }
    }
  } catch (const std::invalid_argument& e) {
    fuzz::RequireMessage(e.what(), name);
  }
  return 0;
}
