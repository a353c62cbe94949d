// Measured acceleration records for `dampsel comfort` (ride/measured.h),
// read and rated. Byte 0 picks the options: bit 0 a 500 Hz rate instead of
// a time column, bit 1 the acceleration column "az" in g, bit 2 the x axis.
#include <sstream>
#include <stdexcept>

#include "fuzz.h"
#include "ride/measured.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  using namespace dampsel;
  if (size < 1) return 0;
  const std::string name = "fuzz_acc.csv";
  ride::AccelerationFileOptions options;
  if ((data[0] & 1U) != 0) options.sample_rate_hz = 500.0;
  if ((data[0] & 2U) != 0) options.columns.push_back(ride::RecordColumn::Parse("acc=az:g"));
  ride::MeasuredComfortOptions rating;
  rating.axis = (data[0] & 4U) != 0 ? ride::Axis::kX : ride::Axis::kZ;
  rating.allow_partial_band = true;
  std::istringstream in(fuzz::Text(data + 1, size - 1));
  ride::AccelerationRecord record;
  try {
    record = ride::ParseAccelerationFile(name, in, options);
  } catch (const std::invalid_argument& e) {
    fuzz::RequireMessage(e.what(), name);
    return 0;
  }
  fuzz::Require(record.acc_mps2.size() >= 2 && fuzz::AllFinite(record.acc_mps2), "finite samples");
  fuzz::Require(std::isfinite(record.sample_rate_hz) && record.sample_rate_hz > 0.0, "a sample rate");
  if (record.sample_rate_hz > 1e5 || record.acc_mps2.size() > 20000) return 0;  // the rating's cost, not a defect
  try {
    const ride::MeasuredComfort m = ride::RateMeasured(record, rating);
    fuzz::Require(std::isfinite(m.metrics.aw_mps2) && m.metrics.aw_mps2 >= 0.0, "aw finite and >= 0");
    fuzz::Require(!m.metrics.comfort_label.empty(), "a comfort label");
  } catch (const std::invalid_argument& e) {
    fuzz::RequireMessage(e.what(), "");
  }
  return 0;
}
