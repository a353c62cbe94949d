// Runs the command line in-process for the CLI tests.
#pragma once

#include <sstream>
#include <string>
#include <vector>

#include "cli/app.h"

namespace dampsel::cli::testing {

struct Result {
  int code;
  std::string out, err;
};

inline Result Invoke(const std::vector<std::string>& args) {
  std::ostringstream out, err;
  const int code = Main(args, out, err);
  return {code, out.str(), err.str()};
}

}  // namespace dampsel::cli::testing
