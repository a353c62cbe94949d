#include "report/match_report.h"

#include <algorithm>

#include "common/text.h"
#include "report/html.h"

namespace dampsel::report {

void WriteMatchHtml(const rig::ReferenceFit& fit, const rig::MatchResult& m, const MatchReportInputs& in,
                    std::ostream& out) {
  HtmlPage page("dampsel match report");
  page.Paragraph("The catalogue dampers nearest to the reference fitted to " + in.title +
                 ": the r.m.s. difference of their force at the wheel from the fitted damper law, weighted by how "
                 "often the record runs at each velocity.");
  std::vector<std::vector<std::string>> inputs;
  for (const auto& [k, v] : in.rows) inputs.push_back({k, v});
  page.Table({"input", "value"}, inputs);

  page.Heading("Nearest dampers");
  std::vector<std::vector<std::string>> rows;
  int rank = 0;
  for (const auto& c : m.candidates)
    rows.push_back({std::to_string(++rank), std::to_string(c.damper.value) + " " + c.damper_name,
                    c.setting + (c.optimized ? " (nearest position)" : ""), ToText(c.distance_N, 4),
                    ToText(100.0 * c.relative_distance, 3), ToText(c.max_difference_N, 4),
                    ToText(100.0 * c.extrapolated_fraction, 3)});
  page.Table({"rank", "damper", "setting", "distance [N]", "relative [%]", "max diff [N]", "extrapolated [%]"}, rows);

  const std::vector<double>& v = m.grid.velocity_mps;
  Plot law;
  law.title = "Damper law at the wheel: the fitted reference and the nearest dampers";
  law.x.label = "deflection velocity at the wheel [m/s] (negative: compression)";
  law.y.label = "damper force at the wheel [N]";
  PlotSeries reference{"fitted reference D̄(v)", {}, {}, PlotSeries::Style::kLine, 0};
  for (double x : v) reference.x.push_back(x), reference.y.push_back(fit.DamperForce(x));
  law.series.push_back(std::move(reference));
  const int drawn = std::min<int>(in.drawn, static_cast<int>(m.candidates.size()));
  for (int i = 0; i < drawn; ++i) {
    const auto& c = m.candidates[static_cast<std::size_t>(i)];
    // Measured stretches solid, extrapolated ones dashed: one series per run
    // of grid points on the same side, sharing the candidate's colour.
    // The legend names the first measured stretch, so that it shows a solid line.
    const auto first_measured = std::find(c.extrapolated_at.begin(), c.extrapolated_at.end(), false);
    const std::size_t named = first_measured == c.extrapolated_at.end()
                                  ? 0
                                  : static_cast<std::size_t>(first_measured - c.extrapolated_at.begin());
    for (std::size_t k = 0; k < v.size();) {
      const bool beyond = c.extrapolated_at[k];
      PlotSeries s{"", {}, {}, beyond ? PlotSeries::Style::kDashed : PlotSeries::Style::kLine, i + 1};
      if (k == named) s.name = std::to_string(i + 1) + ". " + c.damper_name + " " + c.setting;
      if (k > 0) s.x.push_back(v[k - 1]), s.y.push_back(c.wheel_force_N[k - 1]);  // joined to the previous run
      for (; k < v.size() && c.extrapolated_at[k] == beyond; ++k)
        s.x.push_back(v[k]), s.y.push_back(c.wheel_force_N[k]);
      law.series.push_back(std::move(s));
    }
  }
  page.Figure(law,
              "Over the record's velocities (0.5–99.5 %); dashed where the catalogue curve runs past its "
              "measured speeds (the extrapolation rule, not data).");

  Plot weights;
  weights.title = "Velocity distribution of the record (the distance's weights)";
  weights.x.label = "deflection velocity at the wheel [m/s]";
  weights.y.label = "weight per grid point";
  PlotSeries w{"weight", {}, {}, PlotSeries::Style::kLine, 0};
  for (std::size_t k = 0; k < v.size(); ++k) w.x.push_back(v[k]), w.y.push_back(m.grid.weight[k]);
  weights.series.push_back(std::move(w));
  page.Figure(weights, "The histogram of the fitted reference's velocity over " + std::to_string(v.size()) +
                           " grid points; the distance weighs each difference by it.");
  page.Write(out);
}

}  // namespace dampsel::report
