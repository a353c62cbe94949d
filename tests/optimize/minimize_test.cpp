#include "optimize/minimize.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "common/errors.h"
#include "common/text.h"

namespace dampsel::optimize {
namespace {

double Bowl(const std::vector<double>& x) { return std::pow(x[0] - 0.3, 2) + 10.0 * std::pow(x[1] + 0.2, 2); }

TEST(Minimize, FindsAnInteriorMinimumWithinItsTolerance) {
  const MinimizeSummary s = MinimizeMultistart(Bowl, {-1, -1}, {1, 1}, {{0.9, 0.9}}, {});
  ASSERT_EQ(s.starts, 1);
  EXPECT_NEAR(s.x[0], 0.3, 1e-3);
  EXPECT_NEAR(s.x[1], -0.2, 1e-3);
  EXPECT_NEAR(s.value, Bowl(s.x), 1e-15);  // the value is the point's
  EXPECT_EQ(s.termination, MinimizeTermination::kXTolerance);
  EXPECT_TRUE(s.IsSolutionUsable());
  EXPECT_EQ(s.Describe(), "x_tolerance");
  EXPECT_GT(s.evaluations, 5);  // BOBYQA's 2n + 1 starting points, then its steps
  EXPECT_LE(s.evaluations, MinimizeOptions{}.max_evaluations_per_start);
}

TEST(Minimize, StaysInsideTheBoxAndStopsOnTheBoundWhenTheMinimumIsOutside) {
  double lo = INFINITY, hi = -INFINITY;
  const auto f = [&](const std::vector<double>& x) {
    lo = std::min(lo, x[0]), hi = std::max(hi, x[0]);
    return std::pow(x[0] - 2.0, 2);
  };
  const MinimizeSummary s = MinimizeMultistart(f, {0}, {1}, {{5.0}}, {});  // the start is clamped too
  ASSERT_EQ(s.starts, 1);
  EXPECT_NEAR(s.x[0], 1.0, 1e-9);
  EXPECT_GE(lo, 0.0);
  EXPECT_LE(hi, 1.0);
}

TEST(Minimize, KeepsTheBestStartNotTheLast) {
  // Two minima: near −1 (f ≈ −0.3) and near +1 (f ≈ +0.3); each start finds the nearer one.
  const auto f = [](const std::vector<double>& x) { return std::pow(x[0] * x[0] - 1.0, 2) + 0.3 * x[0]; };
  for (const auto& starts : {std::vector<std::vector<double>>{{-1.0}, {1.0}}, {{1.0}, {-1.0}}}) {
    const MinimizeSummary s = MinimizeMultistart(f, {-2}, {2}, starts, {});
    ASSERT_EQ(s.starts, 2);
    EXPECT_NEAR(s.x[0], -1.04, 0.01);
    EXPECT_LT(s.value, -0.28);
  }
}

TEST(Minimize, ReportsTheEvaluationLimit) {
  MinimizeOptions o;
  o.max_evaluations_per_start = 6;
  const MinimizeSummary s = MinimizeMultistart(Bowl, {-1, -1}, {1, 1}, {{0.9, 0.9}, {-0.9, 0.9}}, o);
  EXPECT_EQ(s.starts, 2);
  EXPECT_EQ(s.evaluations, 12);
  EXPECT_EQ(s.termination, MinimizeTermination::kMaxEvaluations);
  EXPECT_NEAR(s.value, Bowl(s.x), 1e-15);
}

TEST(Minimize, RejectsBadOptionsAndBoundsNamingTheRule) {
  MinimizeOptions few;
  few.max_evaluations_per_start = 3;
  EXPECT_THROW(MinimizeMultistart(Bowl, {-1, -1}, {1, 1}, {{0, 0}}, few), std::invalid_argument);
  MinimizeOptions loose;
  loose.relative_tolerance = 0.0;
  EXPECT_THROW(MinimizeMultistart(Bowl, {-1, -1}, {1, 1}, {{0, 0}}, loose), std::invalid_argument);
  EXPECT_THROW(MinimizeMultistart(Bowl, {-1}, {1, 1}, {{0, 0}}, {}), InternalError);  // the caller's defect
  try {
    MinimizeMultistart(Bowl, {-1, 0.5}, {1, 0.5}, {{0, 0.5}}, {});
    FAIL() << "a zero-width bound was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("parameter 1 must be finite with lower < upper, got [0.5, 0.5]"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(MinimizeMultistart(Bowl, {-1, -INFINITY}, {1, 1}, {{0, 0}}, {}), std::invalid_argument);
}

// The names are what stored rank runs carry: each reads back as itself, and
// an unknown one is refused by name.
TEST(Minimize, TerminationNamesReadBack) {
  for (MinimizeTermination t :
       {MinimizeTermination::kSuccess, MinimizeTermination::kXTolerance, MinimizeTermination::kFTolerance,
        MinimizeTermination::kMaxEvaluations, MinimizeTermination::kRoundoffLimited, MinimizeTermination::kNoStart,
        MinimizeTermination::kFailure}) {
    EXPECT_EQ(MinimizeTerminationFromString(ToString(t)), t) << ToString(t);
  }
  EXPECT_STREQ(ToString(MinimizeTermination::kMaxEvaluations), "max_evaluations");
  try {
    MinimizeTerminationFromString("xtol");
    FAIL() << "an unknown name was read";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'xtol'"), std::string::npos) << e.what();
  }
}

TEST(Minimize, NoStartIsAReportedOutcome) {
  const MinimizeSummary s = MinimizeMultistart(Bowl, {-1, -1}, {1, 1}, {}, {});
  EXPECT_EQ(s.starts, 0);
  EXPECT_EQ(s.termination, MinimizeTermination::kNoStart);
  EXPECT_FALSE(s.IsSolutionUsable());
  EXPECT_EQ(s.Describe(), "no start");
  EXPECT_TRUE(s.x.empty());
}

TEST(Minimize, AnExceptionOfTheObjectiveReachesTheCallerAsThrown) {
  // NLopt would report it as "nlopt failure" or "nlopt invalid argument".
  const auto runtime = [](const std::vector<double>&) -> double { throw std::runtime_error("cost: no curve"); };
  const auto invalid = [](const std::vector<double>& x) -> double {
    if (x[0] < 0.5) throw std::invalid_argument("cost: position " + ToText(x[0]) + " below the range");
    return x[0];
  };
  try {
    MinimizeMultistart(runtime, {-1}, {1}, {{0.9}}, {});
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "cost: no curve");
  }
  try {
    MinimizeMultistart(invalid, {-1}, {1}, {{0.9}}, {});
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("below the range"), std::string::npos) << e.what();
  }
}

TEST(Minimize, ANonFiniteValueFailsTheStartAndSaysWhere) {
  for (const double bad : {NAN, INFINITY}) {
    const auto f = [&](const std::vector<double>& x) { return x[0] > 0.5 ? bad : std::pow(x[0] - 0.3, 2); };
    // Alone, the start from 0.6 fails at once: the summary has no point and says why.
    const MinimizeSummary alone = MinimizeMultistart(f, {-1}, {1}, {{0.6}}, {});
    EXPECT_EQ(alone.starts, 0);
    EXPECT_TRUE(alone.x.empty());
    EXPECT_EQ(alone.termination, MinimizeTermination::kFailure);
    EXPECT_FALSE(alone.IsSolutionUsable());
    EXPECT_EQ(alone.Describe(), "failure: the objective is " + ToText(bad) + " at [0.6]");
    // With a start that stays where f is finite, that start's minimum stands.
    const MinimizeSummary both = MinimizeMultistart(f, {-1}, {1}, {{0.6}, {-0.5}}, {});
    ASSERT_EQ(both.starts, 1);
    EXPECT_NEAR(both.x[0], 0.3, 1e-3);
    EXPECT_NE(both.termination, MinimizeTermination::kFailure);
    EXPECT_TRUE(both.failure.empty()) << both.failure;  // the failed start is not the summary's outcome
  }
}

TEST(Minimize, SearchesAnAdjustableDamperFromEveryMeasuredSetting) {
  // F = 3000·e^(−0.08·LS)·(1 + 0.2·HS)·v, with LS in {0, 5, 10} at HS 2 and HS in {0, 1, 2} at LS 0.
  const auto make = [](double ls, double hs) {
    std::vector<double> v{0.01, 0.05, 0.1, 0.2, 0.3}, force;
    for (double s : v) force.push_back(3000.0 * std::exp(-0.08 * ls) * (1.0 + 0.2 * hs) * s);
    return damper::MeasuredSetting{
        ToText(ls) + "-" + ToText(hs), {{"HS", hs}, {"LS", ls}}, {damper::Branch(v, force), damper::Branch(v, force)}};
  };
  const damper::AdjustableDamper d({make(0, 2), make(5, 2), make(10, 2), make(0, 0), make(0, 1)});
  // The target rate lies inside the envelope: LS 5, HS 1 gives 3000·e^(−0.4)·1.2 = 2413 N·s/m.
  const double target_N = 0.1 * 3000.0 * std::exp(-0.4) * 1.2;
  const PositionSearch s =
      MinimizeOverPositions(d, [&](const damper::Curve& c) { return std::pow(c.At(0.1).force_N - target_N, 2); }, {});
  EXPECT_EQ(s.summary.starts, 5);  // one per measured setting
  EXPECT_LT(std::sqrt(s.summary.value), 1e-3 * target_N);
  EXPECT_NEAR(d.At(s.position).At(0.1).force_N, target_N, 1e-3 * target_N);
  ASSERT_EQ(s.position.size(), 2u);
  for (const auto& r : d.ranges()) {
    EXPECT_GE(s.position.at(r.name), r.min);
    EXPECT_LE(s.position.at(r.name), r.max);
  }
}

}  // namespace
}  // namespace dampsel::optimize
