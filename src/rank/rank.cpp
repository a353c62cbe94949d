#include "rank/rank.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <iterator>
#include <mutex>
#include <stdexcept>
#include <string>

#include "common/parallel.h"
#include "common/text.h"
#include "control/impedance.h"
#include "damper/curve.h"
#include "ride/metrics.h"

namespace dampsel::rank {

const char* ToString(VerificationController c) {
  switch (c) {
    case VerificationController::kTwoDof:
      return "two-dof";
    case VerificationController::kPaper:
      return "paper";
    case VerificationController::kPerCandidate:
      return "per-candidate";
  }
  return "?";
}

VerificationController VerificationControllerFromString(const std::string& s) {
  for (const auto c :
       {VerificationController::kTwoDof, VerificationController::kPaper, VerificationController::kPerCandidate}) {
    if (s == ToString(c)) return c;
  }
  throw std::invalid_argument("verification controller '" + s + "': must be two-dof, paper or per-candidate");
}

const char* ToString(Action a) {
  switch (a) {
    case Action::kFit:
      return "fit";
    case Action::kKeep:
      return "keep";
    case Action::kBuild:
      return "build";
  }
  return "?";
}

Action ActionFromString(const std::string& s) {
  for (const auto a : {Action::kFit, Action::kKeep, Action::kBuild})
    if (s == ToString(a)) return a;
  throw std::invalid_argument("decision action '" + s + "': must be fit, keep or build");
}

void RankOptions::Validate() const {
  weights.Validate();
  spec.Validate();
  constraints.Validate();
  optimizer.Validate();
  // At least one: with none checked in the time domain, every candidate that
  // passed the screening would be left out, and the list would hold only
  // the ruled-out ones under "no feasible damper".
  if (top < 1) {
    throw std::invalid_argument("--top must be >= 1 (the candidates that must pass the time-domain check), got " +
                                std::to_string(top));
  }
  if (!(time_domain_duration_s >= 10.0)) throw std::invalid_argument("time-domain duration must be >= 10 s");
  actuator.Validate();
  if (pareto_points == 1 || pareto_points < 0) {
    throw std::invalid_argument("--pareto: at least 2 weights (or 0 for none), got " + std::to_string(pareto_points));
  }
  if (pareto_points > kMaxParetoPoints) {  // each weight costs a ranking of the adjustable dampers (0.64 s measured)
    throw std::invalid_argument("--pareto: at most " + std::to_string(kMaxParetoPoints) +
                                " weights (steps of 1 % in the comfort weight), got " + std::to_string(pareto_points));
  }
  if (threads < 0 || threads > 256) {
    throw std::invalid_argument("--threads must be in [0, 256] (0: one per core), got " + std::to_string(threads));
  }
}

namespace {

// Over the random roads (a bump's aw and DLC are of a transient, not of a
// ride), or over every scenario when there is no random road.
template <typename Get, typename Combine>
double OverRandomRoads(const Score& score, Get get, Combine combine, bool mean) {
  bool any_road = false;
  for (const auto& x : score.scenarios) any_road |= !x.bump;
  double acc = 0.0, n = 0.0;
  for (const auto& x : score.scenarios) {
    if (any_road && x.bump) continue;
    acc = combine(acc, get(x));
    n += 1.0;
  }
  return mean ? acc / n : acc;
}

}  // namespace

int RankResult::feasible_candidates() const {
  return static_cast<int>(
      std::count_if(candidates.begin(), candidates.end(), [](const Candidate& c) { return c.score.feasible; }));
}

const Candidate* RankResult::best_feasible() const {
  const auto it =
      std::find_if(candidates.begin(), candidates.end(), [](const Candidate& c) { return c.score.feasible; });
  return it == candidates.end() ? nullptr : &*it;
}

double Candidate::mean_aw_mps2() const {
  return OverRandomRoads(
      score, [](const ScenarioScore& x) { return x.aw_mps2; }, std::plus<>(), true);
}
double Candidate::mean_dlc() const {
  return OverRandomRoads(
      score, [](const ScenarioScore& x) { return x.dlc; }, std::plus<>(), true);
}
double Candidate::max_rel_rms_m() const {
  return OverRandomRoads(
      score, [](const ScenarioScore& x) { return x.rel_rms_m; }, [](double a, double b) { return std::max(a, b); },
      false);
}

namespace {

// Each scenario's road for `duration_s` (a random road seeded, and at least
// as long as its longest wavelength takes at the scenario's speed), each
// bump as screened.
std::vector<road::RoadSignal> Roads(const std::vector<Scenario>& scenarios, double duration_s, uint64_t seed) {
  std::vector<road::RoadSignal> roads;
  roads.reserve(scenarios.size());
  for (const Scenario& s : scenarios) {
    const double record_s = std::max(duration_s, std::ceil(s.road.shortest_record_s(s.speed_mps)));
    roads.push_back(s.Named([&] {
      return s.kind == Scenario::Kind::kBump ? s.BumpSignal()
                                             : road::SynthesizeIso8608(s.road, {s.speed_mps, record_s, 1e-3}, seed);
    }));
  }
  return roads;
}

// The roads of the time-domain check, made once and shared by every candidate.
std::vector<road::RoadSignal> TimeDomainRoads(const std::vector<Scenario>& scenarios, const RankOptions& o) {
  return Roads(scenarios, o.time_domain_duration_s, o.seed);
}

TimeDomainCheck CheckInTimeDomain(const sim::RideVehicle& v, const damper::Curve& curve,
                                  const std::vector<Scenario>& scenarios, const std::vector<road::RoadSignal>& roads) {
  const sim::DamperForce force = sim::DamperForce::FromCurve(curve);
  TimeDomainCheck c;
  for (std::size_t i = 0; i < scenarios.size(); ++i) {
    if (scenarios[i].kind == Scenario::Kind::kBump) {
      const ride::RideMetrics b = ride::EvaluateRide(v, sim::SimulateRide(v, force, roads[i]));
      c.bump_rel_peak_m = std::max(c.bump_rel_peak_m, b.rel_peak_m);
      c.bump_aw_mps2 = std::max(c.bump_aw_mps2, b.comfort.aw_mps2);
      continue;
    }
    const ride::RideMetrics m = ride::EvaluateRide(v, sim::SimulateRide(v, force, roads[i]), 5.0);
    c.aw_mps2 = std::max(c.aw_mps2, m.comfort.aw_mps2);
    c.dlc = std::max(c.dlc, m.dlc);
    c.rel_peak_m = std::max(c.rel_peak_m, m.rel_peak_m);
    c.liftoff_fraction = std::max(c.liftoff_fraction, m.liftoff_fraction);
  }
  const double travel = std::min(v.travel_compression_m, v.travel_extension_m);
  c.within_travel = c.rel_peak_m <= travel && c.bump_rel_peak_m <= travel;
  return c;
}

// Emulation on the ranking's scenarios, on `roads`: each random road for
// Verification::kRoadSeconds (the time-domain check's seed), each bump as
// screened, made once and shared by every candidate.
Verification EmulateOnRoads(const sim::RideVehicle& v, const damper::Curve& curve,
                            const verify::EmulationController& controller, const std::vector<Scenario>& scenarios,
                            const std::vector<road::RoadSignal>& roads, const verify::ActuatorLimits& actuator,
                            VerificationController kind, bool* clipped) {
  const sim::DamperForce force = sim::DamperForce::FromCurve(curve);
  verify::EmulationOptions eo;
  eo.actuator = actuator;
  Verification out;
  out.controller = kind;
  bool diverged = false;
  double sum2 = 0.0, count = 0.0;
  for (std::size_t i = 0; i < roads.size(); ++i) {
    const verify::EmulationResult e = verify::Emulate(v, force, controller, roads[i], eo);
    const auto n =
        std::min<std::size_t>(e.reference.body_accel_mps2.size(),
                              static_cast<std::size_t>(Verification::Traces::kTraceSeconds / e.time_step_s) + 1);
    auto head = [n](const std::vector<double>& x) {
      return std::vector<double>(x.begin(), x.begin() + static_cast<std::ptrdiff_t>(std::min(n, x.size())));
    };
    out.traces.push_back({scenarios[i].name, e.time_step_s, head(e.reference.body_accel_mps2),
                          head(e.emulated.body_accel_mps2), head(e.emulated.actuator_force_N)});
    // The lead ratio N kept on the scenario with the largest body-acceleration error.
    if (i == 0 || e.accel_error_pct > out.accel_error_pct)
      out.lead_ratio = e.controller == sim::ControllerKind::kTwoDof ? e.lead_ratio : 0.0;
    out.accel_error_pct = std::max(out.accel_error_pct, e.accel_error_pct);
    out.accel_error_wk_pct = std::max(out.accel_error_wk_pct, e.accel_error_wk_pct);
    out.rel_error_pct = std::max(out.rel_error_pct, e.rel_error_pct);
    out.peak_actuator_force_N = std::max(out.peak_actuator_force_N, e.peak_force_N);
    out.peak_actuator_power_W = std::max(out.peak_actuator_power_W, e.peak_power_W);
    sum2 += e.rms_force_N * e.rms_force_N;
    count += 1.0;
    if (!e.emulatable && out.emulatable) out.emulatable = false, out.limit_broken = e.limit_broken;
    // The force limit shaped the run: it clipped the command, or ruled out a larger lead ratio.
    *clipped = *clipped || e.command_saturated_fraction > 0.0 || e.lead_trials.size() > 1;
    diverged = diverged || e.diverged;
  }
  out.rms_actuator_force_N = std::sqrt(sum2 / count);
  out.emulation_error_pct = std::max(out.accel_error_pct, out.rel_error_pct);
  // A road whose loop diverged leaves no figure to report.
  if (diverged) out.emulation_error_pct = NAN;
  return out;
}

// The emulation against the actuator's limits, and again without them for
// what the actuator must deliver (Verification::requirement).
Verification Verify(const sim::RideVehicle& v, const damper::Curve& curve,
                    const verify::EmulationController& controller, const std::vector<Scenario>& scenarios,
                    const std::vector<road::RoadSignal>& roads, const RankOptions& o) {
  bool clipped = false;
  Verification out = EmulateOnRoads(v, curve, controller, scenarios, roads, o.actuator, o.controller, &clipped);
  // The power limit is only checked, so a run the force limit did not touch,
  // and within the target, is already the run without limits.
  verify::ActuatorLimits unlimited = o.actuator;
  unlimited.force_limit_N = unlimited.power_limit_W = INFINITY;
  // Without limits nothing clips, so the lead ratio is chosen for accuracy:
  // the largest within the target error, else the most accurate.
  verify::EmulationController accurate = controller;
  accurate.max_error_pct = ActuatorRequirement::kTargetErrorPct;
  bool ignored = false;
  const bool rerun =
      clipped || out.emulation_error_pct > ActuatorRequirement::kTargetErrorPct || std::isnan(out.emulation_error_pct);
  const Verification free =
      rerun ? EmulateOnRoads(v, curve, accurate, scenarios, roads, unlimited, o.controller, &ignored) : out;
  out.requirement = {free.peak_actuator_force_N, free.rms_actuator_force_N, free.peak_actuator_power_W,
                     o.actuator.bandwidth_hz,    free.lead_ratio,           free.emulation_error_pct};
  if (std::isnan(free.emulation_error_pct)) {  // the loop diverged: no actuator at this bandwidth emulates it
    out.requirement.peak_force_N = out.requirement.rms_force_N = out.requirement.peak_power_W = NAN;
  }
  return out;
}

// The smallest actuator that emulates the target and the verified feasible
// candidates within the target error, over those that any actuator at this
// bandwidth can emulate so.
RigRequirement RequirementOf(const RankResult& r) {
  RigRequirement q;
  auto take = [&q](const Verification& v) {
    q.bandwidth_hz = v.requirement.bandwidth_hz;
    if (!v.requirement.within_target()) return false;
    q.force_N = std::max(q.force_N, v.requirement.peak_force_N);
    q.power_W = std::max(q.power_W, v.requirement.peak_power_W);
    return true;
  };
  if (r.ideal_verification) q.target_included = take(*r.ideal_verification);
  for (const Candidate& c : r.candidates) {
    if (!c.verification || !c.score.feasible) continue;
    ++q.verified;
    q.covered += take(*c.verification) ? 1 : 0;
  }
  return q;
}

// Tie: a feasible candidate within the margin of `cost`, other than `self`.
std::vector<Tie> TiesWith(const RankResult& r, double cost, const Candidate* self) {
  std::vector<Tie> ties;
  for (const Candidate& c : r.candidates) {
    if (&c == self || !c.score.feasible || std::abs(c.score.cost - cost) > Decision::kTieMargin * cost) continue;
    ties.push_back({c.damper, c.damper_name, c.setting, c.score.cost});
  }
  return ties;
}

struct DamperTask {
  DamperId id;
  std::string name;
  std::vector<damper::MeasuredSetting> measured;
  std::optional<damper::AdjustableDamper> adjustable;  // settings that form sweeps
  std::vector<damper::LeaveOneOutRow> leave_one_out;   // of the adjustable model
};

// f() for one damper, its error prefixed with the damper, so that the one
// curve of a catalogue that cannot be evaluated is named.
template <typename F>
auto ForDamper(DamperId id, const std::string& name, const std::string& setting, const F& f) {
  const auto who = [&] {
    return "damper " + std::to_string(id.value) + " (" + name + (setting.empty() ? "" : ", " + setting) + "): ";
  };
  try {
    return f();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(who() + e.what());
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(who() + e.what());
  }
}

// One damper screened: its best realizable position if adjustable, else each measured setting.
std::vector<Candidate> ScreenDamper(const DamperTask& d, const ScreeningEvaluator& evaluator,
                                    const RankOptions& options, int* evaluations) {
  std::vector<Candidate> out;
  if (d.adjustable) {
    const damper::AdjustableDamper& a = *d.adjustable;
    const PositionResult p = OptimizeAdjusters(a, evaluator, options.optimizer, options.allow_adjuster_extrapolation);
    *evaluations += p.evaluations;
    Candidate c;
    c.damper = d.id;
    c.damper_name = d.name;
    c.setting = damper::FormatPosition(p.position, a.ranges());
    if (const damper::MeasuredSetting* m = a.MeasuredAt(p.position)) c.measured_label = m->label;
    c.optimized = true;
    c.position = p.position;
    c.continuous_position = p.continuous;
    c.continuous_text = damper::FormatPosition(p.continuous, a.ranges());
    c.adjuster_extrapolation = p.adjuster_extrapolation;
    c.interpolation_error_pct = damper::InterpolationErrorPct(a, d.leave_one_out, p.position);
    c.on_measured_sweep = a.OnMeasuredSweep(p.position);
    c.best_measured = p.best_measured;
    c.best_measured_cost = p.best_measured_score.cost;
    c.best_measured_feasible = p.best_measured_score.feasible;
    c.score = p.score;
    c.evaluations = p.evaluations;
    c.starts = p.starts;
    c.termination = p.termination;
    c.curve = a.At(p.position);
    out.push_back(std::move(c));
    return out;
  }
  for (const auto& m : d.measured) {
    Candidate c;
    c.damper = d.id;
    c.damper_name = d.name;
    c.setting = m.label;
    c.position = m.position;
    c.score = evaluator.Evaluate(m.curve);
    c.evaluations = 1;
    c.curve = m.curve;
    out.push_back(std::move(c));
    ++*evaluations;
  }
  return out;
}

// The feasible points that no other feasible point beats on both indices.
std::vector<ParetoPoint> ParetoFront(std::vector<ParetoPoint> points) {
  std::sort(points.begin(), points.end(), [](const ParetoPoint& a, const ParetoPoint& b) {
    return a.comfort_index != b.comfort_index ? a.comfort_index < b.comfort_index : a.road_index < b.road_index;
  });
  std::vector<ParetoPoint> front;
  for (const ParetoPoint& p : points) {
    if (front.empty() || p.road_index < front.back().road_index) {
      if (!front.empty() && front.back().damper.value == p.damper.value && front.back().setting == p.setting) continue;
      front.push_back(p);
    }
  }
  return front;
}

}  // namespace

Decision Decide(const RankResult& r) {
  Decision d;
  const Candidate* best = r.best_feasible();
  const bool installed_ok = !r.installed || r.installed->feasible;
  const bool ideal_ok = r.ideal && r.ideal->score.feasible;
  if (best && (best->score.cost < 1.0 - Decision::kTieMargin || !installed_ok)) {
    d.action = Action::kFit;
    d.damper = best->damper;
    d.damper_name = best->damper_name;
    d.setting = best->setting;
    d.position = best->position;
    d.cost = best->score.cost;
    d.reason = installed_ok ? "it beats the installed damper by more than the tie margin"
                            : "the installed damper breaks a constraint, and this one meets them all";
  } else if (installed_ok) {
    d.action = Action::kKeep;
    d.setting = "installed";
    d.cost = 1.0;
    d.reason = best ? "no feasible candidate beats it by more than the tie margin"
                    : "no catalogue candidate meets the constraints";
  } else {
    d.action = Action::kBuild;
    d.reason = "the installed damper breaks a constraint, and no catalogue candidate meets them all";
  }
  if (ideal_ok && d.action != Action::kBuild && r.ideal->score.cost < (1.0 - Decision::kBuildThreshold) * d.cost) {
    d.action = Action::kBuild;
    d.reason = "a damper built to the target beats " +
               std::string(best && installed_ok ? "the best candidate and the installed damper"
                           : best               ? "the best candidate"
                                                : "the installed damper") +
               " by more than the build threshold";
  }
  if (d.action == Action::kBuild) {
    d.damper.reset();
    d.damper_name.clear();
    d.position.clear();
    d.setting = "target";
    d.cost = r.ideal ? r.ideal->score.cost : NAN;
    if (r.ideal && !ideal_ok) d.reason += "; the target breaks a constraint too: the limits may be out of reach";
  }
  d.improvement_pct = 100.0 * (1.0 - d.cost);
  d.headroom_pct = ideal_ok ? 100.0 * (d.cost - r.ideal->score.cost) / d.cost : NAN;
  d.ties = TiesWith(r, d.cost, d.action == Action::kFit ? best : nullptr);
  return d;
}

RankResult RankDampers(const std::vector<damper::CatalogueDamper>& dampers, const sim::RideVehicle& vehicle,
                       const std::vector<Scenario>& scenarios, const RankOptions& options,
                       const std::function<void(int, int)>& progress) {
  options.Validate();
  if (dampers.empty()) throw std::invalid_argument("no damper to rank (import curves first, or widen --kind)");
  const ScreeningEvaluator evaluator(vehicle, scenarios, options.weights, options.constraints);
  RankResult result;
  result.threads = ResolveThreads(options.threads);
  const double installed = vehicle.car.suspension_damping_Nspm / (vehicle.motion_ratio * vehicle.motion_ratio);
  result.installed = evaluator.Evaluate(sim::DamperForce::Linear(installed));
  for (const Scenario& s : scenarios) result.scenario_names.push_back(s.name);
  std::vector<DamperTask> tasks;
  for (const damper::CatalogueDamper& d : dampers) {
    DamperTask t{d.id, d.name, d.measured, d.adjustable, {}};
    if (t.adjustable) t.leave_one_out = damper::LeaveOneOut(t.adjustable->settings(), d.adjusters);
    tasks.push_back(std::move(t));
  }
  // Work items: each damper at the ranking weights, the ideal damper, and
  // each adjustable damper at each swept weight.
  std::vector<ScreeningEvaluator> sweep;
  for (int k = 0; k < options.pareto_points; ++k) {
    const double wc = static_cast<double>(k) / (options.pareto_points - 1);
    sweep.push_back(evaluator.WithWeights({wc, 1.0 - wc}));
  }
  std::vector<std::size_t> adjustable;
  for (std::size_t i = 0; i < tasks.size(); ++i)
    if (tasks[i].adjustable) adjustable.push_back(i);
  const std::size_t n_rank = tasks.size(), n_ideal = options.ideal ? 1 : 0, n_sweep = sweep.size() * adjustable.size();
  const std::size_t n_ideal_sweep = options.ideal ? sweep.size() : 0;
  const std::size_t n_items = n_rank + n_ideal + n_sweep + n_ideal_sweep;
  std::vector<std::vector<Candidate>> ranked(n_rank), swept(n_sweep);
  std::vector<IdealDamperResult> ideal_swept(n_ideal_sweep);
  std::vector<int> evaluations(n_items, 0);
  std::mutex progress_mutex;
  int done = 0;
  ParallelFor(n_items, options.threads, [&](std::size_t i) {
    if (i < n_rank) {
      ranked[i] = ForDamper(tasks[i].id, tasks[i].name, "",
                            [&] { return ScreenDamper(tasks[i], evaluator, options, &evaluations[i]); });
    } else if (i < n_rank + n_ideal) {
      result.ideal = OptimizeIdealDamper(evaluator, installed);
      evaluations[i] = result.ideal->evaluations;
    } else if (i < n_rank + n_ideal + n_sweep) {
      const std::size_t j = i - n_rank - n_ideal;
      const DamperTask& t = tasks[adjustable[j % adjustable.size()]];
      swept[j] = ForDamper(t.id, t.name, "",
                           [&] { return ScreenDamper(t, sweep[j / adjustable.size()], options, &evaluations[i]); });
    } else {
      const std::size_t k = i - n_rank - n_ideal - n_sweep;
      ideal_swept[k] = OptimizeIdealDamper(sweep[k], installed);
      evaluations[i] = ideal_swept[k].evaluations;
    }
    if (progress) {
      const std::lock_guard<std::mutex> lock(progress_mutex);
      progress(++done, static_cast<int>(n_items));
    }
  });
  for (int e : evaluations) result.evaluations += e;
  std::vector<Candidate> entries;
  for (auto& r : ranked) std::move(r.begin(), r.end(), std::back_inserter(entries));
  if (entries.empty()) throw std::invalid_argument("the catalogue has no complete curve to rank");
  if (!sweep.empty()) {
    std::vector<ParetoPoint> points;
    auto add = [&](const Candidate& c, double weight) {
      if (c.score.feasible)
        points.push_back(
            {c.damper, c.damper_name, c.setting, c.optimized, c.score.comfort_index, c.score.road_index, weight});
    };
    for (const Candidate& e : entries)
      if (!e.optimized) add(e, NAN);
    for (std::size_t j = 0; j < n_sweep; ++j)
      for (const Candidate& e : swept[j]) add(e, sweep[j / adjustable.size()].weights().comfort);
    result.pareto = ParetoFront(std::move(points));
    for (std::size_t k = 0; k < n_ideal_sweep; ++k) {
      const Score& sc = ideal_swept[k].score;
      if (sc.feasible) {
        result.ideal_front.push_back({DamperId{0}, "ideal parametric", ideal_swept[k].Describe(), true,
                                      sc.comfort_index, sc.road_index, sweep[k].weights().comfort});
      }
    }
    result.ideal_front = ParetoFront(std::move(result.ideal_front));
  }
  std::stable_sort(entries.begin(), entries.end(), [](const Candidate& a, const Candidate& b) {
    if (a.score.feasible != b.score.feasible) return a.score.feasible;
    return a.score.cost < b.score.cost;
  });
  // An adjuster extrapolation is recommended only when allowed, and then
  // said; otherwise OptimizeAdjusters never picks one.
  for (Candidate& c : entries) {
    if (c.adjuster_extrapolation && !options.allow_adjuster_extrapolation && c.score.feasible) {
      c.score.feasible = false;
      c.score.violated =
          "adjuster extrapolation: the curve at this position leaves the envelope of the measured settings";
    }
  }
  // The time domain decides the working space: one that leaves the travel
  // there is infeasible whatever the screening said. It runs down the
  // screening order, in batches over the cores, until `top` candidates have
  // passed it. Those and every candidate above them keep final verdicts, the
  // same for any --top that lists them; the screening-feasible candidates
  // below are left unchecked and out of the list (counted), so that no listed
  // verdict depends on --top. (Checking all of them costs 22 ms each: 2 min
  // for 10,000 dampers.)
  const std::vector<road::RoadSignal> roads = TimeDomainRoads(scenarios, options);
  std::size_t screened_feasible = 0;
  while (screened_feasible < entries.size() && entries[screened_feasible].score.feasible) ++screened_feasible;
  const std::size_t batch = static_cast<std::size_t>(std::max(1, result.threads));
  std::size_t checked = 0, passed = 0, last = 0;  // `last`: one past the candidate that made `passed` reach top
  while (passed < static_cast<std::size_t>(options.top) && checked < screened_feasible) {
    const std::size_t n = std::min(batch, screened_feasible - checked);
    ParallelFor(n, options.threads, [&](std::size_t k) {
      Candidate& e = entries[checked + k];
      e.time_domain = ForDamper(e.damper, e.damper_name, e.setting,
                                [&] { return CheckInTimeDomain(vehicle, e.curve, scenarios, roads); });
    });
    for (std::size_t k = checked; k < checked + n && passed < static_cast<std::size_t>(options.top); ++k) {
      Candidate& c = entries[k];
      if (c.time_domain->within_travel) {
        ++passed;
      } else {
        c.score.feasible = false;
        c.score.violated = "working space beyond the travel in the time domain";
      }
      last = k + 1;
    }
    checked += n;
  }
  // Checked beyond `last` only because of the batch: not part of the verdict.
  for (std::size_t k = last; k < checked; ++k) entries[k].time_domain.reset();
  result.unchecked_candidates = static_cast<int>(screened_feasible - last);
  entries.erase(entries.begin() + static_cast<std::ptrdiff_t>(last),
                entries.begin() + static_cast<std::ptrdiff_t>(screened_feasible));
  // Feasible first, each part in cost order (the time domain moved some).
  std::stable_sort(entries.begin(), entries.end(), [](const Candidate& a, const Candidate& b) {
    if (a.score.feasible != b.score.feasible) return a.score.feasible;
    return a.score.cost < b.score.cost;
  });
  // The verification emulates the best feasible candidates: fitting one
  // that breaks a constraint is not on the table.
  const auto feasible = static_cast<std::size_t>(
      std::count_if(entries.begin(), entries.end(), [](const Candidate& c) { return c.score.feasible; }));
  const std::size_t top = std::min(feasible, static_cast<std::size_t>(options.top));
  if (result.ideal)
    result.spec = SpecifyTarget(evaluator, *result.ideal, IdealDamperOptions{}, options.spec, options.threads);
  if (options.verify) {
    // The test vehicle: the car with its installed suspension. The paper
    // designs the feedback once, on the nominal plant (section 5), and the
    // two-dof controller adds its feedforward to it; kPerCandidate designs
    // the paper's feedback on each candidate's linearized reference instead (B̄ = the mean statistical linearization
    // over the random roads, at the wheel; K̄ = the installed spring).
    const auto nominal =
        control::DesignImpedanceController(vehicle.car, control::ImpedanceReference::Scaled(vehicle.car, 1.0, 1.0));
    if (!nominal.synthesis.IsSolutionUsable())
      throw std::invalid_argument("--verify: the paper's feedback, designed once on the nominal plant: " +
                                  control::DesignFailure(vehicle.car, nominal));
    const std::vector<road::RoadSignal> verification_roads = Roads(scenarios, Verification::kRoadSeconds, options.seed);
    // The target first (index `top`), with the nominal controller.
    ParallelFor(top + (result.ideal ? 1 : 0), options.threads, [&](std::size_t i) {
      verify::EmulationController controller;
      controller.kind = options.controller == VerificationController::kTwoDof ? sim::ControllerKind::kTwoDof
                                                                              : sim::ControllerKind::kPaper;
      controller.feedback = nominal.synthesis.controller;
      if (i == top) {
        result.ideal_verification =
            Verify(vehicle, result.ideal->parameters.ToCurve(), controller, scenarios, verification_roads, options);
        return;
      }
      std::string fallback;  // per-candidate: why the nominal feedback is used
      if (options.controller == VerificationController::kPerCandidate) {
        double rate = 0.0, n = 0.0;
        for (const auto& x : entries[i].score.scenarios)
          if (!x.bump) rate += x.linearized_rate_Nspm, n += 1.0;
        control::ImpedanceReference ref;
        ref.stiffness_Npm = vehicle.car.suspension_stiffness_Npm;
        ref.damping_Nspm =
            n > 0.0 ? rate / n * vehicle.motion_ratio * vehicle.motion_ratio : vehicle.car.suspension_damping_Nspm;
        const auto own = control::DesignImpedanceController(vehicle.car, ref);
        if (own.synthesis.IsSolutionUsable()) {
          controller.feedback = own.synthesis.controller;
        } else {
          fallback =
              "its own " + control::DesignFailure(vehicle.car, own) + "; emulated with the nominal plant's feedback";
        }
      }
      const Candidate& e = entries[i];
      entries[i].verification = ForDamper(e.damper, e.damper_name, e.setting, [&] {
        return Verify(vehicle, e.curve, controller, scenarios, verification_roads, options);
      });
      entries[i].verification->controller_note = fallback;
    });
  }
  const double wheel_rate = vehicle.car.suspension_stiffness_Npm, mass = vehicle.car.sprung_mass_kg;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    Candidate& c = entries[i];
    c.rank = c.score.feasible ? static_cast<int>(i) + 1 : 0;
    c.zeta_compression = damper::CriticalDampingRatio(damper::EquivalentDamping(c.curve, -Candidate::kZetaSpeed_mps),
                                                      vehicle.motion_ratio, wheel_rate, mass);
    c.zeta_rebound = damper::CriticalDampingRatio(damper::EquivalentDamping(c.curve, Candidate::kZetaSpeed_mps),
                                                  vehicle.motion_ratio, wheel_rate, mass);
    result.candidates.push_back(std::move(c));
  }
  if (options.verify) result.actuator_requirement = RequirementOf(result);
  result.decision = Decide(result);
  return result;
}

}  // namespace dampsel::rank
