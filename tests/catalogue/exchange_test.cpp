#include "catalogue/exchange.h"

#include <gtest/gtest.h>

#include "catalogue/curve_file.h"

namespace dampsel::catalogue {
namespace {

// An asymmetric knee curve, as a catalogue setting holds one.
damper::Curve KneeCurve() {
  return {damper::Branch({0.02, 0.05, 0.1, 0.3}, {300.0, 520.0, 700.0, 1100.0}),
          damper::Branch({0.02, 0.05, 0.13, 0.33}, {410.0, 800.0, 1250.0, 2100.0})};
}

ParsedCurveFile Import(const std::string& text, CurveFormat format = CurveFormat::kAuto) {
  CurveFileOptions o;
  o.format = format;
  o.setting = "s";
  return ParseCurveFile("x", text, o);
}

void ExpectSameBranch(const ParsedBranch& b, const damper::Branch& want) {
  ASSERT_EQ(b.speed_mps.size(), want.speed_mps().size());
  for (std::size_t i = 0; i < b.speed_mps.size(); ++i) {
    EXPECT_NEAR(b.speed_mps[i], want.speed_mps()[i], 1e-12 * want.speed_mps()[i]);
    EXPECT_NEAR(b.force_N[i], want.force_N()[i], 1e-9 * want.force_N()[i]);
  }
}

void ExpectError(const std::string& text, const std::string& words, CurveFormat format = CurveFormat::kAuto) {
  try {
    Import(text, format);
    ADD_FAILURE() << "accepted; expected: " << words;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
  }
}

TEST(Exchange, ExportThenImportGivesTheSameCurveInEveryFormat) {
  const ExchangeCurve c = FromCurve(KneeCurve(), "Acme R1 3");
  struct Case {
    std::string text;
    CurveFormat detected;
  };
  for (const Case& k :
       {Case{WriteChronoJson(c, "test"), CurveFormat::kChronoJson},
        Case{WriteAdamsDpr(c, "test"), CurveFormat::kAdamsDpr}, Case{WriteSignedCsv(c, "test"), CurveFormat::kLong}}) {
    const ParsedCurveFile f = Import(k.text);
    EXPECT_EQ(f.format, k.detected) << k.text;
    ASSERT_EQ(f.settings.size(), 1u);
    ExpectSameBranch(f.settings[0].compression, KneeCurve().compression);
    ExpectSameBranch(f.settings[0].rebound, KneeCurve().rebound);
  }
}

TEST(Exchange, ChronoLawsAreSampledAndSaySo) {
  const ParsedCurveFile linear = Import("{\"Shock\": {\"Damping Coefficient\": 10000}}");
  EXPECT_EQ(*linear.damper.kind, "vehicle_model_table");
  EXPECT_NEAR(linear.settings[0].rebound.force_N[3], 1000.0, 1e-9);  // 0.1 m/s
  EXPECT_NE(linear.notes.back().find("linear law F = c·v, c = 10000 N·s/m"), std::string::npos);
  // Chrono's degressive law: F = c·v/(1 + d·|v|) with d per direction; comments as Chrono allows.
  const ParsedCurveFile degressive = Import(
      "// G500 rear\n{\"Shock\": {\"Damping Coefficient\": 16336.28, \"Degressivity Compression\": 3,\n"
      "  \"Degressivity Expansion\": 1 /* s/m */}}");
  EXPECT_NEAR(degressive.settings[0].compression.force_N[3], 16336.28 * 0.1 / 1.3, 1e-6);
  EXPECT_NEAR(degressive.settings[0].rebound.force_N[3], 16336.28 * 0.1 / 1.1, 1e-6);
  EXPECT_EQ(degressive.settings[0].rebound.speed_mps.size(), ChronoSampleSpeeds().size());
}

TEST(Exchange, ChronoMapTakesTheMidStrokeColumn) {
  const ParsedCurveFile f = Import(
      "{\"Shock\": {\"Deformation\": [0.2, 0.3, 0.4], \"Map Data\": [[-1, -900, -500, -950], [0, 0, 0, 0],"
      " [1, 1900, 1000, 1950]]}}");
  EXPECT_EQ(f.settings[0].compression.force_N, (std::vector<double>{500.0}));
  EXPECT_EQ(f.settings[0].rebound.force_N, (std::vector<double>{1000.0}));
  EXPECT_NE(f.notes.at(1).find("the column at deformation 0.3 m"), std::string::npos) << f.notes.at(1);
}

TEST(Exchange, BadChronoFilesAreNamed) {
  ExpectError("{\"Front Shock\": {\"Damping Coefficient\": 1}, \"Rear Shock\": {\"Damping Coefficient\": 2}}",
              "several dampers (/Front Shock, /Rear Shock)");
  ExpectError("{\"Shock\": {\"Damping Curve Data\": [[-1, -10], [0, 5], [1, 10]]}}",
              "the point at 0 m/s has a force of 5 N");
  ExpectError("{\"Shock\": {\"Damping Curve Data\": [[-1, -10], [1, \"x\"]]}}",
              "/Shock/Damping Curve Data/1 must be [velocity_mps, force_N]");
  ExpectError("{\"Shock\": {\"Spring Coefficient\": 1}}", "no Chrono damper", CurveFormat::kChronoJson);
}

// chrono_damper_models.csv: one damper per row, chosen by its id; quoted
// fields may hold commas; the law is sampled per direction as Chrono's
// "Damping Coefficient" is.
TEST(Exchange, ChronoModelTableImportsTheChosenRow) {
  const std::string table =
      "id,vehicle,position,model,c_comp_Ns_per_m,degr_comp_s_per_m,c_reb_Ns_per_m,degr_reb_s_per_m,source_path,"
      "provenance,notes\n"
      "jeep_rear,\"Jeep Cherokee (XJ), rear\",rear,degressive,3821.138,3.0,8189.49,1.0,a.cpp,MODELLED,\"asymmetric, "
      "\"\"tuned\"\"\"\n"
      "sedan,generic sedan,front,linear,15054.537,0,15054.537,0,b.cpp,MODELLED,\n"
      "bad,x,front,cubic,1,0,1,0,c.cpp,MODELLED,\n";
  CurveFileOptions o;
  o.setting = "modelled";
  o.row = "jeep_rear";
  const ParsedCurveFile jeep = ParseCurveFile("t.csv", table, o);
  EXPECT_EQ(jeep.format, CurveFormat::kChronoModels);  // detected from the header
  EXPECT_EQ(*jeep.damper.kind, "vehicle_model_table");
  const ParsedSetting& s = jeep.settings.at(0);
  EXPECT_NEAR(s.compression.force_N[3], 3821.138 * 0.1 / 1.3, 1e-9);  // 0.1 m/s
  EXPECT_NEAR(s.rebound.force_N[3], 8189.49 * 0.1 / 1.1, 1e-9);
  EXPECT_NE(jeep.notes.back().find("row jeep_rear (t.csv:2): Chrono's degressive law"), std::string::npos)
      << jeep.notes.back();
  o.row = "sedan";
  EXPECT_NEAR(ParseCurveFile("t.csv", table, o).settings.at(0).rebound.force_N[3], 1505.4537, 1e-9);
  const auto error = [&](const std::string& row, const std::string& text) {
    CurveFileOptions e = o;
    e.row = row;
    try {
      ParseCurveFile("t.csv", text, e);
      ADD_FAILURE() << "no error for row '" << row << "'";
      return std::string();
    } catch (const std::invalid_argument& x) {
      return std::string(x.what());
    }
  };
  EXPECT_NE(error("nope", table).find("t.csv: no row with id 'nope' (the rows: jeep_rear, sedan, bad)"),
            std::string::npos);
  EXPECT_NE(error("bad", table).find("t.csv:4: model must be linear, degressive or bilinear_midstroke, got 'cubic'"),
            std::string::npos);
  EXPECT_NE(error("", table).find("one damper per row: give --row ID"), std::string::npos);
  std::string negative = table;
  negative.replace(negative.find("15054.537,0,"), 12, "-15054.537,0,");
  EXPECT_NE(error("sedan", negative).find("t.csv:3: c_comp_Ns_per_m must be a number >= 0, got '-15054.537'"),
            std::string::npos);
  EXPECT_NE(error("sedan", "velocity_mps,force_N\n0.1,100\n").find("--row chooses a row of a chrono-models-csv"),
            std::string::npos);
}

TEST(Exchange, AdamsUnitsAreHonouredAndNeverAssumed) {
  const std::string body = "[CURVE]\n{ vel force }\n-10 -100\n10 150\n";
  const ParsedCurveFile f =
      Import("$ header\n[UNITS]\n LENGTH = 'inch'\n FORCE = 'pound_force'\n TIME = 'second'\n" + body);
  EXPECT_NEAR(f.settings[0].rebound.speed_mps[0], 0.254, 1e-12);
  EXPECT_NEAR(f.settings[0].rebound.force_N[0], 150 * 4.4482216152605, 1e-9);
  EXPECT_NE(f.notes.front().find("converted from [UNITS]"), std::string::npos);
  ExpectError("$ header\n[UNITS]\n LENGTH = 'furlong'\n" + body, "x:3: [UNITS] LENGTH = 'furlong' is not a unit");
  ExpectError("$ header\n[UNITS]\n LENGTH = 'mm'\n FORCE = 'newton'\n" + body, "[UNITS] gives no TIME");
  // Without a header or [UNITS], its [CURVE] block still makes it a .dpr: it was
  // read as a long CSV ("long format needs a velocity column").
  ExpectError(body, "[UNITS] gives no LENGTH: the curve's units are unknown");
  ExpectError("! cut from a property file\n  [CURVE]\n{ vel force }\n-10 -100\n10 150\n", "[UNITS] gives no LENGTH");
  EXPECT_FALSE(LooksLikeAdamsDpr("velocity_mps,force_N\n-0.1,-100\n# [CURVE] in a comment\n"));
  ExpectError("$ header\n[UNITS]\n LENGTH = 'mm'\n FORCE = 'newton'\n TIME = 's'\n[CURVE]\n{ vel force }\n1 2 3\n",
              "x:8: expected 'velocity force' in [CURVE]");
}

}  // namespace
}  // namespace dampsel::catalogue
