#include "report/table.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "common/text.h"

namespace dampsel::report {

std::string FormatComplex(std::complex<double> z, int precision) {
  const double tiny = 1e-9 * std::max(1.0, std::abs(z));
  if (std::abs(z.imag()) <= tiny) return ToText(z.real(), precision);
  return ToText(z.real(), precision) + (z.imag() < 0 ? " - " : " + ") + ToText(std::abs(z.imag()), precision) + "j";
}

std::size_t DisplayWidth(const std::string& text) {
  return static_cast<std::size_t>(
      std::count_if(text.begin(), text.end(), [](char c) { return (static_cast<unsigned char>(c) & 0xC0) != 0x80; }));
}

namespace {

// The first `n` display columns of UTF-8 text, and the last `n`.
std::string HeadColumns(const std::string& text, std::size_t n) {
  std::size_t w = 0, i = 0;
  for (; i < text.size(); ++i) {
    if ((static_cast<unsigned char>(text[i]) & 0xC0) != 0x80 && w++ == n) break;
  }
  return text.substr(0, i);
}
std::string TailColumns(const std::string& text, std::size_t n) {
  std::size_t w = 0, i = text.size();
  while (i > 0 && w < n) {
    --i;
    if ((static_cast<unsigned char>(text[i]) & 0xC0) != 0x80) ++w;
  }
  return text.substr(i);
}

}  // namespace

std::string Truncate(const std::string& text, std::size_t width, bool middle) {
  if (DisplayWidth(text) <= width || width < 2) return text;
  if (!middle) return HeadColumns(text, width - 1) + "…";
  const std::size_t tail = (width - 1) / 2;
  return HeadColumns(text, width - 1 - tail) + "…" + TailColumns(text, tail);
}

std::string Wrap(const std::string& text, std::size_t width, const std::string& indent) {
  std::string out, line;
  std::stringstream words(text);
  std::string word;
  while (words >> word) {
    if (!line.empty() && DisplayWidth(line) + 1 + DisplayWidth(word) > width) {
      out += line + '\n';
      line = indent;
    }
    line += (line.empty() || line == indent ? "" : " ") + word;
  }
  if (!line.empty()) out += line + '\n';
  return out;
}

std::string WithUnit(const std::string& name, const std::string& unit) {
  return name + (unit.empty() ? " (unit not given)" : " [" + unit + "]");
}

std::string CsvField(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + '"';
}

namespace {

// A header cell's lines ("C low\n[N·s/m]": the name over its unit).
std::vector<std::string> HeaderLines(const std::string& cell) {
  std::vector<std::string> lines;
  std::stringstream ss(cell);
  for (std::string l; std::getline(ss, l, '\n');) lines.push_back(l);
  if (lines.empty()) lines.emplace_back();
  return lines;
}

std::vector<std::size_t> ColumnWidths(const std::vector<std::string>& header,
                                      const std::vector<std::vector<std::string>>& rows) {
  std::vector<std::size_t> width(header.size());
  for (std::size_t c = 0; c < header.size(); ++c)
    for (const std::string& l : HeaderLines(header[c])) width[c] = std::max(width[c], DisplayWidth(l));
  for (const auto& r : rows) {
    for (std::size_t c = 0; c < r.size() && c < width.size(); ++c) width[c] = std::max(width[c], DisplayWidth(r[c]));
  }
  return width;
}

}  // namespace

void PrintTable(std::ostream& os, const std::vector<std::string>& header,
                const std::vector<std::vector<std::string>>& rows) {
  const std::vector<std::size_t> width = ColumnWidths(header, rows);
  auto line = [&](const std::vector<std::string>& cells) {
    std::string text;
    for (std::size_t c = 0; c < cells.size(); ++c) {
      text += (c ? "  " : "") + cells[c];
      if (c + 1 < cells.size()) text += std::string(width[c] - DisplayWidth(cells[c]), ' ');
    }
    os << text.substr(0, text.find_last_not_of(' ') + 1) << '\n';
  };
  // Header cells of several lines are written top-aligned, a line per row.
  std::vector<std::vector<std::string>> head;
  head.reserve(header.size());
  std::size_t lines = 1;
  for (const std::string& h : header) {
    head.push_back(HeaderLines(h));
    lines = std::max(lines, head.back().size());
  }
  for (std::size_t k = 0; k < lines; ++k) {
    std::vector<std::string> cells;
    cells.reserve(head.size());
    for (const auto& h : head) cells.push_back(k < h.size() ? h[k] : "");
    line(cells);
  }
  std::vector<std::string> rule;
  rule.reserve(width.size());
  for (std::size_t w : width) rule.emplace_back(w, '-');
  line(rule);
  for (const auto& r : rows) line(r);
}

void FitColumn(const std::vector<std::string>& header, std::vector<std::vector<std::string>>* rows, std::size_t column,
               std::size_t width, std::size_t min_width, bool middle) {
  const std::vector<std::size_t> widths = ColumnWidths(header, *rows);
  std::size_t total = 2 * (widths.size() - 1);
  for (std::size_t w : widths) total += w;
  if (total <= width || column >= widths.size()) return;
  const std::size_t excess = total - width;
  const std::size_t keep = std::max(
      {min_width, ColumnWidths({header[column]}, {}).front(), widths[column] > excess ? widths[column] - excess : 0});
  for (auto& r : *rows) {
    if (column < r.size()) r[column] = Truncate(r[column], keep, middle);
  }
}

}  // namespace dampsel::report
