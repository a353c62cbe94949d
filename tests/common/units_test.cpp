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
  EXPECT_EQ(UnitNames(Quantity::kLength), "m, mm, cm, in, km");
}

// What an import records: one spelling per reading, the table's first of its factor.
TEST(Units, OneCanonicalSpellingPerReading) {
  EXPECT_EQ(CanonicalUnit(Quantity::kVelocity, "MM/S"), "mm/s");
  EXPECT_EQ(CanonicalUnit(Quantity::kVelocity, "mmps"), "mm/s");
  EXPECT_EQ(CanonicalUnit(Quantity::kVelocity, "ips"), "in/s");
  EXPECT_EQ(CanonicalUnit(Quantity::kForce, "lb"), "lbf");
  EXPECT_EQ(CanonicalUnit(Quantity::kForce, "KP"), "kgf");
  EXPECT_EQ(CanonicalUnit(Quantity::kLength, "IN"), "in");
  EXPECT_FALSE(CanonicalUnit(Quantity::kLength, "furlong"));
  for (const Quantity q :
       {Quantity::kTime, Quantity::kLength, Quantity::kVelocity, Quantity::kForce, Quantity::kAcceleration}) {
    for (const Unit& u : UnitsOf(q)) EXPECT_EQ(UnitToSi(q, *CanonicalUnit(q, u.name)), u.to_si) << u.name;
  }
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

TEST(Units, InOtherUnitsFindsTheSameChannelInAnotherUnit) {
  const std::vector<std::string> header = {"t_ms", "acc_g", "acc_MG", "acc_raw", "acc_g_left", "acc_mps2", "xacc_g"};
  EXPECT_EQ(InOtherUnits(header, "acc_mps2", Quantity::kAcceleration), (std::vector<std::string>{"acc_g", "acc_MG"}));
  EXPECT_EQ(InOtherUnits(header, "t_s", Quantity::kTime), std::vector<std::string>{"t_ms"});
  EXPECT_TRUE(InOtherUnits(header, "force_N", Quantity::kForce).empty());
  EXPECT_TRUE(InOtherUnits(header, "acc", Quantity::kAcceleration).empty());  // no unit to stand for
}

}  // namespace
}  // namespace dampsel
