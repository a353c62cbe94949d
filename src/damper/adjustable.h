// A damper whose curve depends on adjuster positions, made continuous from
// the measured settings so that an optimizer can treat positions as real
// numbers, and made honest about where the measurements end.
//
// The measured settings of a manufacturer chart form a "cross": one sweep per
// adjuster through a common base setting (Öhlins: an LS sweep at HS 4.3 and
// an HS sweep at LS 0, both through 0-4.3). The model is multiplicative: each
// adjuster scales the base curve by its own factor at each speed,
//
//   ln F(v; a, b) = ln F(v; a, b0) + ln F(v; a0, b) − ln F(v; a0, b0),
//
// and along a sweep ln F at each speed of a common grid is interpolated
// across the settings by PCHIP in the adjuster value. So the force is
// positive wherever the measured forces are, exact at every measured setting,
// and monotone in each adjuster wherever its measured sweep is (PCHIP keeps
// the data's monotonicity, and the other adjusters only scale it). Physically
// a bleed (LS) or shim-preload (HS) adjuster changes a flow restriction that
// acts in series with the rest of the valve, which scales the pressure drop
// at a given flow rather than adding to it; on the real charts this
// predicts the left-out settings better than the additive model it replaced
// (README, "Adjuster positions": leave-one-out before and after).
//
// The trust region is the envelope of the measured settings: at each grid
// speed, from the softest measured force to the stiffest. A position whose
// curve leaves it at any grid speed is an extrapolation in adjuster space
// (typically the corners of a cross, which no measurement covers). The model
// does not clamp it; it reports it.
//
// Realizable positions: each adjuster moves in steps (clicks; for turns the
// manufacturer's smallest mark, or when that is unknown the coarsest step on
// which every measured value lies). grid() lists the values one can set.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "common/ids.h"
#include "damper/curve.h"

namespace dampsel::damper {

using AdjusterPosition = std::map<std::string, double>;

/// The direction of an adjuster's value that gives less force.
enum class Softer { kIncreasing, kDecreasing };
const char* ToString(Softer s);
/// "increasing" or "decreasing"; throws std::invalid_argument otherwise.
Softer SofterFromString(const std::string& s);

/// What the catalogue knows of an adjuster besides its measured values.
struct AdjusterSpec {
  std::string name, unit;
  std::optional<double> step;    // the manufacturer's smallest marked step (> 0); unset: from the measured values
  std::optional<Softer> softer;  // unset: read off the measured sweep
};

struct AdjusterRange {
  std::string name, unit;
  double min = 0.0, max = 0.0;  // the measured sweep's extent: the model is defined there only
  double step = 1.0;
  bool step_from_measured =
      false;  // the manufacturer's step is unknown: the coarsest step that holds every measured value
  Softer softer = Softer::kIncreasing;
  bool softer_from_data = false;  // not stated by the catalogue: read off the sweep (force at mid-range speed)
  std::vector<double> measured;   // the values on its sweep, ascending
  std::vector<double> grid;       // realizable values in [min, max], ascending: min + k·step and every measured value
  /// The grid values on either side of x (one value when x is on the grid).
  std::vector<double> Neighbours(double x) const;
};

struct MeasuredSetting {
  std::string label;
  AdjusterPosition position;
  Curve curve;
};

/// "LS 1 / HS 4.3", in the order of `ranges` (the manufacturer's), each value
/// with the decimals of its adjuster's step.
std::string FormatPosition(const AdjusterPosition& position, const std::vector<AdjusterRange>& ranges);

class AdjustableDamper {
 public:
  /// Needs at least two settings, every one with the same adjuster names,
  /// forming one sweep per adjuster through a common base, and positive
  /// forces at the common grid speeds. `specs` gives units, steps and the
  /// softer direction by adjuster name, in the manufacturer's order (adjusters
  /// it does not name follow, alphabetically). Throws std::invalid_argument
  /// saying what is missing or wrong.
  /// grid_points: speeds per branch of the interpolated curves (log-spaced
  /// from the slowest measured point of any setting to the fastest speed
  /// every setting reaches).
  explicit AdjustableDamper(std::vector<MeasuredSetting> settings, const std::vector<AdjusterSpec>& specs = {},
                            int grid_points = 320);

  /// In the manufacturer's order.
  const std::vector<AdjusterRange>& ranges() const { return ranges_; }
  const AdjusterPosition& base() const { return settings_[base_].position; }
  const std::vector<MeasuredSetting>& settings() const { return settings_; }

  /// The curve at a position (every adjuster given, inside its range; the
  /// optimizer's continuous positions too). Throws std::invalid_argument
  /// naming the adjuster otherwise.
  Curve At(const AdjusterPosition& position) const;
  /// What a person can set on the damper: At's rules, and every value on its
  /// adjuster's grid (a click, or a measured value). Throws
  /// std::invalid_argument naming the adjuster, its step and the nearest values.
  void RequireSettable(const AdjusterPosition& position) const;

  /// How far a curve leaves the measured envelope: the largest
  /// |ln(F/F_envelope)| over the grid speeds every setting measured where F
  /// is outside it, 0 inside.
  double EnvelopeExcursion(const Curve& curve) const;
  /// EnvelopeExcursion(curve) beyond round-off: an extrapolation in adjuster space.
  bool LeavesEnvelope(const Curve& curve) const;
  bool IsAdjusterExtrapolation(const AdjusterPosition& position) const { return LeavesEnvelope(At(position)); }
  /// The position differs from the base in at most one adjuster: it lies on
  /// a measured sweep, where no combination of adjusters is assumed.
  bool OnMeasuredSweep(const AdjusterPosition& position) const;
  /// The measured setting at this position, if there is one.
  const MeasuredSetting* MeasuredAt(const AdjusterPosition& position) const;
  /// Every realizable position (the product of the grids).
  std::vector<AdjusterPosition> RealizablePositions() const;
  /// The realizable positions around a continuous one: every combination of
  /// the grid values on either side of it (up to 2^adjusters positions).
  std::vector<AdjusterPosition> RealizableNeighbours(const AdjusterPosition& position) const;

 private:
  void CheckPosition(const AdjusterPosition& position) const;  // At's rules
  struct Sweep {
    std::vector<Pchip> comp, reb;  // per grid speed: ln force against the adjuster value
  };

  std::vector<MeasuredSetting> settings_;
  std::size_t base_ = 0;
  std::vector<AdjusterRange> ranges_;
  std::vector<Sweep> sweeps_;  // one per adjuster, same order as ranges_
  std::vector<double> comp_grid_, reb_grid_;
  std::size_t comp_common_ = 0, reb_common_ = 0;  // the first grid speed every setting measured
  std::vector<double> base_comp_, base_reb_;      // ln F of the base setting at the grid speeds
  std::vector<double> env_comp_lo_, env_comp_hi_, env_reb_lo_, env_reb_hi_;
};

/// Leave-one-out check of the interpolation: every measured setting inside a
/// sweep (not an end, not the base) is predicted from the others and compared
/// with its own curve at the grid speeds.
struct LeaveOneOutRow {
  std::string label;
  std::string adjuster;
  double value = 0.0;                                          // the left-out setting's value of that adjuster
  double max_error_N = 0, rms_error_N = 0, max_error_pct = 0;  // pct: points >= 10 % of the branch max
};
std::vector<LeaveOneOutRow> LeaveOneOut(const std::vector<MeasuredSetting>& settings,
                                        const std::vector<AdjusterSpec>& specs = {}, int grid_points = 320);

/// The model at each measured setting against that setting's own measured
/// points (its representation error): per setting and branch, the largest
/// relative error over the points at or above kSignificantShare of the
/// branch's largest measured force and within the model's speed range (to
/// the fastest speed every setting reaches; past it the extrapolation rule
/// speaks, and the points there are counted).
struct RepresentationRow {
  static constexpr double kSignificantShare = 0.1;
  std::string label;
  BranchKind branch = BranchKind::kCompression;
  double max_error_pct = 0, max_error_N = 0;
  double at_speed_mps = 0;     // where the largest relative error is
  int points = 0;              // judged
  int beyond_model_range = 0;  // measured points faster than the model's range
};
std::vector<RepresentationRow> RepresentationError(const AdjustableDamper& damper);

/// The interpolation error to expect at a position [%]: 0 at a measured
/// setting; elsewhere, for each adjuster whose value lies between two
/// measured values, the worst leave-one-out error of the inner settings that
/// bound that interval, summed over the adjusters. NaN where a sweep has no
/// inner setting to estimate it from.
double InterpolationErrorPct(const AdjustableDamper& damper, const std::vector<LeaveOneOutRow>& leave_one_out,
                             const AdjusterPosition& position);

/// A catalogue damper as the ranking and the rig match take it
/// (catalogue::LoadCandidates loads them): they compute on these and never
/// touch the database.
struct CatalogueDamper {
  DamperId id;
  std::string name;  // make, model and valving
  std::vector<MeasuredSetting> measured;
  /// When the settings form one sweep per adjuster; otherwise (dyno runs at
  /// scattered adjuster values) each measured setting stands alone.
  std::optional<AdjustableDamper> adjustable;
  std::vector<AdjusterSpec> adjusters;  // the manufacturer's order, steps and directions
  /// Settings held with one branch only (another file completes them):
  /// not in `measured`, so a ranking says it left them out. The label and
  /// the branch that is missing.
  std::vector<std::pair<std::string, BranchKind>> incomplete;
  /// An adjustable damper without `adjustable`: why its settings form no
  /// model (they are used one by one, with no position between them).
  std::string no_adjuster_model;
};

}  // namespace dampsel::damper
