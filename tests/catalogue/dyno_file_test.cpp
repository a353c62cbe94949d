#include "catalogue/dyno_file.h"

#include <gtest/gtest.h>

#include <sstream>
#include <string>

namespace dampsel::catalogue {
namespace {

DynoFile Parse(const std::string& text, const DynoFileOptions& options = {}) {
  std::istringstream in(text);
  return ParseDynoFile("run.csv", in, options);
}

// 16 samples of x = 1, 2, … and F = 10, 20, … in the header's units.
std::string Samples(const std::string& header) {
  std::string text = header + "\n";
  for (int i = 1; i <= 16; ++i)
    text += std::to_string(0.01 * i) + ",7," + std::to_string(i) + ",9," + std::to_string(10 * i) + "\n";
  return text;
}

TEST(DynoFile, TakesTheUnitEachColumnNamesAndPassesOverRawChannels) {
  // The USC rig's layout: a raw voltage beside each measured channel.
  const DynoFile usc = Parse(Samples("time_s,Displacement (V),Displacement (in),Force (V),Force (lbf)"));
  EXPECT_EQ(usc.displacement_column, "Displacement (in)");
  EXPECT_EQ(usc.force_column, "Force (lbf)");
  EXPECT_DOUBLE_EQ(usc.samples.displacement_m[1], 2 * 0.0254);
  EXPECT_DOUBLE_EQ(usc.samples.force_N[1], 20 * 4.4482216152605);
  // "Displacement (in)" and "Force (lbf)" were found only when named on the command line, and force_kN never.
  const DynoFile si = Parse(Samples("t,stroke,position_cm,load,force_kN"));
  EXPECT_EQ(si.displacement_column, "position_cm");
  EXPECT_DOUBLE_EQ(si.samples.displacement_m[1], 0.02);
  EXPECT_DOUBLE_EQ(si.samples.force_N[1], 20e3);
  // A flag's unit is the user's word over the name's.
  DynoFileOptions mm;
  mm.displacement_unit = "mm";
  EXPECT_DOUBLE_EQ(Parse(Samples("t,a,position_cm,b,force_kN"), mm).samples.displacement_m[1], 2e-3);
  try {
    Parse(Samples("t,a,x,b,Force (V)"));
    FAIL() << "a force in volts was read";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()),
              "run.csv:1: column 'x' names no unit; give --displacement-unit (m, mm, cm, in, km)");
  }
  try {
    Parse(Samples("t,a,x,b,Force (V)"), mm);
    FAIL() << "a force in volts was read";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()),
              "run.csv:1: column 'Force (V)': its unit 'V' is not a force unit dampsel knows (N, kN, daN, lbf, lb, "
              "kgf, kp); name the channel in one of them (--force-column) or give --force-unit");
  }
  // The time in the unit its name gives ("time_ms" was no time column; "t_us" named was read in seconds).
  DynoFileOptions units;
  units.displacement_unit = "mm";
  units.force_unit = "N";
  const DynoFile ms = Parse(Samples("time_ms,a,x,b,F"), units);
  EXPECT_EQ(ms.time_column, "time_ms");
  EXPECT_DOUBLE_EQ(ms.samples.time_s[1], 1e-5);
  EXPECT_EQ(Parse(Samples("Time (s),a,x,b,F"), units).time_column, "Time (s)");
  units.time_column = "t_us";
  EXPECT_DOUBLE_EQ(Parse(Samples("t_us,a,x,b,F"), units).samples.time_s[1], 1e-8);
}

}  // namespace
}  // namespace dampsel::catalogue
