#include "damper/adjustable.h"

#include <gtest/gtest.h>

#include "common/text.h"

namespace dampsel::damper {
namespace {

// A synthetic cross: F = (k_ls(LS) + k_hs(HS))·v, linear in speed, with
// LS in {0, 5, 10} at HS 2 and HS in {0, 1, 2} at LS 0.
MeasuredSetting Make(double ls, double hs) {
  const double c = 3000.0 - 150.0 * ls + 400.0 * hs;
  std::vector<double> v{0.01, 0.05, 0.1, 0.2, 0.3}, f;
  for (double s : v) f.push_back(c * s);
  return {ToText(ls) + "-" + ToText(hs), {{"HS", hs}, {"LS", ls}}, {Branch(v, f), Branch(v, f)}};
}

std::vector<MeasuredSetting> Cross() { return {Make(0, 2), Make(5, 2), Make(10, 2), Make(0, 0), Make(0, 1)}; }

TEST(Adjustable, ExactAtMeasuredSettingsAndAdditiveOffTheSweeps) {
  const AdjustableDamper d(Cross());
  EXPECT_EQ(d.base(), (AdjusterPosition{{"HS", 2}, {"LS", 0}}));
  for (const MeasuredSetting& s : Cross()) {
    const Curve c = d.At(s.position);
    for (double v : {0.02, 0.1, 0.25}) EXPECT_NEAR(c.At(v).force_N, s.curve.At(v).force_N, 1e-9) << s.label;
  }
  // The synthetic effects are additive and linear in the adjusters, so the
  // interpolation is exact everywhere.
  const Curve mid = d.At({{"HS", 0.5}, {"LS", 7.5}});
  EXPECT_NEAR(mid.At(0.1).force_N, (3000.0 - 150.0 * 7.5 + 400.0 * 0.5) * 0.1, 1e-6);
  EXPECT_NEAR(mid.At(-0.2).force_N, -(3000.0 - 150.0 * 7.5 + 400.0 * 0.5) * 0.2, 1e-6);
}

TEST(Adjustable, LeaveOneOutIsExactForDataTheModelHolds) {
  for (const LeaveOneOutRow& r : LeaveOneOut(Cross())) EXPECT_LT(r.max_error_N, 1e-6) << r.label;
  EXPECT_EQ(LeaveOneOut(Cross()).size(), 2u);  // LS 5 and HS 1 are the inner sweep points
}

TEST(Adjustable, RangesAndErrors) {
  const AdjustableDamper d(Cross());
  ASSERT_EQ(d.ranges().size(), 2u);
  EXPECT_EQ(d.ranges()[1].name, "LS");
  EXPECT_EQ(d.ranges()[1].max, 10.0);
  EXPECT_THROW(d.At({{"HS", 2}, {"LS", 11}}), std::invalid_argument);
  EXPECT_THROW(d.At({{"HS", 2}}), std::invalid_argument);
  EXPECT_THROW(AdjustableDamper({Make(0, 2)}), std::invalid_argument);
  // Two settings differing in both adjusters form no sweep.
  EXPECT_THROW(AdjustableDamper({Make(0, 2), Make(5, 1)}), std::invalid_argument);
}

}  // namespace
}  // namespace dampsel::damper
