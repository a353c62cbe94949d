// Shared pieces of the fuzz targets (tests/fuzz/README.md).
//
// Each target feeds one reader arbitrary bytes. The contract under test is
// the one every reader documents: bad input throws std::invalid_argument
// with a message, and good input gives a result that keeps the reader's
// invariants. Anything else (another exception, a crash, a sanitizer report,
// a hang) is a defect, and libFuzzer stops on it.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace dampsel::fuzz {

inline std::string Text(const uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

/// Stops the run with `what` when an invariant of an accepted input fails.
inline void Require(bool ok, const char* what) {
  if (ok) return;
  std::fprintf(stderr, "fuzz: accepted input broke an invariant: %s\n", what);
  std::abort();
}

inline bool AllFinite(const std::vector<double>& v) {
  for (double x : v)
    if (!std::isfinite(x)) return false;
  return true;
}

/// An error message names the input it refers to and says something.
/// DAMPSEL_FUZZ_VERBOSE=1 prints it (to see what a corpus exercises).
inline void RequireMessage(const std::string& message, const std::string& name) {
  if (std::getenv("DAMPSEL_FUZZ_VERBOSE") != nullptr) std::fprintf(stderr, "rejected: %s\n", message.c_str());
  Require(message.find(name) != std::string::npos || message.rfind("--", 0) == 0, "the message names the input");
  Require(message.size() > name.size() + 2, "the message says what is wrong");
}

}  // namespace dampsel::fuzz
