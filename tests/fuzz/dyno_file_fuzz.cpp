// Dyno runs (catalogue/dyno_file.h), read and then processed into F-v points
// (damper/dyno.h) as an import does.
#include <sstream>
#include <stdexcept>

#include "catalogue/dyno_file.h"
#include "damper/dyno.h"
#include "fuzz.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  using namespace dampsel;
  const std::string name = "fuzz_dyno.csv";
  std::istringstream in(fuzz::Text(data, size));
  catalogue::DynoFile file;
  try {
    file = catalogue::ParseDynoFile(name, in);
  } catch (const std::invalid_argument& e) {
    fuzz::RequireMessage(e.what(), name);
    return 0;
  }
  const damper::DynoSamples& s = file.samples;
  fuzz::Require(s.time_s.size() == s.displacement_m.size() && s.time_s.size() == s.force_N.size(), "equal columns");
  fuzz::Require(s.temperature_C.empty() || s.temperature_C.size() == s.time_s.size(), "temperature column length");
  fuzz::Require(fuzz::AllFinite(s.time_s) && fuzz::AllFinite(s.displacement_m) && fuzz::AllFinite(s.force_N),
                "finite samples");
  try {
    const damper::DynoResult r = damper::ProcessDynoRun(s);
    (void)r;
  } catch (const std::invalid_argument& e) {
    fuzz::RequireMessage(e.what(), "");
  }
  return 0;
}
