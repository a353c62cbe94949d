#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <type_traits>
#include <utility>

#include "cli/app.h"
#include "cli/common.h"
#include "common/errors.h"
#include "invoke.h"

namespace dampsel::cli {
namespace {

using testing::Invoke;
using testing::Result;

std::string TempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("dampsel_cli_test_" + name)).string();
}

void ExpectUsageError(const std::vector<std::string>& args, const std::string& words) {
  const Result r = Invoke(args);
  EXPECT_EQ(r.code, kExitUsageError) << r.out << r.err;
  EXPECT_NE(r.err.find(words), std::string::npos) << "stderr: " << r.err;
  EXPECT_EQ(r.out.find("nan"), std::string::npos);
}

// Each tier of error (common/errors.h) has its exit status and its words: a
// broken invariant is never reported as the user's mistake.
TEST(Cli, EachTierOfErrorHasItsExitStatus) {
  static_assert(!std::is_base_of_v<std::invalid_argument, InternalError>);
  const auto report = [](auto error) {
    std::ostringstream err;
    const int code = ReportFailure(std::make_exception_ptr(error), err);
    return std::make_pair(code, err.str());
  };
  EXPECT_EQ(report(std::invalid_argument("--top must be >= 1")),
            std::make_pair(int{kExitUsageError}, std::string("dampsel: error: --top must be >= 1\n")));
  EXPECT_EQ(report(std::runtime_error("SB10HD failed")),
            std::make_pair(int{kExitRuntimeError}, std::string("dampsel: error: SB10HD failed\n")));
  const auto [code, text] = report(InternalError("Series: first has 2 outputs, second has 1 inputs"));
  EXPECT_EQ(code, kExitInternalError);
  EXPECT_EQ(text,
            "dampsel: internal error: Series: first has 2 outputs, second has 1 inputs\nThis is a defect in dampsel, "
            "not in the input: please report it with the command that gave it.\n");
  EXPECT_THROW(ReportFailure(std::make_exception_ptr(42), std::cerr), int);  // not a std::exception: rethrown
}

TEST(Cli, DesignJsonHasTheDocumentedKeys) {
  const Result r = Invoke({"design", "--json", "--sensitivity-at", "200"});
  ASSERT_EQ(r.code, kExitOk) << r.err;
  for (const char* key : {"\"controller_poles\":", "\"controller_zeros\":", "\"controller_gain\":",
                          "\"closed_loop_h2_norm\":", "\"sensitivity_db\":[[200.0,"}) {
    EXPECT_NE(r.out.find(key), std::string::npos) << key << " in " << r.out;
  }
  const Result list = Invoke({"design", "--json", "--sensitivity-at", "200,10"});
  EXPECT_NE(list.out.find("\"sensitivity_db\":[[200.0,"), std::string::npos) << list.out;
  EXPECT_NE(list.out.find("[10.0,"), std::string::npos) << list.out;
}

TEST(Cli, SimulateWritesTheExactCsvHeaderAndSummary) {
  const std::string csv = TempPath("sim.csv");
  const Result r = Invoke({"simulate", "--damping-scale", "0.5", "--stiffness-scale", "1", "--step", "0.01",
                           "--duration", "0.5", "--dt", "1e-3", "--csv", csv, "--json"});
  ASSERT_EQ(r.code, kExitOk) << r.err;
  for (const char* key : {"\"peak_fc_N\":78.0", "\"rel_match_error\":", "\"acc_match_error\":"}) {
    EXPECT_NE(r.out.find(key), std::string::npos) << key << " in " << r.out;
  }
  std::ifstream f(csv);
  std::string header;
  std::getline(f, header);
  EXPECT_EQ(header, "t_s,zr_m,rel_m,acc_mps2,fc_N,rel_ref_m,acc_ref_mps2");
  int lines = 0;
  for (std::string line; std::getline(f, line);) ++lines;
  EXPECT_EQ(lines, 501);
  std::remove(csv.c_str());
}

TEST(Cli, PaperPrintsTheReproductionTable) {
  const Result r = Invoke({"paper"});
  ASSERT_EQ(r.code, kExitOk) << r.err;
  EXPECT_NE(r.out.find("controller zero"), std::string::npos);
  EXPECT_NE(r.out.find("-39.65"), std::string::npos);
  EXPECT_NE(r.out.find("78.067"), std::string::npos);
  // 120 columns, the notes under the table; --wide keeps them in it.
  EXPECT_LE(testing::WidestLine(r.out), 120u) << r.out;
  EXPECT_NE(r.out.find("cannot give -56.6"), std::string::npos) << r.out;
  const Result wide = Invoke({"paper", "--wide"});
  ASSERT_EQ(wide.code, kExitOk) << wide.err;
  EXPECT_GT(testing::WidestLine(wide.out), 120u);
}

TEST(Cli, HelpAndVersionSucceed) {
  for (const auto& args : std::vector<std::vector<std::string>>{
           {"--help"}, {"--version"}, {"design", "--help"}, {"simulate", "--help"}, {"paper", "--help"}}) {
    const Result r = Invoke(args);
    EXPECT_EQ(r.code, kExitOk) << args[0];
    EXPECT_FALSE(r.out.empty());
  }
}

TEST(Cli, VehicleFileAndFlagsOverrideInThatOrder) {
  const std::string path = TempPath("car.toml");
  std::ofstream(path) << "# a heavier body\n[vehicle]\nsprung_mass_kg = 300\ntyre_stiffness_Npm = 150000\n";
  const Result file_only = Invoke({"design", "--json", "--vehicle", path});
  ASSERT_EQ(file_only.code, kExitOk) << file_only.err;
  const Result both = Invoke({"design", "--json", "--vehicle", path, "--suspension-stiffness-Npm", "20000"});
  ASSERT_EQ(both.code, kExitOk) << both.err;
  EXPECT_NE(both.out.find("\"reference_stiffness_Npm\":20000"), std::string::npos) << both.out;
  std::remove(path.c_str());
}

// An output file that cannot be written is refused when the command line is
// read, before any work: rank computed its ranking (and with --db stored
// it) before --html failed, and ride --record failed with exit 1 and no
// option named.
TEST(Cli, AnOutputFileThatCannotBeWrittenIsRefusedBeforeAnyWork) {
  const std::string dir = TempPath("outputs"), missing = TempPath("no_such_dir") + "/out.csv";
  std::filesystem::create_directories(dir);
  const std::string in_dir = "'" + dir + "' is a directory; give a file name";
  const std::string no_dir =
      "cannot write '" + missing + "': its directory '" + TempPath("no_such_dir") + "' does not exist";
  ExpectUsageError({"ride", "--linear-damping", "1500", "--csv", dir}, "--csv: " + in_dir);
  ExpectUsageError({"ride", "--linear-damping", "1500", "--record", missing}, "--record: " + no_dir);
  ExpectUsageError({"emulate", "--linear-damping", "1500", "--html", missing}, "--html: " + no_dir);
  ExpectUsageError({"simulate", "--csv", dir}, "--csv: " + in_dir);
  ExpectUsageError({"export", "1", "--setting", "10-4.3", "--format", "csv", "--output", dir}, "--output: " + in_dir);
  ExpectUsageError({"db", "build", "--out", missing}, "--out: " + no_dir);
  // "-" wrote a file named "-" (export --output -), where many tools would write to standard output.
  ExpectUsageError({"export", "1", "--setting", "10-4.3", "--format", "csv", "--output", "-"},
                   "--output: '-' is not standard output here: it would write a file named '-'; give a file name");
  {  // The default manifest is relative to the working directory: outside the repository it is not there.
    const std::filesystem::path here = std::filesystem::current_path();
    std::filesystem::current_path(dir);
    const Result r = Invoke({"db", "build", "--out", TempPath("built.sqlite")});
    std::filesystem::current_path(here);
    EXPECT_EQ(r.code, kExitUsageError);
    EXPECT_NE(r.err.find("--manifest: db/catalogue.json does not exist (run from the repository's top level, or give "
                         "--manifest FILE)"),
              std::string::npos)
        << r.err;
  }
  const std::string db = TempPath("outputs.sqlite");
  for (const char* s : {"", "-wal", "-shm"}) std::filesystem::remove(db + s);
  ASSERT_EQ(Invoke({"db", "init", "--db", db}).code, kExitOk);
  ExpectUsageError({"rank", "--db", db, "--top", "1", "--html", missing}, "--html: " + no_dir);
  EXPECT_TRUE(nlohmann::json::parse(Invoke({"runs", "--db", db, "--json"}).out).at("rank_runs").empty());
  for (const char* s : {"", "-wal", "-shm"}) std::filesystem::remove(db + s);
  std::filesystem::remove_all(dir);
}

TEST(Cli, BadVehicleFileNamesFileAndLine) {
  const std::string path = TempPath("bad.toml");
  std::ofstream(path) << "sprung_mass_kg = 243\n\nunsprung_mass_kg = -4\n";
  ExpectUsageError({"simulate", "--vehicle", path}, path + ":3: unsprung_mass_kg must be > 0");
  std::ofstream(path) << "sprung_mass_kg = 243\nwheelbase_m = 2.7\n";
  ExpectUsageError({"simulate", "--vehicle", path}, path + ":2: unknown key 'wheelbase_m'");
  // A [preset] key outside its table: "unknown key" alone left the user to guess why.
  std::ofstream(path) << "sprung_mass_kg = 243\nmotion_ratio = 0.7\n";
  ExpectUsageError({"simulate", "--vehicle", path},
                   path + ":2: unknown key 'motion_ratio' here: it goes in the [preset] table (schemas/vehicle.md)");
  // After a byte-order mark, which the file's first key took in ("FILE:0: unknown key '\xEF\xBB\xBF'").
  std::ofstream(path) << "\xEF\xBB\xBF"
                      << "sprung_mass_kg = 243\nwheelbase_m = 2.7\n";
  ExpectUsageError({"simulate", "--vehicle", path}, path + ":2: unknown key 'wheelbase_m'");
  std::ofstream(path) << "\xEF\xBB\xBF"
                      << "sprung_mass_kg = 300\n";
  const Result bom = Invoke({"design", "--json", "--vehicle", path});
  EXPECT_EQ(bom.code, kExitOk) << bom.err;
  std::ofstream(path) << "sprung_mass_kg = heavy\n";
  ExpectUsageError({"simulate", "--vehicle", path}, path + ":1: sprung_mass_kg = 'heavy' is not a finite number");
  // A key given twice is named at its second line (CLI11 merged the two into one key of the first line), and so is a
  // key at the top level and again in [vehicle], of which the first won without a word.
  std::ofstream(path) << "sprung_mass_kg = 243\nsprung_mass_kg = 300\n";
  ExpectUsageError({"simulate", "--vehicle", path},
                   path + ":2: sprung_mass_kg is given again (first at line 1); give each key once");
  std::ofstream(path) << "sprung_mass_kg = 243\n[vehicle]\nsprung_mass_kg = 300\n";
  ExpectUsageError({"simulate", "--vehicle", path},
                   path + ":3: sprung_mass_kg is given again (first at line 1, at the top level); give each key once");
  std::ofstream(path) << "[preset]\ntitle = \"a\"\n\n[preset]\ntitle = \"b\"\n";
  ExpectUsageError({"simulate", "--vehicle", path},
                   path + ":5: title is given again (first at line 2, in [preset]); give each key once");
  std::ofstream(path) << "sprung_mass_kg = [243, 300]\n";
  ExpectUsageError({"simulate", "--vehicle", path},
                   path + ":1: sprung_mass_kg must be one number; the file gives a list of 2");
  // The same name in [preset] and [vehicle] is two keys, each at its own line.
  std::ofstream(path) << "[preset]\ntitle = \"a\"\n[vehicle]\nsprung_mass_kg = 300\ntitle = 1\n";
  ExpectUsageError({"simulate", "--vehicle", path}, path + ":5: unknown key 'title' here");
  std::remove(path.c_str());
  ExpectUsageError({"simulate", "--vehicle", TempPath("does_not_exist.toml")}, "--vehicle");
}

TEST(Cli, EachBadInputGetsOneClearMessage) {
  ExpectUsageError({"simulate", "--sprung-mass-kg", "0"}, "--sprung-mass-kg: sprung_mass_kg must be > 0");
  ExpectUsageError({"simulate", "--unsprung-mass-kg", "-40"}, "unsprung_mass_kg must be > 0");
  ExpectUsageError({"design", "--suspension-stiffness-Npm", "-1"}, "suspension_stiffness_Npm must be > 0");
  ExpectUsageError({"simulate", "--tyre-stiffness-Npm", "nan"}, "'nan' is not a number");
  ExpectUsageError({"simulate", "--step", "inf"}, "'inf' is not a number");
  ExpectUsageError({"simulate", "--step", "0"}, "step height must be finite and non-zero");  // its errors read 0 %
  // A travel or a height in mm given as metres: 80 m of travel never bound the working space.
  ExpectUsageError({"ride", "--linear-damping", "1500", "--travel", "80"},
                   "--travel: '80' must be in (0, 1] m: a suspension's travel from static to a limit, in metres (80 mm "
                   "is 0.08)");
  ExpectUsageError({"rank", "--travel", "1.5"}, "--travel: '1.5' must be in (0, 1] m");
  ExpectUsageError({"ride", "--linear-damping", "1500", "--road", "step:50"},
                   "--road step:50: step height must be within ±0.5 m, got 50 m");
  ExpectUsageError({"simulate", "--dt", "0"}, "--dt: '0' must be > 0");
  ExpectUsageError({"simulate", "--dt", "-1e-3"}, "--dt: '-1e-3' must be > 0");
  ExpectUsageError({"simulate", "--duration", "0"}, "--duration: '0' must be > 0");
  ExpectUsageError({"simulate", "--duration", "1e6"},  // "duration/dt gives more than 5e7 samples; use a larger dt"
                   "a duration of 1e+06 s at a time step of 0.0001 s gives 1e+10 samples, more than 5e7");
  ExpectUsageError({"simulate", "--damping-scale", "0"}, "--damping-scale: '0' must be > 0");
  ExpectUsageError({"simulate", "--bogus"}, "--bogus");
  ExpectUsageError({"frobnicate"}, "unknown command 'frobnicate'");
  ExpectUsageError({}, "A subcommand is required");
  ExpectUsageError({"design", "--w1", "1/1"}, "W1 = (1)/(1) must be strictly proper");
  // An unstable or zero weight is named as such, before the synthesis names the assumption it breaks
  // ("(C2, A) is not detectable", "D12 must have full column rank", "W1 = (0)/(1) must be strictly proper").
  ExpectUsageError({"design", "--w1", "1/1,0"},
                   "--w1: 1/1,0 has a pole at s = 0, not in the open left half-plane: a weight must be stable");
  ExpectUsageError({"design", "--w1", "1000/-0.01,1"}, "--w1: 1000/-0.01,1 has a pole at s = 100, not in the open");
  ExpectUsageError({"design", "--w3", "0.01,1/1,0,4"}, "--w3: 0.01,1/1,0,4 has a pole at s = 0 ± 2i");
  ExpectUsageError({"design", "--w1", "0/0.01,1"}, "--w1: the numerator is zero, which weights nothing");
  ExpectUsageError({"design", "--w2", "0,0/1", "--w3", "none"},
                   "--w2: the numerator is zero, which weights nothing (to leave the term out, give none)");
  ExpectUsageError({"design", "--w1", "1/1e-300,1e300"}, "--w1: the denominator's coefficients are too far apart");
  // A synthesis that fails names the reference, car and weights it was given, in physical units (it said only
  // "H2 design failed (riccati_failed): SB10HD: the X-Riccati equation was not solved successfully").
  ExpectUsageError({"design", "--damping-scale", "1000"},
                   "--damping-scale 1000, --stiffness-scale 1: H2 design failed for the reference B̄ = 370000 N·s/m, "
                   "K̄ = 14671 N/m on the car with Bs = 370 N·s/m, Ks = 14671 N/m, with W1 = (1000)/(0.01s + 1), W2 = "
                   "none, W3 = (0.01s + 1)/(1) (riccati_failed): SB10HD:");
  // The commands that design the paper's feedback once, on the car, say so, and exit 2 as design does (it was 1,
  // with only the synthesis' words, which speak of weights the user never gave).
  for (const std::string command : {"simulate", "emulate"}) {
    std::vector<std::string> args = {command, "--suspension-damping-Nspm", "1e8"};
    if (command == "emulate") args.insert(args.end(), {"--linear-damping", "1500", "--duration", "5"});
    ExpectUsageError(args,
                     "the paper's feedback, designed once on the nominal plant: H2 design failed for the reference B̄ "
                     "= 1e+08 N·s/m, K̄ = 14671 N/m on the car with Bs = 1e+08 N·s/m");
  }
  std::string high = "1/1";
  for (int k = 0; k < 21; ++k) high += ",1";
  ExpectUsageError({"design", "--w1", high}, "--w1: the denominator has degree 21, above 20");
  // Spaces around the numbers, as a job or a shell script may give them.
  EXPECT_EQ(Invoke({"design", "--w1", " 1000 / 0.01 , 1 "}).code, kExitOk);
  ExpectUsageError({"design", "--w3", "none"}, "give W2, W3 or both");
  ExpectUsageError({"design", "--w3", "1,0,0/1"}, "W3");
  ExpectUsageError({"design", "--w1", "abc/1"}, "--w1 numerator: 'abc' is not a finite number");
  ExpectUsageError({"design", "--sensitivity-at", "-5"}, "--sensitivity-at");
  ExpectUsageError({"simulate", "--csv", "/nonexistent-dir/x.csv"},
                   "--csv: cannot write '/nonexistent-dir/x.csv': its directory '/nonexistent-dir' does not exist");
}

// A refusal by CLI11's own checks reads like dampsel's others and names the
// help of the command that was given, down to its subcommand.
TEST(Cli, CommandLineRefusalsNameTheCommandsHelp) {
  const Result r = Invoke({"show", "--speeds", "abc"});
  EXPECT_EQ(r.code, kExitUsageError);
  EXPECT_EQ(r.err, "dampsel: error: --speeds: 'abc' is not a number\nRun 'dampsel show --help' for its options.\n");
  const Result sub = Invoke({"import", "curves"});
  EXPECT_EQ(sub.code, kExitUsageError);
  EXPECT_EQ(sub.err.rfind("dampsel: error: ", 0), 0u) << sub.err;
  EXPECT_NE(sub.err.find("Run 'dampsel import curves --help' for its options."), std::string::npos) << sub.err;
  const Result top = Invoke({});
  EXPECT_EQ(top.err, "dampsel: error: A subcommand is required\nRun 'dampsel --help' for its options.\n");
}

// An id that cannot be one is refused as such: `ride --damper -3` said "give
// exactly one of --damper ID and --linear-damping C", `export 0` named
// --damper, which export does not have, and a 20-digit id was clamped to
// 2^63 − 1 and reported as that.
TEST(Cli, AnIdIsAWholeNumberFromOne) {
  for (const auto& [args, words] : std::vector<std::pair<std::vector<std::string>, std::string>>{
           {{"ride", "--damper", "-3"}, "--damper: '-3' is not the id of a damper (dampsel list)"},
           {{"emulate", "--damper", "0"}, "--damper: '0' is not the id of a damper"},
           {{"export", "0", "--format", "csv"}, "ID: '0' is not the id of a damper"},
           {{"show", "1.5"}, "id: '1.5' is not the id of a damper"},
           {{"show", "99999999999999999999"}, "id: '99999999999999999999' is not the id of a damper"},
           {{"runs", "--show", "-2"}, "--show: '-2' is not the id of a rank run (dampsel runs)"},
           {{"report", "0", "--html", TempPath("id.html")}, "RUN_ID: '0' is not the id of a rank run"},
           {{"db", "delete", "damper", "000", "--db", TempPath("id.sqlite")},
            "ID: '000' is not the id of a damper (dampsel list)"},
           {{"db", "delete", "setting", "soft", "--db", TempPath("id.sqlite")},
            "ID: 'soft' is not the id of a setting (dampsel show)"}}) {
    ExpectUsageError(args, words);
  }
  EXPECT_FALSE(std::filesystem::exists(TempPath("id.sqlite")));
  const Result top = Invoke({"show", "9223372036854775807"});  // 2^63 − 1: an id, of no damper
  EXPECT_NE(top.err.find("no damper with id 9223372036854775807"), std::string::npos) << top.err;
}

// CLI11 reads an integer with a leading zero as octal: `--seed 010` ran seed
// 8, `show 010` showed damper 8, and "08" was "Could not convert".
TEST(Cli, ALeadingZeroIsDecimal) {
  for (const char* seed : {"010", "0010", "+010"}) {
    const Result r = Invoke({"ride", "--linear-damping", "1000", "--duration", "5", "--seed", seed, "--json"});
    ASSERT_EQ(r.code, kExitOk) << r.err;
    EXPECT_EQ(nlohmann::json::parse(r.out).at("seed"), 10) << seed;
  }
  const Result eight = Invoke({"ride", "--linear-damping", "1000", "--duration", "5", "--seed", "08", "--json"});
  ASSERT_EQ(eight.code, kExitOk) << eight.err;
  EXPECT_EQ(nlohmann::json::parse(eight.out).at("seed"), 8);
  const Result show = Invoke({"show", "010", "--json"});
  ASSERT_EQ(show.code, kExitOk) << show.err;
  EXPECT_EQ(nlohmann::json::parse(show.out).at("id"), 10);
  ExpectUsageError({"ride", "--linear-damping", "1000", "--seed", "-010"}, "is negative");
}

// An integer option said "Could not convert: --top = 3.5", and a seed past
// 2^64 − 1 ran as 2^64 − 1: the value, the option and the rule, before any work.
TEST(Cli, AnIntegerOptionNamesWhatItTakes) {
  ExpectUsageError({"rank", "--top", "3.5"}, "--top: '3.5' is not a whole number");
  ExpectUsageError({"rank", "--pareto", "1e1"}, "--pareto: '1e1' is not a whole number");
  ExpectUsageError({"rank", "--threads", "two"}, "--threads: 'two' is not a whole number");
  ExpectUsageError({"rank", "--top", "99999999999"},
                   "--top: '99999999999' is beyond the whole numbers it takes (at most 2147483647)");
  ExpectUsageError({"ride", "--linear-damping", "1000", "--seed", "18446744073709551616"},
                   "--seed: '18446744073709551616' is beyond the whole numbers it takes (at most "
                   "18446744073709551615)");
  const Result largest =
      Invoke({"ride", "--linear-damping", "1000", "--duration", "5", "--seed", "18446744073709551615", "--json"});
  ASSERT_EQ(largest.code, kExitOk) << largest.err;
  EXPECT_EQ(nlohmann::json::parse(largest.out).at("seed").get<uint64_t>(), 18446744073709551615u);
}

}  // namespace
// Issue 14: vehicle presets, listed with their modes and usable by name.
TEST(VehiclesCli, PresetsAreListedAndUsableByName) {
  const Result r = Invoke({"vehicles", "--json"});
  ASSERT_EQ(r.code, kExitOk) << r.err;
  const auto list = nlohmann::json::parse(r.out);
  ASSERT_GE(list.size(), 7u);
  bool bmw = false, e90 = false;
  for (const auto& v : list) {
    EXPECT_TRUE(v.at("name").is_string());
    const double body = v.at("body_frequency_hz").get<double>(), hop = v.at("wheel_hop_frequency_hz").get<double>();
    // passenger-car corners: body 1–2 Hz, wheel hop 9–13 Hz (the Cherokee's solid front axle, 114 kg a wheel: 7.1 Hz)
    EXPECT_GT(body, 0.8) << v.at("name");
    EXPECT_LT(body, 2.0) << v.at("name");
    EXPECT_GT(hop, 7.0) << v.at("name");
    EXPECT_LT(hop, 15.0) << v.at("name");
    if (v.at("name") == "commonroad-bmw-320i-front") {
      bmw = true;
      EXPECT_NEAR(v.at("sprung_mass_kg").get<double>(), 266.38, 0.01);     // 965.71 kg · b/(a + b) / 2
      EXPECT_NEAR(v.at("unsprung_mass_kg").get<double>(), 31.896, 0.001);  // half the axle's 63.79 kg
      EXPECT_EQ(v.at("licence"), "BSD-3-Clause");
      EXPECT_EQ(v.at("motion_ratio"), 1.0);  // CommonRoad's rates are wheel rates
    }
    if (v.at("name") == "chrono-bmw-e90-front") {
      e90 = true;
      EXPECT_NEAR(v.at("sprung_mass_kg").get<double>(), 362.51, 0.01);  // 1442.1 kg · 1.38617/2.75717 / 2
      EXPECT_NEAR(v.at("motion_ratio").get<double>(), 0.930, 1e-9);     // the strut's front-view kinematics
      // The strut's rates at the wheel: × MR².
      EXPECT_NEAR(v.at("suspension_stiffness_Npm").get<double>(), 29770 * 0.9302 * 0.9302, 5.0);
    }
  }
  EXPECT_TRUE(bmw);
  EXPECT_TRUE(e90);
  const Result paper = Invoke({"ride", "--linear-damping", "1500", "--duration", "20", "--json"});
  const Result car = Invoke(
      {"ride", "--vehicle", "commonroad-bmw-320i-front", "--linear-damping", "1500", "--duration", "20", "--json"});
  ASSERT_EQ(car.code, kExitOk) << car.err;
  EXPECT_NE(nlohmann::json::parse(car.out).at("aw_mps2"), nlohmann::json::parse(paper.out).at("aw_mps2"));
  // A preset whose rates are along a strut brings its motion ratio; --motion-ratio wins.
  const Result strut = Invoke({"ride", "--vehicle", "chrono-bmw-e90-front", "--damper", "2", "--setting", "0-4.3",
                               "--duration", "10", "--json"});
  ASSERT_EQ(strut.code, kExitOk) << strut.err;
  EXPECT_DOUBLE_EQ(nlohmann::json::parse(strut.out).at("motion_ratio").get<double>(), 0.930);
  const Result flag = Invoke({"ride", "--vehicle", "chrono-bmw-e90-front", "--damper", "2", "--setting", "0-4.3",
                              "--duration", "10", "--motion-ratio", "1", "--json"});
  EXPECT_DOUBLE_EQ(nlohmann::json::parse(flag.out).at("motion_ratio").get<double>(), 1.0);
  EXPECT_NE(nlohmann::json::parse(flag.out).at("aw_mps2"), nlohmann::json::parse(strut.out).at("aw_mps2"));
  // The reduction to the wheel agrees with the catalogue: the E90 rear's own Chrono damper (5810.4 N·s/m along the
  // damper) acts through the preset's motion ratio 0.842 as the installed 4117.9 N·s/m, so its cost is 1.
  const Result own = Invoke({"rank", "--vehicle", "chrono-bmw-e90-rear", "--unsprung-mass-kg", "45", "--scenarios",
                             "iso8608:C@20", "--top", "100", "--json"});
  ASSERT_EQ(own.code, kExitOk) << own.err;
  bool found = false;
  const auto ranked = nlohmann::json::parse(own.out);
  for (const auto& c : ranked.at("candidates")) {
    if (c.at("damper") != "BMW E90 330i Chrono model: rear double wishbone") continue;
    found = true;
    EXPECT_NEAR(c.at("cost").get<double>(), 1.0, 2e-4);
  }
  EXPECT_TRUE(found);
  const Result bad = Invoke({"ride", "--vehicle", "trabant", "--linear-damping", "1500"});
  EXPECT_EQ(bad.code, kExitUsageError);
  EXPECT_NE(bad.err.find("--vehicle: 'trabant' is neither a file nor a preset (presets: chrono-bmw-e90-front, "
                         "chrono-bmw-e90-rear, chrono-jeep-cherokee-front"),
            std::string::npos)
      << bad.err;
}

// `vehicles NAME` describes one preset in full: every parameter with its
// caveat, the modes, and what its file says of its sources and reduction
// (JSON notes, which the table's footnote points to).
TEST(VehiclesCli, OnePresetIsDescribedInFull) {
  const Result text = Invoke({"vehicles", "chrono-bmw-e90-rear"});
  ASSERT_EQ(text.code, kExitOk) << text.err;
  EXPECT_EQ(text.out.rfind("chrono-bmw-e90-rear: BMW E90 330i rear corner (Chrono, SAE 2007-01-0818)\n", 0), 0u)
      << text.out;
  EXPECT_NE(text.out.find("unsprung_mass_kg          105.04"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("placeholder in the source, not vehicle data"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("motion_ratio              0.842"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("\nReduction (dampsel):\n  sprung mass = 1442.1 kg"), std::string::npos) << text.out;
  EXPECT_EQ(text.out.find("# "), std::string::npos) << text.out;  // the comment marks are taken off
  const Result json = Invoke({"vehicles", "paper", "--json"});
  ASSERT_EQ(json.code, kExitOk) << json.err;
  const auto one = nlohmann::json::parse(json.out);
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one[0].at("name"), "paper");
  EXPECT_NE(one[0].at("notes").get<std::string>().find("da Silva"), std::string::npos) << one[0];
  const Result none = Invoke({"vehicles", "trabant"});
  EXPECT_EQ(none.code, kExitUsageError);
  EXPECT_NE(none.err.find("NAME: no vehicle preset or file 'trabant' (presets: chrono-bmw-e90-front, "),
            std::string::npos)
      << none.err;
}

// Values a source gives as placeholders are flagged in the preset ([preset]
// placeholders), marked in `vehicles`, and named by every ride, emulation
// and ranking on the preset, unless a flag replaces them.
TEST(VehiclesCli, PlaceholderValuesAreFlaggedWhereverThePresetIsUsed) {
  const Result list = Invoke({"vehicles", "--json"});
  ASSERT_EQ(list.code, kExitOk) << list.err;
  std::map<std::string, std::vector<std::string>> flagged;
  for (const auto& v : nlohmann::json::parse(list.out))
    flagged[v.at("name")] = v.at("placeholders").get<std::vector<std::string>>();
  EXPECT_EQ(flagged.at("chrono-jeep-cherokee-front"),
            (std::vector<std::string>{"suspension_stiffness_Npm", "suspension_damping_Nspm", "tyre_stiffness_Npm"}));
  EXPECT_EQ(flagged.at("chrono-bmw-e90-rear"), std::vector<std::string>{"unsprung_mass_kg"});
  EXPECT_TRUE(flagged.at("commonroad-bmw-320i-front").empty());
  // Every shipped preset is inside the ranges of road and race vehicles.
  for (const auto& [name, placeholders] : flagged) {
    const Result r = Invoke({"ride", "--vehicle", name, "--linear-damping", "1500", "--duration", "5", "--json"});
    ASSERT_EQ(r.code, kExitOk) << r.err;
    EXPECT_EQ(r.out.find(" of road and race vehicles"), std::string::npos) << name << ": " << r.out;
  }
  for (const auto& v : nlohmann::json::parse(list.out)) EXPECT_TRUE(v.at("outside_ranges").empty()) << v.at("name");
  // A user's file, described as a preset is ('vehicles FILE' was "no vehicle preset"), with what is outside the ranges.
  const std::string heavy = TempPath("heavy.toml");
  std::ofstream(heavy) << "sprung_mass_kg = 243000\n";
  const Result described = Invoke({"vehicles", heavy});
  ASSERT_EQ(described.code, kExitOk) << described.err;
  EXPECT_EQ(described.out.rfind(heavy + "\n  source: not given ([preset] source)\n", 0), 0u) << described.out;
  EXPECT_NE(described.out.find("sprung_mass_kg            243000"), std::string::npos) << described.out;
  EXPECT_NE(described.out.find("caveat: the body mode (undamped) is at 0.037 Hz, below the 0.3–8 Hz"),
            std::string::npos)
      << described.out;
  const auto described_json = nlohmann::json::parse(Invoke({"vehicles", heavy, "--json"}).out);
  EXPECT_EQ(described_json.at(0).at("outside_ranges").size(), 1u) << described_json;
  // A mass in grams: said beside the figures, which are still computed.
  const Result grams =
      Invoke({"ride", "--sprung-mass-kg", "243000", "--linear-damping", "1500", "--duration", "5", "--json"});
  ASSERT_EQ(grams.code, kExitOk) << grams.err;
  EXPECT_EQ(nlohmann::json::parse(grams.out)
                .at("vehicle_caveat")
                .get<std::string>()
                .rfind("vehicle: the body mode (undamped) is at 0.037 Hz, below the 0.3–8 Hz", 0),
            0u)
      << grams.out;
  const Result text = Invoke({"vehicles"});
  EXPECT_NE(text.out.find("24708*"), std::string::npos) << text.out;  // the Cherokee front's spring
  EXPECT_LE(testing::WidestLine(text.out), 120u) << text.out;         // units under the names
  EXPECT_NE(text.out.find("*: a placeholder in the source"), std::string::npos);

  const std::vector<std::string> ride = {
      "ride", "--vehicle", "chrono-bmw-e90-rear", "--linear-damping", "1500", "--duration", "5", "--json"};
  const Result flagged_ride = Invoke(ride);
  ASSERT_EQ(flagged_ride.code, kExitOk) << flagged_ride.err;
  const std::string caveat = nlohmann::json::parse(flagged_ride.out).at("vehicle_caveat");
  EXPECT_EQ(caveat.rfind("vehicle chrono-bmw-e90-rear: unsprung_mass_kg is a placeholder in its source", 0), 0u)
      << caveat;
  EXPECT_NE(caveat.find("--unsprung-mass-kg"), std::string::npos) << caveat;
  std::vector<std::string> measured = ride;
  measured.insert(measured.end(), {"--unsprung-mass-kg", "45"});
  EXPECT_FALSE(nlohmann::json::parse(Invoke(measured).out).contains("vehicle_caveat"));
  const Result emulate = Invoke(
      {"emulate", "--vehicle", "chrono-jeep-cherokee-rear", "--linear-damping", "3000", "--duration", "5", "--json"});
  ASSERT_EQ(emulate.code, kExitOk) << emulate.err;
  EXPECT_NE(nlohmann::json::parse(emulate.out)
                .at("vehicle_caveat")
                .get<std::string>()
                .find("suspension_stiffness_Npm, suspension_damping_Nspm and tyre_stiffness_Npm are placeholders"),
            std::string::npos);
  const Result rank = Invoke(
      {"rank", "--vehicle", "chrono-jeep-cherokee-front", "--scenarios", "iso8608:C@20", "--top", "1", "--json"});
  ASSERT_EQ(rank.code, kExitOk) << rank.err;
  EXPECT_TRUE(nlohmann::json::parse(rank.out).at("inputs").contains("vehicle_caveat"));

  const std::string path = TempPath("placeholder.toml");
  std::ofstream(path) << "[preset]\nplaceholders = [\"sprung_mass_kg\", \"spring_rate\"]\n";
  const Result bad = Invoke({"ride", "--vehicle", path, "--linear-damping", "1500"});
  EXPECT_EQ(bad.code, kExitUsageError);
  EXPECT_NE(bad.err.find(path + ":2: placeholders: 'spring_rate' is not a vehicle key"), std::string::npos) << bad.err;
  std::filesystem::remove(path);
}

}  // namespace dampsel::cli
