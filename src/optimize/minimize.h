// Bound-constrained derivative-free minimization with multistart, the only
// code that calls NLopt. It serves the ranking's adjuster optimization and
// ideal damper, and the rig match's position search, so it sits under both. NLopt's LN_BOBYQA builds
// quadratic models from function values inside the bounds: the costs here
// are smooth in the parameters but their derivatives are not available
// (each value is a linearization fixed point or a simulation), and a few
// local starts from well-spread points cover the minima seen in practice.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "damper/adjustable.h"

namespace dampsel::optimize {

struct MinimizeOptions {
  int max_evaluations_per_start = 150;
  double relative_tolerance = 1e-4;  // on x
  void Validate() const;
};

/// How the search ended: NLopt's result of the best start, or why no start
/// finished.
enum class MinimizeTermination {
  kSuccess,
  kXTolerance,       // the relative step in x fell below MinimizeOptions::relative_tolerance
  kFTolerance,       // the relative change in f fell below NLopt's tolerance
  kMaxEvaluations,   // MinimizeOptions::max_evaluations_per_start was reached
  kRoundoffLimited,  // NLopt stopped on roundoff; the best point evaluated stands
  kNoStart,          // no start was given (or none was run)
  kFailure,          // every start failed: MinimizeSummary::failure says why
};
/// "success", "x_tolerance", "f_tolerance", "max_evaluations",
/// "roundoff_limited", "no start", "failure" (the names stored runs carry).
const char* ToString(MinimizeTermination t);
/// The inverse of ToString; throws std::invalid_argument naming the text.
MinimizeTermination MinimizeTerminationFromString(const std::string& text);

struct MinimizeSummary {
  std::vector<double> x;  // the best point over the starts
  double value = 0.0;
  int evaluations = 0;  // over all starts
  int starts = 0;       // that finished
  MinimizeTermination termination = MinimizeTermination::kNoStart;
  std::string failure;  // kFailure: why the last start failed (a non-finite value and its point, NLopt's message)
  /// A start finished, so x and value hold its best point.
  bool IsSolutionUsable() const { return starts > 0; }
  /// ToString(termination), with the failure for kFailure ("failure: the objective is nan at [0.6]").
  std::string Describe() const;
};

/// Minimizes f over [lower, upper] (finite, lower < upper) from each start
/// (clamped into the box). A start that NLopt reports as failed, or in which
/// f returns a value that is not finite (BOBYQA cannot model it), is
/// skipped; if every start fails, the summary has starts == 0 and
/// termination says why (for a non-finite value: the value and the point).
/// An exception thrown by f ends the search and reaches the caller as f
/// threw it.
MinimizeSummary MinimizeMultistart(const std::function<double(const std::vector<double>&)>& f,
                                   const std::vector<double>& lower, const std::vector<double>& upper,
                                   const std::vector<std::vector<double>>& starts, const MinimizeOptions& options);

struct PositionSearch {
  damper::AdjusterPosition position;  // the best one found
  MinimizeSummary summary;
};

/// Minimizes f(curve at the position) over the adjusters' continuous ranges,
/// started from every measured setting (the natural spread of starts for a
/// cost that is smooth in the positions but need not be unimodal).
/// summary.starts == 0 when every start failed.
PositionSearch MinimizeOverPositions(const damper::AdjustableDamper& damper,
                                     const std::function<double(const damper::Curve&)>& f,
                                     const MinimizeOptions& options);

}  // namespace dampsel::optimize
