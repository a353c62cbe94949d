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

/// Minimizes the penalized screening cost over the four parameters (damping
/// rates on a log scale), from starts at ½, 1 and 2 times the installed
/// rate. Throws std::runtime_error if every start fails.
IdealDamperResult OptimizeIdealDamper(const ScreeningEvaluator& evaluator, double installed_damper_rate_Nspm,
                                      const IdealDamperOptions& options = {});

}  // namespace dampsel::rank
