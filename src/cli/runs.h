#pragma once

#include <cstdint>
#include <limits>
#include <ostream>
#include <string>

#include "cli/common.h"

namespace dampsel::cli {

/// `dampsel runs`: the rank runs stored in a catalogue.
struct RunsOptions {
  std::string db;
  int64_t show = kNotGiven;
  static constexpr int64_t kNotGiven = std::numeric_limits<int64_t>::min();
  bool json = false, wide = false;
};

Command SetupRuns(CLI::App& parent, RunsOptions* options);
int RunRuns(const RunsOptions& options, std::ostream& out);

}  // namespace dampsel::cli
