// The ideal damper for a set of scenarios: a parametric asymmetric curve
// optimized for the same screening cost as the catalogue (rank/screening.h),
// the reference line the catalogue's dampers approach.
//
// The curve (at the damper, magnitudes per branch, v = |speed|):
//   F(v) = c·v                       for v <= v_knee
//   F(v) = c·v_knee + ρ·c·(v − v_knee) beyond,
// with its own low-speed rate c per branch (compression, rebound) and a
// common knee speed and high-/low-speed ratio ρ: four parameters, the
// shape of a digressive valve. It is tabulated to 1.5 m/s (or twice the
// knee, if further) in the catalogue's representation (damper/curve.h).
#pragma once

#include <string>
#include <vector>

#include "damper/curve.h"
#include "rank/screening.h"

namespace dampsel::rank {

struct IdealDamperParameters {
  double compression_damping_Nspm = 0.0, rebound_damping_Nspm = 0.0;  // below the knee
  double knee_speed_mps = 0.0, high_speed_ratio = 1.0;
  damper::Curve ToCurve() const;
};

struct IdealDamperOptions {
  double min_damping_Nspm = 100.0, max_damping_Nspm = 20000.0;
  double min_knee_mps = 0.02, max_knee_mps = 1.0;
  double min_high_speed_ratio = 0.1, max_high_speed_ratio = 1.0;
  optimize::MinimizeOptions minimizer{250, 1e-4};
  void Validate() const;
};

struct IdealDamperResult {
  IdealDamperParameters parameters;
  Score score;
  int evaluations = 0;
  optimize::MinimizeTermination termination = optimize::MinimizeTermination::kNoStart;  // of the best start
  std::string Describe() const;  // "C 1200 / R 2500 N·s/m, knee 0.10 m/s, HS ratio 0.40"
};

/// The ideal damper as a specification for a supplier: its force at
/// standard dyno test speeds with a tolerance band, and what a supplier's
/// tolerance costs.
struct TargetSpecOptions {
  /// Dyno test speeds [m/s]: 2.05, 5.16, 10.3, 20.6 and 41.2 in/s.
  std::vector<double> speeds_mps = {0.052, 0.131, 0.262, 0.524, 1.047};
  /// The band holds the ideal family's curves whose cost is within this
  /// fraction of the ideal's.
  double band = 0.02;
  /// Family samples per round (a Halton sequence); a round is repeated with
  /// a wider box while curves inside the band reach its edge, at most
  /// kMaxRounds times.
  int samples = 64;
  static constexpr int kMaxRounds = 3;
  double tolerance = 0.10;  // the supplier's tolerance on force, each branch
  void Validate() const;    // throws std::invalid_argument naming the field and the rule
};

struct TargetSpec {
  std::vector<double> speeds_mps;
  std::vector<double> compression_N, rebound_N;  // the target curve's force magnitudes
  std::vector<double> compression_min_N, compression_max_N, rebound_min_N, rebound_max_N;  // the band
  double band_pct = 0.0;
  /// How the family was sampled: samples evaluated, those inside the band,
  /// the rounds, and whether the band still reached the last box's edge (then
  /// the band is at least as wide as given, not exactly).
  int family_samples = 0, family_within_band = 0, rounds = 0;
  bool band_reaches_box = false;
  std::string sampling;  // one sentence for the report
  /// The target with compression × compression_scale and rebound ×
  /// rebound_scale, for each corner of ±tolerance.
  struct Corner {
    double compression_scale = 1.0, rebound_scale = 1.0, cost = 0.0;
    bool feasible = true;
  };
  double tolerance_pct = 0.0;
  std::vector<Corner> tolerance;
  double tolerance_worst_cost = 0.0;  // the largest corner cost
};

/// The specification of `ideal` on `evaluator`'s scenarios. The band: at
/// each speed, the lowest and highest force over the ideal family's curves
/// (the four parameters of IdealDamperParameters) whose cost is within
/// options.band of the ideal's, and which are feasible when the ideal is,
/// sampled by a Halton sequence in a box around the optimum (ln c ± ln 2,
/// knee and ratio ± ¼ of their ranges, within `bounds`), widened ×2 where
/// a curve in the band comes within a tenth of its edge. Evaluations run on
/// `threads` threads.
TargetSpec SpecifyTarget(const ScreeningEvaluator& evaluator, const IdealDamperResult& ideal,
                         const IdealDamperOptions& bounds, const TargetSpecOptions& options, int threads = 0);

/// Minimizes the penalized screening cost over the four parameters (damping
/// rates on a log scale), from starts at ½, 1 and 2 times the installed
/// rate. Throws std::runtime_error if every start fails.
IdealDamperResult OptimizeIdealDamper(const ScreeningEvaluator& evaluator, double installed_damper_rate_Nspm,
                                      const IdealDamperOptions& options = {});

}  // namespace dampsel::rank
