// import rig → fit → match from the command line, on a record the ride
// command generates and on a hand-written file in another layout, and every
// bad record rejected with its line and the catalogue left unchanged.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "cli/common.h"
#include "invoke.h"

namespace dampsel::cli {
namespace {

namespace fs = std::filesystem;
using testing::Invoke;
using testing::Result;

class RigCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("dampsel_rig_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    db_ = (dir_ / "mine.sqlite").string();
    ASSERT_EQ(Invoke({"db", "init", "--db", db_}).code, kExitOk);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string Path(const std::string& name) const { return (dir_ / name).string(); }
  std::string Write(const std::string& name, const std::string& text) const {
    std::ofstream(Path(name)) << text;
    return Path(name);
  }
  std::string ContentHash() const { return testing::ContentHash(db_, Path("dump.txt")); }
  // A good record of n samples at 1 kHz: a 2 Hz sine through K = 15000, B = 1000.
  static std::string Record(int n = 500, const std::string& header = "t_s,zr_m,rel_m,force_N,acc_mps2") {
    std::string s = "# sample_rate_hz=1000\n# vehicle=test\n" + header + "\n";
    for (int k = 0; k < n; ++k) {
      const double t = 0.001 * k, w = 2.0 * M_PI * 2.0, x = 0.01 * std::sin(w * t), v = 0.01 * w * std::cos(w * t);
      s += ToText(t, 10) + ",0," + ToText(x, 12) + "," + ToText(15000.0 * x + 1000.0 * v, 12) + ",0\n";
    }
    return s;
  }
  fs::path dir_;
  std::string db_;
};

TEST_F(RigCli, GeneratedRecordImportFitMatch) {
  const std::string rec = Path("ride.csv");
  ASSERT_EQ(Invoke({"ride", "--linear-damping", "1500", "--duration", "30", "--record", rec, "--noise", "0.01"}).code,
            kExitOk);
  const Result imp = Invoke({"import", "rig", rec, "--db", db_, "--name", "test ride"});
  ASSERT_EQ(imp.code, kExitOk) << imp.err;
  EXPECT_NE(imp.out.find("Imported rig run 1 'test ride': 30001 samples at 1000 Hz"), std::string::npos) << imp.out;
  const Result asym = Invoke({"fit", "1", "--db", db_, "--json"});
  EXPECT_NE(asym.out.find("\"compression_damping_Nspm_stderr\":"), std::string::npos) << asym.out;
  EXPECT_NE(asym.out.find("\"rebound_damping_Nspm\":"), std::string::npos);
  const Result fit = Invoke({"fit", "test ride", "--db", db_, "--model", "linear", "--json"});
  ASSERT_EQ(fit.code, kExitOk) << fit.err;
  for (const char* key : {"\"stiffness_Npm\":", "\"stiffness_Npm_stderr\":", "\"damping_Nspm\":",
                          "\"damping_Nspm_stderr\":", "\"cost\":", "\"termination\":\"CONVERGENCE\""}) {
    EXPECT_NE(fit.out.find(key), std::string::npos) << key << " in " << fit.out;
  }
  const auto b = fit.out.find("\"damping_Nspm\":");
  EXPECT_NEAR(std::stod(fit.out.substr(b + 15)), 1500.0, 30.0);
  const Result runs = Invoke({"runs", "--db", db_});
  EXPECT_NE(runs.out.find("test ride"), std::string::npos) << runs.out;
  EXPECT_NE(runs.out.find("30001"), std::string::npos) << runs.out;
  const Result match = Invoke({"match", "1", "--db", db_, "--top", "3"});
  ASSERT_EQ(match.code, kExitOk) << match.err;
  // Without --model, the model of the latest usable fit (it matched on asymmetric after `fit --model linear`).
  EXPECT_EQ(match.out.rfind("Rig run 1 'test ride': linear reference (", 0), 0u) << match.out;
  EXPECT_NE(match.out.find("\nmodel: that of fit 2, the run's latest usable fit (--model takes another)\n"),
            std::string::npos)
      << match.out;
  EXPECT_NE(match.out.find("distance: r.m.s. over the record's velocity distribution"), std::string::npos) << match.out;
  EXPECT_NE(match.out.find("\n1 "), std::string::npos) << match.out;
  const Result mj = Invoke({"match", "1", "--db", db_, "--top", "3", "--json"});
  EXPECT_NE(mj.out.find("\"candidates\":[{\"rank\":1,\"damper_id\":"), std::string::npos) << mj.out;
  EXPECT_EQ(mj.out.rfind("{\"model_source\":\"stored_fit\",\"model_fit_id\":2,", 0), 0u) << mj.out;
  const Result given = Invoke({"match", "1", "--db", db_, "--top", "1", "--model", "asymmetric", "--json"});
  EXPECT_EQ(given.out.rfind("{\"model_source\":\"option\",\"model_fit_id\":null,", 0), 0u) << given.out;
  EXPECT_NE(given.out.find("\"model\":\"asymmetric\""), std::string::npos) << given.out;
  // The run in a catalogue that import rig started empty: what to do, and where (it said "import curves first").
  const std::string bare = Path("bare.sqlite");
  ASSERT_EQ(Invoke({"import", "rig", rec, "--db", bare}).code, kExitOk);
  ASSERT_EQ(Invoke({"fit", "1", "--db", bare}).code, kExitOk);
  const Result none = Invoke({"match", "1", "--db", bare});
  EXPECT_EQ(none.code, kExitUsageError);
  EXPECT_NE(none.err.find(bare + " holds no damper to match the fit against: import curves or dyno runs into it, or "
                                 "import the rig run into your own copy of the shipped catalogue (dampsel db init"),
            std::string::npos)
      << none.err;
  // db delete takes the run with its channels and its two stored fits.
  const Result ask = Invoke({"db", "delete", "rig-run", "1", "--db", db_});
  EXPECT_NE(ask.out.find("Would delete rig run 1 ('test ride')\n  with 5 channels\n  with 2 fits\n"), std::string::npos)
      << ask.out;
  const Result ask_json = Invoke({"db", "delete", "rig-run", "1", "--db", db_, "--json"});
  EXPECT_EQ(ask_json.code, kExitOk);  // a preview
  EXPECT_NE(ask_json.out.find("\"deleted\":false,\"what\":\"rig run 1 ('test ride')\",\"dependants\":[\"5 channels\""),
            std::string::npos)
      << ask_json.out;
  // By name too, as fit and match take a run ("'test ride' is not the id of a damper, setting or run").
  const Result by_name = Invoke({"db", "delete", "rig-run", "test ride", "--db", db_});
  EXPECT_NE(by_name.out.find("Would delete rig run 1 ('test ride')"), std::string::npos) << by_name.err;
  const Result unknown = Invoke({"db", "delete", "rig-run", "no such ride", "--db", db_});
  EXPECT_EQ(unknown.code, kExitUsageError);
  EXPECT_NE(unknown.err.find("db delete: no rig run 'no such ride' (see dampsel runs)"), std::string::npos)
      << unknown.err;
  const Result deleted = Invoke({"db", "delete", "rig-run", "test ride", "--db", db_, "--yes", "--json"});
  ASSERT_EQ(deleted.code, kExitOk) << deleted.err;
  EXPECT_NE(deleted.out.find("\"deleted\":true"), std::string::npos) << deleted.out;
  EXPECT_EQ(Invoke({"runs", "--db", db_}).out.find("test ride"), std::string::npos);
}

// A fit that explains nothing is a failure verdict, not "CONVERGENCE": here
// the load cell logged another test (a 7 Hz force against a 2 Hz deflection).
TEST_F(RigCli, AFitThatDoesNotFitIsReportedUnusable) {
  std::string s = "# sample_rate_hz=1000\nt_s,zr_m,rel_m,force_N,acc_mps2\n";
  for (int k = 0; k < 4000; ++k) {
    const double t = 0.001 * k;
    s += ToText(t, 10) + ",0," + ToText(0.01 * std::sin(2.0 * M_PI * 2.0 * t), 12) + "," +
         ToText(300.0 * std::sin(2.0 * M_PI * 7.0 * t + 1.0), 12) + ",0\n";
  }
  ASSERT_EQ(Invoke({"import", "rig", Write("other.csv", s), "--db", db_}).code, kExitOk);
  const Result fit = Invoke({"fit", "other", "--db", db_, "--json"});
  EXPECT_EQ(fit.code, kExitRuntimeError) << fit.out;
  EXPECT_NE(fit.out.find("\"usable\":false"), std::string::npos) << fit.out;
  EXPECT_NE(fit.out.find("\"unusable_reason\":\"the reference does not fit the record"), std::string::npos) << fit.out;
  const Result text = Invoke({"fit", "other", "--db", db_});
  EXPECT_NE(text.out.find("NOT USABLE: "), std::string::npos) << text.out;
  const Result match = Invoke({"match", "other", "--db", db_});
  EXPECT_EQ(match.code, kExitRuntimeError);
  EXPECT_NE(match.err.find("nothing to match"), std::string::npos) << match.err;
  // A record that fits: match states its verdict either way.
  ASSERT_EQ(Invoke({"import", "rig", Write("good.csv", Record(2000)), "--db", db_}).code, kExitOk);
  const Result unfitted = Invoke({"match", "good", "--db", db_, "--top", "1"});
  EXPECT_NE(unfitted.out.find("\nmodel: asymmetric, the default: the run has no usable fit (dampsel fit stores one"),
            std::string::npos)
      << unfitted.out;
  EXPECT_EQ(Invoke({"fit", "good", "--db", db_}).code, kExitOk);
  const Result m = Invoke({"match", "good", "--db", db_, "--json"});
  ASSERT_EQ(m.code, kExitOk) << m.err;
  EXPECT_NE(m.out.find("\"matched\":"), std::string::npos) << m.out;
}

// A load cell wired the other way round: the fit says that the negated force
// fits and how to import it; and a solve that fails is reported, not also
// logged raw by Ceres on stderr (unless -v).
TEST_F(RigCli, AForceOfTheOppositeSignIsNamedAsSuch) {
  std::string flipped = "# sample_rate_hz=1000\nt_s,zr_m,rel_m,force_N,acc_mps2\n";
  for (int k = 0; k < 2000; ++k) {  // Record(2000) with the force negated
    const double t = 0.001 * k, w = 2.0 * M_PI * 2.0, x = 0.01 * std::sin(w * t), v = 0.01 * w * std::cos(w * t);
    flipped += ToText(t, 10) + ",0," + ToText(x, 12) + "," + ToText(-(15000.0 * x + 1000.0 * v), 12) + ",0\n";
  }
  ASSERT_EQ(Invoke({"import", "rig", Write("flipped.csv", flipped), "--db", db_}).code, kExitOk);
  for (const char* model : {"linear", "asymmetric", "bilinear"}) {
    ::testing::internal::CaptureStderr();
    const Result fit = Invoke({"fit", "flipped", "--model", model, "--db", db_, "--json"});
    const std::string logged = ::testing::internal::GetCapturedStderr();
    EXPECT_EQ(fit.code, kExitRuntimeError) << model << fit.out;
    EXPECT_NE(fit.out.find("with its force negated the record fits (deflection error "), std::string::npos)
        << model << fit.out;
    EXPECT_NE(fit.out.find("import it again with --column force_N=-SOURCE"), std::string::npos) << fit.out;
    EXPECT_EQ(logged.find("Terminating"), std::string::npos) << model << logged;
  }
  // -v lets it through: the bilinear solve above is one that Ceres logs as an error.
  ::testing::internal::CaptureStderr();
  Invoke({"-v", "fit", "flipped", "--model", "bilinear", "--db", db_});
  EXPECT_NE(::testing::internal::GetCapturedStderr().find("Terminating: "), std::string::npos);
  // The same bytes are imported once; the refusal says how to import them another way.
  const std::vector<std::string> again = {
      "import", "rig", Path("flipped.csv"), "--name", "fixed", "--column", "force_N=-force_N", "--db", db_};
  const Result refused = Invoke(again);
  EXPECT_EQ(refused.code, kExitUsageError);
  EXPECT_NE(refused.err.find("is already in the catalogue as run 1 ('flipped'); to import it again (another "
                             "--column mapping, say), delete that run first: dampsel db delete rig-run 1 --yes"),
            std::string::npos)
      << refused.err;
  ASSERT_EQ(Invoke({"db", "delete", "rig-run", "1", "--yes", "--db", db_}).code, kExitOk);
  ASSERT_EQ(Invoke(again).code, kExitOk);
  EXPECT_EQ(Invoke({"fit", "fixed", "--db", db_}).code, kExitOk);
}

// Another layout: deflection in mm positive in compression, force in kN,
// time in ms, an extra channel, through --column.
TEST_F(RigCli, ColumnMappingAndExtraChannels) {
  std::string s = "# a hand-written record\ntime,road,stroke,load,acc_mps2,temp_C\n";
  for (int k = 0; k < 2000; ++k) {
    const double t = 0.001 * k, w = 2.0 * M_PI * 1.5, x = 0.01 * std::sin(w * t), v = 0.01 * w * std::cos(w * t);
    s += ToText(1e3 * t, 10) + ",0," + ToText(-1e3 * x, 12) + "," + ToText((15000.0 * x + 900.0 * v) / 1e3, 12) +
         ",0,40\n";
  }
  const std::string file = Write("other.csv", s);
  const Result imp = Invoke({"import", "rig", file, "--db", db_, "--column", "t_s=time:ms", "--column", "zr_m=road:m",
                             "--column", "rel_m=-stroke:mm", "--column", "force_N=load:kN", "--json"});
  ASSERT_EQ(imp.code, kExitOk) << imp.err;
  EXPECT_NE(imp.out.find("\"extra_channels\":[\"temp_C\"]"), std::string::npos) << imp.out;
  EXPECT_NE(imp.out.find("\"notes\":[]"), std::string::npos) << imp.out;
  // The unit in a name is read; one given against it is said, in the text as in the JSON.
  std::string named = s;
  named.replace(named.find("time,road,stroke,load"), 21, "time_ms,road,stroke_mm,load_kN");
  const Result by_name =
      Invoke({"import", "rig", Write("named.csv", named), "--db", db_, "--column", "t_s=time_ms", "--column",
              "zr_m=road:m", "--column", "rel_m=-stroke_mm", "--column", "force_N=load_kN:N", "--name", "named"});
  ASSERT_EQ(by_name.code, kExitOk) << by_name.err;
  EXPECT_NE(by_name.out.find("note: column 'load_kN' is read in N (--column force_N=load_kN:N), not in the kN its name "
                             "ends in"),
            std::string::npos)
      << by_name.out;
  const Result fit = Invoke({"fit", "other", "--db", db_, "--model", "linear", "--json"});
  ASSERT_EQ(fit.code, kExitOk) << fit.err;
  const auto b = fit.out.find("\"damping_Nspm\":");
  EXPECT_NEAR(std::stod(fit.out.substr(b + 15)), 900.0, 9.0) << fit.out;
  const auto k = fit.out.find("\"stiffness_Npm\":");
  EXPECT_NEAR(std::stod(fit.out.substr(k + 16)), 15000.0, 150.0) << fit.out;
}

TEST_F(RigCli, EveryBadRecordIsRejectedWithItsLineAndTheCatalogueUnchanged) {
  ASSERT_EQ(Invoke({"import", "rig", Write("good.csv", Record()), "--db", db_}).code, kExitOk);
  const std::string before = ContentHash();
  std::string dup = Record(), back = Record(), nan = Record(), jitter = Record(), ragged = Record();
  // Lines: 1–2 metadata, 3 header, sample k on line k + 4.
  auto replace_line = [](std::string& text, int line, const std::string& with) {
    std::size_t pos = 0;
    for (int i = 1; i < line; ++i) pos = text.find('\n', pos) + 1;
    text.replace(pos, text.find('\n', pos) - pos, with);
  };
  replace_line(dup, 14, "0.009,0,0,0,0");   // sample 10 at the time of sample 9
  replace_line(back, 20, "0.001,0,0,0,0");  // time goes back
  replace_line(nan, 30, "0.026,0,NaN,0,0");
  replace_line(jitter, 40, "0.03605,0,0,0,0");  // 0.55 ms early: 55 % off
  replace_line(ragged, 50, "0.046,0,0,0");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {Write("nocol.csv", Record(500, "t_s,zr_m,rel_m,load,acc_mps2")), "nocol.csv:3: missing column 'force_N'"},
      {Write("mm.csv", Record(500, "t_s,zr_m,rel_mm,force_N,acc_mps2")),
       "mm.csv:3: missing column 'rel_m' ('rel_mm' is there: --column rel_m=rel_mm reads it)"},
      {Write("nocols.csv", Record(500, "t_s,zr_m,x,load,acc_mps2")),
       "nocols.csv:3: missing columns 'rel_m', 'force_N'; the header has: 't_s,zr_m,x,load,acc_mps2'"},
      {Write("dup.csv", dup),
       "dup.csv:14: time 0.009 s does not increase (previous sample 0.009 s): a duplicated time"},
      {Write("back.csv", back), "back.csv:20: time 0.001 s does not increase"},
      {Write("nan.csv", nan), "nan.csv:30: column 'rel_m': 'NaN' is not a finite number"},
      {Write("jitter.csv", jitter), "jitter.csv:40: sample interval"},
      {Write("ragged.csv", ragged), "ragged.csv:50: 4 fields, the header has 5"},
      {Write("short.csv", Record(50)), "50 samples, at least 100 needed"},
      {Write("rate.csv", "# sample_rate_hz=500\n" + Record().substr(Record().find('\n') + 1)),
       "metadata sample_rate_hz=500 does not match"},
      {Path("good.csv"), "this file is already in the catalogue as run 1"},
  };
  for (const auto& [file, words] : cases) {
    const Result r = Invoke({"import", "rig", file, "--db", db_, "--name", "x"});
    EXPECT_EQ(r.code, kExitUsageError) << file;
    EXPECT_NE(r.err.find(words), std::string::npos) << file << ": " << r.err;
    EXPECT_EQ(ContentHash(), before) << file;
  }
  const Result same_name = Invoke({"import", "rig", Write("other.csv", Record(600)), "--db", db_, "--name", "good"});
  EXPECT_EQ(same_name.code, kExitUsageError);
  EXPECT_NE(same_name.err.find("a run named 'good' is already in the catalogue as run 1"), std::string::npos)
      << same_name.err;
  EXPECT_EQ(ContentHash(), before);
  for (const auto& [args, words] : std::vector<std::pair<std::vector<std::string>, std::string>>{
           {{"import", "rig", Path("good.csv"), "--db", db_, "--column", "rel_m=x:furlong"},
            "unit 'furlong' is not one for rel_m"},
           {{"import", "rig", Path("good.csv"), "--db", db_, "--column", "speed=x"}, "'speed' is not one of"},
           {{"import", "rig", Path("good.csv"), "--db", db_, "--jitter-tolerance", "0.7"},
            "--jitter-tolerance: '0.7' must be in (0, 0.5)"},
           {{"fit", "nope", "--db", db_}, "no rig run 'nope'"},
           // Stored as given before: a name 'good ' beside 'good'.
           {{"import", "rig", Write("spaced.csv", Record(700)), "--db", db_, "--name", "good "},
            "--name: the run name: 'good ' begins or ends with a space"},
           {{"match", "7", "--db", db_}, "no rig run '7'"},
           {{"match", "good", "--db", db_, "--top", "0"}, "--top must be >= 1, got 0"},
           // A name of digits could not be found by name: `fit 3` is run id 3.
           {{"import", "rig", Write("3.csv", Record(800)), "--db", db_},
            "--name: the run name '3' is all digits, which fit and match would read as a run id"},
           // Beyond any id: "error: stoll", exit 1.
           {{"fit", "99999999999999999999", "--db", db_}, "no rig run '99999999999999999999'"}}) {
    const Result r = Invoke(args);
    EXPECT_EQ(r.code, kExitUsageError) << words;
    EXPECT_NE(r.err.find(words), std::string::npos) << r.err;
  }
}

// import rig --dry-run, as import curves and import dyno have it: every rule
// checked, the run's id said, nothing written; a catalogue not yet made is
// not created.
TEST_F(RigCli, ADryRunChecksEverythingAndWritesNothing) {
  const std::string rec = Write("good.csv", Record(700));
  const std::string before = ContentHash();
  const Result dry = Invoke({"import", "rig", rec, "--db", db_, "--dry-run"});
  ASSERT_EQ(dry.code, kExitOk) << dry.err;
  EXPECT_EQ(dry.out.rfind("Dry run, nothing written: would import rig run 1 'good': 700 samples", 0), 0u) << dry.out;
  EXPECT_EQ(dry.out.find("Next:"), std::string::npos) << dry.out;
  EXPECT_EQ(ContentHash(), before);
  const Result json = Invoke({"import", "rig", rec, "--db", db_, "--dry-run", "--json"});
  EXPECT_NE(json.out.find("\"outcome\":\"dry_run\""), std::string::npos) << json.out;
  const std::string fresh = Path("fresh.sqlite");
  EXPECT_EQ(Invoke({"import", "rig", rec, "--db", fresh, "--dry-run"}).code, kExitOk);
  EXPECT_FALSE(fs::exists(fresh));
  // The catalogue's own rules are checked too: a name already taken.
  ASSERT_EQ(Invoke({"import", "rig", rec, "--db", db_}).code, kExitOk);
  const std::string imported = ContentHash();
  const Result taken =
      Invoke({"import", "rig", Write("other.csv", Record(800)), "--db", db_, "--name", "good", "--dry-run"});
  EXPECT_EQ(taken.code, kExitUsageError);
  EXPECT_NE(taken.err.find("a run named 'good' is already in the catalogue as run 1"), std::string::npos) << taken.err;
  EXPECT_EQ(ContentHash(), imported);
}

}  // namespace
}  // namespace dampsel::cli
