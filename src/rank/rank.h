// Ranking a catalogue: every damper is screened (rank/screening.h) at its
// best adjuster position (adjustable dampers whose settings form sweeps) or
// at each measured setting; candidates are ordered feasible first, then by
// cost; the top ones are re-evaluated in the time domain on every scenario,
// which decides the working space. The ideal parametric damper
// (rank/ideal.h) is optimized alongside as the reference, and on request a
// sweep of the comfort/road weights gives the Pareto front. Dampers are
// screened in parallel, one task per damper (and per swept weight).
#pragma once

#include <cmath>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "common/ids.h"
#include "damper/adjustable.h"
#include "rank/ideal.h"
#include "rank/screening.h"
#include "verify/emulation.h"

namespace dampsel::rank {

/// The controller the verification emulates with: the two-degree-of-freedom
/// one (the paper's nominal feedback plus a feedforward, sim/closed_loop.h),
/// the paper's (its H2 feedback designed once on the nominal plant), or the
/// paper's structure designed on each candidate's linearized reference.
enum class VerificationController { kTwoDof, kPaper, kPerCandidate };
const char* ToString(VerificationController c);  // "two-dof" | "paper" | "per-candidate"
/// The inverse of ToString; throws std::invalid_argument naming the value.
VerificationController VerificationControllerFromString(const std::string& s);

struct RankOptions {
  CostWeights weights;
  Constraints constraints;
  OptimizerOptions optimizer;
  int top = 10;  // candidates that must pass the time-domain check, >= 1 (see RankDampers)
  double time_domain_duration_s = 60.0;
  uint64_t seed = 1;
  /// Emulate the target (the ideal damper) and the `top` best feasible
  /// candidates on the test vehicle (the vehicle with its installed Bs, Ks
  /// and an impedance controller, verify/emulation.h), each also without
  /// force and power limits for what the actuator must deliver.
  bool verify = false;
  verify::ActuatorLimits actuator;
  VerificationController controller = VerificationController::kTwoDof;
  /// Recommend adjuster positions whose curve leaves the envelope of the
  /// measured settings (damper/adjustable.h); off by default.
  bool allow_adjuster_extrapolation = false;
  bool ideal = true;      // optimize the ideal parametric damper as the reference
  int pareto_points = 0;  // weights in the comfort/road sweep (0: no Pareto view; else 2 to kMaxParetoPoints)
  static constexpr int kMaxParetoPoints = 101;
  int threads = 0;         // 0: one per hardware thread
  TargetSpecOptions spec;  // the ideal damper's specification and band (with ideal)
  void Validate() const;
};

struct TimeDomainCheck {
  double aw_mps2 = 0, dlc = 0, rel_peak_m = 0, liftoff_fraction = 0;  // worst over the random roads
  double bump_rel_peak_m = 0, bump_aw_mps2 = 0;                       // 50 mm bump at 10 m/s
  bool within_travel = true;
};

/// What an actuator must deliver for a curve to be emulated: the same
/// emulation with no force or power limit (Verification::requirement).
struct ActuatorRequirement {
  /// The emulation error the requirement is for: the target, the
  /// two-dof loop's accuracy on linear references being 0.2 %.
  static constexpr double kTargetErrorPct = 3.0;
  double peak_force_N = 0, rms_force_N = 0, peak_power_W = 0;
  double bandwidth_hz = 0;  // the actuator lag it was emulated with (0: ideal)
  double lead_ratio = 0;    // two-dof: the N kept without limits (the largest tried); 0 otherwise
  /// Verification::emulation_error_pct without limits; NaN when the loop
  /// diverged there (then the forces and power are NaN too).
  double error_pct = 0;
  bool within_target() const { return error_pct <= kTargetErrorPct; }
};

struct Verification {
  /// Each random road is emulated for this long, or longer where its longest
  /// wavelength needs it at the scenario's speed (Iso8608::shortest_record_s).
  static constexpr double kRoadSeconds = 10.0;
  VerificationController controller = VerificationController::kTwoDof;
  double emulation_error_pct = 0;  // worst of body acceleration and working space, r.m.s., over the roads
  // worst over the scenarios: body acceleration unweighted and Wk-weighted, working space
  double accel_error_pct = 0, accel_error_wk_pct = 0, rel_error_pct = 0;
  double peak_actuator_force_N = 0, rms_actuator_force_N = 0, peak_actuator_power_W = 0;
  /// two-dof: the lead ratio N kept on the scenario with the largest body-
  /// acceleration error (verify::EmulationResult::lead_ratio; 0 otherwise).
  double lead_ratio = 0;
  bool emulatable = true;
  std::string limit_broken;
  /// per-candidate: why the candidate was emulated with the nominal plant's
  /// feedback instead of its own (its design failed); empty otherwise.
  std::string controller_note;
  /// Every scenario's first kTraceSeconds, for the report: reference
  /// against emulated body acceleration and the actuator's force, one per
  /// scenario in order. Not stored with a rank run.
  struct Traces {
    static constexpr double kTraceSeconds = 5.0;
    std::string scenario;
    double time_step_s = 0.0;
    std::vector<double> reference_accel_mps2, emulated_accel_mps2, actuator_force_N;
  };
  std::vector<Traces> traces;
  /// The same emulation with no force or power limit.
  ActuatorRequirement requirement;
};

struct Candidate {
  int rank = 0;  // 1, 2, … over the feasible candidates; 0 for an infeasible one
  DamperId damper;
  std::string damper_name;
  std::string setting;  // a measured label, or the recommended position in the manufacturer's notation "LS 3 / HS 4.1"
  bool optimized = false;
  /// Adjustable dampers: the recommended position (on every adjuster's grid),
  /// and the optimizer's continuous optimum beside it, for information.
  damper::AdjusterPosition position, continuous_position;
  std::string continuous_text;
  std::string measured_label;  // when the recommended position is a measured setting: its label
  bool adjuster_extrapolation =
      false;  // the position's curve leaves the measured envelope (only with --allow-adjuster-extrapolation)
  /// 0 at a measured setting; elsewhere the leave-one-out estimate for that
  /// region of the adjuster space (damper::InterpolationErrorPct); NaN: no estimate.
  double interpolation_error_pct = 0.0;
  bool on_measured_sweep =
      true;  // false: off the measured cross, where the combination of the adjusters is the model's assumption
  std::string best_measured;  // adjustable dampers: the best measured setting, for comparison
  double best_measured_cost = NAN;
  bool best_measured_feasible = false;
  Score score;
  /// Low-speed damping ratio at the wheel on the ranked vehicle, per branch:
  /// the equivalent rate at kZetaSpeed_mps through MR², against
  /// 2·√(Ks·Ms) (damper::CriticalDampingRatio).
  double zeta_compression = NAN, zeta_rebound = NAN;
  static constexpr double kZetaSpeed_mps = 0.1;
  int evaluations = 0;  // screening evaluations spent on it (the optimizer's, for an optimized position)
  int starts = 0;       // NLopt starts (optimized positions)
  // NLopt's result of the best start (optimized positions; kNoStart at a measured setting)
  optimize::MinimizeTermination termination = optimize::MinimizeTermination::kNoStart;
  std::optional<TimeDomainCheck> time_domain;
  std::optional<Verification> verification;
  damper::Curve curve;  // the curve ranked (at the damper)
  // Over the random-road scenarios (all scenarios if there is none).
  double mean_aw_mps2() const;
  double mean_dlc() const;
  double max_rel_rms_m() const;
};

/// A point of the comfort/road front: a catalogue damper at a setting (its
/// optimum for `comfort_weight`, road weight 1 − comfort_weight, when it is
/// adjustable), not dominated by any other feasible point.
struct ParetoPoint {
  DamperId damper;
  std::string damper_name, setting;
  bool optimized = false;
  double comfort_index = 0.0, road_index = 0.0;
  double comfort_weight = 0.0;  // of the sweep that found it (NaN: a measured setting, weight-free)
};

/// What rank advises, the first thing it says.
///   fit:   the best feasible catalogue candidate beats the installed damper
///          (cost 1) by more than kTieMargin (or the installed one breaks a
///          limit);
///   keep:  the installed damper is feasible and nothing feasible beats it
///          by more than kTieMargin;
///   build: otherwise, or when the ideal damper (the target curve,
///          RankResult::ideal) beats both by more than kBuildThreshold.
enum class Action { kFit, kKeep, kBuild };
const char* ToString(Action a);  // "fit" | "keep" | "build"
/// The inverse of ToString; throws std::invalid_argument naming the value.
Action ActionFromString(const std::string& s);

struct Tie {
  DamperId damper;
  std::string damper_name, setting;
  double cost = 0.0;
};

struct Decision {
  /// Two costs whose difference is below this fraction of the advised
  /// one's are a tie. The screening's cost differs from the time domain's
  /// by up to 1.85 % (road seed 7) and 2.02 % (seed 99) on the 41 shipped
  /// curves and ideal-family curves with cost below 2 on the paper's car
  /// (tests/rank/decision_test, TieMarginCoversTheScreeningsCostError,
  /// 300 s roads): a smaller difference is not a finding.
  static constexpr double kTieMargin = 0.025;
  /// A damper built to the target is advised over one that exists only when
  /// it is better by more than this fraction of the other's cost: about the
  /// smallest change in whole-body vibration magnitude that people notice
  /// (difference thresholds of about 10 %, Griffin, Handbook of Human
  /// Vibration, 1990, ch. 3). A smaller gain does not pay for a new valving.
  static constexpr double kBuildThreshold = 0.10;
  Action action = Action::kKeep;
  std::optional<DamperId> damper;     // fit
  std::string damper_name, setting;   // fit: the candidate; keep: "installed"; build: "target"
  damper::AdjusterPosition position;  // fit: an adjustable damper's position (clicks, turns)
  double cost = 1.0;                  // of what is advised
  double improvement_pct = 0.0;       // 100·(1 − cost): over the installed damper
  /// 100·(cost − ideal cost)/cost: what a damper built to the target would
  /// gain further; NaN without a feasible ideal damper.
  double headroom_pct = NAN;
  std::vector<Tie> ties;  // feasible candidates within kTieMargin·cost of `cost`, best first
  std::string reason;     // one sentence: why this action
};

/// --verify: the smallest actuator that emulates the target and every
/// verified feasible candidate within ActuatorRequirement::kTargetErrorPct
/// (those that any actuator at this bandwidth can; `covered` counts them).
struct RigRequirement {
  double force_N = 0, power_W = 0, bandwidth_hz = 0;
  bool target_included = false;
  int covered = 0, verified = 0;  // feasible candidates within the target without limits, of those verified
};

struct RankResult {
  std::vector<Candidate> candidates;
  int evaluations = 0;  // screening evaluations, the ideal damper's and the sweep's included
  std::vector<std::string> scenario_names;
  std::optional<IdealDamperResult> ideal;
  std::vector<ParetoPoint> pareto;       // ascending comfort index
  std::vector<ParetoPoint> ideal_front;  // the ideal damper optimized at each swept weight (feasible, non-dominated)
  /// Passed the screening but ranked below the top N that passed the time
  /// domain: not checked, so not listed.
  int unchecked_candidates = 0;
  int threads = 1;
  /// The installed damper's own screening score (cost 1 by construction):
  /// whether the vehicle as delivered meets the constraints. When it breaks
  /// one, rank says so (report::InstalledVerdict): with no feasible
  /// candidate either, the limit may be out of reach on this vehicle. Empty
  /// in a run stored by an older dampsel.
  std::optional<Score> installed;
  Decision decision;  // Decide(*this)
  /// The ideal damper as a specification (RankOptions::spec): set with ideal.
  std::optional<TargetSpec> spec;
  /// --verify: the ideal damper emulated first, as the curve to try on the
  /// test vehicle before anyone builds it.
  std::optional<Verification> ideal_verification;
  std::optional<RigRequirement> actuator_requirement;  // --verify
  /// The candidates that meet every constraint, and the best of them (the
  /// first feasible one of the list; null when there is none).
  int feasible_candidates() const;
  const Candidate* best_feasible() const;
};

/// The decision on a ranking (Decision); RankDampers sets it, and a stored
/// run read back without one gets it from here.
Decision Decide(const RankResult& r);

/// Ranks the dampers (catalogue::LoadCandidates loads them). The list:
/// every candidate that passed the screening and then the time domain, down
/// to the options.top-th (with each one ruled out by the time domain on the
/// way), then every candidate the screening ruled out. A verdict in the list
/// does not depend on options.top.
/// Throws std::invalid_argument for no dampers, no complete curve, or bad
/// options. progress(done, total) is called after each task, from the
/// worker that finished it (never two at once).
RankResult RankDampers(const std::vector<damper::CatalogueDamper>& dampers, const sim::RideVehicle& vehicle,
                       const std::vector<Scenario>& scenarios, const RankOptions& options,
                       const std::function<void(int, int)>& progress = {});

}  // namespace dampsel::rank
