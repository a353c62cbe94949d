// Terminal text: display widths of UTF-8, tables with aligned columns, and
// prose wrapped at 120 columns. Every command's text form is written with
// these (report/output.h).
#pragma once

#include <complex>
#include <cstddef>
#include <ostream>
#include <string>
#include <vector>

namespace dampsel::report {

/// "−39.6514" or "−0.617 + 7.326j".
std::string FormatComplex(std::complex<double> z, int precision = 6);

/// Display columns of UTF-8 text (continuation bytes take none).
std::size_t DisplayWidth(const std::string& text);

/// `text` cut to `width` display columns, "…" marking the cut: at the end,
/// or in the middle (keeping both ends of a label such as a run name).
std::string Truncate(const std::string& text, std::size_t width, bool middle = false);
/// `text` wrapped at spaces to lines of at most `width` display columns
/// (a longer word stands alone), continuation lines indented; ends in '\n'.
std::string Wrap(const std::string& text, std::size_t width = 120, const std::string& indent = "");

/// "HS [clicks]", or "HS (unit not given)" when the unit is empty: never an
/// empty bracket.
std::string WithUnit(const std::string& name, const std::string& unit);

/// A CSV field: `text` in double quotes, its own quotes doubled (RFC 4180).
std::string CsvField(const std::string& text);

/// Writes a plain-text table with aligned columns. A header cell may have
/// several lines, such as a name over its unit ("C low\n[N·s/m]").
void PrintTable(std::ostream& os, const std::vector<std::string>& header,
                const std::vector<std::vector<std::string>>& rows);
/// Shortens the cells of `column` ("…" in the middle, or at the end), just
/// enough that PrintTable writes the table in at most `width` display
/// columns; the column keeps at least its header's width and `min_width`.
void FitColumn(const std::vector<std::string>& header, std::vector<std::vector<std::string>>* rows, std::size_t column,
               std::size_t width = 120, std::size_t min_width = 12, bool middle = true);

}  // namespace dampsel::report
