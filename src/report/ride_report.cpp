#include "report/ride_report.h"

#include <algorithm>
#include <cmath>

#include "common/text.h"
#include "report/html.h"

namespace dampsel::report {

void WriteRideHtml(const sim::RideTrace& t, const RideReportInputs& in, std::ostream& out) {
  HtmlPage page("dampsel ride report");
  page.Paragraph("The passive quarter car with " + in.title + ", simulated in the time domain.");
  std::vector<std::vector<std::string>> rows;
  for (const auto& [k, v] : in.rows) rows.push_back({k, v});
  page.Heading("Inputs and metrics");
  page.Table({"quantity", "value"}, rows);
  const double dt = t.time_step_s;
  const std::size_t n = t.body_accel_mps2.size();
  if (n >= 2 && dt > 0.0) {
    const std::size_t k0 = std::min(n - 1, static_cast<std::size_t>(in.start_s / dt));
    const std::size_t k1 = std::min(n, k0 + static_cast<std::size_t>(in.window_s / dt) + 1);
    auto series = [&](const std::vector<double>& v, const std::string& name, PlotSeries::Style style, int color,
                      double scale) {
      PlotSeries s{name, {}, {}, style, color};
      for (std::size_t k = k0; k < k1 && k < v.size(); ++k)
        s.x.push_back(static_cast<double>(k) * dt), s.y.push_back(scale * v[k]);
      return s;
    };
    auto level = [&](double y, const std::string& name, int color) {
      return PlotSeries{name,
                        {static_cast<double>(k0) * dt, static_cast<double>(k1 - 1) * dt},
                        {y, y},
                        PlotSeries::Style::kDashed,
                        color};
    };
    const std::string window =
        ToText(static_cast<double>(k0) * dt, 4) + " to " + ToText(static_cast<double>(k1 - 1) * dt, 4) + " s";
    Plot acc;
    acc.title = "Body acceleration";
    acc.x.label = "time [s]";
    acc.y.label = "body acceleration [m/s²]";
    acc.series = {series(t.body_accel_mps2, "unweighted", PlotSeries::Style::kLine, 0, 1.0),
                  series(in.weighted_accel_mps2, "Wk-weighted (ISO 2631-1)", PlotSeries::Style::kLine, 1, 1.0)};
    page.Figure(
        acc, "Body acceleration and its Wk-weighted form (what aw, VDV and MTVV are computed from), " + window + ".");
    Plot rel;
    rel.title = "Working space";
    rel.x.label = "time [s]";
    rel.y.label = "deflection rel = z_s − z_us [mm]";
    rel.series = {series(t.rel_m, "deflection", PlotSeries::Style::kLine, 0, 1e3),
                  level(1e3 * in.travel_m, "travel limits", 3), level(-1e3 * in.travel_m, "", 3)};
    page.Figure(rel, "Suspension deflection from static, with the travel limits, same window.");
    Plot tyre;
    tyre.title = "Dynamic tyre force";
    tyre.x.label = "time [s]";
    tyre.y.label = "dynamic tyre force [N]";
    tyre.series = {series(t.tyre_force_dyn_N, "dynamic tyre force", PlotSeries::Style::kLine, 2, 1.0),
                   level(-in.static_load_N, "− static load (below it the wheel lifts)", 3)};
    page.Figure(tyre, "Dynamic tyre force against the static load (road holding, DLC), same window.");
  }
  page.Write(out);
}

}  // namespace dampsel::report
