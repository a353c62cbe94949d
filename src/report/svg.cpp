#include "report/svg.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "common/text.h"

namespace dampsel::report {
namespace {

// Twelve colours that can be told apart (Tableau's ten, olive-dark and
// navy); past twelve, the same colours again with a dotted line.
constexpr const char* kPalette[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b",
                                    "#e377c2", "#17becf", "#7f7f7f", "#bcbd22", "#393b79", "#637939"};
constexpr int kMarginLeft = 70, kMarginRight = 20, kMarginTop = 34, kMarginBottom = 48;
constexpr int kLegendRow = 15;  // px per legend entry, below the plot

const char* Color(int i) { return kPalette[static_cast<std::size_t>(std::abs(i)) % std::size(kPalette)]; }

// The stroke-dasharray attribute of a series: dashed for kDashed (the
// plots' "beyond the data"), dotted for a colour's second use.
std::string Dash(const PlotSeries& s, bool legend) {
  const bool second = static_cast<std::size_t>(std::abs(s.color)) >= std::size(kPalette);
  if (s.style == PlotSeries::Style::kDashed) return legend ? " stroke-dasharray=\"4,3\"" : " stroke-dasharray=\"6,4\"";
  return second ? " stroke-dasharray=\"1.5,2.5\"" : "";
}

bool Drawable(double v, bool log) { return std::isfinite(v) && (!log || v > 0.0); }

struct Scale {
  double lo, hi;
  bool log;
  double pixel_lo, pixel_hi;
  double operator()(double v) const {
    const double a = log ? std::log10(lo) : lo, b = log ? std::log10(hi) : hi, x = log ? std::log10(v) : v;
    return pixel_lo + (x - a) / (b - a) * (pixel_hi - pixel_lo);
  }
};

// Ticks: 1, 2, 5 × 10^k steps on a linear axis; decades (or 1-2-5 within
// them when the axis spans less than two) on a log axis.
std::vector<double> Ticks(double lo, double hi, bool log) {
  std::vector<double> t;
  if (log) {
    const int a = static_cast<int>(std::floor(std::log10(lo))), b = static_cast<int>(std::ceil(std::log10(hi)));
    const bool fine = b - a <= 2;
    for (int k = a; k <= b; ++k) {
      for (double m : fine ? std::vector<double>{1, 2, 5} : std::vector<double>{1}) {
        const double v = m * std::pow(10.0, k);
        if (v >= lo * (1 - 1e-9) && v <= hi * (1 + 1e-9)) t.push_back(v);
      }
    }
    return t;
  }
  const double raw = (hi - lo) / 5.0, mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double step = raw / mag < 1.5 ? mag : raw / mag < 3.5 ? 2 * mag : raw / mag < 7.5 ? 5 * mag : 10 * mag;
  for (double v = std::ceil(lo / step) * step; v <= hi + 1e-9 * step; v += step)
    t.push_back(std::abs(v) < 1e-12 * step ? 0.0 : v);
  return t;
}

// Data bounds, padded (linear) or widened to whole decades' edges (log).
std::pair<double, double> Bounds(const Plot& p, bool x_axis) {
  const bool log = x_axis ? p.x.log : p.y.log;
  double lo = INFINITY, hi = -INFINITY;
  for (const PlotSeries& s : p.series) {
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      if (!Drawable(s.x[i], p.x.log) || !Drawable(s.y[i], p.y.log)) continue;
      const double v = x_axis ? s.x[i] : s.y[i];
      lo = std::min(lo, v), hi = std::max(hi, v);
    }
  }
  if (x_axis) {
    for (const PlotMarker& m : p.markers) {
      if (Drawable(m.x, log)) lo = std::min(lo, m.x), hi = std::max(hi, m.x);
    }
  }
  if (!(lo <= hi)) return {NAN, NAN};
  if (log) {
    if (hi / lo < 1.5) lo /= 1.5, hi *= 1.5;
    return {lo, hi};
  }
  if (hi - lo < 1e-12 * std::max(1.0, std::abs(hi))) lo -= 1.0, hi += 1.0;
  const double pad = 0.04 * (hi - lo);
  return {lo - pad, hi + pad};
}

}  // namespace

std::string EscapeXml(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string RenderSvg(const Plot& p) {
  std::ostringstream o;
  const int w = p.width_px, h = p.height_px;
  // The legend goes below the plot, never over the data: the image grows by a row per named series.
  const auto named =
      std::count_if(p.series.begin(), p.series.end(), [](const PlotSeries& s) { return !s.name.empty(); });
  const int total_h = h + (named > 0 ? 6 + kLegendRow * static_cast<int>(named) : 0);
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"plot\" width=\"" << w << "\" height=\"" << total_h
    << "\" viewBox=\"0 0 " << w << ' ' << total_h << "\" role=\"img\" aria-label=\"" << EscapeXml(p.title) << "\">";
  o << "<title>" << EscapeXml(p.title) << "</title>";
  o << "<rect width=\"" << w << "\" height=\"" << total_h << "\" fill=\"#fff\"/>";
  o << "<text x=\"" << w / 2 << "\" y=\"20\" text-anchor=\"middle\" font-size=\"14\" font-weight=\"bold\">"
    << EscapeXml(p.title) << "</text>";
  const auto [x0, x1] = Bounds(p, true);
  const auto [y0, y1] = Bounds(p, false);
  if (!std::isfinite(x0) || !std::isfinite(y0)) {
    o << "<text x=\"" << w / 2 << "\" y=\"" << h / 2
      << "\" text-anchor=\"middle\" font-size=\"13\">no data to plot</text></svg>";
    return o.str();
  }
  const Scale sx{x0, x1, p.x.log, static_cast<double>(kMarginLeft), static_cast<double>(w - kMarginRight)};
  const Scale sy{y0, y1, p.y.log, static_cast<double>(h - kMarginBottom), static_cast<double>(kMarginTop)};
  o << "<g font-size=\"11\" fill=\"#333\">";
  for (double t : Ticks(x0, x1, p.x.log)) {
    o << "<line x1=\"" << sx(t) << "\" x2=\"" << sx(t) << "\" y1=\"" << kMarginTop << "\" y2=\"" << h - kMarginBottom
      << "\" stroke=\"#e5e5e5\"/><text x=\"" << sx(t) << "\" y=\"" << h - kMarginBottom + 15
      << "\" text-anchor=\"middle\">" << ToText(t, 4) << "</text>";
  }
  for (double t : Ticks(y0, y1, p.y.log)) {
    o << "<line x1=\"" << kMarginLeft << "\" x2=\"" << w - kMarginRight << "\" y1=\"" << sy(t) << "\" y2=\"" << sy(t)
      << "\" stroke=\"#e5e5e5\"/><text x=\"" << kMarginLeft - 6 << "\" y=\"" << sy(t) + 4 << "\" text-anchor=\"end\">"
      << ToText(t, 4) << "</text>";
  }
  o << "<rect x=\"" << kMarginLeft << "\" y=\"" << kMarginTop << "\" width=\"" << w - kMarginLeft - kMarginRight
    << "\" height=\"" << h - kMarginTop - kMarginBottom << "\" fill=\"none\" stroke=\"#999\"/>";
  o << "<text x=\"" << (kMarginLeft + w - kMarginRight) / 2 << "\" y=\"" << h - 10
    << "\" text-anchor=\"middle\" font-size=\"12\">" << EscapeXml(p.x.label) << "</text>";
  o << "<text transform=\"translate(16," << (kMarginTop + h - kMarginBottom) / 2
    << ") rotate(-90)\" text-anchor=\"middle\" font-size=\"12\">" << EscapeXml(p.y.label) << "</text></g>";
  for (const PlotMarker& m : p.markers) {
    if (!Drawable(m.x, p.x.log)) continue;
    o << "<g><title>" << EscapeXml(m.label) << "</title><line x1=\"" << sx(m.x) << "\" x2=\"" << sx(m.x) << "\" y1=\""
      << kMarginTop << "\" y2=\"" << h - kMarginBottom << "\" stroke=\"#666\" stroke-dasharray=\"2,3\"/><text x=\""
      << sx(m.x) + 3 << "\" y=\"" << kMarginTop + 12 << "\" font-size=\"10\" fill=\"#666\">" << EscapeXml(m.label)
      << "</text></g>";
  }
  o << "<g fill=\"none\" stroke-width=\"1.6\">";
  for (const PlotSeries& s : p.series) {
    o << "<g class=\"series\"><title>" << EscapeXml(s.name) << "</title>";
    std::string points;
    auto flush = [&] {
      if (!points.empty()) {
        o << "<polyline stroke=\"" << Color(s.color) << "\"" << Dash(s, false) << " points=\"" << points << "\"/>";
      }
      points.clear();
    };
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      if (!Drawable(s.x[i], p.x.log) || !Drawable(s.y[i], p.y.log)) {
        flush();
        continue;
      }
      if (s.style == PlotSeries::Style::kPoints) {
        o << "<circle cx=\"" << sx(s.x[i]) << "\" cy=\"" << sy(s.y[i]) << "\" r=\"2.2\" fill=\"" << Color(s.color)
          << "\"/>";
      } else {
        points += ToText(sx(s.x[i]), 6) + "," + ToText(sy(s.y[i]), 6) + " ";
      }
    }
    flush();
    o << "</g>";
  }
  o << "</g>";
  // Legend: one entry per named series, below the plot.
  int row = 0;
  o << "<g font-size=\"11\" class=\"legend\">";
  for (const PlotSeries& s : p.series) {
    if (s.name.empty()) continue;
    const int y = h + 6 + kLegendRow * row++ + 10;
    if (s.style == PlotSeries::Style::kPoints) {
      o << "<circle cx=\"" << kMarginLeft + 17 << "\" cy=\"" << y - 4 << "\" r=\"3\" fill=\"" << Color(s.color)
        << "\"/>";
    } else {
      o << "<line x1=\"" << kMarginLeft + 8 << "\" x2=\"" << kMarginLeft + 26 << "\" y1=\"" << y - 4 << "\" y2=\""
        << y - 4 << "\" stroke=\"" << Color(s.color) << "\" stroke-width=\"2\"" << Dash(s, true) << "/>";
    }
    o << "<text x=\"" << kMarginLeft + 30 << "\" y=\"" << y << "\">" << EscapeXml(s.name) << "</text>";
  }
  o << "</g></svg>";
  return o.str();
}

}  // namespace dampsel::report
