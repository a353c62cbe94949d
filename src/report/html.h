// One self-contained HTML page: inline CSS, inline SVG plots (report/svg.h),
// no script and nothing fetched, so it opens offline, prints and zooms.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "report/svg.h"

namespace dampsel::report {

class HtmlPage {
 public:
  explicit HtmlPage(std::string title);
  HtmlPage& Heading(const std::string& text);    // a section: <h2>
  HtmlPage& Paragraph(const std::string& text);  // escaped text
  HtmlPage& Table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows);
  HtmlPage& Figure(const Plot& plot, const std::string& caption = "");
  /// The whole document.
  void Write(std::ostream& out) const;

 private:
  std::string title_, body_;
};

}  // namespace dampsel::report
