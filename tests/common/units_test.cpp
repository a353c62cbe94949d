#include "common/units.h"

#include <gtest/gtest.h>

namespace dampsel {
namespace {

TEST(Units, EveryUnitOfAQuantityConvertsInAnyCase) {
  for (const Quantity q :
       {Quantity::kTime, Quantity::kLength, Quantity::kVelocity, Quantity::kForce, Quantity::kAcceleration}) {
    for (const Unit& u : UnitsOf(q)) {
      EXPECT_EQ(UnitToSi(q, u.name), u.to_si) << u.name;
      std::string upper = u.name;
      for (char& c : upper) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
      EXPECT_EQ(UnitToSi(q, upper), u.to_si) << upper;
    }
  }
  EXPECT_DOUBLE_EQ(*UnitToSi(Quantity::kForce, "kn"), 1e3);
  EXPECT_DOUBLE_EQ(*UnitToSi(Quantity::kVelocity, "mph"), 0.44704);
  EXPECT_FALSE(UnitToSi(Quantity::kLength, "mm/s"));  // a unit of another quantity
  EXPECT_FALSE(UnitToSi(Quantity::kForce, ""));
  EXPECT_EQ(UnitNames(Quantity::kLength), "m, mm, cm, in");
}

TEST(Units, TheUnitAColumnNameWritesAfterItsWord) {
  const std::vector<std::string_view> velocity = {"velocity", "speed", "v"};
  EXPECT_EQ(UnitAfterWord("Velocity (mm/s)", velocity), "mm/s");
  EXPECT_EQ(UnitAfterWord("speed_in_per_s", velocity), "in/s");
  EXPECT_EQ(UnitAfterWord("velocity", velocity), "");
  EXPECT_EQ(UnitAfterWord("v", velocity), "");
  EXPECT_EQ(UnitAfterWord("force [kN]", {"force"}), "kN");
  EXPECT_EQ(UnitAfterWord("Displacement (mm)", {"displacement"}), "mm");
  EXPECT_FALSE(UnitAfterWord("stroke_mm", {"displacement", "position"}));
  EXPECT_FALSE(UnitAfterWord("", {"force"}));
}

}  // namespace
}  // namespace dampsel
