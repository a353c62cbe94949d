// Number formatting shared by error messages and reports.
#pragma once

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <iomanip>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace dampsel {

/// n and a noun in the number n takes: "1 setting", "3 settings", "2
/// branches" (Counted(2, "branch", "branches")); `many` defaults to one + "s".
inline std::string Counted(long long n, const std::string& one, const std::string& many = "") {
  return std::to_string(n) + " " + (n == 1 ? one : many.empty() ? one + "s" : many);
}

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

/// The whole of `text` as a decimal whole number >= 0 that fits an int64
/// ("7", "010" as ten), else nullopt: no sign, space or exponent.
inline std::optional<int64_t> ParseDigits(std::string_view text) {
  int64_t v = 0;
  const auto res = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || text[0] == '-' || res.ec != std::errc() || res.ptr != text.data() + text.size())
    return std::nullopt;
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

/// The unit a column name ends in: in brackets ("Force (kN)" → "kN",
/// "az [g]" → "g"), else after its last '_' ("az_g" → "g"); "" for none
/// ("t").
inline std::string UnitSuffix(const std::string& name) {
  if (!name.empty() && (name.back() == ')' || name.back() == ']')) {
    const auto open = name.rfind(name.back() == ')' ? '(' : '[');
    if (open != std::string::npos) return Trim(name.substr(open + 1, name.size() - open - 2));
  }
  const auto underscore = name.rfind('_');
  return underscore == std::string::npos ? std::string() : name.substr(underscore + 1);
}

/// parse(value), a refusal (std::invalid_argument) prefixed with where the
/// value was given: a flag ("--velocity-unit: …") or a file's key.
template <class Parse>
auto ParsedAt(const std::string& where, const std::string& value, Parse parse) {
  try {
    return parse(value);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(where + ": " + e.what());
  }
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
/// 60 and last 12 bytes (moved to whole UTF-8 characters) and its length in
/// bytes, so that a 5 MB cell is not echoed whole.
inline std::string QuoteCell(const std::string& cell) {
  constexpr std::size_t kMax = 80;
  if (cell.size() <= kMax) return "'" + cell + "'";
  const auto continuation = [&cell](std::size_t i) { return (static_cast<unsigned char>(cell[i]) & 0xC0) == 0x80; };
  std::size_t head = 60, tail = cell.size() - 12;
  while (head > 0 && continuation(head)) --head;
  while (tail < cell.size() && continuation(tail)) ++tail;
  std::string q = "'";  // appended, not a chain of +, which GCC 12 misreads as an overlapping copy (-Wrestrict)
  q += cell.substr(0, head);
  q += "…";
  q += cell.substr(tail);
  q += "' (" + std::to_string(cell.size()) + " bytes)";
  return q;
}

/// The position (1-based) of the first byte of `line` that is not text: NUL
/// or another control character (a tab and a CR are text), or a byte outside
/// well-formed UTF-8 (RFC 3629, table 3-7 of Unicode); 0 when all is text.
inline std::size_t FirstNonTextByte(std::string_view line) {
  for (std::size_t i = 0; i < line.size();) {
    const auto c = static_cast<unsigned char>(line[i]);
    if (c < 0x80) {
      if ((c < 0x20 && c != '\t' && c != '\r') || c == 0x7F) return i + 1;
      ++i;
      continue;
    }
    // A lead byte: the sequence's length, and the range of its second byte.
    std::size_t length = 0;
    unsigned char low = 0x80, high = 0xBF;
    if (c >= 0xC2 && c <= 0xDF) {
      length = 2;
    } else if (c >= 0xE0 && c <= 0xEF) {
      length = 3;
      if (c == 0xE0) low = 0xA0;   // no overlong form
      if (c == 0xED) high = 0x9F;  // no surrogate
    } else if (c >= 0xF0 && c <= 0xF4) {
      length = 4;
      if (c == 0xF0) low = 0x90;   // no overlong form
      if (c == 0xF4) high = 0x8F;  // not beyond U+10FFFF
    } else {
      return i + 1;
    }
    if (i + length > line.size()) return i + 1;
    for (std::size_t k = 1; k < length; ++k) {
      const auto b = static_cast<unsigned char>(line[i + k]);
      if (b < (k == 1 ? low : 0x80) || b > (k == 1 ? high : 0xBF)) return i + 1;
    }
    i += length;
  }
  return 0;
}

/// FirstNonTextByte for a name, a label or an argument, which a table
/// prints on one line: a tab or a CR is not text there either.
inline std::size_t FirstNonNameByte(std::string_view text) {
  const std::size_t bad = FirstNonTextByte(text), tab = text.find_first_of("\t\r");
  if (tab == std::string_view::npos) return bad;
  return bad == 0 ? tab + 1 : std::min(bad, tab + 1);
}

/// FirstNonTextByte for text of several lines: a line feed is text too.
inline std::size_t FirstNonTextByteOfLines(std::string_view text) {
  for (std::size_t start = 0; start <= text.size();) {
    const std::size_t end = std::min(text.find('\n', start), text.size());
    if (const std::size_t at = FirstNonTextByte(text.substr(start, end - start)); at != 0) return start + at;
    start = end + 1;
  }
  return 0;
}

/// "byte 5 (0xB5) is not UTF-8" or "byte 4 (0x00) is a control character":
/// byte `at` (1-based, as FirstNonTextByte gives it) of `text`, for a message.
inline std::string DescribeNonTextByte(std::string_view text, std::size_t at) {
  static constexpr char kHex[] = "0123456789ABCDEF";
  const auto b = static_cast<unsigned char>(text[at - 1]);
  std::string d = "byte " + std::to_string(at) + " (0x";
  d += kHex[b >> 4];
  d += kHex[b & 0xF];
  d += b >= 0x80 ? ") is not UTF-8" : ") is a control character";
  return d;
}

/// Throws std::invalid_argument "WHAT: byte 3 (0x07) is a control character;
/// a name must be UTF-8 text without control characters" when `text`, a
/// name or a label to be stored or printed, is not (FirstNonNameByte), and
/// "WHAT: ' Acme' begins or ends with a space; remove it …" (or "is blank")
/// for one that would be told apart from its trimmed twin only by spaces.
inline void RequireName(const std::string& what, std::string_view text) {
  if (const std::size_t at = FirstNonNameByte(text); at != 0) {
    throw std::invalid_argument(what + ": " + DescribeNonTextByte(text, at) +
                                "; a name must be UTF-8 text without control characters");
  }
  if (!text.empty() && (text.front() == ' ' || text.back() == ' ')) {
    const bool blank = text.find_first_not_of(' ') == std::string_view::npos;
    throw std::invalid_argument(what + ": '" + std::string(text) + "' " +
                                (blank ? "is blank; give a name"
                                       : "begins or ends with a space; remove it (a name that differs only by its "
                                         "spaces looks the same in every table)"));
  }
}

/// Throws std::invalid_argument when line `line_number` of the file `path` is
/// not text (FirstNonTextByte), naming the byte and where it is; on the first
/// line, also the kind of file its opening bytes show (a workbook, a
/// database, an archive), which is the usual reason.
inline void RequireTextLine(const std::string& path, int line_number, std::string_view line) {
  const std::size_t at = FirstNonTextByte(line);
  if (at == 0) return;
  const std::string where = path + ":" + std::to_string(line_number) + ": ";
  if (line_number == 1) {
    static const std::pair<std::string_view, const char*> kKinds[] = {
        {"PK\x03\x04", "a ZIP archive, as an .xlsx or .ods workbook is; export the sheet as CSV"},
        {"\xD0\xCF\x11\xE0\xA1\xB1\x1A\xE1", "an OLE2 compound file, as an .xls workbook is; export the sheet as CSV"},
        {std::string_view("SQLite format 3\0", 16),
         "an SQLite database, as a dampsel catalogue is (give those with --db)"},
        {"\x1F\x8B", "a gzip archive; unpack it first"},
    };
    for (const auto& [magic, kind] : kKinds) {
      if (line.substr(0, magic.size()) == magic) throw std::invalid_argument(where + "not a text file: it is " + kind);
    }
  }
  const bool utf8 = static_cast<unsigned char>(line[at - 1]) >= 0x80;
  throw std::invalid_argument(where + DescribeNonTextByte(line, at) +
                              (utf8 ? ": the file must be UTF-8 text (one saved as Latin-1 or Windows-1252 can be "
                                      "saved again as UTF-8)"
                                    : ": the file must be text"));
}

/// RequireTextLine for every line of a whole file's text.
inline void RequireText(const std::string& path, std::string_view text) {
  int n = 1;
  for (std::size_t start = 0; start <= text.size(); ++n) {
    const std::size_t end = std::min(text.find('\n', start), text.size());
    RequireTextLine(path, n, text.substr(start, end - start));
    start = end + 1;
  }
}

/// Why a line that should have been a comma-separated header may have
/// failed: a file delimited by semicolons (a spreadsheet in a locale with
/// decimal commas, whose numbers then split at the comma: "0,05;200"), tabs
/// or spaces. Empty when no comma-separated field holds a semicolon or a
/// tab, and the line has a comma or no space between two fields.
inline std::string DelimiterHint(const std::string& header_line) {
  const std::vector<std::string> fields = SplitCsv(header_line);
  auto hint = [](const std::string& name) {
    return "; the fields look separated by " + name + ": save the file as comma-separated values with '.' as the " +
           "decimal point";
  };
  for (const auto& [c, name] :
       {std::pair{';', "semicolons (a spreadsheet export with decimal commas?)"}, std::pair{'\t', "tabs"}}) {
    for (const std::string& field : fields) {
      if (field.find(c) != std::string::npos) return hint(name);
    }
  }
  if (fields.size() == 1 && fields[0].find(' ') != std::string::npos) return hint("spaces");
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
