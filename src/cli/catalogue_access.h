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
/// from db/ by every build, so writing to it is refused rather than lost.
catalogue::Database OpenCatalogueForWriting(const std::string& path);

}  // namespace dampsel::cli
