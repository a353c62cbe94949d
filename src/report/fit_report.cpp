#include "report/fit_report.h"

#include <algorithm>
#include <cmath>

#include "common/text.h"
#include "report/html.h"

namespace dampsel::report {

void WriteFitHtml(const rig::RigRecord& record, const rig::ReferenceFit& f, const FitReportInputs& in,
                  std::ostream& out) {
  HtmlPage page("dampsel rig fit report");
  page.Paragraph("The impedance reference fitted to " + in.title +
                 " (output error: the reference is driven by the "
                 "measured force and its deflection compared with the measured one).");
  std::vector<std::vector<std::string>> inputs;
  for (const auto& [k, v] : in.rows) inputs.push_back({k, v});
  page.Heading("Record");
  page.Table({"input", "value"}, inputs);
  page.Heading("Fit");
  std::vector<std::vector<std::string>> rows = {
      {"verdict", f.usable ? "usable" : "NOT USABLE: " + f.unusable_reason},
      {"Ceres termination",
       std::string(damper::ToString(f.termination)) + (f.Converged() ? "" : " (did not converge)")},
      {"deflection error r.m.s.", ToText(1e3 * f.rms_error_m, 4) + " mm (" + ToText(100.0 * f.relative_rms_error, 3) +
                                      " % of the measured r.m.s.)"}};
  for (const auto& p : f.parameters)
    rows.push_back(
        {p.name, ToText(p.value, 6) + (std::isfinite(p.stderr_value) ? " ± " + ToText(p.stderr_value, 3) : "")});
  page.Table({"quantity", "value"}, rows);

  const std::size_t n = std::min(record.size(), f.reference_rel_m.size());
  if (n >= 2) {
    const double dt = record.t_s[1] - record.t_s[0];
    const auto half = static_cast<std::size_t>(0.5 * in.window_s / dt);
    const std::size_t mid = n / 2, k0 = mid > half ? mid - half : 0, k1 = std::min(n, mid + half + 1);
    Plot rel;
    rel.title = "Deflection: measured against the fitted reference";
    rel.x.label = "time [s]";
    rel.y.label = "deflection rel = z_s − z_us [mm]";
    PlotSeries measured{"measured", {}, {}, PlotSeries::Style::kLine, 0};
    PlotSeries fitted{"fitted reference", {}, {}, PlotSeries::Style::kDashed, 1};
    for (std::size_t k = k0; k < k1; ++k) {
      measured.x.push_back(record.t_s[k]), measured.y.push_back(1e3 * record.rel_m[k]);
      fitted.x.push_back(record.t_s[k]), fitted.y.push_back(1e3 * f.reference_rel_m[k]);
    }
    rel.series = {std::move(measured), std::move(fitted)};
    page.Figure(rel, "The middle " + ToText(in.window_s) + " s of the record.");

    // The residual over the whole record: what the reference does not explain.
    Plot residual;
    residual.title = "Deflection residual: measured − fitted";
    residual.x.label = "time [s]";
    residual.y.label = "residual [mm]";
    PlotSeries res{"measured − fitted reference", {}, {}, PlotSeries::Style::kLine, 0};
    const std::size_t every = std::max<std::size_t>(1, n / 3000);
    for (std::size_t k = 0; k < n; k += every)
      res.x.push_back(record.t_s[k]), res.y.push_back(1e3 * (record.rel_m[k] - f.reference_rel_m[k]));
    residual.series = {std::move(res)};
    page.Figure(residual, "The whole record (every " + std::to_string(every) +
                              ". sample); its r.m.s. is the fit's deflection error above.");

    // The measured force less the fitted spring and offset, against the
    // measured deflection velocity (central differences of rel), beside the
    // fitted damper law D̄(v): both from the record, so the scatter is the
    // record's own and not the reference's (which lies on D̄ by construction).
    double k_bar = 0.0, offset = 0.0;
    for (const auto& p : f.parameters) {
      if (p.name == "stiffness_Npm") k_bar = p.value;
      if (p.name == "force_offset_N") offset = p.value;
    }
    Plot force;
    force.title = "Damper force: measured against the fitted law";
    force.x.label = "measured deflection velocity [m/s] (negative: compression)";
    force.y.label = "force [N] (tension positive)";
    PlotSeries points{"measured F − F₀ − K̄·rel", {}, {}, PlotSeries::Style::kPoints, 0};
    const std::size_t stride = std::max<std::size_t>(1, n / 1500);
    double vmin = 0.0, vmax = 0.0;
    for (std::size_t k = 1; k + 1 < n; k += stride) {
      const double v = (record.rel_m[k + 1] - record.rel_m[k - 1]) / (record.t_s[k + 1] - record.t_s[k - 1]);
      points.x.push_back(v);
      points.y.push_back(record.force_N[k] - offset - k_bar * record.rel_m[k]);
      vmin = std::min(vmin, v), vmax = std::max(vmax, v);
    }
    PlotSeries law{"fitted D̄(v)", {}, {}, PlotSeries::Style::kLine, 1};
    for (int i = 0; i <= 100; ++i) {
      const double v = vmin + (vmax - vmin) * i / 100.0;
      law.x.push_back(v), law.y.push_back(f.DamperForce(v));
    }
    force.series = {std::move(points), std::move(law)};
    page.Figure(force, "Every " + std::to_string(stride) +
                           ". sample of the record (velocity by central differences of the measured deflection); "
                           "the line is the fitted reference's damper law.");
  }
  page.Write(out);
}

}  // namespace dampsel::report
