#include "catalogue/curve_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace dampsel::catalogue {
namespace {

CurveFileOptions Mm(std::set<RepairRule> repairs = {}) {
  CurveFileOptions o;
  o.velocity_to_mps = 1e-3;
  o.setting = std::string("s");
  o.repairs = std::move(repairs);
  return o;
}

void ExpectError(const std::string& text, const CurveFileOptions& o, const std::string& words) {
  try {
    ParseCurveFile("f.csv", text, o);
    FAIL() << "expected an error containing: " << words;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
  }
}

TEST(CurveFile, TwoColumnInterleavedBranchesBySign) {
  const auto f = ParseCurveFile("f.csv", "10, 50\n10, -40\n20, 90\n20, -70\n", Mm());
  EXPECT_EQ(f.format, CurveFormat::kTwoColumn);
  ASSERT_EQ(f.settings.size(), 1u);
  EXPECT_EQ(f.settings[0].compression.speed_mps, (std::vector<double>{0.01, 0.02}));
  EXPECT_EQ(f.settings[0].rebound.force_N, (std::vector<double>{40.0, 70.0}));
}

// A force that falls as the speed rises (the Polaris RZR table's −262 N at
// 0.33 m/s after −1625 N at 0.13 m/s) was imported without a word; it is
// imported as given and said, the largest fall named, and not stored with
// the options (which decide whether a re-import asks for the same thing).
TEST(CurveFile, AForceThatFallsWithSpeedIsSaid) {
  const auto f = ParseCurveFile("f.csv", "10, 50\n20, 45\n30, 80\n40, 60\n10, -40\n20, -70\n", Mm());
  EXPECT_EQ(f.findings, (std::vector<std::string>{
                            "setting 's' compression: the force falls as the speed rises in 2 places, most from 80 N "
                            "at 0.03 m/s to 60 N at 0.04 m/s: imported as given, the curve damps negatively there"}));
  EXPECT_EQ(
      f.notes,
      (std::vector<std::string>{"force read in N: the file names no unit for it and --force-unit was not given"}));
  EXPECT_TRUE(ParseCurveFile("f.csv", "10, 50\n20, 50\n10, -40\n", Mm()).findings.empty());  // level is not falling
}

// A unit neither the file nor an option names is read as SI, and the notes
// say so; a unit in the column name or an option given leaves no note.
TEST(CurveFile, AUnitNobodyNamedIsSaid) {
  CurveFileOptions none;
  none.setting = "s";
  const auto bare = ParseCurveFile("f.csv", "0.1, 50\n0.1, -40\n", none);
  EXPECT_EQ(bare.settings[0].compression.speed_mps, (std::vector<double>{0.1}));
  EXPECT_EQ(bare.notes, (std::vector<std::string>{
                            "velocity read in m/s: the file names no unit for it and --velocity-unit was not given",
                            "force read in N: the file names no unit for it and --force-unit was not given"}));
  EXPECT_EQ(
      ParseCurveFile("f.csv", "10, 50\n", Mm()).notes,
      (std::vector<std::string>{"force read in N: the file names no unit for it and --force-unit was not given"}));
  const auto named = ParseCurveFile("f.csv", "velocity_mm/s,force_lbf\n-100,-10\n100,12\n", none);
  EXPECT_TRUE(named.notes.empty());
  EXPECT_NEAR(named.settings[0].rebound.force_N[0], 12 * 4.4482216152605, 1e-9);
  const auto half = ParseCurveFile("f.csv", "velocity,force_N\n-0.1,-10\n0.1,12\n", none);
  EXPECT_EQ(half.notes, (std::vector<std::string>{
                            "velocity read in m/s: the file names no unit for it and --velocity-unit was not given"}));
}

// A flag the format leaves nothing to do for was ignored without a word:
// --velocity-unit mm/s on a dampsel JSON file (in m/s by its format), a unit
// for an Adams file (its [UNITS] block decides), --positive-velocity
// compression on a two-column file (magnitudes, the force's sign gives the
// branch). Each is refused; the m/s and N the catalogue manifest states for
// its Chrono files are accepted.
TEST(CurveFile, AFlagTheFormatCannotUseIsRefused) {
  const std::string json =
      R"({"format": "dampsel-curves/1", "settings": [{"label": "s", "compression": [[-0.1, -100]], "rebound": [[0.1, 80]]}]})";
  CurveFileOptions mm = Mm();
  ExpectError(json, mm, "f.csv: --velocity-unit: a json file is in m/s and N, which the flag cannot change");
  CurveFileOptions lbf;
  lbf.force_to_N = 4.4482216152605;
  ExpectError(json, lbf, "--force-unit: a json file is in m/s and N");
  CurveFileOptions si;
  si.velocity_to_mps = 1.0;
  si.force_to_N = 1.0;
  EXPECT_EQ(ParseCurveFile("f.json", json, si).settings.size(), 1u);
  CurveFileOptions dpr_units = si;
  dpr_units.setting = "s";
  ExpectError(
      "$ header\n[UNITS]\n LENGTH = 'mm'\n FORCE = 'newton'\n TIME = 'second'\n[CURVE]\n{ vel force }\n-10 -100\n10 "
      "150\n",
      dpr_units, "--velocity-unit: an adams-dpr file's [UNITS] block gives its units");
  CurveFileOptions compression = Mm();
  compression.positive_velocity_is_extension = false;
  ExpectError("10, 50\n10, -40\n", compression,
              "--positive-velocity: only a long file has velocities whose sign the flag could say; this file is "
              "two-column (its speeds are magnitudes");
  EXPECT_EQ(ParseCurveFile("f.csv", "velocity,force\n-10,-50\n10,40\n", compression).settings[0].compression.force_N,
            (std::vector<double>{40.0}));  // a long file: the flag is read (compression positive)
}

TEST(CurveFile, WideRaggedColumns) {
  const std::string text =
      "(0-1) V-C,(0-1) C,(0-1) V-R,(0-1) R\n"
      "10,50,10,-40\n"
      "20,90,,\n";
  const auto f = ParseCurveFile("w.csv", text, Mm());
  EXPECT_EQ(f.format, CurveFormat::kWide);
  EXPECT_EQ(f.settings[0].label, "0-1");
  EXPECT_EQ(f.settings[0].compression.speed_mps.size(), 2u);
  EXPECT_EQ(f.settings[0].rebound.speed_mps.size(), 1u);
}

TEST(CurveFile, LongTableInOtherUnitsOneBranch) {
  // in/s and lbf named in the header; compression positive as in HyperMu.
  CurveFileOptions o;
  o.positive_velocity_is_extension = false;
  const auto f = ParseCurveFile("l.csv", "setting,velocity_inps,force_lbf\nsoft,5,100\nsoft,10,150\n", o);
  EXPECT_EQ(f.format, CurveFormat::kLong);
  ASSERT_EQ(f.settings[0].compression.speed_mps.size(), 2u);
  EXPECT_NEAR(f.settings[0].compression.speed_mps[0], 0.127, 1e-12);
  EXPECT_NEAR(f.settings[0].compression.force_N[1], 150 * 4.4482216152605, 1e-9);
  EXPECT_TRUE(f.settings[0].rebound.empty());
}

// A dyno sheet of speed and force magnitudes with a branch column: the
// branch gives the sign, and the import says it read magnitudes. One
// negative value makes the file signed again, where a branch contradicting
// its sign is refused as before.
TEST(CurveFile, MagnitudesWithABranchColumnAreSignedByIt) {
  CurveFileOptions o;
  o.setting = "s";
  const auto f = ParseCurveFile(
      "m.csv", "speed_ips,force_lbf,direction\n5,50,compression\n10,80,compression\n5,40,rebound\n10,70,Rebound\n", o);
  ASSERT_EQ(f.settings[0].compression.speed_mps.size(), 2u);
  EXPECT_NEAR(f.settings[0].compression.speed_mps[1], 0.254, 1e-12);
  EXPECT_NEAR(f.settings[0].compression.force_N[1], 80 * 4.4482216152605, 1e-9);
  EXPECT_NEAR(f.settings[0].rebound.force_N[0], 40 * 4.4482216152605, 1e-9);
  EXPECT_NE(std::find(f.notes.begin(), f.notes.end(),
                      "velocities and forces read as magnitudes signed by the branch column: none in the file is "
                      "below 0"),
            f.notes.end());
  ExpectError("speed_mps,force_N,branch\n0.1,50,compression\n0.2,80,bump\n", o,
              "f.csv:3:3: branch 'bump': a file of speed magnitudes needs each row's branch, compression or rebound");
  ExpectError("velocity_mps,force_N,branch\n-0.1,-50,compression\n0.1,40,compression\n", o,
              "f.csv:3:3: branch 'compression' contradicts the velocity sign (rebound)");
  // A signed file with its branch column is read as before, and says nothing of magnitudes.
  const auto signed_file = ParseCurveFile(
      "s.csv", "velocity_mps,force_N,branch\n-0.2,-150,compression\n-0.1,-100,compression\n0.1,80,rebound\n", o);
  EXPECT_EQ(signed_file.settings[0].compression.speed_mps, (std::vector<double>{0.1, 0.2}));
  EXPECT_TRUE(signed_file.notes.empty());
}

// A unit in a column name is recognized or the file is refused with the column
// named (issue: velocity_in_per_s and velocity_kmph imported as m/s, force_kgf
// as N).
TEST(CurveFile, UnitsInColumnNamesAreRecognizedOrRefused) {
  CurveFileOptions o;
  o.setting = "s";
  const auto first = [&o](const std::string& header) {
    const auto f = ParseCurveFile("u.csv", header + "\n-0.5,-100\n0.5,120\n", o);
    return std::pair{f.settings[0].rebound.speed_mps[0], f.settings[0].rebound.force_N[0]};
  };
  EXPECT_NEAR(first("velocity_in_per_s,force_lbf").first, 0.5 * 0.0254, 1e-12);
  EXPECT_NEAR(first("velocity_kmph,force_kgf").first, 0.5 / 3.6, 1e-12);
  EXPECT_NEAR(first("velocity_kmph,force_kgf").second, 120 * 9.80665, 1e-9);
  const auto mm_kn = ParseCurveFile("u.csv", "Velocity (mm/s),Force [kN]\n-50,-0.1\n50,0.12\n", o);
  EXPECT_NEAR(mm_kn.settings[0].rebound.speed_mps[0], 0.05, 1e-12);
  EXPECT_NEAR(mm_kn.settings[0].rebound.force_N[0], 120.0, 1e-9);
  EXPECT_NEAR(first("velocity,force").first, 0.5, 1e-12);  // no unit in the name: the flags' (m/s, N)
  for (const std::string header : {"velocity_furlong_per_fortnight,force_N", "velocity_mps,force_tonnes"}) {
    try {
      ParseCurveFile("u.csv", header + "\n-0.5,-100\n0.5,120\n", o);
      ADD_FAILURE() << header << " accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("u.csv:1:"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("is not one dampsel knows"), std::string::npos) << e.what();
    }
  }
}

// A spreadsheet's UTF-8 byte-order mark is not part of the first header name.
TEST(CurveFile, ByteOrderMarkIsStripped) {
  const std::string path = (std::filesystem::temp_directory_path() / "dampsel_bom.csv").string();
  std::ofstream(path) << "\xEF\xBB\xBFsetting,velocity_mps,force_N\nsoft,-0.5,-100\nsoft,0.5,120\n";
  const auto f = ReadCurveFile(path, {});
  ASSERT_EQ(f.settings.size(), 1u);
  EXPECT_EQ(f.settings[0].label, "soft");
  std::filesystem::remove(path);
}

TEST(CurveFile, JsonFormat) {
  const std::string text = R"({"format": "dampsel-curves/1",
    "damper": {"make": "Acme", "model": "R1", "adjustable": true},
    "settings": [{"label": "3", "adjusters": {"clicks": 3},
                  "compression": [[-0.1, -300], [-0.05, -200]],
                  "rebound": [[0.05, 250], [0.1, 400]]}]})";
  const auto f = ParseCurveFile("c.json", text, CurveFileOptions{});
  EXPECT_EQ(f.format, CurveFormat::kJson);
  EXPECT_EQ(*f.damper.make, "Acme");
  EXPECT_EQ(f.settings[0].adjusters.at("clicks"), 3.0);
  EXPECT_EQ(f.settings[0].compression.speed_mps, (std::vector<double>{0.05, 0.1}));
}

// A damper's adjusters as the manifest declares them: name, unit, meaning,
// and a step and softer direction when known; each bad field by its pointer.
TEST(CurveFile, JsonDeclaresTheDampersAdjusters) {
  auto with = [](const std::string& adjusters) {
    return R"({"format": "dampsel-curves/1", "damper": {"make": "Acme", "model": "R1", "licence": "CC-BY-4.0",
      "adjusters": )" +
           adjusters + R"(}, "settings": [{"label": "3", "adjusters": {"LS": 3}, "rebound": [[0.05, 250]]}]})";
  };
  const auto f = ParseCurveFile(
      "c.json", with(R"([{"name": "LS", "unit": "clicks", "meaning": "from closed", "step": 1, "softer": "increasing"},
               {"name": "HS", "unit": "turns", "meaning": "from open"}])"),
      CurveFileOptions{});
  ASSERT_EQ(f.damper.adjusters.size(), 2u);
  EXPECT_EQ(f.damper.adjusters[0], (AdjusterInfo{"LS", "clicks", "from closed", 1.0, damper::Softer::kIncreasing}));
  EXPECT_EQ(f.damper.adjusters[1], (AdjusterInfo{"HS", "turns", "from open", std::nullopt, std::nullopt}));
  EXPECT_EQ(*f.damper.licence, "CC-BY-4.0");
  // A setting may give one branch (another file completes it), not none.
  EXPECT_TRUE(f.settings[0].compression.empty());
  EXPECT_EQ(f.settings[0].rebound.speed_mps, (std::vector<double>{0.05}));
  ExpectError(R"({"format": "dampsel-curves/1", "settings": [{"label": "x"}]})", CurveFileOptions{},
              "f.csv: /settings/0: gives neither \"compression\" nor \"rebound\"");
  ExpectError(with(R"({"name": "LS"})"), CurveFileOptions{}, "f.csv: /damper/adjusters: must be an array");
  ExpectError(with(R"([{"name": "LS", "meaning": "m"}])"), CurveFileOptions{},
              "f.csv: /damper/adjusters/0: 'unit' is required (each adjuster gives name, unit and meaning)");
  ExpectError(with(R"([{"name": "LS", "unit": "clicks", "meaning": "m", "step": 0}])"), CurveFileOptions{},
              "f.csv: /damper/adjusters/0/step: must be a number > 0");
  ExpectError(with(R"([{"name": "LS", "unit": "clicks", "meaning": "m", "softer": "up"}])"), CurveFileOptions{},
              "f.csv: /damper/adjusters/0/softer: softer must be 'increasing' or 'decreasing'");
  ExpectError(with(R"([{"name": "LS", "unit": "u", "meaning": "m"}, {"name": "LS", "unit": "u", "meaning": "m"}])"),
              CurveFileOptions{}, "f.csv: /damper/adjusters/1/name: 'LS' is named twice");
}

// A JSON point's error names its pointer, down to the speed (/0) or the
// force (/1); an order error on the negative side quotes the velocities as
// the file writes them, in its order, and points at the second.
TEST(CurveFile, PointErrorsNameTheJsonPointerAndTheFilesOwnVelocities) {
  auto json = [](const std::string& compression, const std::string& rebound) {
    return R"({"format": "dampsel-curves/1", "settings": [{"label": "a", "compression": )" + compression +
           R"(, "rebound": )" + rebound + "}]}";
  };
  ExpectError(json("[[-0.1, -100], [-0.2, -150]]", "[[0.1, 80], [0.2, 120]]"), {},
              "f.csv: /settings/0/compression/1/0: setting 'a' compression: velocities are not increasing "
              "(-0.1 then -0.2 m/s; repair rule sort)");
  ExpectError(json("[[-0.2, -150], [-0.1, -100]]", "[[0.1, 80], [0.2, 3e5]]"), {},
              "f.csv: /settings/0/rebound/1/1: setting 'a' rebound: force 300000 N is impossible");
  CurveFileOptions sort;
  sort.repairs = {RepairRule::kSort};
  ExpectError(json("[[-0.2, -150], [-0.1, -100]]", "[[0.1, 80], [0.1, 90]]"), sort,
              "f.csv: /settings/0/rebound/1/0: setting 'a' rebound: duplicate velocity 0.1 m/s");
  ExpectError(json("[[-0.2, -150], [-0.1, 100]]", "[[0.1, 80], [0.2, 120]]"), {},
              "f.csv: /settings/0/compression/1/1: setting 'a' compression: force has the wrong sign");
  CurveFileOptions si;
  si.setting = std::string("s");
  ExpectError("velocity_mps,force_N\n-0.1,-100\n-0.2,-150\n0.1,80\n0.2,120\n", si,
              "f.csv:3:1: setting 's' compression: velocities are not increasing (-0.1 then -0.2 m/s");
}

TEST(CurveFile, EachBadInputClassNamesFileLineAndColumn) {
  ExpectError("10, 50\n20, abc\n", Mm(), "f.csv:2:2: column 'force': 'abc' is not a number");
  ExpectError("10, 50\n20, nan\n", Mm(), "f.csv:2:2: column 'force': 'nan' is not finite");
  ExpectError("(a) V-C,(a) C,(a) V-R,(a) R\n10,50,10,-40\n20,90,20,45\n", Mm(),
              "f.csv:3:4: setting 'a' rebound: force has the wrong sign");
  ExpectError("10, 50\n5, 60\n", Mm(), "f.csv:2:1: setting 's' compression: velocities are not increasing");
  ExpectError("10, 50\n10, 60\n", Mm({RepairRule::kSort}), "duplicate velocity");
  // A duplicate before a decrease still needs the sort (found by tests/fuzz).
  ExpectError("10, 50\n10, 60\n5, 40\n", Mm({RepairRule::kMergeDuplicates}),
              "f.csv:3:1: setting 's' compression: velocities are not increasing (0.01 then 0.005 m/s");
  const auto repaired =
      ParseCurveFile("f.csv", "10, 50\n10, 60\n5, 40\n", Mm({RepairRule::kSort, RepairRule::kMergeDuplicates}));
  EXPECT_EQ(repaired.settings[0].compression.speed_mps, (std::vector<double>{0.005, 0.01}));
  EXPECT_EQ(repaired.settings[0].compression.force_N, (std::vector<double>{40.0, 55.0}));
  ExpectError("(a) V-C,(a) C,(a) V-R,(a) R\n10,50,,\n", Mm(), "setting 'a': the rebound branch is empty");
  CurveFileOptions metres = Mm();
  metres.velocity_to_mps = 1.0;
  ExpectError("254, 716\n", metres, "f.csv:1:1: setting 's' compression: speed 254 m/s is impossible for a damper");
  ExpectError("10, 5e6\n", Mm(), "force 5e+06 N is impossible");
  // The speed's own column, where the long format puts it after the force (it named column 1, the force's).
  CurveFileOptions long_format;
  long_format.setting = "s";
  ExpectError("force_N,velocity_mps\n-100,-0.5\n120,50\n", long_format,
              "f.csv:3:2: setting 's' rebound: speed 50 m/s is impossible for a damper");
  // And at the low end: a curve in m/s read with --velocity-unit mm/s, or one in kN read as N.
  ExpectError("0.05, 50\n0.3, 140\n", Mm(),
              "f.csv:2:1: setting 's' compression: its fastest point is at 0.0003 m/s, too slow for a damper's curve "
              "(< 0.001 m/s); check --velocity-unit");
  ExpectError("50, 0.05\n300, 0.14\n", Mm(),
              "f.csv:2:2: setting 's' compression: its largest force is 0.14 N, too small for a damper (< 1 N); check "
              "--force-unit");
  CurveFileOptions wide = Mm();
  wide.format = CurveFormat::kWide;
  ExpectError("10, 50\n", wide, "f.csv:1: the file is not in format wide (it looks like two-column)");
  ExpectError("10, 50, 3\n", Mm(), "f.csv:1: expected 2 columns");
  ExpectError("{\"format\": \"dampsel-curves/1\", \"settings\": [}", CurveFileOptions{}, "f.csv:1: not valid JSON");
  ExpectError("{\"format\": \"dampsel-curves/1\", \"settings\": [1e999]}", CurveFileOptions{},
              "f.csv: not valid JSON: [json.exception.out_of_range.406] number overflow");
  // A format that is not a string is named, not a JSON library exception (found by tests/fuzz).
  ExpectError("{\"format\": {\"make\": \"Acme\"}, \"settings\": []}", CurveFileOptions{},
              "/format: must be \"dampsel-curves/1\"");
  // A JSON array was read as a long CSV file: "the file holds no data".
  ExpectError("[1, 2, 3]", CurveFileOptions{}, "f.csv: /: must be an object (a dampsel-curves/1 file), not array");
  ExpectError("[v],[f]\n1,2\n", Mm(), "f.csv:1: long format needs a velocity column");  // a header, not JSON
  ExpectError(
      R"({"format": "dampsel-curves/1", "settings": [{"label": "x", "compression": [[0.1, 5]], "rebound": []}]})",
      CurveFileOptions{}, "/settings/0/compression/0: a compression velocity must be < 0");
}

TEST(CurveFile, RepairsAreExplicitAndRecorded) {
  const std::string text = "(a) V-C,(a) C,(a) V-R,(a) R\n0,7,0.2,5.7\n10,50,10,-40\n20,90,20,-80\n";
  ExpectError(text, Mm(), "speed 0 m/s must be > 0 (repair rule drop-nonpositive-speed)");
  const auto f = ParseCurveFile("f.csv", text, Mm({RepairRule::kDropNonpositiveSpeed, RepairRule::kDropWrongSign}));
  EXPECT_EQ(f.settings[0].compression.speed_mps.size(), 2u);
  EXPECT_EQ(f.settings[0].rebound.speed_mps.size(), 2u);
  ASSERT_EQ(f.repairs.size(), 2u);
  EXPECT_EQ(f.repairs[0].rule, RepairRule::kDropNonpositiveSpeed);
  EXPECT_EQ(f.repairs[1].rule, RepairRule::kDropWrongSign);
  EXPECT_NE(f.repairs[1].detail.find("5.7 N"), std::string::npos) << f.repairs[1].detail;
}

TEST(CurveFile, UnitAndRuleNamesRoundTrip) {
  for (const std::string& name : AllRepairRuleNames()) EXPECT_EQ(ToString(RepairRuleFromString(name)), name);
  EXPECT_THROW(RepairRuleFromString("fix-everything"), std::invalid_argument);
  // The flags take every unit a column name may give (common/units.h).
  EXPECT_DOUBLE_EQ(VelocityUnitToMps("km/h"), 1.0 / 3.6);
  EXPECT_DOUBLE_EQ(ForceUnitToN("kgf"), 9.80665);
  EXPECT_THROW(VelocityUnitToMps("furlong/s"), std::invalid_argument);
  EXPECT_THROW(ForceUnitToN("stone"), std::invalid_argument);
  EXPECT_THROW(CurveFormatFromString("xlsx"), std::invalid_argument);
}

}  // namespace
}  // namespace dampsel::catalogue
