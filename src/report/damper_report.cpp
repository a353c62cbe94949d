#include "report/damper_report.h"

#include "common/text.h"
#include "report/html.h"
#include "report/table.h"

namespace dampsel::report {

void WriteDamperHtml(const DamperReportInputs& in, std::ostream& out) {
  HtmlPage page("dampsel damper report: " + in.name);
  page.Heading("Damper");
  std::vector<std::vector<std::string>> rows;
  for (const auto& [k, v] : in.facts) rows.push_back({k, v});
  page.Table({"", ""}, rows);

  page.Heading("Measured settings");
  Plot fv{"Force against velocity, every measured setting",
          {"damper velocity [m/s] (negative: compression)"},
          {"force [N] (tension positive)"},
          {},
          {}};
  rows.clear();
  int color = 0;
  for (const damper::MeasuredSetting& s : in.settings) {
    PlotSeries line{s.label, {}, {}, PlotSeries::Style::kLine, color++};
    const auto& c = s.curve.compression;
    for (std::size_t i = c.speed_mps().size(); i-- > 0;)
      line.x.push_back(-c.speed_mps()[i]), line.y.push_back(-c.force_N()[i]);
    line.x.push_back(0.0), line.y.push_back(0.0);
    const auto& r = s.curve.rebound;
    for (std::size_t i = 0; i < r.speed_mps().size(); ++i)
      line.x.push_back(r.speed_mps()[i]), line.y.push_back(r.force_N()[i]);
    fv.series.push_back(std::move(line));
    const damper::CurveFigures f = damper::ComputeFigures(s.curve);
    rows.push_back({s.label, std::to_string(c.speed_mps().size()) + " / " + std::to_string(r.speed_mps().size()),
                    ToText(c.max_speed_mps(), 3) + " / " + ToText(r.max_speed_mps(), 3),
                    ToText(f.compression.low_speed_damping_Nspm, 4), ToText(f.compression.high_speed_damping_Nspm, 4),
                    ToText(f.rebound.low_speed_damping_Nspm, 4), ToText(f.rebound.high_speed_damping_Nspm, 4)});
  }
  page.Figure(fv, "The measured points of each setting, joined; nothing is drawn beyond them.");
  page.Table({"setting", "points C / R", "measured to C / R [m/s]", "C low [N·s/m]", "C high [N·s/m]", "R low [N·s/m]",
              "R high [N·s/m]"},
             rows);

  if (in.adjustable) {
    const damper::AdjustableDamper& a = *in.adjustable;
    page.Heading("Adjuster map");
    page.Paragraph("Force against each adjuster along its measured sweep (the other adjusters at the base setting " +
                   damper::FormatPosition(a.base(), a.ranges()) +
                   "): dots are measured settings, lines the adjuster model between them.");
    for (const damper::AdjusterRange& r : a.ranges()) {
      Plot map{"Force against " + r.name,
               {WithUnit(r.name, r.unit) + " (softer " +
                (r.softer == damper::Softer::kIncreasing ? "upwards" : "downwards") + ")"},
               {"force magnitude [N]"},
               {},
               {}};
      color = 0;
      for (const double v : {0.05, 0.1, 0.25}) {
        for (int b = 0; b < 2; ++b) {
          const std::string name = std::string(b == 0 ? "compression" : "rebound") + " at " + ToText(v) + " m/s";
          PlotSeries model{name, {}, {}, b == 0 ? PlotSeries::Style::kLine : PlotSeries::Style::kDashed, color};
          PlotSeries measured{"", {}, {}, PlotSeries::Style::kPoints, color};
          damper::AdjusterPosition p = a.base();
          for (int k = 0; k <= 100; ++k) {
            p[r.name] = r.min + (r.max - r.min) * k / 100.0;
            const damper::Curve c = a.At(p);
            model.x.push_back(p[r.name]), model.y.push_back((b == 0 ? c.compression : c.rebound).At(v).force_N);
          }
          for (double x : r.measured) {
            p[r.name] = x;
            const damper::MeasuredSetting* m = a.MeasuredAt(p);
            if (!m) continue;
            measured.x.push_back(x),
                measured.y.push_back((b == 0 ? m->curve.compression : m->curve.rebound).At(v).force_N);
          }
          map.series.push_back(std::move(model));
          map.series.push_back(std::move(measured));
        }
        ++color;
      }
      page.Figure(map, "Solid: compression, dashed: rebound. " +
                           std::string(r.step_from_measured ? "The manufacturer's step is not known; " : "") +
                           "realizable from " + ToText(r.min) + " to " + ToText(r.max) + " " + r.unit +
                           " in steps of " + ToText(r.step) + ".");
    }
  }
  if (!in.dyno_runs.empty()) {
    page.Heading("Dyno runs");
    Plot fx{"Force against displacement (work loops)",
            {"displacement from the mean [mm] (negative: compressed)"},
            {"force [N] (tension positive)"},
            {},
            {}};
    Plot fv_loop{"Force against velocity, every sample of the used half-cycles",
                 {"damper velocity [m/s] (negative: compression)"},
                 {"force [N] (tension positive)"},
                 {},
                 {}};
    std::vector<std::string> missing;
    color = 0;
    for (const DynoLoop& run : in.dyno_runs) {
      if (run.force_N.empty()) {
        missing.push_back(run.setting);
        continue;
      }
      PlotSeries x{run.setting, {}, run.force_N, PlotSeries::Style::kLine, color};
      for (double d : run.displacement_m) x.x.push_back(1e3 * d);
      fx.series.push_back(std::move(x));
      fv_loop.series.push_back({run.setting, run.velocity_mps, run.force_N, PlotSeries::Style::kLine, color++});
    }
    if (!fx.series.empty()) {
      page.Figure(fx,
                  "Filtered as imported, the force's sign fixed and the gas force removed; the area of a loop is "
                  "the energy the damper dissipates per cycle.");
      page.Figure(fv_loop,
                  "The same samples against velocity: the spread about the binned curve is the hysteresis "
                  "and the run-to-run scatter the binned median removes.");
    }
    if (!missing.empty()) {
      std::string list;
      for (const std::string& m : missing) list += (list.empty() ? "" : ", ") + m;
      page.Paragraph("No samples stored for " + list +
                     ": imported before catalogue schema 6. To draw their loops, delete those settings (dampsel db "
                     "delete setting ID --db FILE --yes) and import the dyno files again.");
    }
  }
  page.Write(out);
}

}  // namespace dampsel::report
