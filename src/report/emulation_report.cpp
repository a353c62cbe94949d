#include "report/emulation_report.h"

#include <algorithm>
#include <cmath>

#include "common/text.h"
#include "report/emulate_output.h"
#include "report/html.h"

namespace dampsel::report {

void WriteEmulationHtml(const verify::EmulationResult& r, const EmulationReportInputs& in, std::ostream& out) {
  HtmlPage page("dampsel emulation report");
  page.Paragraph("Emulation of " + in.title + " by the impedance-controlled test vehicle (" +
                 sim::ToString(r.controller) + " controller).");
  page.Heading("Inputs");
  std::vector<std::vector<std::string>> inputs;
  for (const auto& [k, v] : in.rows) inputs.push_back({k, v});
  page.Table({"input", "value"}, inputs);
  page.Heading("Result");
  page.Table({"quantity", "value"},
             {{"body acceleration error [%]", ToText(r.accel_error_pct, 3)},
              {"body acceleration error, Wk-weighted [%]", ToText(r.accel_error_wk_pct, 3)},
              {"working-space error [%]", ToText(r.rel_error_pct, 3)},
              {"actuator force peak / r.m.s. [N]", ToText(r.peak_force_N, 4) + " / " + ToText(r.rms_force_N, 4)},
              {"actuator power peak [W]", ToText(r.peak_power_W, 4)},
              {"command peak [N]", ToText(r.peak_command_N, 4)},
              {"command clipped by the force limit [% of time]", ToText(100.0 * r.command_saturated_fraction, 3)},
              {"lead ratio N", r.controller == sim::ControllerKind::kTwoDof ? ToText(r.lead_ratio) : "-"},
              {"verdict", r.emulatable ? "emulatable on this rig" : "not emulatable: the " + r.limit_broken}});
  if (const std::string trials = LeadTrialsText(r); !trials.empty()) {
    page.Paragraph(trials);
    page.Table(LeadTrialsHeader(), LeadTrialsRows(r));
  }

  // The window: centred on the largest acceleration difference.
  const std::size_t n = r.emulated.body_accel_mps2.size();
  std::size_t worst = 0;
  for (std::size_t k = 0; k < n; ++k) {
    if (std::abs(r.emulated.body_accel_mps2[k] - r.reference.body_accel_mps2[k]) >
        std::abs(r.emulated.body_accel_mps2[worst] - r.reference.body_accel_mps2[worst]))
      worst = k;
  }
  const auto half = static_cast<std::size_t>(0.5 * in.window_s / r.time_step_s);
  const std::size_t k0 = worst > half ? worst - half : 0, k1 = std::min(n, k0 + 2 * half + 1);
  auto series = [&](const std::vector<double>& v, const std::string& name, PlotSeries::Style style, int color,
                    double scale = 1.0) {
    PlotSeries s{name, {}, {}, style, color};
    for (std::size_t k = k0; k < k1; ++k) {
      s.x.push_back(static_cast<double>(k) * r.time_step_s);
      s.y.push_back(scale * v[k]);
    }
    return s;
  };
  const std::string window = "t = " + ToText(static_cast<double>(k0) * r.time_step_s, 4) + " to " +
                             ToText(static_cast<double>(k1 - 1) * r.time_step_s, 4) +
                             " s, around the largest acceleration difference";
  Plot acc;
  acc.title = "Body acceleration";
  acc.x.label = "time [s]";
  acc.y.label = "body acceleration [m/s²]";
  acc.series = {
      series(r.reference.body_accel_mps2, "passive car with the candidate (reference)", PlotSeries::Style::kLine, 0),
      series(r.emulated.body_accel_mps2, "test vehicle emulating it", PlotSeries::Style::kDashed, 1)};
  page.Figure(acc, "Reference against emulated body acceleration, " + window + ".");
  Plot rel;
  rel.title = "Working space";
  rel.x.label = "time [s]";
  rel.y.label = "deflection rel = z_s − z_us [mm]";
  rel.series = {series(r.reference.rel_m, "reference", PlotSeries::Style::kLine, 0, 1e3),
                series(r.emulated.rel_m, "emulated", PlotSeries::Style::kDashed, 1, 1e3)};
  page.Figure(rel, "Reference against emulated suspension deflection, same window.");
  Plot force;
  force.title = "Actuator force";
  force.x.label = "time [s]";
  force.y.label = "actuator force F_a [N]";
  force.series = {series(r.emulated.actuator_force_N, "actuator force", PlotSeries::Style::kLine, 2)};
  if (in.force_limit_N > 0.0) {
    for (const double sign : {1.0, -1.0}) {
      PlotSeries lim{sign > 0 ? "force limit" : "", {}, {}, PlotSeries::Style::kDashed, 3};
      for (const std::size_t k : {k0, k1 - 1}) {
        lim.x.push_back(static_cast<double>(k) * r.time_step_s);
        lim.y.push_back(sign * in.force_limit_N);
      }
      force.series.push_back(std::move(lim));
    }
  }
  page.Figure(force, "The actuator's force, with its limit, same window.");
  page.Write(out);
}

}  // namespace dampsel::report
