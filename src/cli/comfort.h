#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "cli/common.h"

namespace dampsel::cli {

/// `dampsel comfort FILE`: ISO 2631-1 comfort of a measured acceleration
/// record (ride/measured.h), with the keys `ride` uses.
struct ComfortOptions {
  std::string file;
  std::vector<std::string> columns;  // acc=NAME[:UNIT], t=NAME[:UNIT]
  double sample_rate_hz = 0.0;
  std::string axis = "z";
  bool allow_partial_band = false;
  bool json = false;
};

Command SetupComfort(CLI::App& parent, ComfortOptions* options);
int RunComfort(const ComfortOptions& options, std::ostream& out);

}  // namespace dampsel::cli
