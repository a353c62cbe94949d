#pragma once

#include <ostream>

#include "cli/common.h"

namespace dampsel::cli {

/// `dampsel paper`: the reproduction table of the seed paper.
struct PaperOptions {
  bool json = false;
};

Command SetupPaper(CLI::App& parent, PaperOptions* options);
int RunPaper(const PaperOptions& options, std::ostream& out);

}  // namespace dampsel::cli
