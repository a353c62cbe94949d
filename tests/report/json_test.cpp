#include "report/json.h"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

namespace dampsel::report {
namespace {

TEST(Json, WritesNestedValuesWithCommasAndEscapes) {
  std::ostringstream os;
  JsonWriter j(os);
  j.BeginObject();
  j.Key("a").Value(1.5);
  j.Key("b").BeginArray();
  j.Pair(1.0, -2.0);
  j.Value("x\"y");
  j.EndArray();
  j.Key("c").Value(NAN);
  j.Key("d").Value(true);
  j.EndObject();
  EXPECT_EQ(os.str(), R"({"a":1.5,"b":[[1,-2],"x\"y"],"c":null,"d":true})");
}

TEST(Json, NumbersRoundTrip) {
  EXPECT_EQ(std::stod(FormatNumber(0.1 + 0.2)), 0.1 + 0.2);
  EXPECT_EQ(FormatNumber(INFINITY), "null");
}

}  // namespace
}  // namespace dampsel::report
