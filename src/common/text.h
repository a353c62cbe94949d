// Number formatting shared by error messages and reports.
#pragma once

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace dampsel {

/// v with `precision` significant digits as %g writes them ("-3", "0.0001",
/// "1.5e+09"), except that a number from 1 to 10⁶ is written out ("10000"
/// where %g would write "1e+04").
inline std::string ToText(double v, int precision = 6) {
  std::ostringstream os;
  os << std::setprecision(precision) << v;
  std::string text = os.str();
  if (std::abs(v) >= 1.0 && std::abs(v) < 1e6 && text.find('e') != std::string::npos) {
    std::ostringstream fixed;  // %g's rounding, written out
    fixed << std::fixed << std::setprecision(0) << std::stod(text);
    text = fixed.str();
  }
  return text;
}

/// The whole of `text` as a number ("1e3", "-0.5", "+2", also "nan" and
/// "inf"), else nullopt.
inline std::optional<double> ParseNumber(const std::string& text) {
  const char* b = text.data() + (!text.empty() && text[0] == '+' ? 1 : 0);
  const char* e = text.data() + text.size();
  double v = 0.0;
  const auto res = std::from_chars(b, e, v);
  if (text.empty() || res.ec != std::errc() || res.ptr != e) return std::nullopt;
  return v;
}

/// ParseNumber restricted to finite values.
inline std::optional<double> ParseDouble(const std::string& text) {
  const auto v = ParseNumber(text);
  return v && std::isfinite(*v) ? v : std::nullopt;
}

/// `text` without leading and trailing white space and double quotes.
inline std::string Trim(const std::string& text) {
  constexpr const char* kStrip = " \t\r\n\v\f\"";
  const auto b = text.find_first_not_of(kStrip), e = text.find_last_not_of(kStrip);
  return b == std::string::npos ? std::string() : text.substr(b, e - b + 1);
}

/// `text` without a leading UTF-8 byte-order mark (spreadsheets write one;
/// left in, it would make the first header name differ invisibly).
inline std::string WithoutBom(const std::string& text) {
  return text.rfind("\xEF\xBB\xBF", 0) == 0 ? text.substr(3) : text;
}

/// `text` folded for matching names as a person types them: ASCII lower
/// case, and the Latin-1 letters with diacritics (UTF-8 U+00C0–U+00FF) to
/// their base letter ("Öhlins" → "ohlins"); other bytes unchanged.
inline std::string FoldForMatching(const std::string& text) {
  // U+00C0 … U+00FF, lower-cased base letters ('?' where there is none: ×, ÷).
  static constexpr const char* kBase =
      "aaaaaaaceeeeiiiidnooooo?ouuuuyts"
      "aaaaaaaceeeeiiiidnooooo?ouuuuyty";
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c == 0xC3 && i + 1 < text.size()) {
      const auto d = static_cast<unsigned char>(text[i + 1]);
      if (d >= 0x80 && d <= 0xBF) {
        out += kBase[d - 0x80];
        ++i;
        continue;
      }
    }
    out += (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : static_cast<char>(c);
  }
  return out;
}

/// The comma-separated fields of one line, each trimmed; a trailing comma
/// gives an empty last field.
inline std::vector<std::string> SplitCsv(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) fields.push_back(Trim(cell));
  if (!line.empty() && line.back() == ',') fields.emplace_back();
  return fields;
}

/// A CSV line whose fields may be quoted (RFC 4180: "a, b" is one field, a
/// doubled quote inside is a quote); fields trimmed. Throws
/// std::invalid_argument for a quote left open.
inline std::vector<std::string> SplitQuotedCsv(const std::string& line) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted && c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
      fields.back() += '"';
      ++i;
    } else if (c == '"') {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      fields.emplace_back();
    } else {
      fields.back() += c;
    }
  }
  if (quoted) throw std::invalid_argument("a quoted field is not closed");
  for (std::string& f : fields) f = Trim(f);
  return fields;
}

/// A cell quoted for an error message: 'cell', or for a long one its first
/// 60 and last 12 characters and its length, so that a 5 MB cell is not
/// echoed whole.
inline std::string QuoteCell(const std::string& cell) {
  constexpr std::size_t kMax = 80;
  if (cell.size() <= kMax) return "'" + cell + "'";
  std::string q = "'";
  q += cell.substr(0, 60);
  q += "…";
  q += cell.substr(cell.size() - 12);
  q += "' (" + std::to_string(cell.size()) + " characters)";
  return q;
}

/// Why a header line that is not comma-separated may have failed: a file
/// delimited by semicolons (a spreadsheet in a locale with decimal commas)
/// or tabs. Empty when the line splits on commas into two or more fields.
inline std::string DelimiterHint(const std::string& header_line) {
  if (SplitCsv(header_line).size() >= 2) return "";
  for (const auto& [c, name] : {std::pair{';', "semicolons"}, std::pair{'\t', "tabs"}}) {
    if (header_line.find(c) != std::string::npos) {
      std::string h = "; the fields look separated by ";
      h += name;
      h += c == ';' ? " (a spreadsheet export with decimal commas?)" : "";
      h += ": save the file as comma-separated values with '.' as the decimal point";
      return h;
    }
  }
  return "";
}

/// For a cell that is not a number: a hint when it is one with a decimal
/// comma ("0,5"); empty otherwise.
inline std::string DecimalCommaHint(const std::string& cell) {
  const auto comma = cell.find(',');
  if (comma == std::string::npos || cell.find(',', comma + 1) != std::string::npos) return "";
  std::string dot = cell;
  dot[comma] = '.';
  char* end = nullptr;
  std::strtod(dot.c_str(), &end);
  return end != nullptr && *end == '\0' && !dot.empty() ? " (a decimal comma? write '.' as the decimal point)" : "";
}

}  // namespace dampsel
