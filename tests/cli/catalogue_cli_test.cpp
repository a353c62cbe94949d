// The catalogue commands end to end: list, show, db check, and import with
// every class of bad input leaving the database exactly as it was.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "catalogue/build.h"
#include "catalogue/catalogue.h"
#include "cli/app.h"
#include "cli/catalogue_commands.h"
#include "cli/common.h"
#include "invoke.h"

namespace dampsel::cli {
namespace {

namespace fs = std::filesystem;

using testing::Invoke;
using testing::Result;

class CatalogueCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("dampsel_cli_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    db_ = (dir_ / "mine.sqlite").string();
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string Write(const std::string& name, const std::string& text) {
    std::string p = (dir_ / name).string();
    std::ofstream(p) << text;
    return p;
  }

  std::string ContentHash() { return testing::ContentHash(db_, (dir_ / "dump.txt").string()); }

  fs::path dir_;
  std::string db_;
};

const char* kGoodJson = R"({"format": "dampsel-curves/1",
  "damper": {"make": "Acme", "model": "R1", "adjustable": true, "kind": "dyno_measurement"},
  "settings": [{"label": "3", "adjusters": {"clicks": 3},
                "compression": [[-0.1, -300], [-0.05, -200]],
                "rebound": [[0.05, 250], [0.1, 400]]}]})";

TEST_F(CatalogueCli, ListShowAndCheckTheShippedCatalogue) {
  const Result list = Invoke({"list", "--wide"});
  ASSERT_EQ(list.code, kExitOk) << list.err;
  EXPECT_NE(list.out.find("c12/r12"), std::string::npos);
  const Result narrow = Invoke({"list"});
  EXPECT_LE(testing::WidestLine(narrow.out), 120u) << narrow.out;
  EXPECT_GT(testing::WidestLine(list.out), 120u);
  EXPECT_NE(list.out.find("orion-miller/University-of-Guelph-Projects"), std::string::npos);
  EXPECT_NE(list.out.find("projectchrono/chrono"), std::string::npos);
  const Result csv = Invoke({"list", "--adjustable", "--csv"});
  EXPECT_EQ(std::count(csv.out.begin(), csv.out.end(), '\n'), 4);  // header + 3 Öhlins
  // A make as a person types it: case and diacritics do not matter.
  for (const char* make : {"ohlins", "OHLINS", "Öhlins", "öHLINS"}) {
    const Result typed = Invoke({"list", "--make", make, "--csv"});
    EXPECT_EQ(std::count(typed.out.begin(), typed.out.end(), '\n'), 4) << make;
  }
  const Result none = Invoke({"list", "--make", "ohlin", "--csv"});
  EXPECT_EQ(std::count(none.out.begin(), none.out.end(), '\n'), 1);  // the whole name, not a prefix
  // The text says so, with the makes there are (an empty table said nothing).
  const Result no_text = Invoke({"list", "--make", "ohlin", "--adjustable"});
  ASSERT_EQ(no_text.code, kExitOk);
  EXPECT_NE(no_text.out.find("No adjustable damper of make 'ohlin' in "), std::string::npos) << no_text.out;
  EXPECT_NE(no_text.out.find("Jeep Cherokee XJ"), std::string::npos) << no_text.out;
  EXPECT_LE(testing::WidestLine(no_text.out), 120u) << no_text.out;
  EXPECT_EQ(Invoke({"list"}).out.find("No damper"), std::string::npos);
  const Result show = Invoke({"show", "1", "--setting", "0-4.3", "--json"});
  ASSERT_EQ(show.code, kExitOk) << show.err;
  for (const char* key :
       {"\"settings\":", "\"figures\":", "\"cross_checks\":", "\"repairs\":", "\"low_speed_damping_Nspm\":"}) {
    EXPECT_NE(show.out.find(key), std::string::npos) << key;
  }
  const Result speeds = Invoke({"show", "3", "--setting", "hf", "--speeds", "0.13", "1.0"});
  ASSERT_EQ(speeds.code, kExitOk) << speeds.err;
  EXPECT_NE(speeds.out.find("-5789"), std::string::npos) << speeds.out;  // the FEDA hf table at −0.13 m/s
  EXPECT_NE(speeds.out.find('*'), std::string::npos);                    // 1 m/s is past the table
  // A comma list, as --kind and --scenarios take ("'0.13,1.0' is not a number").
  EXPECT_EQ(Invoke({"show", "3", "--setting", "hf", "--speeds", "0.13,1.0"}).out, speeds.out);
  const Result zero = Invoke({"show", "3", "--speeds", "0.1", "0"});
  EXPECT_EQ(zero.code, kExitUsageError);
  EXPECT_NE(zero.err.find("--speeds: '0' must be > 0"), std::string::npos) << zero.err;
  EXPECT_EQ(Invoke({"db", "check"}).code, kExitOk);
  const Result missing = Invoke({"show", "999"});
  EXPECT_EQ(missing.code, kExitUsageError);
  EXPECT_NE(missing.err.find("no damper with id 999"), std::string::npos);
}

// show fits a 120-column terminal for every shipped damper: prose wraps, the
// adjusters' names go to the header, units go under the names, long sources
// and fit parameters are shortened (never a setting label, which --setting
// takes); --wide gives everything whole. The stored fit parameters are shown
// at 4 significant figures rather than as 17-digit JSON.
// The corner for ζ is checked before anything is written (half the text, then the error, before).
TEST_F(CatalogueCli, ShowChecksTheCornerFirst) {
  for (const char* flag : {"--motion-ratio", "--wheel-rate-Npm", "--sprung-mass-kg"}) {
    const Result r = Invoke({"show", "1", flag, "0"});
    EXPECT_EQ(r.code, kExitUsageError) << flag;
    EXPECT_NE(r.err.find(std::string(flag) + ": '0' must be > 0"), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out.substr(0, 200);
  }
}

TEST_F(CatalogueCli, ShowFitsA120ColumnTerminal) {
  const Result list = Invoke({"list", "--csv"});
  const auto dampers = std::count(list.out.begin(), list.out.end(), '\n') - 1;
  ASSERT_GE(dampers, 11);
  for (long id = 1; id <= dampers; ++id) {
    const Result r = Invoke({"show", std::to_string(id), "--validate"});
    ASSERT_EQ(r.code, kExitOk) << id << ": " << r.err;
    EXPECT_LE(testing::WidestLine(r.out), 120u) << r.out;
    EXPECT_EQ(r.out.find(" \n"), std::string::npos) << "trailing blanks: " << r.out;
  }
  const Result ohlins = Invoke({"show", "1"});
  EXPECT_NE(ohlins.out.find("LS/HS"), std::string::npos) << ohlins.out;  // the manufacturer's order, as in "0-4.3"
  EXPECT_NE(ohlins.out.find("0-4.3    0/4.3"), std::string::npos) << ohlins.out;
  EXPECT_NE(ohlins.out.find("c_high_Nspm=174 c_low_Nspm=4007"), std::string::npos) << ohlins.out;
  const Result wide = Invoke({"show", "1", "--wide"});
  EXPECT_GT(testing::WidestLine(wide.out), 120u);
  EXPECT_NE(wide.out.find("HS=4.3 LS=0"), std::string::npos);
  EXPECT_NE(wide.out.find("4006.563111358073"), std::string::npos);  // the stored parameters whole
  // The USC dyno runs include two at the same adjusters: no sweep model, said.
  const Result usc = Invoke({"show", "4", "--validate"});
  EXPECT_NE(usc.out.find("No leave-one-out check: the settings form no model of the adjusters (settings"),
            std::string::npos)
      << usc.out;
  EXPECT_NE(usc.out.find("'t1_1_1_18_18_s5_n10_150psi' are at the same position (HSC 1, HSR 1, LSC 18, LSR 18)"),
            std::string::npos)
      << usc.out;
  // A position asked of it gets the same reason ("its settings form no sweeps", or "do not form one sweep").
  for (const std::vector<std::string>& command : {std::vector<std::string>{"show"}, {"export", "--format", "csv"}}) {
    std::vector<std::string> args = command;
    args.insert(args.begin() + 1, {"4", "--at", "HSC=1,HSR=1,LSC=18,LSR=18"});
    const Result at = Invoke(args);
    EXPECT_EQ(at.code, kExitUsageError) << command[0];
    EXPECT_NE(at.err.find("--at: damper 4 has no adjuster model: settings 't1_1_1_18_18_s5_n10_50psi' and "
                          "'t1_1_1_18_18_s5_n10_150psi' are at the same position"),
              std::string::npos)
        << at.err;
  }
  EXPECT_NE(usc.out.find("t1_2_2_24_24_s5_n10_100psi"), std::string::npos);
  // A damper that is not adjustable, or one setting, has nothing to check: said, where it printed nothing.
  EXPECT_NE(Invoke({"show", "3", "--validate"}).out.find("No leave-one-out check: the damper is not adjustable"),
            std::string::npos);
  const Result one = Invoke({"show", "1", "--validate", "--setting", "0-0"});
  EXPECT_EQ(one.code, kExitUsageError);
  EXPECT_NE(one.err.find("--validate: the leave-one-out check predicts each setting from the others; leave out "
                         "--setting"),
            std::string::npos)
      << one.err;
}

// show --at prints exactly the speeds asked, as JSON too, and says whether the
// position leaves the envelope of the measured settings; show --json lists
// each adjuster's range, step, unit and softer direction.
TEST_F(CatalogueCli, ShowAtAPositionWithSpeedsAndAdjusters) {
  const Result at = Invoke({"show", "1", "--at", "LS=1,HS=0.9", "--speeds", "0.01", "0.025", "0.3", "--json"});
  ASSERT_EQ(at.code, kExitOk) << at.err;
  const auto j = nlohmann::json::parse(at.out);
  ASSERT_EQ(j["points"].size(), 3u);
  EXPECT_EQ(j["points"][0]["speed_mps"], 0.01);
  // The old additive model's dead zone: 0 N at 0.01 m/s. Every measured
  // setting pushes there, and so must every position.
  EXPECT_GT(j["points"][0]["compression_N"].get<double>(), 10.0);
  EXPECT_GT(j["points"][0]["rebound_N"].get<double>(), 10.0);
  EXPECT_FALSE(j["points"][1]["extrapolated"].get<bool>());
  EXPECT_TRUE(j["points"][2]["extrapolated"].get<bool>());  // the chart ends at 0.254 m/s
  EXPECT_FALSE(j["adjuster_extrapolation"].get<bool>());
  const Result corner = Invoke({"show", "1", "--at", "LS=25,HS=0", "--json"});
  ASSERT_EQ(corner.code, kExitOk) << corner.err;
  EXPECT_TRUE(nlohmann::json::parse(corner.out)["adjuster_extrapolation"].get<bool>());
  const Result text = Invoke({"show", "1", "--at", "LS=25,HS=0", "--speeds", "0.05"});
  EXPECT_NE(text.out.find("Adjuster extrapolation"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("LS 25 / HS 0.0"), std::string::npos) << text.out;
  const auto measured =
      nlohmann::json::parse(Invoke({"show", "1", "--setting", "0-0", "--speeds", "0.01", "0.3", "--json"}).out);
  ASSERT_EQ(measured["points"].size(), 2u);
  EXPECT_GT(measured["points"][0]["compression_N"].get<double>(), 0.0);  // magnitudes
  EXPECT_TRUE(measured["points"][1]["extrapolated"].get<bool>());
  EXPECT_EQ(measured["setting"], "0-0");
  const auto show = nlohmann::json::parse(Invoke({"show", "1", "--json"}).out);
  ASSERT_EQ(show["adjusters"].size(), 2u);
  EXPECT_EQ(show["adjusters"][0]["name"], "LS");  // the manufacturer's order
  EXPECT_EQ(show["adjusters"][0]["step"], 1.0);
  EXPECT_EQ(show["adjusters"][0]["softer"], "increasing");
  EXPECT_EQ(show["adjusters"][1]["name"], "HS");
  EXPECT_NEAR(show["adjusters"][1]["step"].get<double>(), 0.1, 1e-12);
  EXPECT_TRUE(show["adjusters"][1]["step_from_measured"].get<bool>());
  EXPECT_EQ(show["adjusters"][1]["max"], 4.3);
  EXPECT_EQ(show["adjusters"][1]["unit"], "turns");
}

// Every rank candidate says where its recommendation stands: a realizable
// position, the share of the ride beyond its data, its interpolation error,
// and why it is infeasible when it is.
// --at takes what can be set on the damper, for show and for the commands
// that simulate or export it: whole clicks, each adjuster once, by its name.
TEST_F(CatalogueCli, AtTakesOnlyPositionsThatCanBeSet) {
  struct Case {
    std::vector<std::string> args;
    std::string message;
  };
  const std::vector<Case> cases = {
      {{"show", "1", "--at", "LS=3.5,HS=1"},
       "--at: adjuster position: LS = 3.5 cannot be set: LS moves from 0 to 25 clicks in steps of 1; the nearest "
       "values are 3 and 4"},
      {{"export", "1", "--at", "LS=3,HS=1.05", "--format", "csv"}, "HS = 1.05 cannot be set"},
      {{"ride", "--damper", "1", "--at", "LS=3,HS=1,LS=4"}, "--at: LS is given twice"},
      {{"emulate", "--damper", "1", "--at", "LS=3,HS=1,XX=4"},
       "--at: adjuster position: no adjuster 'XX' (the adjusters: LS, HS)"},
      {{"show", "1", "--at", "ls=3,hs=1"}, "no adjuster 'hs' (the adjusters: LS, HS; 'HS' differs in case only)"},
  };
  for (const Case& c : cases) {
    const Result r = Invoke(c.args);
    EXPECT_EQ(r.code, kExitUsageError) << c.args[0];
    EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
  }
  // Spaces around the names and values are allowed.
  const Result spaced = Invoke({"show", "1", "--at", "LS = 3, HS = 1", "--json"});
  ASSERT_EQ(spaced.code, kExitOk) << spaced.err;
  EXPECT_EQ(nlohmann::json::parse(spaced.out)["position"]["HS"], 1.0);
}

TEST_F(CatalogueCli, RankCandidatesCarryPositionExtrapolationAndReasons) {
  const Result r = Invoke({"rank", "--json", "--top", "10", "--max-extrapolation", "1"});
  ASSERT_EQ(r.code, kExitOk) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  int optimized = 0;
  for (const auto& c : j["candidates"]) {
    for (const char* key : {"position", "setting", "extrapolated_fraction", "interpolation_error_pct", "feasible"}) {
      EXPECT_TRUE(c.contains(key)) << key;
    }
    if (!c["feasible"].get<bool>()) {
      EXPECT_TRUE(c.contains("infeasible_reason"));
    }
    if (!c["optimized"].get<bool>()) continue;
    ++optimized;
    EXPECT_FALSE(c["adjuster_extrapolation"].get<bool>());
    const double ls = c["position"]["LS"].get<double>(), hs = c["position"]["HS"].get<double>();
    EXPECT_EQ(ls, std::round(ls));                                                   // whole clicks
    EXPECT_NEAR(10.0 * hs, std::round(10.0 * hs), 1e-9);                             // tenths of a turn
    EXPECT_EQ(c["setting"].get<std::string>().rfind("LS ", 0), 0u) << c["setting"];  // LS first, as Öhlins writes it
    EXPECT_TRUE(c.contains("continuous_position"));
  }
  EXPECT_EQ(optimized, 2);
  // The default limit: the Öhlins charts end at 0.254 m/s, and ISO D at
  // 10 m/s drives even the stiffest setting past that 20 % of the time.
  const auto d = nlohmann::json::parse(Invoke({"rank", "--json", "--top", "1"}).out);
  for (const auto& c : d["candidates"]) {
    if (c["extrapolated_fraction"].get<double>() > 0.05) {
      EXPECT_FALSE(c["feasible"].get<bool>()) << c["setting"];
    }
  }
  EXPECT_EQ(Invoke({"rank", "--max-extrapolation", "1.5"}).code, kExitUsageError);
}

// Queries open the catalogue read-only: an installed read-only catalogue (and
// a user's WAL catalogue in a read-only folder) can be queried, and only
// writes need write access. Run as a user without write access: as root
// (CI), a forked child drops to nobody first, since root writes anywhere.
TEST_F(CatalogueCli, AReadOnlyCatalogueCanBeQueried) {
  const fs::path ro = dir_ / "ro";
  fs::create_directories(ro);
  const std::string shipped = (ro / "shipped.sqlite").string(), mine = (ro / "mine.sqlite").string();
  catalogue::BuildCatalogueFile(std::string(DAMPSEL_SOURCE_DIR) + "/db/catalogue.json",
                                shipped);                         // as the build makes it
  ASSERT_EQ(Invoke({"db", "init", "--db", mine}).code, kExitOk);  // WAL, as every user catalogue
  for (const char* s : {"-wal", "-shm"}) fs::remove(mine + s);
  for (const auto& f : {shipped, mine})
    fs::permissions(f, fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read);
  fs::permissions(ro, fs::perms::owner_read | fs::perms::owner_exec | fs::perms::group_read | fs::perms::group_exec |
                          fs::perms::others_read | fs::perms::others_exec);
  fs::permissions(dir_, fs::perms::others_exec | fs::perms::others_read, fs::perm_options::add);
  const std::string curves = Write("w.csv", "velocity_mps,force_N\n-0.1,-100\n0.1,120\n");
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    if (geteuid() == 0 && (setgid(65534) != 0 || setuid(65534) != 0)) _exit(90);
    int failures = 0;
    for (const auto& db : {shipped, mine}) {
      failures += Invoke({"list", "--db", db}).code != kExitOk;
      failures += Invoke({"show", "1", "--db", db, "--json"}).code != kExitOk;
    }
    // A rank run is kept only where it can be written; it says so.
    const Result rank = Invoke({"rank", "--db", mine, "--top", "1"});
    failures += rank.code != kExitOk || rank.out.find("Not stored: ") == std::string::npos;
    const Result write =
        Invoke({"import", "curves", curves, "--db", mine, "--make", "A", "--model", "B", "--setting", "s"});
    failures += write.code == kExitOk;  // must be refused
    _exit(failures);
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << "queries of a read-only catalogue failed (90: could not drop to nobody)";
  fs::permissions(ro, fs::perms::owner_all, fs::perm_options::add);
}

// A setting with one branch is not ranked; the run names it (the damper was left out without a word), and a
// catalogue of such settings alone says which they are.
TEST_F(CatalogueCli, RankSaysWhichSettingsItLeftOutForAMissingBranch) {
  const std::string half = Write("half.csv", "velocity_mps,force_N\n-0.3,-600\n-0.1,-250\n-0.05,-150\n");
  ASSERT_EQ(Invoke({"import", "curves", half, "--db", db_, "--make", "Half", "--model", "One", "--setting", "s"}).code,
            kExitOk);
  const Result none = Invoke({"rank", "--db", db_, "--kind", "user"});
  EXPECT_EQ(none.code, kExitUsageError);
  EXPECT_NE(none.err.find("the catalogue has no complete curve to rank: Half One (1) setting 's': no rebound branch "
                          "(import the other branch's file with the same --setting to complete it)"),
            std::string::npos)
      << none.err;
  const std::string whole = Write("whole.csv", "velocity_mps,force_N\n-0.3,-600\n-0.1,-250\n0.1,300\n0.3,700\n");
  ASSERT_EQ(
      Invoke({"import", "curves", whole, "--db", db_, "--make", "Whole", "--model", "Two", "--setting", "s"}).code,
      kExitOk);
  const Result text = Invoke({"rank", "--db", db_, "--kind", "user", "--top", "1"});
  ASSERT_EQ(text.code, kExitOk) << text.err;
  EXPECT_NE(text.out.find("Not ranked, one branch only: Half One (1) setting 's': no rebound branch"),
            std::string::npos)
      << text.out;
  const Result json = Invoke({"rank", "--db", db_, "--kind", "user", "--top", "1", "--json"});
  ASSERT_EQ(json.code, kExitOk) << json.err;
  EXPECT_EQ(nlohmann::json::parse(json.out).at("inputs").at("left_out"),
            nlohmann::json::array({"Half One (1) setting 's': no rebound branch"}));
  // The stored run keeps it.
  const Result again = Invoke({"runs", "--db", db_, "--show", "2"});
  ASSERT_EQ(again.code, kExitOk) << again.err;
  EXPECT_NE(again.out.find("Not ranked, one branch only: Half One (1)"), std::string::npos) << again.out;
  // An adjustable damper whose settings form no model is ranked at them alone, and the run says why.
  const std::string twin = Write("twin.json", R"({"format": "dampsel-curves/1",
    "damper": {"make": "Acme", "model": "Twin", "kind": "user",
               "adjusters": [{"name": "LS", "unit": "clicks", "meaning": "bleed"}]},
    "settings": [
      {"label": "a", "adjusters": {"LS": 1},
       "compression": [[-0.3, -600], [-0.1, -250]], "rebound": [[0.1, 300], [0.3, 700]]},
      {"label": "b", "adjusters": {"LS": 1},
       "compression": [[-0.3, -500], [-0.1, -200]], "rebound": [[0.1, 250], [0.3, 600]]}]})");
  ASSERT_EQ(Invoke({"import", "curves", twin, "--db", db_}).code, kExitOk);
  const Result twins = Invoke({"rank", "--db", db_, "--kind", "user", "--top", "1", "--json"});
  ASSERT_EQ(twins.code, kExitOk) << twins.err;
  EXPECT_EQ(nlohmann::json::parse(twins.out).at("inputs").at("settings_only"),
            nlohmann::json::array({"Acme Twin (3): settings 'a' and 'b' are at the same position (LS 1): two curves "
                                   "where the model has room for one"}));
}

TEST_F(CatalogueCli, WrongDatabaseFilesAreNamed) {
  const std::string text = Write("notes.txt", "this is not a database, it is a text file of more than a few bytes\n");
  const Result r = Invoke({"list", "--db", text});
  EXPECT_EQ(r.code, kExitUsageError);
  EXPECT_NE(r.err.find("'" + text + "' is not a dampsel catalogue"), std::string::npos) << r.err;
  // A catalogue from a newer dampsel.
  ASSERT_EQ(Invoke({"db", "init", "--db", db_}).code, kExitOk);
  catalogue::Database::OpenRaw(db_, false).Exec("PRAGMA user_version = 99");
  const Result newer = Invoke({"list", "--db", db_});
  EXPECT_EQ(newer.code, kExitUsageError);
  EXPECT_NE(newer.err.find("newer than this dampsel"), std::string::npos) << newer.err;
  const Result check = Invoke({"db", "check", "--db", db_});
  EXPECT_EQ(check.code, kExitRuntimeError);
  EXPECT_NE(check.out.find("newer than this dampsel"), std::string::npos) << check.out;
  const Result check_json = Invoke({"db", "check", "--db", db_, "--json"});
  EXPECT_EQ(check_json.code, kExitRuntimeError);
  EXPECT_NE(check_json.out.find("\"schema_version\":99,\"latest_schema_version\":"), std::string::npos)
      << check_json.out;
  EXPECT_NE(check_json.out.find("\"ok\":false"), std::string::npos) << check_json.out;
}

// A workbook, a database or a Latin-1 export given where a text file
// belongs: each reader names the file, the line and what the bytes are, and
// an import leaves the catalogue as it was (the messages echoed the raw bytes
// and stopped at the first NUL).
TEST_F(CatalogueCli, EveryFileReaderRefusesBinaryAndNonUtf8Files) {
  ASSERT_EQ(Invoke({"db", "init", "--db", db_}).code, kExitOk);
  const std::string before = ContentHash();
  static constexpr char kZip[] = "PK\x03\x04\x14\x00\x06\x00\x08\x00[Content_Types].xml";
  const std::string xlsx = Write("book.xlsx", std::string(kZip, sizeof kZip - 1));
  const std::string latin1 = Write("latin1.csv", "t_s,acc_mps2\n0,0.1\n0.01,0.2 \xB5m\n");
  const std::string zip_kind = "book.xlsx:1: not a text file: it is a ZIP archive, as an .xlsx or .ods workbook is";
  const std::string latin1_byte = "latin1.csv:3: byte 10 (0xB5) is not UTF-8";
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"import", "curves", xlsx, "--make", "A", "--model", "B", "--db", db_}, zip_kind},
      {{"import", "curves", latin1, "--make", "A", "--model", "B", "--db", db_}, latin1_byte},
      {{"import", "dyno", xlsx, "--make", "A", "--model", "B", "--db", db_}, zip_kind},
      {{"import", "rig", db_, "--db", db_}, "mine.sqlite:1: not a text file: it is an SQLite database"},
      {{"comfort", latin1}, latin1_byte},
      {{"comfort", xlsx}, zip_kind},
      {{"ride", "--linear-damping", "1000", "--road", "file:" + xlsx}, zip_kind},
      {{"ride", "--linear-damping", "1000", "--vehicle", xlsx}, zip_kind},
      {{"rank", "--job", latin1}, latin1_byte},
      {{"rank", "--scenarios", xlsx}, zip_kind},
  };
  for (const auto& [args, words] : cases) {
    const Result r = Invoke(args);
    EXPECT_EQ(r.code, kExitUsageError) << args[0] << " " << args[1] << ": " << r.err;
    EXPECT_NE(r.err.find(words), std::string::npos) << args[0] << " " << args[1] << ": " << r.err;
    EXPECT_EQ(FirstNonTextByte(r.err.substr(0, r.err.size() - 1)), 0u) << r.err;  // one line, and text
  }
  EXPECT_EQ(ContentHash(), before);
}

// Names and labels reach the catalogue from arguments and from JSON escapes
// as well as from text lines: a control character or a byte outside UTF-8
// in one was stored, garbled every table, and made every later JSON output
// of the catalogue fail ("invalid UTF-8 byte").
TEST_F(CatalogueCli, NamesThatAreNotTextAreRefusedBeforeTheyAreStored) {
  ASSERT_EQ(Invoke({"db", "init", "--db", db_}).code, kExitOk);
  const std::string before = ContentHash();
  const std::string csv = Write("two.csv", "0.1,100\n0.2,200\n0.1,-80\n0.2,-150\n");
  const Result arg = Invoke({"import", "curves", csv, "--make", "Ac\xFFme", "--model", "R", "--setting", "s",
                             "--velocity-unit", "m/s", "--force-unit", "N", "--db", db_});
  EXPECT_EQ(arg.code, kExitUsageError);
  EXPECT_EQ(arg.err,
            "dampsel: error: argument 5 (after --make): byte 3 (0xFF) is not UTF-8; arguments must be UTF-8 text "
            "without control characters\n");
  const Result tab = Invoke({"list", "--make", "Ac\tme", "--db", db_});
  EXPECT_EQ(tab.code, kExitUsageError);
  EXPECT_NE(tab.err.find("argument 3 (after --make): byte 3 (0x09) is a control character"), std::string::npos)
      << tab.err;
  auto json = [](const std::string& make, const std::string& label, const std::string& adjuster) {
    return R"({"format": "dampsel-curves/1", "damper": {"make": ")" + make +
           R"(", "model": "R1", "adjustable": true, "kind": "dyno_measurement"}, "settings": [{"label": ")" + label +
           R"(", "adjusters": {")" + adjuster +
           R"(": 3}, "compression": [[-0.1, -300], [-0.05, -200]], "rebound": [[0.05, 250], [0.1, 400]]}]})";
  };
  const std::vector<std::pair<std::string, std::string>> cases = {
      {json("Ac\\u0000me", "3", "clicks"), "make.json: damper make: byte 3 (0x00) is a control character"},
      {json("Acme", "3\\n4", "clicks"), "make.json: a setting label: byte 2 (0x0A) is a control character"},
      {json("Acme", "3", "cl\\u001bicks"),
       "make.json: an adjuster name of setting '3': byte 3 (0x1B) is a control character"},
  };
  for (const auto& [text, words] : cases) {
    const Result r = Invoke({"import", "curves", Write("make.json", text), "--db", db_});
    EXPECT_EQ(r.code, kExitUsageError) << text;
    EXPECT_NE(r.err.find(words), std::string::npos) << r.err;
  }
  EXPECT_EQ(ContentHash(), before);
  const Result clean = Invoke({"import", "curves", Write("make.json", json("Acme", "3", "clicks")), "--db", db_});
  EXPECT_EQ(clean.code, kExitOk) << clean.err;
}

// A name that a dampsel before 2026-12-17 stored without checking it (the
// imports refuse one now, above): db check names the row and the byte, and a
// JSON output that would carry it says so and where to look, instead of
// nlohmann's bare "invalid UTF-8 byte".
TEST_F(CatalogueCli, DbCheckFindsTextStoredBeforeNamesWereChecked) {
  ASSERT_EQ(Invoke({"db", "init", "--db", db_}).code, kExitOk);
  ASSERT_EQ(Invoke({"import", "curves", Write("good.json", kGoodJson), "--db", db_}).code, kExitOk);
  std::string damper, setting;
  {
    catalogue::Database db = catalogue::Database::Open(db_);
    catalogue::Statement q = db.Prepare(
        "SELECT d.id, s.id FROM damper d JOIN setting s ON s.damper_id = d.id "
        "WHERE d.make = 'Acme'");
    ASSERT_TRUE(q.Step());
    damper = std::to_string(q.ColumnInt(0));
    setting = std::to_string(q.ColumnInt(1));
    db.Exec("UPDATE damper SET make = CAST(X'41FF6D65' AS TEXT), notes = 'two' || char(10) || 'lines' WHERE id = " +
            damper);
    db.Exec("UPDATE setting SET label = '3' || char(10) || '4' WHERE id = " + setting);
  }
  const Result check = Invoke({"db", "check", "--db", db_});
  EXPECT_EQ(check.code, kExitRuntimeError);
  EXPECT_NE(check.out.find("stored text: 2 values that are not text\n  damper id=" + damper +
                           ", make: byte 2 (0xFF) is not UTF-8\n  setting id=" + setting +
                           ", label: byte 2 (0x0A) is a control character\n"),
            std::string::npos)
      << check.out;  // the notes' line feed is text
  const Result check_json = Invoke({"db", "check", "--db", db_, "--json"});
  EXPECT_EQ(check_json.code, kExitRuntimeError);
  EXPECT_EQ(nlohmann::json::parse(check_json.out).at("text_violations").size(), 2u) << check_json.out;
  const Result list = Invoke({"list", "--db", db_, "--json"});
  EXPECT_EQ(list.code, kExitRuntimeError);
  EXPECT_EQ(list.out, "");
  EXPECT_NE(list.err.find("invalid UTF-8 byte"), std::string::npos) << list.err;
  EXPECT_NE(list.err.find("dampsel db check --db FILE finds it"), std::string::npos) << list.err;
  EXPECT_EQ(Invoke({"db", "delete", "damper", damper, "--db", db_, "--yes"}).code, kExitOk);
  EXPECT_EQ(Invoke({"db", "check", "--db", db_}).code, kExitOk);
}

TEST_F(CatalogueCli, ImportThenReimportIsDetectedByHash) {
  const std::string f = Write("acme.json", kGoodJson);
  const Result first = Invoke({"import", "curves", f, "--db", db_});
  ASSERT_EQ(first.code, kExitOk) << first.err;
  EXPECT_NE(first.out.find("added 1 setting, 2 branches, 4 points"), std::string::npos) << first.out;
  const std::string before = ContentHash();
  const Result again = Invoke({"import", "curves", f, "--db", db_});
  EXPECT_EQ(again.code, kExitOk);
  EXPECT_NE(again.out.find("already imported"), std::string::npos) << again.out;
  EXPECT_EQ(ContentHash(), before);
  const Result shown = Invoke({"list", "--db", db_, "--json"});
  EXPECT_NE(shown.out.find("\"make\":\"Acme\""), std::string::npos) << shown.out;
}

// The same bytes asked for differently (another damper or label, another
// unit) said "already imported; nothing changed" with exit 0, and the
// earlier import stood: a unit fixed on the second try was never applied.
// They are refused, naming both and what to delete; asked the same way,
// they are still "already imported".
TEST_F(CatalogueCli, ReimportAskedDifferentlyIsRefused) {
  const std::string f = Write("plain.csv", "velocity_mps,force_N\n-0.2,-190\n-0.1,-110\n0.1,180\n0.2,300\n");
  const std::vector<std::string> base = {"import", "curves", f, "--db", db_, "--make", "Acme", "--model", "P"};
  auto with = [&base](std::vector<std::string> more) {
    std::vector<std::string> args = base;
    args.insert(args.end(), more.begin(), more.end());
    return args;
  };
  ASSERT_EQ(Invoke(with({"--setting", "s1", "--velocity-unit", "m/s"})).code, kExitOk);
  const std::string before = ContentHash();
  // The same unit in another spelling is the same import (stored as typed, "mps" and "m/s" differed).
  for (const char* same : {"m/s", "M/S", "mps"}) {
    EXPECT_NE(Invoke(with({"--setting", "s1", "--velocity-unit", same})).out.find("already imported"),
              std::string::npos)
        << same;
  }
  EXPECT_EQ(ContentHash(), before);
  for (const auto& [more, words] : std::vector<std::pair<std::vector<std::string>, std::string>>{
           {{"--setting", "s2"}, "this import asks for Acme P / s2; format=auto positive_velocity=extension."},
           {{"--setting", "s1", "--velocity-unit", "mm/s"}, "asks for Acme P / s1; format=auto velocity_unit=mm/s"},
           {{"--setting", "s1", "--dry-run", "--positive-velocity", "compression"}, "positive_velocity=compression"}}) {
    const Result r = Invoke(with(more));
    EXPECT_EQ(r.code, kExitUsageError) << words;
    EXPECT_NE(r.err.find("plain.csv: these bytes were imported before (import #"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(": Acme P / s1; format=auto velocity_unit=m/s positive_velocity=extension), and"),
              std::string::npos)
        << r.err;
    EXPECT_NE(r.err.find(words), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("first delete setting "), std::string::npos) << r.err;
    EXPECT_EQ(ContentHash(), before);
  }
}

// Issue 13: when file 2 of 3 fails, the message says exactly what was
// committed (file 1, in its own transaction) and what was not (2 and 3).
// A JSON file's own damper name wins over --make and --model (as
// schemas/curve-files.md says); the flags given were dropped without a word.
TEST_F(CatalogueCli, AFlagTheFileOverridesIsSaid) {
  const std::string file = Write("named.json",
                                 R"({"format": "dampsel-curves/1", "damper": {"make": "Acme", "model": "R1"},
          "settings": [{"label": "s", "compression": [[-0.1, -100]], "rebound": [[0.1, 80]]}]})");
  const Result r = Invoke({"import", "curves", file, "--db", db_, "--make", "Other", "--model", "R1", "--dry-run"});
  ASSERT_EQ(r.code, kExitOk) << r.err;
  EXPECT_NE(r.out.find("(Acme R1)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("note: --make 'Other' not used: the file names its own, 'Acme', which wins"), std::string::npos)
      << r.out;
  EXPECT_EQ(r.out.find("--model"), std::string::npos) << r.out;  // the same name: nothing to say
}

TEST_F(CatalogueCli, MultiFileImportSaysWhatWasCommittedAndWhatNot) {
  const std::string a = Write("a.csv", "velocity_mps,force_N\n-0.1,-100\n0.1,120\n");
  const std::string b = Write("b.csv", "velocity_mps,force_N\n-0.1,-100\n0.1,oops\n");
  const std::string c = Write("c.csv", "velocity_mps,force_N\n-0.2,-150\n0.2,170\n");
  const Result r =
      Invoke({"import", "curves", a, b, c, "--db", db_, "--make", "Acme", "--model", "L", "--setting", "s"});
  EXPECT_NE(r.code, kExitOk);
  EXPECT_NE(r.err.find(b + ":3"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("committed before the failure: " + a + "\n"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("not imported: " + b + ", " + c), std::string::npos) << r.err;
  catalogue::Database db = catalogue::Database::Open(db_);
  EXPECT_EQ(catalogue::ListDampers(db).size(), 1u);  // a.csv's damper, and nothing of b or c
}

// Issue 13: an import can be undone, with its dependants, after a
// confirmation; the file can then be imported again (its SHA-256 is freed).
// Options that changed nothing are refused, naming the one they need or exclude.
TEST_F(CatalogueCli, OptionsThatWouldBeIgnoredAreRefused) {
  const Result both = Invoke({"show", "1", "--setting", "0-0", "--at", "LS=1,HS=0.9"});
  EXPECT_EQ(both.code, kExitUsageError);
  EXPECT_NE(both.err.find("--setting excludes --at"), std::string::npos) << both.err;
  const std::string f = Write("acme.json", kGoodJson);
  const Result labels = Invoke({"import", "curves", f, "--label-adjusters", "LS,HS", "--db", db_});
  EXPECT_EQ(labels.code, kExitUsageError);
  EXPECT_NE(labels.err.find("--label-adjusters requires --adjustable"), std::string::npos) << labels.err;
  EXPECT_FALSE(std::filesystem::exists(db_));  // refused before the catalogue was opened
}

TEST_F(CatalogueCli, DeleteUndoesAnImportAfterConfirmation) {
  const std::string f = Write("acme.json", kGoodJson);
  ASSERT_EQ(Invoke({"import", "curves", f, "--db", db_}).code, kExitOk);
  const std::string before = ContentHash();
  const Result ask = Invoke({"db", "delete", "damper", "1", "--db", db_});
  EXPECT_EQ(ask.code, kExitOk);  // a preview is what was asked for, not an error
  EXPECT_NE(ask.out.find("Would delete damper 1 (Acme"), std::string::npos) << ask.out;
  EXPECT_NE(ask.out.find("with 4 curve points"), std::string::npos) << ask.out;
  EXPECT_NE(ask.out.find("Nothing deleted: add --yes"), std::string::npos) << ask.out;
  EXPECT_EQ(ContentHash(), before);
  const Result none = Invoke({"db", "delete", "setting", "99", "--db", db_, "--yes"});
  EXPECT_EQ(none.code, kExitUsageError);
  EXPECT_NE(none.err.find("no setting with id 99"), std::string::npos) << none.err;
  EXPECT_EQ(ContentHash(), before);
  const Result done = Invoke({"db", "delete", "damper", "1", "--db", db_, "--yes"});
  ASSERT_EQ(done.code, kExitOk) << done.err;
  EXPECT_NE(done.out.find("1 import record (" + f + "; importable again)"), std::string::npos) << done.out;
  {
    catalogue::Database db = catalogue::Database::Open(db_);
    EXPECT_TRUE(catalogue::ListDampers(db).empty());
    EXPECT_TRUE(catalogue::CheckDatabase(db).ok());
  }
  const Result again = Invoke({"import", "curves", f, "--db", db_});
  ASSERT_EQ(again.code, kExitOk) << again.err;
  EXPECT_NE(again.out.find("added 1 setting,"), std::string::npos) << again.out;
  EXPECT_NE(Invoke({"db", "delete", "rank-run", "1", "--db", db_, "--yes"}).err.find("no rank run with id 1"),
            std::string::npos);
}

// Issue 13: an imported curve is fitted on import, as the shipped ones are
// (bilinear and digressive, per branch of three or more points).
TEST_F(CatalogueCli, ImportedCurvesAreFittedLikeTheShippedOnes) {
  const std::string f =
      Write("fit.csv", "velocity_mps,force_N\n-0.3,-700\n-0.1,-450\n-0.05,-300\n0.05,200\n0.1,350\n0.3,600\n");
  const Result r = Invoke({"import", "curves", f, "--db", db_, "--make", "Acme", "--model", "F", "--setting", "s"});
  ASSERT_EQ(r.code, kExitOk) << r.err;
  EXPECT_NE(r.out.find("; 4 parametric fits (Ceres)"), std::string::npos) << r.out;
  catalogue::Database db = catalogue::Database::Open(db_);
  const auto fits = catalogue::LoadFits(db, catalogue::ListDampers(db)[0].id);
  ASSERT_EQ(fits.size(), 4u);
  for (const auto& fit : fits)
    EXPECT_LT(fit.rms_residual_N, 0.1 * 700.0) << fit.model << ' ' << fit.branch;  // 10 % of the force
}

TEST_F(CatalogueCli, OneFilePerBranchCompletesASetting) {
  const std::string c = Write("c.csv", "velocity_inps,force_lbf\n-10,-50\n-5,-30\n");
  const std::string r = Write("r.csv", "velocity_inps,force_lbf\n5,40\n10,70\n");
  for (const auto& f : {c, r}) {
    const Result res =
        Invoke({"import", "curves", f, "--db", db_, "--make", "Acme", "--model", "L", "--setting", "std"});
    ASSERT_EQ(res.code, kExitOk) << res.err;
  }
  catalogue::Database db = catalogue::Database::Open(db_);
  const auto settings = catalogue::LoadSettings(db, catalogue::ListDampers(db)[0].id);
  ASSERT_EQ(settings.size(), 1u);
  EXPECT_TRUE(settings[0].complete());
  EXPECT_NEAR(settings[0].rebound.speed_mps[0], 0.127, 1e-12);
  // Deleting the setting frees both files' import records, the completing
  // one's too (schema 7), so both import again.
  const Result del = Invoke({"db", "delete", "setting", std::to_string(settings[0].id.value), "--db", db_, "--yes"});
  ASSERT_EQ(del.code, kExitOk) << del.err;
  EXPECT_NE(del.out.find("with 2 import records ("), std::string::npos) << del.out;
  EXPECT_NE(del.out.find("r.csv; importable again)"), std::string::npos) << del.out;
  for (const auto& f : {c, r}) {
    const Result res =
        Invoke({"import", "curves", f, "--db", db_, "--make", "Acme", "--model", "L", "--setting", "std"});
    EXPECT_EQ(res.code, kExitOk) << res.err;
  }
}

TEST_F(CatalogueCli, EveryBadInputLeavesTheDatabaseUnchanged) {
  ASSERT_EQ(Invoke({"import", "curves", Write("acme.json", kGoodJson), "--db", db_}).code, kExitOk);
  const std::string before = ContentHash();
  struct Case {
    std::string name, text;
    std::vector<std::string> extra;
    std::string words;
  };
  const std::vector<Case> cases = {
      {"nonnumeric.csv",
       "10, 50\n20, abc\n",
       {"--velocity-unit", "mm/s"},
       "nonnumeric.csv:2:2: column 'force': 'abc' is not a number"},
      {"nan.csv", "10, 50\n20, NaN\n", {"--velocity-unit", "mm/s"}, "nan.csv:2:2:"},
      {"sign.csv",
       "(a) V-C,(a) C,(a) V-R,(a) R\n10,50,10,-40\n20,90,20,45\n",
       {"--velocity-unit", "mm/s"},
       "sign.csv:3:4:"},
      {"order.csv",
       "10, 50\n5, 60\n",
       {"--velocity-unit", "mm/s"},
       "order.csv:2:1: setting 's' compression: velocities are not increasing"},
      {"dup.csv", "10, 50\n10, 60\n", {"--velocity-unit", "mm/s", "--repair", "sort"}, "duplicate velocity"},
      {"empty.csv",
       "(a) V-C,(a) C,(a) V-R,(a) R\n10,50,,\n",
       {"--velocity-unit", "mm/s"},
       "the rebound branch is empty"},
      {"units.csv", "254, 716\n", {}, "units.csv:1:1: setting 's' compression: speed 254 m/s is impossible"},
      {"format.csv", "10, 50\n", {"--format", "wide"}, "is not in format wide"},
      {"format.csv",
       "10, 50\n",
       {"--format", "xlsx"},
       "--format: 'xlsx' is not a curve format (auto, two-column, wide, long, json, chrono-json, adams-dpr, "
       "chrono-models-csv)"},
      // Issue 13: files from other tools get a hint, and a huge cell is not echoed whole.
      {"semicolon.csv",
       "velocity_mps;force_N\n-0,1;-100\n",
       {},
       "semicolon.csv:1: long format needs a velocity column and a force column in the header, got "
       "'velocity_mps;force_N'; the fields look separated by semicolons"},
      {"comma.csv", "velocity_mps,force_N\n-0.1,-100,5\n", {}, "found 3 (a decimal comma, as in 0,5, splits"},
      {"huge.csv",
       "10, 50\n20, " + std::string(5000000, '7') + "x\n",
       {"--velocity-unit", "mm/s"},
       "huge.csv:2:2: column 'force': '7777777777"},
      // The second setting clashes with the stored one: the first must roll back too.
      {"clash.json",
       R"({"format": "dampsel-curves/1", "damper": {"make": "Acme", "model": "R1"}, "settings": [
          {"label": "4", "compression": [[-0.1, -310]], "rebound": [[0.1, 410]]},
          {"label": "3", "compression": [[-0.1, -300]], "rebound": [[0.1, 400]]}]})",
       {},
       "setting '3' of Acme R1 already has a compression branch"},
  };
  for (const Case& c : cases) {
    std::vector<std::string> args = {"import",  "curves", Write(c.name, c.text), "--db", db_, "--make", "Acme",
                                     "--model", "R1",     "--setting",           "s"};
    args.insert(args.end(), c.extra.begin(), c.extra.end());
    const Result r = Invoke(args);
    EXPECT_EQ(r.code, kExitUsageError) << c.name << ": " << r.out;
    EXPECT_NE(r.err.find(c.words), std::string::npos) << c.name << ": " << r.err.substr(0, 400);
    EXPECT_LT(r.err.size(), 400u) << c.name;  // no cell echoed whole
    EXPECT_EQ(ContentHash(), before) << c.name;
  }
}

TEST_F(CatalogueCli, DynoImportAndItsBadInputs) {
  std::string run = "time_s,displacement_mm,force_N\n";
  for (int i = 0; i < 3000; ++i) {
    const double t = i / 300.0, w = 2.0 * 3.14159265358979 * 1.0;
    const double x = 19.0 * std::sin(w * t), v = 0.019 * w * std::cos(w * t);
    run += ToText(t, 10) + "," + ToText(x, 10) + "," + ToText((v < 0 ? 1500 : 900) * v, 10) + "\n";
  }
  const std::string good = Write("run.csv", run);
  const Result dry = Invoke({"import", "dyno", good, "--db", db_, "--make", "Acme", "--model", "D", "--adjuster",
                             "clicks=4", "--dry-run", "--json"});
  ASSERT_EQ(dry.code, kExitOk) << dry.err;
  const nlohmann::json file = nlohmann::json::parse(dry.out).at("files").at(0);
  EXPECT_EQ(file.at("outcome"), "dry_run") << dry.out;
  const int cycles = file.at("dyno").at("cycles").get<int>();  // 10 s at 1 Hz, less the ends the processing drops
  EXPECT_GE(cycles, 8) << dry.out;
  EXPECT_LE(cycles, 10) << dry.out;
  EXPECT_NEAR(file.at("dyno").at("peak_speed_mps").get<double>(), 0.019 * 2.0 * 3.14159265358979, 0.01) << dry.out;
  EXPECT_EQ(file.at("notes"), nlohmann::json::array()) << dry.out;  // its force rises with speed on both branches
  // More bins than the run can fill: the points it gives are said ("251+251 binned points" for 100000 did not).
  const Result fine = Invoke(
      {"import", "dyno", good, "--db", db_, "--make", "Acme", "--model", "D", "--bins", "5000", "--dry-run", "--json"});
  ASSERT_EQ(fine.code, kExitOk) << fine.err;
  const nlohmann::json fine_notes = nlohmann::json::parse(fine.out).at("files").at(0).at("notes");
  ASSERT_EQ(fine_notes.size(), 2u) << fine.out;
  EXPECT_EQ(fine_notes[0].get<std::string>().rfind("setting 'run' compression: ", 0), 0u) << fine_notes;
  EXPECT_NE(fine_notes[0].get<std::string>().find(" of the 5000 speed bins give a point"), std::string::npos)
      << fine_notes;
  // A valve that gives way: the force falls past 0.08 m/s, which the binned curve keeps and the import says.
  std::string blow_off = "time_s,displacement_mm,force_N\n";
  for (int i = 0; i < 3000; ++i) {
    const double t = i / 300.0, w = 2.0 * 3.14159265358979 * 1.0;
    const double x = 19.0 * std::sin(w * t), v = 0.019 * w * std::cos(w * t), s = std::abs(v);
    const double f = (s < 0.08 ? 2000.0 * s : 160.0 - 3000.0 * (s - 0.08)) * (v < 0 ? -1 : 1);
    blow_off += ToText(t, 10) + "," + ToText(x, 10) + "," + ToText(f, 10) + "\n";
  }
  const Result falls = Invoke(
      {"import", "dyno", Write("falls.csv", blow_off), "--db", db_, "--make", "Acme", "--model", "D", "--dry-run"});
  ASSERT_EQ(falls.code, kExitOk) << falls.err;
  EXPECT_NE(falls.out.find("note: setting 'falls' compression: the force falls as the speed rises in"),
            std::string::npos)
      << falls.out;
  EXPECT_NE(falls.out.find("note: setting 'falls' rebound: the force falls as the speed rises in"), std::string::npos)
      << falls.out;
  const Result r =
      Invoke({"import", "dyno", good, "--db", db_, "--make", "Acme", "--model", "D", "--adjuster", "clicks=4"});
  ASSERT_EQ(r.code, kExitOk) << r.err;
  EXPECT_NE(r.out.find("added setting 'run'"), std::string::npos) << r.out;
  const std::string before = ContentHash();
  // The good run with a comment line and its 11th sample a third of an interval late.
  std::string jitter = "# rig 2\n" + run;
  std::size_t at = jitter.find('\n', jitter.find('\n') + 1);
  for (int k = 0; k < 10; ++k) at = jitter.find('\n', at + 1);
  jitter.replace(at + 1, jitter.find(',', at) - at - 1, ToText(10.0 / 300.0 + 1.0 / 900.0, 10));
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"nocol.csv", "time_s,stroke,force_N\n0,1,2\n"},
      {"nounit.csv", "time_s,position,force_N\n0,1,2\n"},
      {"volts.csv", "time_s,Displacement (V),force_N\n0,1,2\n"},
      {"none.csv", "a;b;c\n0;1;2\n"},
      {"cell.csv", "time_s,displacement_mm,force_N\n0,1,2\n0.1,abc,3\n"},
      {"time.csv", "time_s,displacement_mm,force_N\n0,1,2\n0,1,3\n"},
      {"extra.csv", "time_s,displacement_mm,force_N\n0,1,2\n0.1,1,2,7\n"},
      {"jitter.csv", jitter},
  };
  // The literals split across lines are one message each.
  // NOLINTBEGIN(bugprone-suspicious-missing-comma)
  const std::vector<std::string> words = {
      "nocol.csv:1: no displacement column",
      "nounit.csv:1: column 'position' names no unit; give --displacement-unit (m, mm, cm, in, km)",
      // A raw channel beside the measured one is passed over; alone, its unit is refused.
      "volts.csv:1: column 'Displacement (V)': its unit 'V' is not a length unit dampsel knows (m, mm, cm, in, km); "
      "name "
      "the channel in one of them (--displacement-column) or give --displacement-unit",
      "none.csv:1: no time column (Timestamp, time_s, t); give --time-column; no displacement column; give "
      "--displacement-column; no force column; give --force-column; the fields look separated by semicolons",
      "cell.csv:3:2: column 'displacement_mm': 'abc'", "time.csv:3:1: time does not increase",
      "extra.csv:3: 4 fields, the header has 3",
      // A rule the processing checks is named at the file's line (it said "at sample 11", no line).
      "jitter.csv:13: dyno: sample interval 0.00444444 s at sample 11 deviates from the median 0.00333333 s"};
  // NOLINTEND(bugprone-suspicious-missing-comma)
  for (std::size_t i = 0; i < bad.size(); ++i) {
    const Result b =
        Invoke({"import", "dyno", Write(bad[i].first, bad[i].second), "--db", db_, "--make", "Acme", "--model", "D"});
    EXPECT_EQ(b.code, kExitUsageError);
    EXPECT_NE(b.err.find(words[i]), std::string::npos) << b.err;
    EXPECT_EQ(ContentHash(), before);
  }
  const Result psi =
      Invoke({"import", "dyno", good, "--db", db_, "--make", "Acme", "--model", "D", "--gas-pressure-psi", "-50"});
  EXPECT_EQ(psi.code, kExitUsageError);
  EXPECT_NE(psi.err.find("--gas-pressure-psi: '-50' must be > 0"), std::string::npos) << psi.err;
  const Result furlong =
      Invoke({"import", "dyno", good, "--db", db_, "--make", "Acme", "--model", "D", "--displacement-unit", "furlong"});
  EXPECT_EQ(furlong.code, kExitUsageError);
  EXPECT_NE(furlong.err.find(
                "--displacement-unit: 'furlong' is not a length unit dampsel knows; give one of m, mm, cm, in, km"),
            std::string::npos)
      << furlong.err;
  // An adjuster given twice, in one --adjuster or in two, is refused (the second was dropped).
  for (const std::vector<std::string>& twice :
       {std::vector<std::string>{"--adjuster", "clicks=4,clicks=5"},
        std::vector<std::string>{"--adjuster", "clicks=4", "--adjuster", "clicks=5"}}) {
    std::vector<std::string> args = {"import", "dyno", good, "--db", db_, "--make", "Acme", "--model", "D"};
    args.insert(args.end(), twice.begin(), twice.end());
    const Result b = Invoke(args);
    EXPECT_EQ(b.code, kExitUsageError);
    EXPECT_NE(b.err.find("--adjuster: clicks is given twice"), std::string::npos) << b.err;
    EXPECT_EQ(ContentHash(), before);
  }
  // A list option must not take the file that follows it for an adjuster name.
  const Result names = Invoke({"import", "curves", "--label-adjusters", "LS,HS",
                               Write("ab.csv", "velocity_mps,force_N\n-0.1,-100\n0.1,120\n"), "--db", db_, "--make",
                               "Acme", "--model", "E", "--setting", "1-2", "--adjustable", "--dry-run"});
  EXPECT_EQ(names.code, kExitOk) << names.err;
  // A label part that is not a finite number is no adjuster value (std::stod read "nan-2" as LS = NaN).
  const Result nan_label =
      Invoke({"import", "curves", "--label-adjusters", "LS,HS", (dir_ / "ab.csv").string(), "--db", db_, "--make",
              "Acme", "--model", "E", "--setting", "nan-2", "--adjustable", "--dry-run"});
  EXPECT_EQ(nan_label.code, kExitUsageError);
  EXPECT_NE(nan_label.err.find("setting label 'nan-2': 'nan' is not a value of adjuster LS"), std::string::npos)
      << nan_label.err;
  const Result again = Invoke({"import", "dyno", good, "--db", db_, "--make", "Acme", "--model", "D"});
  EXPECT_NE(again.out.find("already imported"), std::string::npos);
  EXPECT_EQ(ContentHash(), before);
  // A unit flag reads the same bytes differently: it said "already imported" and kept the forces in newtons.
  const Result lbf =
      Invoke({"import", "dyno", good, "--db", db_, "--make", "Acme", "--model", "D", "--force-unit", "LB"});
  EXPECT_EQ(lbf.code, kExitUsageError);
  EXPECT_NE(lbf.err.find("force=force_N), and this import asks for Acme D / run; "), std::string::npos) << lbf.err;
  EXPECT_NE(lbf.err.find("force=force_N force_unit=lbf. Nothing was written"), std::string::npos) << lbf.err;
  EXPECT_EQ(ContentHash(), before);
  const Result other = Invoke({"import", "dyno", good, "--db", db_, "--make", "Acme", "--model", "D2"});
  EXPECT_EQ(other.code, kExitUsageError);
  EXPECT_NE(other.err.find("this import asks for Acme D2 / "), std::string::npos) << other.err;
  EXPECT_EQ(ContentHash(), before);
}

// --db naming a directory, or a new file in a directory that does not exist:
// named as such, exit 2 (SQLite's "disk I/O error" or "unable to open
// database file" with exit 1 before; a dry run into the missing directory
// passed).
TEST_F(CatalogueCli, ADbPathThatCannotBeACatalogueIsNamed) {
  const std::string curves = Write("acme.json", kGoodJson), dir = dir_.string();
  const std::string missing = (dir_ / "no" / "such.sqlite").string();
  const std::string is_dir = "--db: '" + dir + "' is a directory; give the catalogue's file";
  const std::string no_dir =
      "--db: cannot create '" + missing + "': its directory '" + (dir_ / "no").string() + "' does not exist";
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"import", "curves", curves, "--db", dir}, is_dir},
      {{"list", "--db", dir}, is_dir},
      {{"db", "check", "--db", dir}, is_dir},
      {{"db", "init", "--db", dir}, is_dir},
      {{"import", "curves", curves, "--db", missing}, no_dir},
      {{"import", "curves", curves, "--db", missing, "--dry-run"}, no_dir},
      {{"db", "init", "--db", missing}, no_dir},
      {{"db", "check", "--db", missing}, "--db: no catalogue at '" + missing + "'"}};
  for (const auto& [args, words] : cases) {
    const Result r = Invoke(args);
    EXPECT_EQ(r.code, kExitUsageError) << args[0] << " " << args[1];
    EXPECT_NE(r.err.find(words), std::string::npos) << r.err;
  }
  EXPECT_FALSE(fs::exists(dir_ / "no"));
}

// A catalogue with damaged pages takes no writes (it did: exit 0).
TEST_F(CatalogueCli, ADamagedCatalogueTakesNoWrites) {
  ASSERT_EQ(Invoke({"db", "init", "--db", db_}).code, kExitOk);
  for (const char* s : {"-wal", "-shm"}) ASSERT_FALSE(fs::exists(db_ + s)) << "db init leaves no WAL to checkpoint";
  const auto size = fs::file_size(db_);
  ASSERT_GT(size, 40000u);
  {
    std::fstream f(db_, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(static_cast<std::streamoff>(size / 2));
    const std::string garbage(8192, '\x5a');
    f.write(garbage.data(), static_cast<std::streamsize>(garbage.size()));
  }
  std::stringstream before;
  before << std::ifstream(db_, std::ios::binary).rdbuf();
  const Result r = Invoke({"import", "curves", Write("acme.json", kGoodJson), "--db", db_});
  EXPECT_EQ(r.code, kExitUsageError) << r.out;
  EXPECT_NE(r.err.find("fails SQLite's quick_check"), std::string::npos) << r.err;
  std::stringstream after;
  after << std::ifstream(db_, std::ios::binary).rdbuf();
  EXPECT_TRUE(before.str() == after.str()) << "the damaged file was written";
}

// db check on a file SQLite cannot open said "SQLite exec failed: file is
// not a database [PRAGMA journal_mode = WAL]"; it names what the file is.
TEST_F(CatalogueCli, DbCheckNamesAFileItCannotOpen) {
  ASSERT_EQ(Invoke({"db", "init", "--db", db_}).code, kExitOk);
  std::string head(1024, '\0');
  std::ifstream(db_, std::ios::binary).read(head.data(), static_cast<std::streamsize>(head.size()));
  const std::string cut = (dir_ / "cut.sqlite").string();
  std::ofstream(cut, std::ios::binary) << head;  // its first page only
  const Result damaged = Invoke({"db", "check", "--db", cut});
  EXPECT_EQ(damaged.code, kExitRuntimeError);
  EXPECT_NE(
      damaged.err.find("--db: '" + cut + "' is damaged: SQLite cannot open it (database disk image is malformed)"),
      std::string::npos)
      << damaged.err;
  const Result text = Invoke({"db", "check", "--db", Write("notes.sqlite", "not a database\n")});
  EXPECT_EQ(text.code, kExitUsageError);
  EXPECT_NE(text.err.find("is not a dampsel catalogue (not an SQLite database)"), std::string::npos) << text.err;
}

TEST_F(CatalogueCli, DryRunWritesNothingAndTheShippedCatalogueIsNotWritten) {
  const Result dry = Invoke({"import", "curves", Write("acme.json", kGoodJson), "--db", db_, "--dry-run"});
  ASSERT_EQ(dry.code, kExitOk) << dry.err;
  EXPECT_NE(dry.out.find("dry run, would add 1 setting, "), std::string::npos) << dry.out;
  EXPECT_FALSE(fs::exists(db_)) << "a dry run created the catalogue";
  ASSERT_EQ(Invoke({"db", "init", "--db", db_}).code, kExitOk);
  ASSERT_EQ(Invoke({"import", "curves", Write("acme2.json", kGoodJson), "--db", db_, "--dry-run"}).code, kExitOk);
  EXPECT_TRUE(Invoke({"list", "--db", db_, "--csv"}).out.find("Acme") == std::string::npos);
  const Result shipped = Invoke({"import", "curves", Write("b.json", kGoodJson), "--db", DefaultCatalogue()});
  EXPECT_EQ(shipped.code, kExitUsageError);
  EXPECT_NE(shipped.err.find("is rebuilt from db/ by the build"), std::string::npos) << shipped.err;
}

// export writes a setting in each exchange format; importing it into a new
// catalogue and exporting again gives the same points.
TEST(ExportCli, RoundTripsThroughEveryFormat) {
  const fs::path dir = fs::temp_directory_path() / "dampsel_export_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  for (const std::string format : {"chrono-json", "adams-dpr", "csv"}) {
    const std::string file = (dir / ("hf." + format)).string(), db = (dir / (format + ".sqlite")).string();
    const Result e = Invoke({"export", "3", "--setting", "hf", "--format", format, "--output", file});
    ASSERT_EQ(e.code, kExitOk) << e.err;
    const Result i =
        Invoke({"import", "curves", file, "--setting", "hf", "--make", "Chrono", "--model", "FED", "--db", db});
    ASSERT_EQ(i.code, kExitOk) << i.err;
    const Result again = Invoke({"export", "1", "--setting", "hf", "--format", "csv", "--db", db});
    const Result first = Invoke({"export", "3", "--setting", "hf", "--format", "csv"});
    ASSERT_EQ(again.code, kExitOk) << again.err;
    const auto points = [](const std::string& text) { return text.substr(text.find("velocity_mps,force_N")); };
    EXPECT_EQ(points(again.out), points(first.out)) << format;
  }
  const Result both = Invoke({"export", "1", "--setting", "0-4.3", "--at", "LS=3,HS=4.3", "--format", "csv"});
  EXPECT_EQ(both.code, kExitUsageError);
  EXPECT_NE(both.err.find("--setting and --at: give one"), std::string::npos) << both.err;
  // A setting the damper does not have is named, with the ones it has (export and show alike).
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"export", "3", "--setting", "c12", "--format", "csv"},
        std::vector<std::string>{"show", "3", "--setting", "c12"}}) {
    const Result wrong = Invoke(args);
    EXPECT_EQ(wrong.code, kExitUsageError);
    EXPECT_NE(wrong.err.find("--setting: damper 3 has no setting 'c12' (its settings: "), std::string::npos)
        << wrong.err;
    EXPECT_NE(wrong.err.find("hf"), std::string::npos) << wrong.err;
  }
  // A path that cannot be written is the user's to correct: exit 2, as for --html (it was 1).
  const Result nowhere = Invoke({"export", "3", "--setting", "hf", "--format", "csv", "--output", dir.string()});
  EXPECT_EQ(nowhere.code, kExitUsageError);
  EXPECT_NE(nowhere.err.find("--output: '" + dir.string() + "' is a directory; give a file name"), std::string::npos)
      << nowhere.err;
  const Result at = Invoke({"export", "1", "--at", "LS=3,HS=4.3", "--format", "adams-dpr"});
  ASSERT_EQ(at.code, kExitOk) << at.err;
  EXPECT_NE(at.out.find(" LENGTH  =  'mm'"), std::string::npos) << at.out;
  EXPECT_NE(at.out.find("at LS 3 / HS 4.3"), std::string::npos) << at.out;
  fs::remove_all(dir);
}

// --format json (dampsel-curves/1) carries the damper's record, so that
// import curves takes it back with no flag: the same settings, points and
// adjusters (units, steps, softer directions), so the same curve at a
// position. A position is exported as what it is: not a measurement.
TEST(ExportCli, JsonCarriesTheWholeDamperAndImportsWithoutFlags) {
  const fs::path dir = fs::temp_directory_path() / "dampsel_export_json_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string file = (dir / "d1.json").string(), db = (dir / "copy.sqlite").string();
  const Result e = Invoke({"export", "1", "--format", "json", "--output", file});
  ASSERT_EQ(e.code, kExitOk) << e.err;
  EXPECT_NE(e.out.find("(11 settings, 6105 points)"), std::string::npos) << e.out;
  const Result i = Invoke({"import", "curves", file, "--db", db});
  ASSERT_EQ(i.code, kExitOk) << i.err;
  const auto shown = [](const std::vector<std::string>& args) {
    const Result r = Invoke(args);
    EXPECT_EQ(r.code, kExitOk) << r.err;
    return nlohmann::json::parse(r.out);
  };
  const nlohmann::json original = shown({"show", "1", "--json"}), copy = shown({"show", "1", "--json", "--db", db});
  EXPECT_EQ(copy["make"], original["make"]);
  EXPECT_EQ(copy["valving"], original["valving"]);
  EXPECT_EQ(copy["kind"], original["kind"]);
  EXPECT_EQ(copy["licence"], original["licence"]);
  EXPECT_EQ(copy["adjusters"], original["adjusters"]);  // units, steps, softer, measured values
  ASSERT_EQ(copy["settings"].size(), original["settings"].size());
  for (std::size_t k = 0; k < copy["settings"].size(); ++k) {
    for (const char* key : {"label", "adjusters", "compression", "rebound"})
      EXPECT_EQ(copy["settings"][k][key], original["settings"][k][key]) << k << " " << key;
  }
  // The provenance of the original goes along in the notes.
  EXPECT_NE(copy["notes"].get<std::string>().find("orion-miller/University-of-Guelph-Projects @ "), std::string::npos);
  const std::vector<std::string> at = {"show", "1", "--at", "LS=3,HS=2", "--json"};
  std::vector<std::string> at_copy = at;
  at_copy.insert(at_copy.end(), {"--db", db});
  EXPECT_EQ(shown(at_copy)["points"], shown(at)["points"]);

  // One position: kind user, and the notes say it is the adjuster model's.
  const Result position = Invoke({"export", "1", "--at", "LS=3,HS=2", "--format", "json"});
  ASSERT_EQ(position.code, kExitOk) << position.err;
  const nlohmann::json p = nlohmann::json::parse(position.out);
  EXPECT_EQ(p["damper"]["kind"], "user");
  EXPECT_EQ(p["damper"]["notes"].get<std::string>().rfind("dampsel's adjuster model at LS 3 / HS 2.0", 0), 0u);
  ASSERT_EQ(p["settings"].size(), 1u);
  EXPECT_EQ(p["settings"][0]["label"], "LS 3 / HS 2.0");
  EXPECT_EQ(p["settings"][0]["adjusters"], (nlohmann::json{{"HS", 2.0}, {"LS", 3.0}}));
  // A file whose declared adjusters differ from the damper it lands in is refused, naming both.
  std::string other = position.out;
  other.replace(other.find("\"clicks\""), 8, "\"turns\"");
  const std::string other_file = (dir / "other.json").string();
  std::ofstream(other_file) << other;
  const Result clash = Invoke({"import", "curves", other_file, "--db", db});
  EXPECT_EQ(clash.code, kExitUsageError);
  EXPECT_NE(clash.err.find("is already in the catalogue with other adjusters (LS, HS) than the file declares (LS, "
                           "HS); import it under another model, or delete the stored one first"),
            std::string::npos)
      << clash.err;
  EXPECT_EQ(shown({"show", "1", "--json", "--db", db})["settings"].size(), 11u);  // nothing written
  // A setting may set only the adjusters its damper declares, and declared adjusters make it adjustable.
  auto acme = [&](const std::string& damper, const std::string& setting_adjusters) {
    const std::string path = (dir / "acme.json").string();
    std::ofstream(path) << R"({"format": "dampsel-curves/1", "damper": {"make": "Acme", "model": "R1", )" << damper
                        << R"(, "adjusters": [{"name": "LS", "unit": "clicks", "meaning": "from closed"}]},
      "settings": [{"label": "3", "adjusters": )"
                        << setting_adjusters << R"(, "rebound": [[0.05, 250], [0.1, 400]]}]})";
    return Invoke({"import", "curves", path, "--db", db, "--dry-run"});
  };
  const Result undeclared = acme(R"("kind": "user")", R"({"LS": 3, "HS": 1})");
  EXPECT_EQ(undeclared.code, kExitUsageError);
  EXPECT_NE(undeclared.err.find("setting '3' sets adjuster 'HS', which the file's damper does not declare (it "
                                "declares LS)"),
            std::string::npos)
      << undeclared.err;
  const Result fixed = acme(R"("adjustable": false)", R"({"LS": 3})");
  EXPECT_EQ(fixed.code, kExitUsageError);
  EXPECT_NE(fixed.err.find("damper Acme R1 declares adjusters (LS) but is not adjustable"), std::string::npos)
      << fixed.err;
  EXPECT_EQ(acme(R"("kind": "user")", R"({"LS": 3})").code, kExitOk);
  // A setting of one branch is exported as it is stored (the other formats need both).
  const std::string half = (dir / "half.json").string();
  std::ofstream(half) << R"({"format": "dampsel-curves/1", "damper": {"make": "Acme", "model": "Half"},
    "settings": [{"label": "a", "rebound": [[0.05, 250], [0.1, 400]]}]})";
  ASSERT_EQ(Invoke({"import", "curves", half, "--db", db}).code, kExitOk);
  const Result half_out = Invoke({"export", "2", "--setting", "a", "--format", "json", "--db", db});
  ASSERT_EQ(half_out.code, kExitOk) << half_out.err;
  const nlohmann::json h = nlohmann::json::parse(half_out.out);
  EXPECT_EQ(h["settings"][0]["rebound"], (nlohmann::json{{0.05, 250.0}, {0.1, 400.0}}));
  EXPECT_FALSE(h["settings"][0].contains("compression"));
  fs::remove_all(dir);
}

TEST(ListCli, FiltersByKindAndShowsTheLicence) {
  const Result r = Invoke({"list", "--kind", "vehicle_model", "--json"});
  ASSERT_EQ(r.code, kExitOk) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["dampers"].size(), 27u);  // FED-Alpha, seven Chrono JSON files and 19 rows of Chrono's damping laws
  for (const auto& d : j["dampers"]) EXPECT_EQ(d["licence"].get<std::string>().rfind("BSD-3-Clause", 0), 0u) << d;
  const Result text = Invoke({"list"});
  EXPECT_NE(text.out.find("licence"), std::string::npos);
  EXPECT_NE(text.out.find("BSD-3-Clause"), std::string::npos);
  const Result bad = Invoke({"rank", "--kind", "dyno"});
  EXPECT_EQ(bad.code, kExitUsageError);
  EXPECT_NE(bad.err.find("--kind: 'dyno' is not a kind"), std::string::npos) << bad.err;
}

}  // namespace
}  // namespace dampsel::cli
