#include "report/paper.h"

#include <gtest/gtest.h>

#include <cmath>

namespace dampsel::report {
namespace {

const PaperRow& Row(const PaperReproduction& p, const std::string& item) {
  for (const auto& r : p.rows) {
    if (r.item == item) return r;
  }
  throw std::runtime_error("no row " + item);
}

TEST(Paper, EveryReportedNumberIsReproduced) {
  const PaperReproduction p = ReproducePaper();
  EXPECT_EQ(Row(p, "controller order").dampsel_value, 2.0);
  EXPECT_NEAR(Row(p, "controller pole 1").dampsel_value, -4374.4, 4374.4 * 1e-3);
  EXPECT_NEAR(Row(p, "controller pole 2").dampsel_value, -100.0, 0.1);
  EXPECT_NEAR(Row(p, "controller zero").dampsel_value, -39.6514, 1e-3);
  EXPECT_LT(Row(p, "|S(j200)|").dampsel_value, -20.0);  // "below −20 dB up to about 200 rad/s"
  EXPECT_NEAR(Row(p, "-50 % damping: peak |F_c|").dampsel_value, 78.07, 0.78);
  EXPECT_NEAR(Row(p, "+50 % damping: peak |F_c|").dampsel_value, 68.76, 0.69);
  EXPECT_NEAR(Row(p, "+50 % stiffness and damping: peak |F_c|").dampsel_value, 117.54, 1.18);
  EXPECT_LT(Row(p, "-50 % damping: rel matching error").dampsel_value, 1.0);
  EXPECT_LT(Row(p, "+50 % damping: rel matching error").dampsel_value, 1.0);
  EXPECT_LT(Row(p, "+50 % stiffness and damping: rel matching error").dampsel_value, 3.0);
  for (const auto& r : p.rows) EXPECT_TRUE(std::isfinite(r.dampsel_value)) << r.item;
}

}  // namespace
}  // namespace dampsel::report
