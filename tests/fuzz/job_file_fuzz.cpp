// Job files (`rank --job FILE`, cli/common.h ApplyJobFile) applied to the
// rank command's options, as the CLI does. The reader takes a path, so each
// input is written to a file of this process first.
#include <unistd.h>

#include <fstream>
#include <stdexcept>

#include "cli/common.h"
#include "cli/rank.h"
#include "fuzz.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  using namespace dampsel;
  static const std::string path = "/tmp/dampsel-fuzz-job-" + std::to_string(getpid()) + ".toml";
  std::ofstream(path, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  CLI::App parent;
  cli::RankCliOptions options;
  const cli::Command rank = cli::SetupRank(parent, &options);
  try {
    cli::ApplyJobFile(rank.app, path, "rank");
  } catch (const std::invalid_argument& e) {
    fuzz::RequireMessage(e.what(), path);
  }
  return 0;
}
