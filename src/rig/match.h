// Catalogue dampers nearest to a fitted reference (issue: rig import, fit,
// match). The distance is the r.m.s. force difference at the wheel,
//
//   d = √( Σᵢ wᵢ·(MR·F_d(MR·vᵢ) − D̄(vᵢ))² / Σᵢ wᵢ ),
//
// over a velocity grid spanning the 0.5–99.5 % range of the reference's
// velocity in the record, weighted by how often the record was there (a
// histogram of the reference velocity, so that the speeds the ride actually
// used count). Adjustable dampers whose settings form sweeps are also
// matched at their best continuous position (NLopt BOBYQA, optimize/minimize.h).
#pragma once

#include <string>
#include <vector>

#include "common/ids.h"
#include "damper/adjustable.h"
#include "rig/fit.h"

namespace dampsel::rig {

struct MatchOptions {
  double motion_ratio = 1.0;  // damper travel per wheel travel
  int grid_points = 41;
  int top = 10;
  /// The nearest damper is a match only if it is nearer than this share of
  /// the reference's own r.m.s. force (MatchResult::matched).
  double max_relative_distance = 0.25;
  void Validate() const;
};

struct VelocityWeights {
  std::vector<double> velocity_mps, weight;  // grid and histogram weights (sum 1)
};

/// The grid and weights for a fit's reference velocities.
VelocityWeights WeightsOf(const ReferenceFit& fit, int grid_points);

struct MatchCandidate {
  DamperId damper;
  std::string damper_name, setting;
  bool optimized = false;
  double distance_N = 0.0;
  double relative_distance = 0.0;      // distance / weighted r.m.s. of D̄ on the grid
  double max_difference_N = 0.0;       // on the grid
  double extrapolated_fraction = 0.0;  // of the weight where the curve is past its measured speeds
  std::vector<double> wheel_force_N;   // MR·F_d(MR·v) at each grid velocity (for the report)
  std::vector<bool> extrapolated_at;   // at each grid velocity: past the curve's measured speeds
};

struct MatchResult {
  VelocityWeights grid;
  double reference_rms_force_N = 0.0;
  std::vector<MatchCandidate> candidates;  // nearest first, at most options.top
  int dampers = 0, settings = 0;
  double max_relative_distance = 0.0;  // options.max_relative_distance
  bool matched = false;                // the nearest is within it
};

/// Matches the fitted reference to the dampers (catalogue::LoadCandidates
/// loads them); none gives no candidate. Throws std::invalid_argument for
/// bad options.
MatchResult MatchDampers(const std::vector<damper::CatalogueDamper>& dampers, const ReferenceFit& fit,
                         const MatchOptions& options = {});

}  // namespace dampsel::rig
