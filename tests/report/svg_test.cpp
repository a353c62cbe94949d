#include "report/svg.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

#include "report/html.h"

namespace dampsel::report {
namespace {

int Count(const std::string& text, const std::string& what) {
  int n = 0;
  for (auto p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}

TEST(Svg, SeriesBecomeLinesDashesAndPoints) {
  Plot p{"F–v <test>", {"v [m/s]"}, {"F [N]"}, {}, {}};
  p.series.push_back({"solid & named", {0, 1, 2}, {0, 1, 4}, PlotSeries::Style::kLine, 0});
  // A gap (NaN) splits a line in two.
  p.series.push_back({"", {0, 1, NAN, 3, 4}, {1, 2, NAN, 3, 4}, PlotSeries::Style::kDashed, 1});
  p.series.push_back({"points", {0.5, 1.5}, {1, 2}, PlotSeries::Style::kPoints, 2});
  p.markers.push_back({3.5, "data end"});
  const std::string svg = RenderSvg(p);
  EXPECT_EQ(svg.rfind("<svg xmlns=\"http://www.w3.org/2000/svg\"", 0), 0u);
  EXPECT_EQ(Count(svg, "<polyline"), 3);
  EXPECT_EQ(Count(svg, "stroke-dasharray=\"6,4\""), 2);
  EXPECT_EQ(Count(svg, "<circle"), 3);  // two points and the legend's mark
  EXPECT_NE(svg.find("F–v &lt;test&gt;"), std::string::npos);
  EXPECT_NE(svg.find("solid &amp; named"), std::string::npos);
  EXPECT_NE(svg.find("data end"), std::string::npos);
  EXPECT_EQ(svg.find("nan"), std::string::npos);
}

// The legend sits below the plot area, never over the data, and twelve
// series can be told apart by colour; a thirteenth reuses a colour dotted.
TEST(Svg, LegendBelowThePlotAndTwelveColours) {
  Plot p{"many", {"x"}, {"y"}, {}, {}};
  for (int i = 0; i < 13; ++i) {
    std::string name = "s";  // appended: GCC 12 warns falsely (-Wrestrict) on "s" + std::to_string(i)
    name += std::to_string(i);
    p.series.push_back({name, {0, 1}, {0, static_cast<double>(i)}, PlotSeries::Style::kLine, i});
  }
  const std::string svg = RenderSvg(p);
  const std::string legend = svg.substr(svg.find("class=\"legend\""));
  // Each entry's text baseline is below the plot's own height.
  for (auto at = legend.find("<text x="); at != std::string::npos; at = legend.find("<text x=", at + 1)) {
    const auto y = legend.find(" y=\"", at) + 4;
    EXPECT_GT(std::stod(legend.substr(y)), p.height_px) << legend.substr(at, 60);
  }
  EXPECT_NE(svg.find("height=\"" + std::to_string(p.height_px + 6 + 15 * 13) + "\""), std::string::npos);
  std::set<std::string> colours;
  for (auto at = svg.find("<polyline stroke=\""); at != std::string::npos; at = svg.find("<polyline stroke=\"", at + 1))
    colours.insert(svg.substr(at + 18, 7));
  EXPECT_EQ(colours.size(), 12u);
  EXPECT_EQ(Count(svg, "stroke-dasharray=\"1.5,2.5\""), 2);  // the thirteenth, in the plot and in the legend
}

TEST(Svg, LogAxesTickDecadesAndDropNonPositivePoints) {
  Plot p{"transmissibility", {"f [Hz]", true}, {"|H|", true}, {}, {}};
  p.series.push_back({"a", {0.5, 5, 50, -1}, {0.01, 1, 100, 3}, PlotSeries::Style::kLine, 0});
  const std::string svg = RenderSvg(p);
  for (const char* tick : {">1<", ">10<", ">0.01<", ">100<"}) EXPECT_NE(svg.find(tick), std::string::npos) << tick;
  EXPECT_EQ(Count(svg, "<polyline"), 1);
}

TEST(Svg, APlotWithoutDataSaysSo) {
  Plot p{"empty", {"x"}, {"y"}, {}, {}};
  p.series.push_back({"a", {NAN}, {1}, PlotSeries::Style::kLine, 0});
  EXPECT_NE(RenderSvg(p).find("no data to plot"), std::string::npos);
}

TEST(Html, PageEscapesTextAndHoldsItsFigures) {
  HtmlPage page("report <1>");
  page.Heading("a & b")
      .Paragraph("x < y")
      .Table({"h"}, {{"<td>"}})
      .Figure({"plot", {"x"}, {"y"}, {{"s", {0, 1}, {0, 1}}}, {}});
  std::ostringstream out;
  page.Write(out);
  const std::string html = out.str();
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_NE(html.find("<h1>report &lt;1&gt;</h1>"), std::string::npos);
  EXPECT_NE(html.find("<td>&lt;td&gt;</td>"), std::string::npos);
  EXPECT_EQ(Count(html, "<svg"), 1);
  EXPECT_EQ(html.find("<script"), std::string::npos);  // nothing to run, nothing fetched
  EXPECT_EQ(html.find("http://"), html.find("http://www.w3.org/2000/svg"));
}

}  // namespace
}  // namespace dampsel::report
