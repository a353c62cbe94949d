// Ride scenarios as given to --scenarios (rank/screening.h).
#include <stdexcept>

#include "fuzz.h"
#include "rank/screening.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  using namespace dampsel;
  const std::string text = fuzz::Text(data, size);
  if (text.find(':') == std::string::npos) return 0;  // would name a scenario file
  try {
    for (const rank::Scenario& s : rank::ParseScenarios(text)) {
      fuzz::Require(std::isfinite(s.speed_mps) && s.speed_mps > 0.0, "speed > 0");
      fuzz::Require(std::isfinite(s.weight) && s.weight >= 0.0, "weight >= 0");
      fuzz::Require(rank::ParseScenarios(s.ToSpec()).size() == 1, "ToSpec reads back");
    }
  } catch (const std::invalid_argument& e) {
    fuzz::RequireMessage(e.what(), "");
  }
  return 0;
}
