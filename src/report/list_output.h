// The result of `dampsel list`: the catalogue's dampers with their
// provenance, as text (120 columns, or whole with --wide), CSV and JSON
// (report/output.h).
#pragma once

#include <ostream>
#include <vector>

#include "catalogue/catalogue.h"
#include "report/json.h"
#include "report/output.h"

namespace dampsel::report {

struct ListOutput {
  std::vector<catalogue::DamperRow> dampers;
};

/// {"dampers": [{id, make, model, valving, adjustable, kind, settings,
/// points, source_repository, source_commit, source_path, licence}, …]}
/// (source_path: the path in the source repository, or the file a user's
/// import read first)
void to_json(Json& j, const ListOutput& l);
void from_json(const Json& j, ListOutput& l);
void WriteText(const ListOutput& l, const TextOptions& text, std::ostream& out);
void WriteCsv(const ListOutput& l, std::ostream& out);

}  // namespace dampsel::report
