#include "damper/adjustable.h"

#include <gtest/gtest.h>

#include <cmath>

#include "common/text.h"

namespace dampsel::damper {
namespace {

// A synthetic cross whose adjusters act multiplicatively, as the model
// assumes: F = c0·k_ls(LS)·k_hs(HS)·v, with LS in {0, 5, 10} at HS 2 and HS
// in {0, 1, 2} at LS 0. LS opens a bleed (more clicks, less force); HS adds
// preload (more turns, more force).
double Rate(double ls, double hs) { return 3000.0 * std::exp(-0.08 * ls) * (1.0 + 0.2 * hs); }

MeasuredSetting Make(double ls, double hs) {
  std::vector<double> v{0.01, 0.05, 0.1, 0.2, 0.3}, f;
  for (double s : v) f.push_back(Rate(ls, hs) * s);
  return {ToText(ls) + "-" + ToText(hs), {{"HS", hs}, {"LS", ls}}, {Branch(v, f), Branch(v, f)}};
}

std::vector<MeasuredSetting> Cross() { return {Make(0, 2), Make(5, 2), Make(10, 2), Make(0, 0), Make(0, 1)}; }
const std::vector<AdjusterSpec> kSpecs = {{"LS", "clicks", 1.0, Softer::kIncreasing},
                                          {"HS", "turns", std::nullopt, std::nullopt}};

TEST(Adjustable, ExactAtMeasuredSettingsAndMultiplicativeOffTheSweeps) {
  const AdjustableDamper d(Cross(), kSpecs);
  EXPECT_EQ(d.base(), (AdjusterPosition{{"HS", 2}, {"LS", 0}}));
  for (const MeasuredSetting& s : Cross()) {
    const Curve c = d.At(s.position);
    for (double v : {0.02, 0.1, 0.25})
      EXPECT_NEAR(c.At(v).force_N, s.curve.At(v).force_N, 1e-9 * s.curve.At(v).force_N) << s.label;
    EXPECT_FALSE(d.IsAdjusterExtrapolation(s.position)) << s.label;
    ASSERT_NE(d.MeasuredAt(s.position), nullptr);
    EXPECT_EQ(d.MeasuredAt(s.position)->label, s.label);
  }
  // The synthetic effects are multiplicative and exponential/linear in the
  // adjusters; PCHIP in ln F between three knots is close but not exact.
  const Curve mid = d.At({{"HS", 0.5}, {"LS", 7.5}});
  EXPECT_NEAR(mid.At(0.1).force_N, Rate(7.5, 0.5) * 0.1, 0.01 * Rate(7.5, 0.5) * 0.1);
  EXPECT_NEAR(mid.At(-0.2).force_N, -Rate(7.5, 0.5) * 0.2, 0.01 * Rate(7.5, 0.5) * 0.2);
  EXPECT_EQ(d.MeasuredAt({{"HS", 0.5}, {"LS", 7.5}}), nullptr);
}

// Two runs at one position (a dyno's runs at two gas pressures) are named; the
// model failed deep in its interpolation with "Pchip: x must be strictly increasing".
// A chart whose settings start at different speeds (a digitization that
// begins LS 10's compression at 0.0865 m/s, the others far lower): the model
// reproduces every measured setting at every measured point, below the
// slowest speed all settings share too. It started its grid there, so that
// HS 0 at 0.0159 m/s came out as the straight line from the origin.
TEST(Adjustable, EveryMeasuredPointOfSettingsThatStartAtDifferentSpeeds) {
  const auto make = [](double ls, double hs, double first_mps) {
    std::vector<double> v, f;
    for (int i = 0; i <= 24; ++i) v.push_back(first_mps * std::pow(0.3 / first_mps, i / 24.0));
    for (double x : v) f.push_back(Rate(ls, hs) * 0.1 * std::pow(x / 0.1, 0.6));  // digressive
    return MeasuredSetting{ToText(ls) + "-" + ToText(hs), {{"HS", hs}, {"LS", ls}}, {Branch(v, f), Branch(v, f)}};
  };
  const std::vector<MeasuredSetting> settings = {make(0, 2, 0.005), make(5, 2, 0.01), make(10, 2, 0.0865),
                                                 make(0, 0, 0.004), make(0, 1, 0.02)};
  const AdjustableDamper d(settings, kSpecs);
  const Curve hs0 = d.At({{"HS", 0}, {"LS", 0}});
  EXPECT_NEAR(hs0.compression.At(0.0159).force_N, settings[3].curve.compression.At(0.0159).force_N,
              0.02 * settings[3].curve.compression.At(0.0159).force_N);
  const std::vector<RepresentationRow> rows = RepresentationError(d);
  ASSERT_EQ(rows.size(), 2 * settings.size());
  for (const RepresentationRow& r : rows) {
    EXPECT_LE(r.max_error_pct, 2.0) << r.label << " " << ToString(r.branch) << " at " << r.at_speed_mps;
    EXPECT_GT(r.points, 10) << r.label;
    EXPECT_EQ(r.beyond_model_range, 0) << r.label;  // every setting reaches 0.3 m/s
  }
  // The envelope is judged where every setting was measured: the measured settings are inside it.
  for (const MeasuredSetting& s : settings) EXPECT_FALSE(d.IsAdjusterExtrapolation(s.position)) << s.label;
}

TEST(Adjustable, TwoSettingsAtOnePositionAreNamed) {
  std::vector<MeasuredSetting> settings = Cross();
  settings.push_back(Make(5, 2));
  settings.back().label = "5-2 again";
  try {
    const AdjustableDamper d(settings, kSpecs);
    FAIL() << "a model was built with two curves at LS 5 / HS 2";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()),
              "adjustable damper: settings '5-2' and '5-2 again' are at the same position (HS 2, LS 5): two curves "
              "where the model has room for one");
  }
}

TEST(Adjustable, LeaveOneOutIsExactForDataTheModelHolds) {
  // ln F is linear in LS here, and PCHIP reproduces a linear function.
  const auto rows = LeaveOneOut(Cross(), kSpecs);
  ASSERT_EQ(rows.size(), 2u);  // LS 5 and HS 1 are the inner sweep points
  for (const LeaveOneOutRow& r : rows) {
    if (r.adjuster == "LS") {
      EXPECT_LT(r.max_error_N, 1e-6) << r.label;
    }
  }
}

TEST(Adjustable, RangesStepsAndTheManufacturersOrder) {
  const AdjustableDamper d(Cross(), kSpecs);
  ASSERT_EQ(d.ranges().size(), 2u);
  const AdjusterRange& ls = d.ranges()[0];
  const AdjusterRange& hs = d.ranges()[1];
  EXPECT_EQ(ls.name, "LS");  // the specs' order, not the alphabet
  EXPECT_EQ(ls.max, 10.0);
  EXPECT_EQ(ls.step, 1.0);
  EXPECT_FALSE(ls.step_from_measured);
  EXPECT_EQ(ls.grid.size(), 11u);
  EXPECT_EQ(ls.softer, Softer::kIncreasing);
  EXPECT_FALSE(ls.softer_from_data);
  // HS has no stated step: the coarsest one that holds 0, 1, 2 is 1; the
  // data say more turns give more force.
  EXPECT_EQ(hs.step, 1.0);
  EXPECT_TRUE(hs.step_from_measured);
  EXPECT_EQ(hs.softer, Softer::kDecreasing);
  EXPECT_TRUE(hs.softer_from_data);
  EXPECT_EQ(FormatPosition({{"HS", 1}, {"LS", 3}}, d.ranges()), "LS 3 / HS 1");
  EXPECT_EQ(FormatPosition({{"HS", 1.25}, {"LS", 3}}, d.ranges()),
            "LS 3 / HS 1.25");  // off the grid: two more decimals
  // and more while the text would read as a click (HS 1.00 is HS 1)
  EXPECT_EQ(FormatPosition({{"HS", 1.0004}, {"LS", 3}}, d.ranges()), "LS 3 / HS 1.0004");
  EXPECT_EQ(FormatPosition({{"HS", 1.0 + 1e-9}, {"LS", 3}}, d.ranges()), "LS 3 / HS 1");  // on it, to rounding
  EXPECT_EQ(d.RealizablePositions().size(), 11u * 3u);
  EXPECT_EQ(ls.Neighbours(3.4), (std::vector<double>{3, 4}));
  EXPECT_EQ(ls.Neighbours(3.0), (std::vector<double>{3}));
  EXPECT_EQ(d.RealizableNeighbours({{"HS", 0.5}, {"LS", 3.4}}).size(), 4u);
  EXPECT_THROW(d.At({{"HS", 2}, {"LS", 11}}), std::invalid_argument);
  EXPECT_THROW(d.At({{"HS", 2}}), std::invalid_argument);
  EXPECT_THROW(AdjustableDamper({Make(0, 2)}), std::invalid_argument);
  // Two settings differing in both adjusters form no sweep.
  EXPECT_THROW(AdjustableDamper({Make(0, 2), Make(5, 1)}), std::invalid_argument);
}

// What a person can set: clicks and measured values, not the optimizer's
// continuous positions; each refusal names the adjuster and what it takes.
TEST(Adjustable, OnlyPositionsOnTheGridCanBeSet) {
  const AdjustableDamper d(Cross(), kSpecs);
  EXPECT_NO_THROW(d.RequireSettable({{"HS", 1}, {"LS", 3}}));
  EXPECT_NO_THROW(d.At({{"HS", 1.25}, {"LS", 3.4}}));  // the model itself is continuous
  auto message = [&](const AdjusterPosition& p) {
    try {
      d.RequireSettable(p);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(message({{"HS", 1}, {"LS", 3.5}}),
            "adjuster position: LS = 3.5 cannot be set: LS moves from 0 to 10 clicks in steps of 1; the nearest "
            "values are 3 and 4");
  EXPECT_NE(message({{"HS", 1.25}, {"LS", 3}})
                .find("HS = 1.25 cannot be set: HS moves from 0 to 2 turns in steps of 1 "
                      "(the manufacturer's step is not known"),
            std::string::npos);
  EXPECT_EQ(message({{"HS", 1}, {"LS", 3}, {"XX", 4}}), "adjuster position: no adjuster 'XX' (the adjusters: LS, HS)");
  EXPECT_EQ(message({{"hs", 1}, {"LS", 3}}),
            "adjuster position: no adjuster 'hs' (the adjusters: LS, HS; 'HS' differs in case only)");
  EXPECT_EQ(message({{"LS", 3}}), "adjuster position: HS is not given (the adjusters: LS, HS)");
  EXPECT_EQ(message({{"HS", 1}, {"LS", 11}}), "adjuster position: LS = 11 is outside the measured range [0, 10]");
}

TEST(Adjustable, StepOfMeasuredTurnsHoldsEveryMeasuredValue) {
  // Öhlins' HS sweep: 0, 1, 2, 3, 4.3 turns, no published step.
  std::vector<MeasuredSetting> s{Make(0, 4.3), Make(5, 4.3)};
  for (double hs : {0.0, 1.0, 2.0, 3.0}) s.push_back(Make(0, hs));
  const AdjustableDamper d(s);
  const AdjusterRange& hs = d.ranges()[0];
  ASSERT_EQ(hs.name, "HS");
  EXPECT_NEAR(hs.step, 0.1, 1e-12);
  EXPECT_TRUE(hs.step_from_measured);
  EXPECT_EQ(hs.grid.size(), 44u);
  EXPECT_NEAR(hs.grid.back(), 4.3, 1e-12);
}

// The corners of a cross, which no measurement covers, leave the envelope:
// softest LS with softest HS is softer than every measured setting.
TEST(Adjustable, CornersOfTheCrossAreAdjusterExtrapolations) {
  const AdjustableDamper d(Cross(), kSpecs);
  EXPECT_TRUE(d.IsAdjusterExtrapolation({{"HS", 0}, {"LS", 10}}));
  EXPECT_GT(d.EnvelopeExcursion(d.At({{"HS", 0}, {"LS", 10}})), 0.1);
  EXPECT_FALSE(d.IsAdjusterExtrapolation({{"HS", 1}, {"LS", 2}}));
  EXPECT_EQ(d.EnvelopeExcursion(d.At({{"HS", 2}, {"LS", 5}})), 0.0);
}

TEST(Adjustable, InterpolationErrorFromTheLeaveOneOutOfItsRegion) {
  const AdjustableDamper d(Cross(), kSpecs);
  const std::vector<LeaveOneOutRow> loo = {{"5-2", "LS", 5.0, 10.0, 5.0, 4.0}, {"0-1", "HS", 1.0, 10.0, 5.0, 7.0}};
  EXPECT_EQ(InterpolationErrorPct(d, loo, {{"HS", 2}, {"LS", 5}}), 0.0);         // measured
  EXPECT_DOUBLE_EQ(InterpolationErrorPct(d, loo, {{"HS", 2}, {"LS", 3}}), 4.0);  // LS in (0, 5): bounded by LS 5
  EXPECT_DOUBLE_EQ(InterpolationErrorPct(d, loo, {{"HS", 1.5}, {"LS", 7}}), 7.0 + 4.0);  // both interpolated
  EXPECT_DOUBLE_EQ(InterpolationErrorPct(d, loo, {{"HS", 1}, {"LS", 5}}), 0.0);   // off the cross, both values measured
  EXPECT_TRUE(std::isnan(InterpolationErrorPct(d, {}, {{"HS", 2}, {"LS", 3}})));  // no estimate
}

}  // namespace
}  // namespace dampsel::damper
