// Static SVG line and scatter plots for the HTML reports: vector graphics
// that print and zoom cleanly and need no script. (Debian's libjs-vega ships
// Vega only as its 40 UMD modules without the umbrella bundle; as plain
// scripts each module replaces the global `vega`, so inlining it would need
// a hand-written module loader. These plots need lines, markers, dashes,
// log axes and a legend, which this writes directly.)
#pragma once

#include <string>
#include <vector>

namespace dampsel::report {

struct PlotSeries {
  std::string name;  // legend entry ("" = none)
  std::vector<double> x, y;
  enum class Style { kLine, kDashed, kPoints } style = Style::kLine;
  int color = 0;  // index into the palette; series of one candidate share it
};

struct PlotAxis {
  std::string label;  // with its unit: "damper velocity [m/s]"
  bool log = false;
};

/// A vertical rule across the plot at x, labelled (e.g. the end of the data).
struct PlotMarker {
  double x;
  std::string label;
};

struct Plot {
  std::string title;
  PlotAxis x, y;
  std::vector<PlotSeries> series;
  std::vector<PlotMarker> markers;
  int width_px = 680, height_px = 380;
};

/// The plot as one <svg> element. Non-finite points (and non-positive ones on
/// a log axis) are left out; a plot with no drawable point says so in place
/// of its axes.
std::string RenderSvg(const Plot& plot);

/// Escapes &, <, >, " and ' for HTML and SVG text and attributes.
std::string EscapeXml(const std::string& text);

}  // namespace dampsel::report
