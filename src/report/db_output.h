// The results of `dampsel db check | build | init | delete`, as text and
// JSON (report/output.h).
#pragma once

#include <ostream>
#include <string>

#include "catalogue/build.h"
#include "catalogue/catalogue.h"
#include "report/json.h"
#include "report/output.h"

namespace dampsel::report {

/// {"db", "integrity", "foreign_key_violations": […], "text_violations": […],
/// "schema_version", "latest_schema_version", "ok"}
struct DbCheckOutput {
  std::string db_path;
  catalogue::CheckReport check;
};
void to_json(Json& j, const DbCheckOutput& c);
void from_json(const Json& j, DbCheckOutput& c);
void WriteText(const DbCheckOutput& c, const TextOptions& text, std::ostream& out);

/// {"manifest", "out", "dampers", "settings", "points", "files", "repairs",
/// "fits", "cross_checked_branches", "elapsed_ms"}; `show ID` lists a
/// damper's cross-checks.
struct DbBuildOutput {
  std::string manifest_path, out_path;
  int dampers = 0, settings = 0, points = 0, files = 0, repairs = 0, fits = 0, cross_checked_branches = 0;
  double elapsed_ms = 0.0;
  DbBuildOutput() = default;
  DbBuildOutput(std::string manifest, std::string out, const catalogue::BuildReport& r, double ms);
};
void to_json(Json& j, const DbBuildOutput& b);
void from_json(const Json& j, DbBuildOutput& b);
void WriteText(const DbBuildOutput& b, const TextOptions& text, std::ostream& out);

/// {"db", "from"}: a new catalogue copied from the shipped one.
struct DbInitOutput {
  std::string db_path, from_path;
};
void to_json(Json& j, const DbInitOutput& i);
void from_json(const Json& j, DbInitOutput& i);
void WriteText(const DbInitOutput& i, const TextOptions& text, std::ostream& out);

/// {"db", "deleted", "what", "dependants": […]}: deleted false is the plan
/// of a delete without --yes.
struct DbDeleteOutput {
  std::string db_path;
  bool deleted = false;
  catalogue::DeletePlan plan;
};
void to_json(Json& j, const DbDeleteOutput& d);
void from_json(const Json& j, DbDeleteOutput& d);
void WriteText(const DbDeleteOutput& d, const TextOptions& text, std::ostream& out);

}  // namespace dampsel::report
