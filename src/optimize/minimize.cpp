#include "optimize/minimize.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <nlopt.hpp>
#include <sstream>
#include <stdexcept>
#include <string>

#include "common/errors.h"
#include "common/text.h"

namespace dampsel::optimize {

void MinimizeOptions::Validate() const {
  if (max_evaluations_per_start < 4) throw std::invalid_argument("optimizer: at least 4 evaluations per start");
  if (!(relative_tolerance > 0.0)) throw std::invalid_argument("optimizer: tolerance must be > 0");
}

const char* ToString(MinimizeTermination t) {
  switch (t) {
    case MinimizeTermination::kSuccess:
      return "success";
    case MinimizeTermination::kXTolerance:
      return "x_tolerance";
    case MinimizeTermination::kFTolerance:
      return "f_tolerance";
    case MinimizeTermination::kMaxEvaluations:
      return "max_evaluations";
    case MinimizeTermination::kRoundoffLimited:
      return "roundoff_limited";
    case MinimizeTermination::kNoStart:
      return "no start";
    case MinimizeTermination::kFailure:
      return "failure";
  }
  return "?";
}

MinimizeTermination MinimizeTerminationFromString(const std::string& text) {
  for (MinimizeTermination t :
       {MinimizeTermination::kSuccess, MinimizeTermination::kXTolerance, MinimizeTermination::kFTolerance,
        MinimizeTermination::kMaxEvaluations, MinimizeTermination::kRoundoffLimited, MinimizeTermination::kNoStart,
        MinimizeTermination::kFailure}) {
    if (text == ToString(t)) return t;
  }
  throw std::invalid_argument("optimizer termination: '" + text + "' is none of NLopt's results dampsel names");
}

std::string MinimizeSummary::Describe() const {
  return termination == MinimizeTermination::kFailure ? std::string(ToString(termination)) + ": " + failure
                                                      : ToString(termination);
}

MinimizeSummary MinimizeMultistart(const std::function<double(const std::vector<double>&)>& f,
                                   const std::vector<double>& lower, const std::vector<double>& upper,
                                   const std::vector<std::vector<double>>& starts, const MinimizeOptions& options) {
  options.Validate();
  const std::size_t n = lower.size();
  if (n == 0 || upper.size() != n) throw InternalError("optimizer: bounds of different or zero size");
  for (std::size_t i = 0; i < n; ++i) {
    if (!(std::isfinite(lower[i]) && std::isfinite(upper[i]) && lower[i] < upper[i])) {
      throw std::invalid_argument("optimizer: bounds of parameter " + std::to_string(i) +
                                  " must be finite with lower < upper, got [" + ToText(lower[i]) + ", " +
                                  ToText(upper[i]) + "]");
    }
  }
  // What the objective saw in the current start: its best finite value (so
  // that every way a start ends keeps the best point evaluated), the first
  // non-finite value, and an exception of f, which stops the start through
  // NLopt's forced stop and then reaches the caller as f threw it.
  struct Context {
    const std::function<double(const std::vector<double>&)>* f;
    const std::vector<double>*lower, *upper;
    std::vector<double> clamped, best_x;
    double best_value = INFINITY;
    double non_finite = 0.0;  // the value that stopped the start, when f did not throw
    std::exception_ptr error;
    int evaluations = 0;
  } ctx{&f, &lower, &upper, std::vector<double>(n), {}, INFINITY, 0.0, nullptr, 0};
  auto objective = [](unsigned dim, const double* x, double* grad, void* data) -> double {
    (void)grad;  // derivative-free
    auto* c = static_cast<Context*>(data);
    for (unsigned i = 0; i < dim; ++i) c->clamped[i] = std::clamp(x[i], (*c->lower)[i], (*c->upper)[i]);
    ++c->evaluations;
    double value = 0.0;
    try {
      value = (*c->f)(c->clamped);
    } catch (...) {
      c->error = std::current_exception();
      throw nlopt::forced_stop();
    }
    if (!std::isfinite(value)) {  // BOBYQA's quadratic models cannot use it
      c->non_finite = value;
      throw nlopt::forced_stop();
    }
    if (value < c->best_value) c->best_value = value, c->best_x = c->clamped;
    return value;
  };
  std::vector<double> step(n);
  for (std::size_t i = 0; i < n; ++i) step[i] = 0.1 * (upper[i] - lower[i]);
  MinimizeSummary best;
  best.value = INFINITY;
  best.termination = MinimizeTermination::kNoStart;
  for (const auto& start : starts) {
    std::vector<double> x(n);
    for (std::size_t i = 0; i < n; ++i) x[i] = std::clamp(start.at(i), lower[i], upper[i]);
    nlopt::opt opt(nlopt::LN_BOBYQA, static_cast<unsigned>(n));
    opt.set_lower_bounds(lower);
    opt.set_upper_bounds(upper);
    opt.set_min_objective(objective, &ctx);
    opt.set_xtol_rel(options.relative_tolerance);
    opt.set_maxeval(options.max_evaluations_per_start);
    opt.set_initial_step(step);
    ctx.best_value = INFINITY;
    MinimizeTermination termination = MinimizeTermination::kSuccess;
    // A failed start: the summary's failure unless a start has finished.
    auto failed = [&best](std::string why) {
      if (best.starts > 0) return;
      best.termination = MinimizeTermination::kFailure;
      best.failure = std::move(why);
    };
    try {
      double value = INFINITY;
      const nlopt::result r = opt.optimize(x, value);
      termination = r == nlopt::MAXEVAL_REACHED ? MinimizeTermination::kMaxEvaluations
                    : r == nlopt::XTOL_REACHED  ? MinimizeTermination::kXTolerance
                    : r == nlopt::FTOL_REACHED  ? MinimizeTermination::kFTolerance
                                                : MinimizeTermination::kSuccess;
    } catch (const nlopt::roundoff_limited&) {
      termination = MinimizeTermination::kRoundoffLimited;  // the best point evaluated stands
    } catch (const nlopt::forced_stop&) {
      if (ctx.error) std::rethrow_exception(ctx.error);
      std::ostringstream at;
      for (std::size_t i = 0; i < n; ++i) at << (i ? ", " : "") << ToText(ctx.clamped[i]);
      failed("the objective is " + ToText(ctx.non_finite) + " at [" + at.str() + "]");
      continue;
    } catch (const std::runtime_error& e) {
      failed(e.what());
      continue;
    }
    if (!std::isfinite(ctx.best_value)) continue;  // nothing evaluated: a finished start always has its point
    ++best.starts;
    best.failure.clear();
    if (ctx.best_value < best.value) {
      best.x = ctx.best_x;
      best.value = ctx.best_value;
      best.termination = termination;
    }
  }
  best.evaluations = ctx.evaluations;
  return best;
}

PositionSearch MinimizeOverPositions(const damper::AdjustableDamper& damper,
                                     const std::function<double(const damper::Curve&)>& f,
                                     const MinimizeOptions& options) {
  const auto& ranges = damper.ranges();
  std::vector<double> lower, upper;
  for (const auto& r : ranges) lower.push_back(r.min), upper.push_back(r.max);
  auto position_of = [&](const std::vector<double>& x) {
    damper::AdjusterPosition p;
    for (std::size_t i = 0; i < ranges.size(); ++i) p[ranges[i].name] = x[i];
    return p;
  };
  std::vector<std::vector<double>> starts;
  starts.reserve(damper.settings().size());
  for (const damper::MeasuredSetting& s : damper.settings()) {
    std::vector<double> x;
    x.reserve(ranges.size());
    for (const auto& r : ranges) x.push_back(s.position.at(r.name));
    starts.push_back(std::move(x));
  }
  PositionSearch out;
  out.summary = MinimizeMultistart([&](const std::vector<double>& x) { return f(damper.At(position_of(x))); }, lower,
                                   upper, starts, options);
  if (out.summary.starts > 0) out.position = position_of(out.summary.x);
  return out;
}

}  // namespace dampsel::optimize
