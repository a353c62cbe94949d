// Runs the command line in-process for the CLI tests, and fingerprints a
// catalogue's content to show that a failed command left it unchanged.
#pragma once

#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "catalogue/catalogue.h"
#include "cli/app.h"

namespace dampsel::cli::testing {

struct Result {
  int code;
  std::string out, err;
};

inline Result Invoke(const std::vector<std::string>& args) {
  std::ostringstream out, err;
  const int code = Main(args, out, err);
  return {code, out.str(), err.str()};
}

/// The display columns of the widest line of `text` (UTF-8 code points).
inline std::size_t WidestLine(const std::string& text) {
  std::size_t widest = 0, w = 0;
  for (char c : text) {
    if (c == '\n') {
      widest = std::max(widest, w), w = 0;
    } else if ((static_cast<unsigned char>(c) & 0xC0) != 0x80) {
      ++w;
    }
  }
  return std::max(widest, w);
}

/// SHA-256 of a canonical dump of every table (schema and rows) of the
/// catalogue at `db_path`; `scratch` is a file the dump may use.
inline std::string ContentHash(const std::string& db_path, const std::string& scratch) {
  catalogue::Database db = catalogue::Database::OpenRaw(db_path, false);
  std::ofstream out(scratch);
  std::vector<std::string> tables;
  for (auto q = db.Prepare("SELECT name, sql FROM sqlite_master ORDER BY name"); q.Step();) {
    out << q.ColumnText(0) << ": " << q.ColumnText(1) << '\n';
    if (q.ColumnText(1).rfind("CREATE TABLE", 0) == 0) tables.push_back(q.ColumnText(0));
  }
  for (const std::string& t : tables) {
    std::string cols;
    for (auto q = db.Prepare("SELECT name FROM pragma_table_info('" + t + "')"); q.Step();) {
      cols += (cols.empty() ? "quote(" : " || ',' || quote(") + q.ColumnText(0) + ")";
    }
    for (auto q = db.Prepare("SELECT " + cols + " FROM " + t + " ORDER BY 1"); q.Step();)
      out << t << ' ' << q.ColumnText(0) << '\n';
  }
  out << "user_version " << db.UserVersion() << '\n';
  out.close();
  return catalogue::Sha256OfFile(scratch);
}

}  // namespace dampsel::cli::testing
