#include "report/html.h"

namespace dampsel::report {

HtmlPage::HtmlPage(std::string title) : title_(std::move(title)) {}

HtmlPage& HtmlPage::Heading(const std::string& text) {
  body_ += "<h2>" + EscapeXml(text) + "</h2>\n";
  return *this;
}

HtmlPage& HtmlPage::Paragraph(const std::string& text) {
  body_ += "<p>" + EscapeXml(text) + "</p>\n";
  return *this;
}

HtmlPage& HtmlPage::Table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows) {
  body_ += "<table><thead><tr>";
  for (const std::string& h : header) body_ += "<th>" + EscapeXml(h) + "</th>";
  body_ += "</tr></thead><tbody>\n";
  for (const auto& row : rows) {
    body_ += "<tr>";
    for (const std::string& cell : row) body_ += "<td>" + EscapeXml(cell) + "</td>";
    body_ += "</tr>\n";
  }
  body_ += "</tbody></table>\n";
  return *this;
}

HtmlPage& HtmlPage::Figure(const Plot& plot, const std::string& caption) {
  body_ += "<figure>" + RenderSvg(plot);
  if (!caption.empty()) body_ += "<figcaption>" + EscapeXml(caption) + "</figcaption>";
  body_ += "</figure>\n";
  return *this;
}

void HtmlPage::Write(std::ostream& out) const {
  out << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>" << EscapeXml(title_) << "</title>\n"
      << "<style>body{font-family:sans-serif;max-width:1100px;margin:2em auto;color:#222}"
         "table{border-collapse:collapse;font-size:13px;margin:0.5em 0 1em}th,td{border:1px solid #ccc;padding:3px "
         "6px;text-align:left}"
         "th{background:#f3f3f3}figure{margin:1em 0}figcaption{font-size:12px;color:#555;max-width:680px}"
         "h2{border-bottom:1px solid #ddd;padding-bottom:3px;margin-top:1.6em}@media "
         "print{figure{break-inside:avoid}}</style>\n"
      << "</head><body>\n<h1>" << EscapeXml(title_) << "</h1>\n"
      << body_ << "</body></html>\n";
}

}  // namespace dampsel::report
