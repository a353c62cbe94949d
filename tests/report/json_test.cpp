#include "report/json.h"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

namespace dampsel::report {
namespace {

// What every --json relies on: keys in written order, non-finite numbers
// as null, exact doubles, int64 ids, escaped strings.
TEST(Json, KeysKeepTheirOrderAndNonFiniteNumbersAreNull) {
  const Json j = {
      {"z", 1.5}, {"a", Json::array({Json::array({1.0, -2.0}), "x\"y"})}, {"c", NAN}, {"id", int64_t{1} << 60}};
  EXPECT_EQ(j.dump(), R"({"z":1.5,"a":[[1.0,-2.0],"x\"y"],"c":null,"id":1152921504606846976})");
  EXPECT_EQ(Json::parse(Json(0.1 + 0.2).dump()).get<double>(), 0.1 + 0.2);
}

TEST(Json, NumbersRoundTrip) {
  EXPECT_EQ(std::stod(FormatNumber(0.1 + 0.2)), 0.1 + 0.2);
  EXPECT_EQ(FormatNumber(INFINITY), "null");
}

}  // namespace
}  // namespace dampsel::report
