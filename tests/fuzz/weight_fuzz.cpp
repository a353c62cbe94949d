// The H2 weights of `dampsel design --w1/--w2/--w3 NUM/DEN` (cli/design.h).
#include <stdexcept>

#include "cli/design.h"
#include "fuzz.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  using namespace dampsel;
  try {
    const auto w = cli::ParseWeight(fuzz::Text(data, size), "--w1");
    if (!w) return 0;  // "none"
    fuzz::Require(!w->num.empty() && !w->den.empty(), "a numerator and a denominator");
    fuzz::Require(fuzz::AllFinite(w->num) && fuzz::AllFinite(w->den), "finite coefficients");
  } catch (const std::invalid_argument& e) {
    fuzz::RequireMessage(e.what(), "--w1");
  }
  return 0;
}
