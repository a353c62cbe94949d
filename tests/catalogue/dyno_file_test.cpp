#include "catalogue/dyno_file.h"

#include <gtest/gtest.h>

#include <initializer_list>
#include <sstream>
#include <string>
#include <utility>

namespace dampsel::catalogue {
namespace {

DynoFile Parse(const std::string& text, const DynoFileOptions& options = {}) {
  std::istringstream in(text);
  return ParseDynoFile("run.csv", in, options);
}

// `o` with each field set. Assigned from std::string: g++ 12 warns falsely
// (-Wrestrict) on assigning a one-letter literal, and -Wextra on designated
// initializers that leave fields out.
DynoFileOptions With(std::initializer_list<std::pair<std::string DynoFileOptions::*, std::string>> fields) {
  DynoFileOptions o;
  for (const auto& [field, value] : fields) o.*field = value;
  return o;
}

// The refusal of `text`, or "" when it parses.
std::string Refusal(const std::string& text, const DynoFileOptions& options = {}) {
  try {
    Parse(text, options);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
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
  const DynoFileOptions mm = With({{&DynoFileOptions::displacement_unit, "mm"}});
  EXPECT_DOUBLE_EQ(Parse(Samples("t,a,position_cm,b,force_kN"), mm).samples.displacement_m[1], 2e-3);
  EXPECT_EQ(Refusal(Samples("t,a,x,b,Force (V)")),
            "run.csv:1: column 'x' names no unit; give --displacement-unit (m, mm, cm, in, km)");
  EXPECT_EQ(Refusal(Samples("t,a,x,b,Force (V)"), mm),
            "run.csv:1: column 'Force (V)': its unit 'V' is not a force unit dampsel knows (N, kN, daN, lbf, lb, "
            "kgf, kp); name the channel in one of them (--force-column) or give --force-unit");
  // The time in the unit its name gives ("time_ms" was no time column; "t_us" named was read in seconds).
  const DynoFileOptions units =
      With({{&DynoFileOptions::displacement_unit, "mm"}, {&DynoFileOptions::force_unit, "N"}});
  const DynoFile ms = Parse(Samples("time_ms,a,x,b,F"), units);
  EXPECT_EQ(ms.time_column, "time_ms");
  EXPECT_DOUBLE_EQ(ms.samples.time_s[1], 1e-5);
  EXPECT_EQ(Parse(Samples("Time (s),a,x,b,F"), units).time_column, "Time (s)");
  const DynoFileOptions us = With({{&DynoFileOptions::time_column, "t_us"},
                                   {&DynoFileOptions::displacement_unit, "mm"},
                                   {&DynoFileOptions::force_unit, "N"}});
  EXPECT_DOUBLE_EQ(Parse(Samples("t_us,a,x,b,F"), us).samples.time_s[1], 1e-8);
}

// The temperature was found only as "Temperature (C)" or "temperature_C", and a
// column named with --temperature-column was read in °C whatever its unit.
TEST(DynoFile, ReadsTheTemperatureInTheUnitItsNameGives) {
  const auto celsius = [](const DynoFile& f) { return f.samples.temperature_C.at(0); };
  // By its word, passing over a raw channel: 9 °F.
  const DynoFile f = Parse(Samples("t,Temperature (V),position_mm,Temp (F),force_N"));
  EXPECT_EQ(f.temperature_column, "Temp (F)");
  EXPECT_DOUBLE_EQ(celsius(f), (9.0 - 32.0) * 5.0 / 9.0);
  EXPECT_DOUBLE_EQ(celsius(Parse(Samples("t,temperature_K,position_mm,b,force_N"))), 7.0 - 273.15);
  EXPECT_DOUBLE_EQ(celsius(Parse(Samples("t,Temperature (°C),position_mm,b,force_N"))), 7.0);
  // Named, in its name's unit.
  const DynoFileOptions named = With({{&DynoFileOptions::temperature_column, "Temp (F)"}});
  EXPECT_DOUBLE_EQ(celsius(Parse(Samples("t,a,position_mm,Temp (F),force_N"), named)), (9.0 - 32.0) * 5.0 / 9.0);
  // Found but in no unit: optional, so not read, and said.
  const DynoFile unitless = Parse(Samples("t,temperature,position_mm,b,force_N"));
  EXPECT_TRUE(unitless.samples.temperature_C.empty());
  ASSERT_EQ(unitless.notes.size(), 1u);
  EXPECT_EQ(unitless.notes[0],
            "column 'temperature' is not read as the run's temperature: it names no unit (--temperature-unit C, "
            "degC, °C, F, degF, °F, K reads it)");
  const DynoFileOptions kelvin = With({{&DynoFileOptions::temperature_unit, "k"}});
  EXPECT_DOUBLE_EQ(celsius(Parse(Samples("t,temperature,position_mm,b,force_N"), kelvin)), 7.0 - 273.15);
  // Named in no unit, or a flag with no unit dampsel knows: refused at the header.
  EXPECT_EQ(
      Refusal(Samples("t,a,position_mm,probe_3,force_N"), With({{&DynoFileOptions::temperature_column, "probe_3"}})),
      "run.csv:1: column 'probe_3' names no unit; give --temperature-unit (C, degC, °C, F, degF, °F, K)");
  EXPECT_EQ(Refusal(Samples("t,a,position_mm,probe_3,force_N"), With({{&DynoFileOptions::temperature_column, "probe_3"},
                                                                      {&DynoFileOptions::temperature_unit, "R"}})),
            "run.csv:1: --temperature-unit: 'R' is not a temperature unit dampsel knows; give one of C, degC, °C, "
            "F, degF, °F, K");
  // Also on a file without a temperature column (import dyno then crashed recording the unit).
  EXPECT_EQ(Refusal(Samples("t,a,position_mm,b,force_N"), With({{&DynoFileOptions::temperature_unit, "R"}})),
            "run.csv:1: --temperature-unit: 'R' is not a temperature unit dampsel knows; give one of C, degC, °C, "
            "F, degF, °F, K");
}

}  // namespace
}  // namespace dampsel::catalogue
