#include "report/rank_report.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "common/text.h"
#include "report/html.h"
#include "ride/stochastic.h"

namespace dampsel::report {
namespace {

std::string Label(const rank::Candidate& c) {
  std::string s;
  if (c.rank > 0) {
    s = "#";  // appended piecewise: GCC 12 warns falsely (-Wrestrict) on "#" + std::to_string(...)
    s += std::to_string(c.rank);
    s += ' ';
  }
  s += c.damper_name;
  s += ' ';
  s += c.setting;
  return s;
}

std::string Pct(double fraction) { return fraction < 5e-4 ? "0" : ToText(100.0 * fraction, 3); }

// One branch as signed (v, F) samples: solid inside the measured speeds,
// dashed beyond them up to `limit_mps`.
void AddBranch(Plot& plot, const damper::Branch& b, double sign, double limit_mps, int color, const std::string& name) {
  PlotSeries in{name, {}, {}, PlotSeries::Style::kLine, color}, out{"", {}, {}, PlotSeries::Style::kDashed, color};
  const double vmax = b.max_speed_mps();
  for (int i = 0; i <= 80; ++i) {
    const double v = std::min(vmax, limit_mps) * i / 80.0;
    in.x.push_back(sign * v), in.y.push_back(sign * b.At(v).force_N);
  }
  if (limit_mps > vmax) {
    for (int i = 0; i <= 20; ++i) {
      const double v = vmax + (limit_mps - vmax) * i / 20.0;
      out.x.push_back(sign * v), out.y.push_back(sign * b.At(v).force_N);
    }
  }
  plot.series.push_back(std::move(in));
  if (!out.x.empty()) plot.series.push_back(std::move(out));
}

double Phi(double x) { return 0.5 * std::erfc(-x / std::numbers::sqrt2); }

// A velocity distribution as two series of one colour: solid inside the
// curve's measured speeds [−vc, vr], dashed beyond (NaN gaps keep them apart).
void AddSplitByRange(Plot* plot, const std::string& name, int color, const std::vector<double>& v,
                     const std::vector<double>& y, double vc, double vr) {
  PlotSeries inside{name, {}, {}, PlotSeries::Style::kLine, color},
      beyond{"", {}, {}, PlotSeries::Style::kDashed, color};
  for (std::size_t k = 0; k < v.size(); ++k) {
    const bool in_range = v[k] >= -vc && v[k] <= vr;
    (in_range ? inside : beyond).x.push_back(v[k]), (in_range ? inside : beyond).y.push_back(y[k]);
    (in_range ? beyond : inside).x.push_back(NAN), (in_range ? beyond : inside).y.push_back(NAN);
  }
  plot->series.push_back(std::move(inside));
  plot->series.push_back(std::move(beyond));
}

}  // namespace

void WriteRankHtml(const rank::RankResult& r, const RankRunInputs& in, std::ostream& out) {
  constexpr int kPlotted = 5;  // candidates drawn in the plots
  HtmlPage page("dampsel rank report");
  // The candidates drawn: the first feasible ones, else the first ones.
  std::vector<const rank::Candidate*> shown;
  for (const auto& c : r.candidates)
    if (c.score.feasible && static_cast<int>(shown.size()) < kPlotted) shown.push_back(&c);
  if (shown.empty()) {
    for (const auto& c : r.candidates)
      if (static_cast<int>(shown.size()) < kPlotted) shown.push_back(&c);
  }
  const int feasible = r.feasible_candidates();

  page.Heading("Decision");
  for (const std::string& line : DecisionParagraphs(r, in)) page.Paragraph(line);
  for (const std::string& line : VerificationParagraphs(r)) page.Paragraph(line);
  if (r.spec && r.ideal) {
    const rank::TargetSpec& spec = *r.spec;
    std::vector<std::vector<std::string>> rows;
    for (std::size_t i = 0; i < spec.speeds_mps.size(); ++i) {
      rows.push_back({ToText(spec.speeds_mps[i], 4), ToText(spec.compression_N[i], 4),
                      ToText(spec.compression_min_N[i], 4), ToText(spec.compression_max_N[i], 4),
                      ToText(spec.rebound_N[i], 4), ToText(spec.rebound_min_N[i], 4),
                      ToText(spec.rebound_max_N[i], 4)});
    }
    page.Heading("Target curve");
    page.Paragraph(SpecParagraph(spec, *r.ideal));
    page.Table({"speed [m/s]", "compression [N]", "min [N]", "max [N]", "rebound [N]", "min [N]", "max [N]"}, rows);
    page.Paragraph(ToleranceParagraph(spec));
  }

  page.Heading("Inputs");
  std::vector<std::vector<std::string>> rows;
  for (auto* f = model::QuarterCarFieldsBegin(); f != model::QuarterCarFieldsEnd(); ++f)
    rows.push_back({f->name, ToText(in.vehicle.car.*(f->member))});
  rows.push_back({"motion_ratio", ToText(in.vehicle.motion_ratio)});
  rows.push_back({"travel_m", ToText(std::min(in.vehicle.travel_compression_m, in.vehicle.travel_extension_m))});
  for (const auto& s : in.scenarios) rows.push_back({"scenario", s.name + " (weight " + ToText(s.weight) + ")"});
  for (const auto& [k, v] : in.settings) rows.push_back({k, v});
  page.Table({"input", "value"}, rows);

  if (!in.vehicle_caveat.empty()) page.Paragraph("Caveat: " + in.vehicle_caveat);
  if (!in.left_out.empty()) page.Paragraph(OneBranchLine("ranked", in.left_out));
  if (!in.settings_only.empty()) page.Paragraph(SettingsOnlyLine(in));
  page.Heading("Ranking");
  if (feasible == 0) {
    page.Paragraph(
        "No feasible damper: every candidate breaks a constraint (column 'verdict'). The plots show the first " +
        Counted(static_cast<long long>(shown.size()), "candidate") + " anyway.");
  } else {
    page.Paragraph(std::to_string(feasible) + " feasible candidates.");
  }
  if (const std::string installed = InstalledVerdict(r, in); !installed.empty()) page.Paragraph(installed);
  if (r.unchecked_candidates > 0) {
    page.Paragraph(std::to_string(r.unchecked_candidates) +
                   " more candidates passed the screening below these and were not checked in the time domain.");
  }
  for (const bool feasible_part : {true, false}) {
    rows.clear();
    for (const auto& c : r.candidates) {
      if (c.score.feasible != feasible_part) continue;
      std::string ver = "-";
      if (c.verification) {
        const rank::Verification& v = *c.verification;
        ver = ToText(v.accel_error_pct, 3) + " % / " + ToText(v.rel_error_pct, 3) + " %" +
              (v.emulatable ? "" : " (not emulatable: " + v.limit_broken + ")") + "; needs " +
              ToText(v.requirement.peak_force_N, 4) + " N, " + ToText(v.requirement.peak_power_W, 4) + " W";
      }
      const std::string interp =
          std::isnan(c.interpolation_error_pct) ? "unknown" : ToText(c.interpolation_error_pct, 2);
      std::vector<std::string> row{c.damper_name,
                                   c.setting,
                                   ToText(c.score.cost, 4),
                                   ToText(c.score.comfort_index, 4),
                                   ToText(c.score.road_index, 4),
                                   ToText(c.zeta_compression, 2) + " / " + ToText(c.zeta_rebound, 2),
                                   Pct(c.score.extrapolated_fraction),
                                   interp,
                                   feasible_part ? ver : c.score.violated};
      if (feasible_part) row.insert(row.begin(), std::to_string(c.rank));
      rows.push_back(std::move(row));
    }
    if (rows.empty()) continue;
    std::vector<std::string> header{
        "damper",          "setting",           "cost",
        "comfort index",   "road index",        "ζ C / R",
        "beyond data [%]", "interp. error [%]", feasible_part ? "emulation error acc / ws" : "why infeasible"};
    if (feasible_part) header.insert(header.begin(), "rank");
    page.Paragraph(feasible_part ? "Feasible candidates, best first:" : "Infeasible candidates, in cost order:");
    page.Table(header, rows);
  }

  // Force–velocity curves of the candidates shown, at a common speed range.
  // To 3σ of the fastest scenario, or 2.5× the longest measured range if that is shorter.
  double limit = 0.0, measured = 0.0;
  for (const auto* c : shown) {
    measured = std::max({measured, c->curve.compression.max_speed_mps(), c->curve.rebound.max_speed_mps()});
    for (const auto& s : c->score.scenarios)
      if (std::isfinite(s.damper_velocity_rms_mps)) limit = std::max(limit, 3.0 * s.damper_velocity_rms_mps);
  }
  limit = limit > 0.0 ? std::min(limit, 2.5 * measured) : 1.5 * measured;
  Plot fv{"Force against velocity (at the damper)",
          {"damper velocity [m/s] (negative: compression)"},
          {"force [N] (tension positive)"},
          {},
          {}};
  int color = 0;
  for (const auto* c : shown) {
    AddBranch(fv, c->curve.compression, -1.0, limit, color, Label(*c));
    AddBranch(fv, c->curve.rebound, 1.0, limit, color, "");
    if (!c->optimized) {  // a measured setting: its points
      PlotSeries pts{"", {}, {}, PlotSeries::Style::kPoints, color};
      for (int b = 0; b < 2; ++b) {
        const damper::Branch& br = b == 0 ? c->curve.compression : c->curve.rebound;
        for (std::size_t i = 0; i < br.speed_mps().size(); ++i) {
          if (br.speed_mps()[i] > limit) break;
          pts.x.push_back((b == 0 ? -1.0 : 1.0) * br.speed_mps()[i]);
          pts.y.push_back((b == 0 ? -1.0 : 1.0) * br.force_N()[i]);
        }
      }
      fv.series.push_back(std::move(pts));
    }
    ++color;
  }
  if (r.ideal) {
    const damper::Curve ideal = r.ideal->parameters.ToCurve();
    AddBranch(fv, ideal.compression, -1.0, limit, color, "target " + r.ideal->Describe());
    AddBranch(fv, ideal.rebound, 1.0, limit, color, "");
    if (r.spec) {  // the band at the spec's speeds
      PlotSeries lo{"target band (" + ToText(r.spec->band_pct) + " % of its cost): lowest",
                    {},
                    {},
                    PlotSeries::Style::kPoints,
                    color},
          hi{"target band: highest", {}, {}, PlotSeries::Style::kPoints, color + 1};
      for (std::size_t i = 0; i < r.spec->speeds_mps.size(); ++i) {
        const double v = r.spec->speeds_mps[i];
        lo.x.insert(lo.x.end(), {-v, v}),
            lo.y.insert(lo.y.end(), {-r.spec->compression_min_N[i], r.spec->rebound_min_N[i]});
        hi.x.insert(hi.x.end(), {-v, v}),
            hi.y.insert(hi.y.end(), {-r.spec->compression_max_N[i], r.spec->rebound_max_N[i]});
      }
      fv.series.push_back(std::move(lo));
      fv.series.push_back(std::move(hi));
    }
    color += 3;
  }
  {  // the installed damper: linear at the damper
    const double c = in.vehicle.car.suspension_damping_Nspm / (in.vehicle.motion_ratio * in.vehicle.motion_ratio);
    fv.series.push_back({"installed " + ToText(in.vehicle.car.suspension_damping_Nspm) + " N·s/m at the wheel",
                         {-limit, limit},
                         {-c * limit, c * limit},
                         PlotSeries::Style::kLine,
                         color});
  }
  page.Figure(fv,
              "Solid: inside the measured speeds; dashed: the extrapolation rule (the high-speed rate continued); "
              "dots: measured points "
              "(measured settings). Positions between settings are the adjuster model's curve.");

  if (!r.pareto.empty() || !r.ideal_front.empty()) {
    page.Heading("Comfort and road holding");
    Plot pf{"Comfort/road front (1 = as delivered)",
            {"comfort index (Wk aw relative)"},
            {"road index (DLC relative)"},
            {},
            {}};
    PlotSeries cat{"catalogue (feasible, non-dominated)", {}, {}, PlotSeries::Style::kPoints, 0};
    for (const auto& p : r.pareto) cat.x.push_back(p.comfort_index), cat.y.push_back(p.road_index);
    PlotSeries ideal{"ideal damper at the same weights", {}, {}, PlotSeries::Style::kLine, 1};
    for (const auto& p : r.ideal_front) ideal.x.push_back(p.comfort_index), ideal.y.push_back(p.road_index);
    pf.series = {cat, ideal};
    page.Figure(pf);
  }

  page.Heading("Metrics per scenario");
  rows.clear();
  for (const auto* c : shown) {
    for (std::size_t i = 0; i < c->score.scenarios.size() && i < in.scenarios.size(); ++i) {
      const auto& s = c->score.scenarios[i];
      rows.push_back({Label(*c), in.scenarios[i].name, ToText(s.aw_mps2, 3), ToText(s.dlc, 3),
                      ToText(1e3 * s.rel_rms_m, 3), ToText(1e3 * s.rel_peak_m, 3),
                      std::isfinite(s.damper_velocity_rms_mps) ? ToText(s.damper_velocity_rms_mps, 3) : "-",
                      Pct(s.extrapolated_fraction)});
    }
  }
  page.Table({"candidate", "scenario", "aw [m/s²]", "DLC", "ws rms [mm]", "ws 3σ or peak [mm]",
              "damper velocity rms [m/s]", "beyond data [%]"},
             rows);

  // The damper-velocity distribution on each random road.
  for (std::size_t i = 0; i < in.scenarios.size(); ++i) {
    if (in.scenarios[i].kind != rank::Scenario::Kind::kRandomRoad) continue;
    Plot hist{"Damper velocity on " + in.scenarios[i].name,
              {"damper velocity [m/s] (negative: compression)"},
              {"probability density [s/m]"},
              {},
              {}};
    std::vector<std::vector<std::string>> split;
    color = 0;
    for (const auto* c : shown) {
      const double sigma = c->score.scenarios[i].damper_velocity_rms_mps;
      if (!(sigma > 0.0)) continue;
      const double vc = c->curve.compression.max_speed_mps(), vr = c->curve.rebound.max_speed_mps();
      std::vector<double> vs, pdf;
      for (int k = -200; k <= 200; ++k) {
        const double v = 4.0 * sigma * k / 200.0;
        vs.push_back(v);
        pdf.push_back(std::exp(-0.5 * v * v / (sigma * sigma)) / (sigma * std::sqrt(2.0 * std::numbers::pi)));
      }
      AddSplitByRange(&hist, Label(*c), color, vs, pdf, vc, vr);
      const auto fig = damper::ComputeFigures(c->curve);
      const double kc = fig.compression.knee_speed_mps, kr = fig.rebound.knee_speed_mps;
      split.push_back({Label(*c), ToText(sigma, 3), ToText(kc, 3) + " / " + ToText(kr, 3), Pct(0.5 - Phi(-kc / sigma)),
                       Pct(Phi(-kc / sigma)), Pct(0.5 - Phi(-kr / sigma)), Pct(Phi(-kr / sigma)),
                       Pct(c->score.scenarios[i].extrapolated_fraction)});
      if (color == 0)
        hist.markers = {{-vc, "data end (#" + std::to_string(c->rank) + ")"},
                        {vr, "data end (#" + std::to_string(c->rank) + ")"}};
      ++color;
    }
    page.Heading("Velocity distribution: " + in.scenarios[i].name);
    page.Figure(hist,
                "The Gaussian damper velocity of each candidate's statistical linearization; dashed beyond its "
                "measured speeds. "
                "Rules: the first candidate's data range.");
    page.Table({"candidate", "σ [m/s]", "knee C / R [m/s]", "low-speed compression [%]", "high-speed compression [%]",
                "low-speed rebound [%]", "high-speed rebound [%]", "beyond data [%]"},
               split);
  }

  // The damper-velocity histogram over each bump, from the simulation the
  // screening runs (rank::BumpDamperVelocity): the share of the time spent in
  // each velocity bin, as a density.
  for (std::size_t i = 0; i < in.scenarios.size(); ++i) {
    const rank::Scenario& scenario = in.scenarios[i];
    if (scenario.kind != rank::Scenario::Kind::kBump) continue;
    std::vector<std::vector<double>> velocities;
    double v_max = 0.0;
    for (const auto* c : shown) {
      velocities.push_back(rank::BumpDamperVelocity(in.vehicle, scenario, c->curve));
      for (double v : velocities.back()) v_max = std::max(v_max, std::abs(v));
    }
    if (!(v_max > 0.0)) continue;
    constexpr int kBins = 80;
    const double width = 2.0 * v_max / kBins;
    Plot hist{"Damper velocity over " + scenario.name,
              {"damper velocity [m/s] (negative: compression)"},
              {"time share density [s/m]", true},
              {},
              {}};
    std::vector<std::vector<std::string>> split;
    color = 0;
    for (std::size_t k = 0; k < shown.size(); ++k) {
      const rank::Candidate& c = *shown[k];
      const std::vector<double>& vel = velocities[k];
      std::vector<double> count(kBins, 0.0);
      for (double v : vel)
        count[std::min<std::size_t>(kBins - 1, static_cast<std::size_t>((v + v_max) / width))] += 1.0;
      const double vc = c.curve.compression.max_speed_mps(), vr = c.curve.rebound.max_speed_mps();
      std::vector<double> centre, density;
      for (int b = 0; b < kBins; ++b) {
        centre.push_back(-v_max + (b + 0.5) * width);
        density.push_back(count[b] / (static_cast<double>(vel.size()) * width));
      }
      AddSplitByRange(&hist, Label(c), color, centre, density, vc, vr);
      const auto fig = damper::ComputeFigures(c.curve);
      const double kc = fig.compression.knee_speed_mps, kr = fig.rebound.knee_speed_mps;
      auto share = [&](auto&& in_bin) {
        return static_cast<double>(std::count_if(vel.begin(), vel.end(), in_bin)) / static_cast<double>(vel.size());
      };
      split.push_back(
          {Label(c), ToText(v_max, 3), ToText(kc, 3) + " / " + ToText(kr, 3),
           Pct(share([&](double v) { return v < 0.0 && v >= -kc; })), Pct(share([&](double v) { return v < -kc; })),
           Pct(share([&](double v) { return v > 0.0 && v <= kr; })), Pct(share([&](double v) { return v > kr; })),
           Pct(share([&](double v) { return v < -vc || v > vr; }))});
      if (color == 0)
        hist.markers = {{-vc, "data end (#" + std::to_string(c.rank) + ")"},
                        {vr, "data end (#" + std::to_string(c.rank) + ")"}};
      ++color;
    }
    page.Heading("Velocity distribution: " + scenario.name);
    page.Figure(hist, "The damper velocity of each candidate over the simulated bump (" +
                          ToText(scenario.bump_height_m) + " m at " + ToText(scenario.speed_mps) +
                          " m/s, 3 s at 1 kHz): the share of the time in each of " + std::to_string(kBins) +
                          " bins (log scale: the car is near rest most of the time), dashed beyond the curve's "
                          "measured speeds. Rules: the first "
                          "candidate's data range.");
    page.Table({"candidate", "largest |v| [m/s]", "knee C / R [m/s]", "low-speed compression [%]",
                "high-speed compression [%]", "low-speed rebound [%]", "high-speed rebound [%]", "beyond data [%]"},
               split);
  }

  // Transmissibilities at each candidate's mean linearized rate over the random roads.
  Plot body{"Body acceleration per road velocity |z̈s/żr|", {"frequency [Hz]", true}, {"|z̈s/żr| [1/s]", true}, {}, {}};
  Plot tyre{"Dynamic tyre force per road velocity |F_tyre/żr|",
            {"frequency [Hz]", true},
            {"|F_tyre/żr| [N·s/m]", true},
            {},
            {}};
  color = 0;
  {
    const double installed =
        in.vehicle.car.suspension_damping_Nspm / (in.vehicle.motion_ratio * in.vehicle.motion_ratio);
    const ride::Transmissibility t = ride::PassiveTransmissibility(in.vehicle, installed);
    const std::string name = "installed (" + ToText(installed, 4) + " N·s/m)";
    body.series.push_back({name, t.frequency_hz, t.body_accel_per_road_velocity, PlotSeries::Style::kDashed, 0});
    tyre.series.push_back({name, t.frequency_hz, t.tyre_force_per_road_velocity_Nspm, PlotSeries::Style::kDashed, 0});
    color = 1;
  }
  for (const auto* c : shown) {
    double rate = 0.0, n = 0.0;
    for (const auto& s : c->score.scenarios)
      if (!s.bump && std::isfinite(s.linearized_rate_Nspm)) rate += s.linearized_rate_Nspm, n += 1.0;
    if (n == 0.0) continue;
    const ride::Transmissibility t = ride::PassiveTransmissibility(in.vehicle, rate / n);
    const std::string name = Label(*c) + " (" + ToText(rate / n, 4) + " N·s/m)";
    body.series.push_back({name, t.frequency_hz, t.body_accel_per_road_velocity, PlotSeries::Style::kLine, color});
    tyre.series.push_back({name, t.frequency_hz, t.tyre_force_per_road_velocity_Nspm, PlotSeries::Style::kLine, color});
    ++color;
  }
  if (body.series.size() > 1) {
    page.Heading("Transmissibility");
    page.Paragraph("The linear car with each candidate's statistical linearization, averaged over the random roads.");
    page.Figure(body);
    page.Figure(tyre);
  }

  // The emulation on the test vehicle, one panel per scenario: the target
  // and the first verified candidates (rank --verify; a stored run has no traces).
  struct Traced {
    std::string name;
    const rank::Verification* v;
  };
  std::vector<Traced> traced;
  if (r.ideal_verification && !r.ideal_verification->traces.empty())
    traced.push_back({"target", &*r.ideal_verification});
  for (const rank::Candidate& c : r.candidates) {
    if (c.verification && !c.verification->traces.empty() && traced.size() < 4)
      traced.push_back({Label(c), &*c.verification});
  }
  if (!traced.empty()) {
    page.Heading("Verification: the emulation on the test vehicle");
    page.Paragraph("The first " + ToText(rank::Verification::Traces::kTraceSeconds) +
                   " s of each scenario: the target and up to three verified candidates. The errors are the worst over "
                   "every scenario; 'needs' is the actuator the curve needs without limits.");
    for (std::size_t k = 0; k < traced.front().v->traces.size(); ++k) {
      const std::string& scenario = traced.front().v->traces[k].scenario;
      Plot accel{"Body acceleration on " + scenario + ": reference (dashed) and emulated (solid)",
                 {"time [s]"},
                 {"z̈s [m/s²]"},
                 {},
                 {}};
      Plot force{"Actuator force on " + scenario, {"time [s]"}, {"force [N]"}, {}, {}};
      for (std::size_t c = 0; c < traced.size(); ++c) {
        if (k >= traced[c].v->traces.size()) continue;
        const rank::Verification::Traces& t = traced[c].v->traces[k];
        std::vector<double> time(t.reference_accel_mps2.size());
        for (std::size_t i = 0; i < time.size(); ++i) time[i] = static_cast<double>(i) * t.time_step_s;
        const int color = static_cast<int>(c);
        accel.series.push_back({traced[c].name, time, t.emulated_accel_mps2, PlotSeries::Style::kLine, color});
        accel.series.push_back({"", time, t.reference_accel_mps2, PlotSeries::Style::kDashed, color});
        force.series.push_back({traced[c].name, time, t.actuator_force_N, PlotSeries::Style::kLine, color});
      }
      page.Figure(accel);
      page.Figure(force);
    }
    std::vector<std::vector<std::string>> rows;
    for (const Traced& t : traced) {
      const rank::Verification& v = *t.v;
      rows.push_back({t.name, ToText(v.accel_error_pct, 3), ToText(v.accel_error_wk_pct, 3), ToText(v.rel_error_pct, 3),
                      ToText(v.peak_actuator_force_N, 4), ToText(v.peak_actuator_power_W, 4),
                      v.lead_ratio > 0.0 ? ToText(v.lead_ratio) : "-", v.emulatable ? "yes" : "no: " + v.limit_broken,
                      ToText(v.requirement.peak_force_N, 4) + " N, " + ToText(v.requirement.peak_power_W, 4) + " W"});
    }
    page.Table({"curve", "acc error [%]", "acc error Wk [%]", "ws error [%]", "peak force [N]", "peak power [W]",
                "lead ratio N", "emulatable", "needs"},
               rows);
  }
  page.Write(out);
}

}  // namespace dampsel::report
