// A damper whose curve depends on adjuster positions, made continuous from
// the measured settings so that an optimizer can treat positions as real
// numbers.
//
// The measured settings of a manufacturer chart form a "cross": one sweep per
// adjuster through a common base setting (Öhlins: an LS sweep at HS 4.3 and
// an HS sweep at LS 0, both through 0-4.3). Along a sweep the force at each
// speed of a common grid is interpolated across the settings by PCHIP in the
// adjuster value (monotone in the clicks when the data are). Off the sweeps
// the effects are taken as additive about the base:
//   F(v; a, b) = F(v; a, b0) + F(v; a0, b) − F(v; a0, b0),  clamped at 0,
// which is exact on the sweeps and an assumption elsewhere (no chart measures
// the other positions).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "damper/curve.h"

namespace dampsel::damper {

using AdjusterPosition = std::map<std::string, double>;

/// "HS=1.12,LS=2.44" (3 significant digits).
std::string FormatPosition(const AdjusterPosition& position);

struct MeasuredSetting {
  std::string label;
  AdjusterPosition position;
  Curve curve;
};

struct AdjusterRange {
  std::string name;
  double min, max;
  std::vector<double> measured;  // the values on its sweep, ascending
};

class AdjustableDamper {
 public:
  /// Needs at least two settings, every one with the same adjuster names,
  /// forming one sweep per adjuster through a common base. Throws
  /// std::invalid_argument saying what is missing.
  /// grid_points: speeds per branch of the interpolated curves (log-spaced
  /// over the range every setting measured).
  explicit AdjustableDamper(std::vector<MeasuredSetting> settings, int grid_points = 48);

  const std::vector<AdjusterRange>& ranges() const { return ranges_; }
  const AdjusterPosition& base() const { return settings_[base_].position; }
  const std::vector<MeasuredSetting>& settings() const { return settings_; }

  /// The curve at a position (every adjuster given, inside its range).
  /// Throws std::invalid_argument naming the adjuster otherwise.
  Curve At(const AdjusterPosition& position) const;

 private:
  struct Sweep {
    std::vector<double> values;        // adjuster values, ascending
    std::vector<Pchip> comp, reb;      // per grid speed: force against the adjuster value
  };
  static std::vector<double> Along(const std::vector<Pchip>& per_speed, double value);

  std::vector<MeasuredSetting> settings_;
  std::size_t base_ = 0;
  std::vector<AdjusterRange> ranges_;
  std::vector<Sweep> sweeps_;  // one per adjuster, same order as ranges_
  std::vector<double> comp_grid_, reb_grid_;
};

/// Leave-one-out check of the interpolation: every measured setting inside a
/// sweep (not an end, not the base) is predicted from the others and compared
/// with its own curve at the grid speeds.
struct LeaveOneOutRow {
  std::string label;
  std::string adjuster;
  double max_error_N = 0, rms_error_N = 0, max_error_pct = 0;  // pct: points >= 10 % of the branch max
};
std::vector<LeaveOneOutRow> LeaveOneOut(const std::vector<MeasuredSetting>& settings, int grid_points = 48);

}  // namespace dampsel::damper
