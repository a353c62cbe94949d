// Builds a catalogue from a manifest (db/catalogue.json, format in
// schemas/catalogue-manifest.md): every file it lists is parsed with the
// repair rules the manifest names for it and imported, duplicates becoming
// cross-checks. The build is reproducible: same manifest and files, same
// curves.
#pragma once

#include <string>
#include <vector>

#include "catalogue/catalogue.h"

namespace dampsel::catalogue {

struct BuildReport {
  int dampers = 0, settings = 0, points = 0, files = 0, repairs = 0, fits = 0;
  std::vector<CrossCheckRow> cross_checks;
};

/// Imports the manifest into an open (migrated) database.
BuildReport BuildFromManifest(Database& db, const std::string& manifest_path);

/// Builds `out_path` from scratch (into a temporary file renamed at the end,
/// so a failed build never leaves a half-built catalogue).
BuildReport BuildCatalogueFile(const std::string& manifest_path, const std::string& out_path);

}  // namespace dampsel::catalogue
