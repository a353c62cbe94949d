#pragma once

#include <ostream>
#include <string>

#include "cli/catalogue_access.h"
#include "cli/common.h"

namespace dampsel::cli {

/// `dampsel export ID (--setting S | --at POS) --format F [--output FILE]`:
/// a catalogue setting, or an adjustable damper at a position (a rank
/// candidate), in a format other tools read (catalogue/exchange.h).
struct ExportOptions {
  DamperChoice damper;
  std::string format;
  std::string output;  // empty: stdout
};

Command SetupExport(CLI::App& parent, ExportOptions* options);
int RunExport(const ExportOptions& options, std::ostream& out);

}  // namespace dampsel::cli
