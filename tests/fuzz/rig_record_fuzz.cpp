// Rig records (rig/record.h, schemas/rig-records.md).
#include <sstream>
#include <stdexcept>

#include "fuzz.h"
#include "rig/record.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  using namespace dampsel;
  const std::string name = "fuzz_rig.csv";
  std::istringstream in(fuzz::Text(data, size));
  rig::RigReadOptions options;
  options.min_samples = 8;  // the checks stay the same; short inputs reach them
  try {
    const rig::RigRecord r = rig::ParseRigRecord(name, in, options);
    fuzz::Require(r.size() >= options.min_samples, "enough samples");
    for (const std::string& c : rig::RequiredChannels()) {
      fuzz::Require(r.channel(c).size() == r.size(), "every channel has every sample");
      fuzz::Require(fuzz::AllFinite(r.channel(c)), "finite samples");
    }
    for (std::size_t i = 1; i < r.size(); ++i) fuzz::Require(r.t_s[i] > r.t_s[i - 1], "time increases");
    fuzz::Require(r.sample_rate_hz >= options.min_sample_rate_hz && r.sample_rate_hz <= options.max_sample_rate_hz,
                  "plausible sample rate");
  } catch (const std::invalid_argument& e) {
    fuzz::RequireMessage(e.what(), name);
  }
  return 0;
}
