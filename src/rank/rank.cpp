#include "rank/rank.h"

#include <algorithm>
#include <stdexcept>

#include "common/text.h"
#include "control/impedance.h"
#include "ride/metrics.h"

namespace dampsel::rank {

void RankOptions::Validate() const {
  weights.Validate();
  constraints.Validate();
  optimizer.Validate();
  if (top < 0) throw std::invalid_argument("--top must be >= 0");
  if (!(time_domain_duration_s >= 10.0)) throw std::invalid_argument("time-domain duration must be >= 10 s");
  actuator.Validate();
}

double Candidate::mean_aw_mps2() const {
  double s = 0;
  for (const auto& x : score.scenarios) s += x.aw_mps2;
  return s / static_cast<double>(score.scenarios.size());
}
double Candidate::mean_dlc() const {
  double s = 0;
  for (const auto& x : score.scenarios) s += x.dlc;
  return s / static_cast<double>(score.scenarios.size());
}
double Candidate::max_rel_rms_m() const {
  double s = 0;
  for (const auto& x : score.scenarios) s = std::max(s, x.rel_rms_m);
  return s;
}

namespace {

std::string PositionText(const damper::AdjusterPosition& p) {
  std::string s;
  for (const auto& [k, v] : p) s += (s.empty() ? "" : ",") + k + "=" + ToText(v, 3);
  return s;
}

TimeDomainCheck CheckInTimeDomain(const sim::RideVehicle& v, const damper::Curve& curve, const std::vector<Scenario>& scenarios,
                                  const RankOptions& o) {
  const sim::DamperForce force = sim::DamperForce::FromCurve(curve);
  TimeDomainCheck c;
  for (const Scenario& s : scenarios) {
    road::SamplingOptions sampling{s.speed_mps, o.time_domain_duration_s, 1e-3};
    const ride::RideMetrics m =
        ride::EvaluateRide(v, sim::SimulateRide(v, force, road::SynthesizeIso8608(s.road, sampling, o.seed)), 5.0);
    c.aw_mps2 = std::max(c.aw_mps2, m.comfort.aw_mps2);
    c.dlc = std::max(c.dlc, m.dlc);
    c.rel_peak_m = std::max(c.rel_peak_m, m.rel_peak_m);
    c.liftoff_fraction = std::max(c.liftoff_fraction, m.liftoff_fraction);
  }
  road::SamplingOptions bump{10.0, 3.0, 1e-3};
  const ride::RideMetrics b = ride::EvaluateRide(v, sim::SimulateRide(v, force, road::Bump(0.05, 1.0, bump)));
  c.bump_rel_peak_m = b.rel_peak_m;
  c.bump_aw_mps2 = b.comfort.aw_mps2;
  const double travel = std::min(v.travel_compression_m, v.travel_extension_m);
  c.within_travel = c.rel_peak_m <= travel && c.bump_rel_peak_m <= travel;
  return c;
}

// Emulation on the 50 mm bump at 10 m/s (3 s) and ISO 8608 C at 20 m/s (10 s).
Verification Verify(const sim::RideVehicle& v, const damper::Curve& curve, const control::StateSpace& controller,
                    const RankOptions& o) {
  const sim::DamperForce force = sim::DamperForce::FromCurve(curve);
  sim::EmulationOptions eo;
  eo.actuator = o.actuator;
  road::Iso8608 c;
  c.road_class = 'C';
  const std::vector<road::RoadSignal> roads = {road::Bump(0.05, 1.0, {10.0, 3.0, 1e-3}),
                                               road::SynthesizeIso8608(c, {20.0, 10.0, 1e-3}, o.seed)};
  Verification out;
  double sum2 = 0.0, count = 0.0;
  for (const road::RoadSignal& r : roads) {
    const sim::EmulationResult e = sim::Emulate(v, force, controller, r, eo);
    out.accel_error_pct = std::max(out.accel_error_pct, e.accel_error_pct);
    out.rel_error_pct = std::max(out.rel_error_pct, e.rel_error_pct);
    out.peak_actuator_force_N = std::max(out.peak_actuator_force_N, e.peak_force_N);
    out.peak_actuator_power_W = std::max(out.peak_actuator_power_W, e.peak_power_W);
    sum2 += e.rms_force_N * e.rms_force_N;
    count += 1.0;
    if (!e.emulatable && out.emulatable) out.emulatable = false, out.limit_broken = e.limit_broken;
  }
  out.rms_actuator_force_N = std::sqrt(sum2 / count);
  out.emulation_error_pct = std::max(out.accel_error_pct, out.rel_error_pct);
  return out;
}

}  // namespace

RankResult RankCatalogue(catalogue::Database& db, const sim::RideVehicle& vehicle, const std::vector<Scenario>& scenarios,
                         const RankOptions& options, const std::function<void(int, int)>& progress) {
  options.Validate();
  const ScreeningEvaluator evaluator(vehicle, scenarios, options.weights, options.constraints);
  const auto dampers = catalogue::ListDampers(db);
  if (dampers.empty()) throw std::invalid_argument("the catalogue is empty: nothing to rank (import curves first)");
  RankResult result;
  for (const Scenario& s : scenarios) result.scenario_names.push_back(s.name);
  struct Entry {
    Candidate candidate;
    damper::Curve curve;  // for the time-domain check and the verification
  };
  std::vector<Entry> entries;
  int done = 0;
  for (const auto& d : dampers) {
    const std::string name = d.info.make + " " + d.info.model + (d.info.valving.empty() ? "" : " " + d.info.valving);
    const auto measured = catalogue::MeasuredSettings(db, d.id);
    bool optimized = false;
    if (d.info.adjustable && measured.size() >= 2) {
      try {
        const damper::AdjustableDamper adj(measured);
        const PositionResult p = OptimizeAdjusters(adj, evaluator, options.optimizer);
        result.evaluations += p.evaluations;
        entries.push_back({{0, d.id, name, PositionText(p.position), true, p.score, std::nullopt, std::nullopt}, adj.At(p.position)});
        optimized = true;
      } catch (const std::invalid_argument&) {
        // The settings do not form sweeps (e.g. dyno runs at scattered
        // adjuster values): rank them one by one below.
      }
    }
    if (!optimized) {
      for (const auto& m : measured) {
        entries.push_back({{0, d.id, name, m.label, false, evaluator.Evaluate(m.curve), std::nullopt, std::nullopt}, m.curve});
        ++result.evaluations;
      }
    }
    if (progress) progress(++done, static_cast<int>(dampers.size()));
  }
  if (entries.empty()) throw std::invalid_argument("the catalogue has no complete curve to rank");
  std::stable_sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) {
    const Score& x = a.candidate.score;
    const Score& y = b.candidate.score;
    if (x.feasible != y.feasible) return x.feasible;
    return x.feasible ? x.cost < y.cost : x.penalized < y.penalized;
  });
  // The time domain decides the working space of the leaders: a candidate
  // that leaves the travel there is infeasible whatever the screening said.
  for (std::size_t i = 0; i < entries.size() && static_cast<int>(i) < options.top; ++i) {
    Candidate& c = entries[i].candidate;
    c.time_domain = CheckInTimeDomain(vehicle, entries[i].curve, scenarios, options);
    if (!c.time_domain->within_travel && c.score.feasible) {
      c.score.feasible = false;
      c.score.violated = "working space beyond the travel in the time domain";
    }
  }
  std::stable_sort(entries.begin(), entries.end(),
                   [](const Entry& a, const Entry& b) { return a.candidate.score.feasible && !b.candidate.score.feasible; });
  if (options.verify) {
    // The test vehicle: the car with its installed suspension, controller
    // designed once on the nominal plant (paper, section 5).
    const auto design = control::DesignImpedanceController(vehicle.car, control::ImpedanceReference::Scaled(vehicle.car, 1.0, 1.0));
    if (!design.synthesis.IsSolutionUsable()) throw std::runtime_error("impedance controller design failed: " + design.synthesis.message);
    for (std::size_t i = 0; i < entries.size() && static_cast<int>(i) < options.top; ++i) {
      entries[i].candidate.verification = Verify(vehicle, entries[i].curve, design.synthesis.controller, options);
    }
  }
  for (std::size_t i = 0; i < entries.size(); ++i) {
    entries[i].candidate.rank = static_cast<int>(i) + 1;
    result.candidates.push_back(std::move(entries[i].candidate));
  }
  return result;
}

}  // namespace dampsel::rank
