#pragma once

#include <cstdint>
#include <ostream>
#include <string>

#include "cli/common.h"

namespace dampsel::cli {

/// `dampsel report RUN_ID --html FILE`: the HTML report of a stored rank
/// run, drawn again from what the run stored (its inputs and its results).
struct ReportOptions {
  std::string db;
  int64_t run = 0;
  std::string html;
};

Command SetupReport(CLI::App& parent, ReportOptions* options);
int RunReport(const ReportOptions& options, std::ostream& out);

}  // namespace dampsel::cli
