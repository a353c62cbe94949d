#include "cli/catalogue_access.h"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include "cli/catalogue_commands.h"

namespace dampsel::cli {

std::string DefaultCatalogue() {
  if (const char* env = std::getenv("DAMPSEL_DB"); env != nullptr && *env != '\0') return env;
  return DAMPSEL_SHIPPED_CATALOGUE;
}

catalogue::Database OpenCatalogueForReading(const std::string& path) {
  if (path != ":memory:" && !std::filesystem::exists(path)) {
    throw std::invalid_argument("--db: no catalogue at '" + path +
                                "' (build the project for the shipped one, or give --db)");
  }
  if (path == ":memory:") return catalogue::Database::Open(path, /*create=*/false);
  // Queries open read-only, so that an installed read-only catalogue works;
  // an older schema is migrated first where the file can be written.
  try {
    return catalogue::Database::OpenReadOnly(path);
  } catch (const std::invalid_argument& e) {
    const bool older = std::string(e.what()).find("older than this dampsel") != std::string::npos;
    if (!older || access(path.c_str(), W_OK) != 0) throw;
  }
  catalogue::Database::Open(path, /*create=*/false);  // migrates, in one transaction
  return catalogue::Database::OpenReadOnly(path);
}

bool IsShippedCatalogue(const std::string& path) {
  std::error_code ec;
  return std::filesystem::exists(path) && std::filesystem::equivalent(path, DAMPSEL_SHIPPED_CATALOGUE, ec);
}

catalogue::Database OpenCatalogueForWriting(const std::string& path) {
  if (IsShippedCatalogue(path)) {
    throw std::invalid_argument("--db: the shipped catalogue '" + path +
                                "' is rebuilt from db/ by the build; import into your own catalogue with --db PATH "
                                "(`dampsel db init --db PATH` starts it as a copy of the shipped one)");
  }
  // A damaged file takes no writes: they could bury the damage deeper.
  if (path != ":memory:" && std::filesystem::exists(path)) {
    const std::string verdict = catalogue::Database::QuickCheck(path);
    if (verdict != "ok") {
      throw std::invalid_argument(
          "--db: '" + path + "' fails SQLite's quick_check (" + verdict.substr(0, 80) +
          "): it is damaged, and nothing was written. Restore it from a copy (or try `sqlite3 FILE .recover`)");
    }
  }
  return catalogue::Database::Open(path, /*create=*/true);
}

catalogue::Database OpenCatalogueForImport(const std::string& path, bool dry_run) {
  // A dry run into a catalogue that does not exist checks against an empty
  // one in memory: it must not create the file.
  if (dry_run && !std::filesystem::exists(path)) return catalogue::Database::Open(":memory:");
  return OpenCatalogueForWriting(path);
}

}  // namespace dampsel::cli
