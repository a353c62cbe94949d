#pragma once

#include <string>

#include "catalogue/database.h"

namespace dampsel::cli {

/// Opens an existing catalogue for queries. Throws std::invalid_argument
/// naming --db when there is none.
catalogue::Database OpenCatalogueForReading(const std::string& path);
/// True when `path` is the catalogue the build ships (never written).
bool IsShippedCatalogue(const std::string& path);
/// Opens (creating) a catalogue for imports. The shipped catalogue is rebuilt
/// from db/ by every build, so writing to it is refused rather than lost; a
/// file that fails SQLite's quick_check is refused (std::invalid_argument).
catalogue::Database OpenCatalogueForWriting(const std::string& path);
/// OpenCatalogueForWriting, except that a dry run into a file that does not
/// exist uses an empty catalogue in memory (it must create nothing).
catalogue::Database OpenCatalogueForImport(const std::string& path, bool dry_run);

}  // namespace dampsel::cli
