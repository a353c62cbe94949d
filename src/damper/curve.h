// Tabulated asymmetric damper force–velocity curves.
//
// Convention (see model/quarter_car.h): v is the deflection velocity d(rel)/dt,
// negative in compression and positive in rebound (extension); the force
// carries the sign of v. A branch stores magnitudes: speed > 0 increasing,
// force >= 0.
//
// Between the origin and the last measured speed a branch is interpolated by
// shape-preserving monotone cubic Hermite interpolation (Fritsch–Carlson
// PCHIP, with the origin as an extra knot: a damper makes no force at rest).
// Past the last measured speed it continues linearly from the last measured
// point with the branch's high-speed rate: the slope of the least-squares
// bilinear fit past its knee (BestKneeSplit, >= 0; a one-point branch uses
// its secant F/v). This one rule serves every curve, measured or
// interpolated, and every evaluation there is flagged.
#pragma once

#include <string>
#include <vector>

namespace dampsel::damper {

enum class BranchKind { kCompression, kRebound };
const char* ToString(BranchKind b);
/// Accepts "compression" and "rebound". Throws std::invalid_argument.
BranchKind BranchKindFromString(const std::string& s);

/// Piecewise cubic Hermite interpolant through (x, y), x strictly increasing.
class Pchip {
 public:
  Pchip() = default;
  /// Throws std::invalid_argument if x is not strictly increasing, sizes
  /// differ, or there are fewer than two knots.
  Pchip(std::vector<double> x, std::vector<double> y);
  /// Value inside [x.front(), x.back()]; clamps to the end knots outside.
  double operator()(double x) const;
  const std::vector<double>& x() const { return x_; }
  const std::vector<double>& y() const { return y_; }
  const std::vector<double>& slopes() const { return d_; }

 private:
  std::vector<double> x_, y_, d_;
};

/// One branch of a curve, as magnitudes.
class Branch {
 public:
  Branch() = default;
  /// speed_mps > 0 strictly increasing, force_N >= 0, at least one point.
  /// Throws std::invalid_argument naming the rule.
  Branch(std::vector<double> speed_mps, std::vector<double> force_N);

  struct Value {
    double force_N;
    bool extrapolated;
  };
  /// Force magnitude at speed >= 0.
  Value At(double speed_mps) const;
  double max_speed_mps() const { return speed_.back(); }
  const std::vector<double>& speed_mps() const { return speed_; }
  const std::vector<double>& force_N() const { return force_; }

 private:
  std::vector<double> speed_, force_;
  Pchip pchip_;  // through (0, 0) and the measured points
  double tail_slope_ = 0.0;
};

/// An asymmetric curve: compression and rebound branches.
struct Curve {
  Branch compression;
  Branch rebound;

  /// Signed force at signed deflection velocity v (force has the sign of v).
  Branch::Value At(double velocity_mps) const;
  const Branch& branch(BranchKind k) const { return k == BranchKind::kCompression ? compression : rebound; }
};

/// Figures an engineer reads off a curve.
struct BranchFigures {
  double low_speed_damping_Nspm;   // secant slope from 0 to the knee
  double high_speed_damping_Nspm;  // secant slope from the knee to the last point
  double knee_speed_mps;           // where the two secants meet best (see CurveFigures)
  double knee_force_N;
};
struct CurveFigures {
  BranchFigures compression, rebound;
  /// F_rebound/F_compression at each of the speeds below.
  std::vector<double> speeds_mps;
  std::vector<double> rebound_to_compression;
};

/// The least-squares bilinear fit through the origin that breaks at one of
/// the measured speeds: slope c_low up to speed[knee_index], then c_high
/// (clamped at >= 0). O(n) by prefix sums. Needs at least two points.
struct KneeSplit {
  std::size_t knee_index;
  double c_low_Nspm, c_high_Nspm, sse_N2;
};
KneeSplit BestKneeSplit(const std::vector<double>& speed_mps, const std::vector<double>& force_N);

/// Knee by the two-segment (bilinear through the origin) least-squares split
/// over the measured points; the ratios at `ratio_speeds_mps`.
CurveFigures ComputeFigures(const Curve& curve, const std::vector<double>& ratio_speeds_mps = {0.05, 0.1, 0.25});

/// Equivalent linear damping F(v)/v at a signed velocity (v ≠ 0).
double EquivalentDamping(const Curve& curve, double velocity_mps);

/// Critical damping ratio at the wheel: ζ = c_wheel/(2·√(k_wheel·m_sprung)),
/// c_wheel = c_damper·MR², with MR = damper travel per wheel travel.
double CriticalDampingRatio(double damper_damping_Nspm, double motion_ratio, double wheel_rate_Npm,
                            double sprung_mass_kg);

}  // namespace dampsel::damper
