// Dyno runs (catalogue/dyno_file.h), read and then processed into F-v points
// (damper/dyno.h) as an import does.
#include <cmath>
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
    // The loops (schema 6): equal lengths, and a sample is finite in all
    // three channels or a NaN separator in all three.
    fuzz::Require(r.loop_displacement_m.size() == r.loop_force_N.size() &&
                      r.loop_velocity_mps.size() == r.loop_force_N.size() && !r.loop_force_N.empty(),
                  "loop lengths");
    for (std::size_t k = 0; k < r.loop_force_N.size(); ++k) {
      const bool gap = std::isnan(r.loop_force_N[k]);
      fuzz::Require(gap == std::isnan(r.loop_displacement_m[k]) && gap == std::isnan(r.loop_velocity_mps[k]) &&
                        (gap || (std::isfinite(r.loop_force_N[k]) && std::isfinite(r.loop_displacement_m[k]) &&
                                 std::isfinite(r.loop_velocity_mps[k]))),
                    "loop samples finite or a separator in all three channels");
    }
  } catch (const std::invalid_argument& e) {
    fuzz::RequireMessage(e.what(), "");
  }
  return 0;
}
