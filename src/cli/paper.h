#pragma once

#include <ostream>

#include "cli/common.h"

namespace dampsel::cli {

/// `dampsel paper`: the reproduction table of the seed paper.
struct PaperOptions {
  bool json = false, wide = false;
  std::string controller = "paper";  // paper | two-dof: the loop of the step tests
};

Command SetupPaper(CLI::App& parent, PaperOptions* options);
int RunPaper(const PaperOptions& options, std::ostream& out);

}  // namespace dampsel::cli
