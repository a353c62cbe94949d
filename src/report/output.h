// The report layer's one way out: every command builds a typed result and
// hands it to report::Write, which writes it as text (120 columns, or every
// column whole with --wide), CSV or JSON. Each result type has, in one place
// (report/<command>_output.h):
//   void to_json(Json&, const T&)      --json, and what is stored
//   void from_json(const Json&, T&)    read back (round-trip tested)
//   void WriteText(const T&, const TextOptions&, std::ostream&)
//   void WriteCsv(const T&, std::ostream&)   where a table makes sense
#pragma once

#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "report/json.h"

namespace dampsel::report {

enum class Format { kText, kCsv, kJson };

/// Format from a command's --json and --csv flags (text when neither).
inline Format FormatOf(bool json, bool csv = false) {
  return json ? Format::kJson : csv ? Format::kCsv : Format::kText;
}

/// How a setting with one branch is completed, after a list of them.
inline constexpr const char* kCompleteTheSetting =
    " (import the other branch's file with the same --setting to complete it)";

/// "Not ranked, one branch only: A; B (import …)." for the settings a
/// command left out (catalogue::OneBranchSettings); `verb` is "ranked" or "matched".
inline std::string OneBranchLine(const std::string& verb, const std::vector<std::string>& settings) {
  std::string which;
  for (const std::string& s : settings) which += (which.empty() ? "" : "; ") + s;
  return "Not " + verb + ", one branch only: " + which + kCompleteTheSetting + ".";
}

struct TextOptions {
  bool wide = false;     ///< every column whole, lines may pass 120 columns
  bool explain = false;  ///< also how the figures were computed (rank --explain)
};

template <class Result>
void Write(const Result& result, Format format, std::ostream& out, const TextOptions& text = {}) {
  switch (format) {
    case Format::kJson:
      out << Json(result).dump() << '\n';
      return;
    case Format::kCsv:
      if constexpr (requires { WriteCsv(result, out); }) {
        WriteCsv(result, out);
        return;
      } else {
        throw std::invalid_argument("--csv: this command's result is not a table; use --json");
      }
    case Format::kText:
      WriteText(result, text, out);
      return;
  }
}

}  // namespace dampsel::report
