#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli/app.h"
#include "cli/common.h"
#include "cli/emulate.h"
#include "cli/rank.h"
#include "cli/vehicle_options.h"
#include "invoke.h"
#include "rank/screening.h"
#include "report/emulate_output.h"

namespace dampsel::cli {
namespace {

using testing::Invoke;
using testing::Result;

TEST(RideCli, JsonHasTheDocumentedKeysForBothMethods) {
  for (const char* method : {"time", "exact"}) {
    const Result r = Invoke({"ride", "--damper", "2", "--setting", "0-4.3", "--road", "iso8608:B", "--speed", "25",
                             "--duration", "60", "--method", method, "--json"});
    ASSERT_EQ(r.code, kExitOk) << r.err;
    for (const char* key :
         {"\"aw_mps2\":", "\"vdv_mps175\":", "\"mtvv_mps2\":", "\"crest_factor\":", "\"comfort_label\":", "\"dlc\":",
          "\"liftoff_fraction\":", "\"rel_rms_m\":", "\"rel_peak_m\":"}) {
      EXPECT_NE(r.out.find(key), std::string::npos) << method << " " << key;
    }
    EXPECT_EQ(r.out.find("nan"), std::string::npos);
    // The random road's seed, so that the result can be drawn again; the exact method draws none.
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j.contains("seed"), std::string(method) == "time") << method;
    if (j.contains("seed")) {
      EXPECT_EQ(j.at("seed"), 1);
    }
  }
  const Result lin =
      Invoke({"ride", "--linear-damping", "1000", "--road", "bump:0.05,2", "--speed", "10", "--duration", "3"});
  ASSERT_EQ(lin.code, kExitOk) << lin.err;
  EXPECT_NE(lin.out.find("aw (Wk)"), std::string::npos);
  EXPECT_EQ(lin.out.find("seed"), std::string::npos) << lin.out;  // a bump is not drawn
  const Result seeded =
      Invoke({"ride", "--linear-damping", "1000", "--road", "iso8608:C", "--duration", "5", "--seed", "7"});
  ASSERT_EQ(seeded.code, kExitOk) << seeded.err;
  EXPECT_NE(seeded.out.find("on iso8608:C (seed 7) at 20 m/s"), std::string::npos) << seeded.out;
}

TEST(RideCli, EachBadInputGetsAClearError) {
  const std::string profile = (std::filesystem::temp_directory_path() / "dampsel_ride_profile.csv").string();
  struct Case {
    std::vector<std::string> args;
    std::string words;
  };
  const std::vector<Case> cases = {
      {{"ride", "--linear-damping", "1000", "--road", "iso8608:Q"},
       "--road iso8608:Q: ISO 8608 class must be A to H, got 'Q'"},
      {{"ride", "--linear-damping", "1000", "--speed", "0"}, "--speed: '0' must be > 0"},
      {{"ride", "--linear-damping", "1000", "--speed", "-5"}, "--speed: '-5' must be > 0"},
      // Each was taken: a negative spring ran, -1 meant the default lead-in,
      // and a noise without a record to put it on was ignored.
      {{"ride", "--linear-damping", "1000", "--stiffness", "-1"}, "--stiffness: '-1' must be > 0"},
      {{"ride", "--linear-damping", "1000", "--lead-in", "-1"}, "--lead-in: '-1' must be >= 0"},
      {{"ride", "--linear-damping", "1000", "--noise", "-0.5"}, "--noise: '-0.5' must be >= 0"},
      {{"ride", "--linear-damping", "1000", "--noise", "0.01"}, "--noise requires --record"},
      {{"rank", "--liftoff-max", "1"}, "--liftoff-max: '1' must be in (0, 1)"},
      {{"emulate", "--linear-damping", "1000", "--dt", "0"}, "--dt: '0' must be > 0"},
      {{"ride", "--linear-damping", "1000", "--band", "2,1"}, "empty band"},
      // A low end of 0 was called an empty band.
      {{"ride", "--linear-damping", "1000", "--band", "0,1"},
       "need 0 < low < high, got 0 to 1 cycle/m (the low end sets the longest wavelength, 1/low, so it must be above "
       "0)"},
      {{"ride", "--damper", "999"}, "--damper: no damper with id 999"},
      {{"ride", "--damper", "1"},
       "has several settings (0-0, 0-1, 0-2, 0-3, 0-4.3, 2-4.3, 4-4.3, 6-4.3, 10-4.3, 15-4.3, 25-4.3); choose one, or "
       "--at for an adjuster position"},
      // --at only for an adjustable damper (FED-Alpha's two are laws, not positions).
      {{"ride", "--damper", "3"}, "damper 3 has several settings (hf, lf); choose one\n"},
      {{"ride"}, "give exactly one of --damper ID and --linear-damping C"},
      // Each was ignored: --at won over --setting, and a linear damper took neither.
      {{"ride", "--damper", "1", "--setting", "0-4.3", "--at", "LS=1,HS=1"}, "--setting and --at: give one"},
      {{"emulate", "--damper", "1", "--setting", "0-4.3", "--at", "LS=1,HS=1"}, "--setting and --at: give one"},
      {{"ride", "--linear-damping", "1000", "--setting", "0-4.3"},
       "--setting goes with --damper ID: a linear damper has no settings"},
      {{"emulate", "--linear-damping", "1000", "--at", "LS=1"}, "--at goes with --damper ID"},
      {{"ride", "--linear-damping", "1000", "--road", "step:0.01", "--method", "exact"},
       "--method exact needs an ISO 8608 road"},
      {{"ride", "--linear-damping", "1000", "--road", "file:" + profile, "--speed", "10", "--duration", "1"},
       ":3: gap of 5 m"},
      {{"ride", "--linear-damping", "1000", "--road", "cobbles"}, "unknown road 'cobbles'"},
      // The lead-in leaves too little to rate ("ride metrics: the run is shorter than the lead-in", or aw of 10 ms).
      {{"ride", "--linear-damping", "1000", "--lead-in", "200"},
       "--lead-in: 200 s of lead-in in the --duration 120 s leave 0 s to rate; the metrics need at least 1 s"},
      {{"ride", "--linear-damping", "1000", "--lead-in", "119.99"}, "leave 0.01 s to rate"},
      {{"ride", "--linear-damping", "1000", "--road", "step:0.05", "--duration", "0.5"},
       "--duration: 0 s of lead-in in the --duration 0.5 s leave 0.5 s to rate; the metrics need at least 1 s"},
      {{"ride", "--linear-damping", "1000", "--band", "2.83,0.011"}, "--band: ISO 8608 band: need 0 < low < high"},
      {{"ride", "--linear-damping", "1000", "--band", "0.011x,2.83"},
       "--band: expected LOW,HIGH in cycle/m, got '0.011x,2.83'"},  // std::stod read 0.011
      // A negative seed was taken modulo 2^64.
      {{"ride", "--linear-damping", "1000", "--seed", "-1"}, "--seed: '-1' is negative; give a whole number >= 0"},
      {{"emulate", "--linear-damping", "1000", "--seed", " -3"}, "--seed: ' -3' is negative"},
  };
  std::ofstream(profile) << "distance_m,height_m\n0,0\n5,0.01\n10,0\n";
  for (const Case& c : cases) {
    const Result r = Invoke(c.args);
    EXPECT_EQ(r.code, kExitUsageError) << c.words << ": " << r.out;
    EXPECT_NE(r.err.find(c.words), std::string::npos) << r.err;
  }
  std::ofstream(profile) << "distance_m,height_m\n0,0\n0.5,0.01\n0.4,0\n";
  const Result back =
      Invoke({"ride", "--linear-damping", "1000", "--road", "file:" + profile, "--speed", "0.1", "--duration", "2"});
  EXPECT_EQ(back.code, kExitUsageError);
  EXPECT_NE(back.err.find(":4: distance_m 0.4 does not increase"), std::string::npos) << back.err;
  std::filesystem::remove(profile);
}

// A full disk (here /dev/full) under an output file is a failure, with the
// system's reason; ride said "Time series written" with exit status 0.
TEST(RideCli, AnOutputFileTheSystemRefusesIsAFailure) {
  for (const char* option : {"--csv", "--record", "--html"}) {
    const Result r = Invoke({"ride", "--linear-damping", "1000", "--duration", "5", option, "/dev/full"});
    EXPECT_EQ(r.code, kExitRuntimeError) << option << ": " << r.out;
    EXPECT_EQ(r.err,
              "dampsel: error: " + std::string(option) + ": writing '/dev/full' failed (No space left on device)\n");
    EXPECT_EQ(r.out.find("written"), std::string::npos) << r.out;
  }
}

// A default is a claim: every shipped vehicle without a placeholder value
// meets every limit of the default scenarios as delivered (rank's default
// travel and lift-off limit). With ISO 8608 D at 10 m/s in the defaults, 8 of
// the 11 failed their own test. The placeholder presets (the Jeep Cherokee's
// springs and dampers, the BMW E90 rear's unsprung mass) are not held to it.
TEST(RankCli, PresetsAsDeliveredAreFeasibleUnderTheDefaults) {
  const RankCliOptions defaults;
  int held = 0;
  for (const model::VehiclePreset& p : ListVehiclePresets()) {
    if (!p.placeholders.empty()) continue;
    sim::RideVehicle v;
    v.car = p.car;
    v.motion_ratio = p.motion_ratio;
    v.travel_compression_m = v.travel_extension_m = defaults.travel_m;
    rank::Constraints limits;
    limits.liftoff_probability_max = defaults.liftoff_max;
    const rank::ScreeningEvaluator e(v, rank::ParseScenarios(defaults.scenarios), rank::CostWeights{}, limits);
    const rank::Score installed =
        e.Evaluate(sim::DamperForce::Linear(p.car.suspension_damping_Nspm / (p.motion_ratio * p.motion_ratio)));
    EXPECT_TRUE(installed.feasible) << p.name << ": " << installed.violated;
    ++held;
  }
  EXPECT_EQ(held, 8);  // the paper's car, CommonRoad's six corners, the BMW E90 front
}

// rank --spec writes the target as a specification: CSV for a supplier, and
// JSON that import curves takes as a damper of kind target, whose points
// export gives back (here as Chrono JSON), with the spec beside them.
TEST(RankCli, TheTargetIsWrittenAsASpecificationAndImportedAsATarget) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "dampsel_rank_spec_test";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string csv = (dir / "target.csv").string(), json = (dir / "target.json").string();
  const std::string db = (dir / "c.sqlite").string();
  const Result r = Invoke({"rank", "--top", "1", "--kind", "measured", "--spec", csv, "--spec-speeds", "0.05,0.2,0.6",
                           "--band", "1", "--json"});
  ASSERT_EQ(r.code, kExitOk) << r.err;
  const Json spec = Json::parse(r.out).at("ideal").at("spec");
  EXPECT_EQ(spec.at("speeds_mps"), Json({0.05, 0.2, 0.6}));
  EXPECT_EQ(spec.at("band_pct"), 1.0);
  std::ifstream in(csv);
  std::string line, header;
  int rows = 0;
  while (std::getline(in, line)) {
    if (line.rfind("#", 0) == 0) continue;
    if (header.empty()) {
      header = line;
      continue;
    }
    ++rows;
  }
  EXPECT_EQ(header,
            "speed_mps,compression_N,compression_min_N,compression_max_N,rebound_N,rebound_min_N,rebound_max_N");
  EXPECT_EQ(rows, 3);
  ASSERT_EQ(Invoke({"rank", "--top", "1", "--kind", "measured", "--spec", json}).code, kExitOk);
  ASSERT_EQ(Invoke({"db", "init", "--db", db}).code, kExitOk);
  const Result imported = Invoke({"import", "curves", json, "--db", db});
  ASSERT_EQ(imported.code, kExitOk) << imported.err;
  const Json listed = Json::parse(Invoke({"list", "--kind", "target", "--db", db, "--json"}).out);
  ASSERT_EQ(listed.at("dampers").size(), 1u) << listed;
  const Json& target = listed.at("dampers").at(0);
  EXPECT_EQ(target.at("kind"), "target");
  const Result exported =
      Invoke({"export", std::to_string(target.at("id").get<int>()), "--format", "chrono-json", "--db", db});
  ASSERT_EQ(exported.code, kExitOk) << exported.err;
  EXPECT_NE(exported.out.find("Damping Curve Data"), std::string::npos);
  std::ifstream file(json);
  const Json written = Json::parse(file);
  EXPECT_EQ(written.at("format"), "dampsel-curves/1");
  EXPECT_EQ(written.at("spec").at("speeds_mps").size(), 5u);  // the default speeds this time
  EXPECT_EQ(written.at("damper").at("kind"), "target");
  // The format comes from the name; another is refused before any work.
  const Result bad = Invoke({"rank", "--spec", (dir / "target.txt").string()});
  EXPECT_EQ(bad.code, kExitUsageError);
  EXPECT_NE(bad.err.find("--spec: '"), std::string::npos) << bad.err;
  EXPECT_NE(bad.err.find("' must end in .csv or .json"), std::string::npos) << bad.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "target.txt"));
  std::filesystem::remove_all(dir);
}

// The text names the weights it ranked by: "--weights comfort=1" (road 0)
// and a scenario's "*2" were in the JSON only.
TEST(RankCli, TheTextNamesTheWeights) {
  const Result r = Invoke({"rank", "--scenarios", "bump:0.05@10*2,iso8608:C@20", "--weights", "comfort=1", "--top", "1",
                           "--kind", "measured"});
  ASSERT_EQ(r.code, kExitOk) << r.err;
  EXPECT_NE(r.out.find("\nRanked on 50 mm bump at 10 m/s (weight 2) | ISO 8608 C at 20 m/s; cost 1 = the installed"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("comfort=1 (--explain says how).\n"), std::string::npos) << r.out;
  // How it was ranked: behind --explain, below the tables.
  EXPECT_EQ(r.out.find("Method:"), std::string::npos) << r.out;
  const Result e = Invoke({"rank", "--scenarios", "bump:0.05@10*2,iso8608:C@20", "--weights", "comfort=1", "--top", "1",
                           "--kind", "measured", "--explain"});
  ASSERT_EQ(e.code, kExitOk) << e.err;
  ASSERT_NE(e.out.find("candidates, "), std::string::npos) << e.out;
  EXPECT_GT(e.out.find("\nMethod:\n"), e.out.find("candidates, ")) << e.out;
  EXPECT_NE(e.out.find("until 1 candidate passes it."), std::string::npos) << e.out;  // "1 candidates pass it"
}

TEST(RankCli, RanksTheShippedCatalogue) {
  const Result r = Invoke({"rank", "--top", "2", "--max-extrapolation", "1", "--json"});
  ASSERT_EQ(r.code, kExitOk) << r.err;
  for (const char* key : {"\"candidates\":", "\"rank\":1", "\"damper_id\":", "\"setting\":", "\"cost\":",
                          "\"aw_mps2\":", "\"dlc\":", "\"rel_rms_m\":", "\"time_domain\":"}) {
    EXPECT_NE(r.out.find(key), std::string::npos) << key;
  }
  const Result v = Invoke({"rank", "--top", "1", "--verify", "--json"});
  ASSERT_EQ(v.code, kExitOk) << v.err;
  {  // the decision, the target as a spec and verified, the actuator it needs, ζ; no rank for the infeasible
    const Json j = Json::parse(v.out);
    const Json& d = j.at("decision");
    for (const char* key :
         {"action", "damper_id", "setting", "position", "cost", "improvement_pct", "headroom_pct", "ties"})
      EXPECT_TRUE(d.contains(key)) << key;
    EXPECT_EQ(d.at("action"), "keep");  // the paper's car: nothing in the catalogue beats its soft damper
    EXPECT_TRUE(d.at("damper_id").is_null());
    const Json& spec = j.at("ideal").at("spec");
    for (const char* key : {"speeds_mps", "compression_N", "rebound_N", "compression_min_N", "compression_max_N",
                            "rebound_min_N", "rebound_max_N", "band_pct", "tolerance_10pct_worst_cost"})
      EXPECT_TRUE(spec.contains(key)) << key;
    EXPECT_EQ(spec.at("speeds_mps"), Json({0.052, 0.131, 0.262, 0.524, 1.047}));
    for (const char* key : {"emulation_error_pct", "required_peak_force_N", "required_rms_force_N",
                            "required_peak_power_W", "emulatable"})
      EXPECT_TRUE(j.at("ideal").at("verification").contains(key)) << key;
    EXPECT_TRUE(j.at("actuator_requirement").contains("force_N"));
    int infeasible = 0;
    for (const Json& c : j.at("candidates")) {
      EXPECT_TRUE(c.at("zeta_compression").is_number());
      if (c.at("feasible").get<bool>()) continue;
      EXPECT_TRUE(c.at("rank").is_null());
      ++infeasible;
    }
    EXPECT_GT(infeasible, 0);
  }
  for (const char* key :
       {"\"verification\":", "\"emulation_error\":", "\"peak_actuator_force_N\":", "\"emulatable\":"}) {
    EXPECT_NE(v.out.find(key), std::string::npos) << key;
  }
  const Result weak = Invoke({"rank", "--top", "1", "--verify", "--force-limit", "10", "--wide"});
  ASSERT_EQ(weak.code, kExitOk) << weak.err;
  EXPECT_NE(weak.out.find(", not on this rig: actuator force limit 10 N; needs ≥ "), std::string::npos) << weak.out;
  EXPECT_NE(Invoke({"rank", "--top", "1", "--verify", "--force-limit", "10"}).out.find("force limit"),
            std::string::npos);
  for (const auto& [args, words] : std::vector<std::pair<std::vector<std::string>, std::string>>{
           {{"rank", "--weights", "comfort=0,road=0"}, "weights are all zero"},
           {{"rank", "--verify", "--force-limit", "0"}, "--force-limit: '0' must be > 0"},
           {{"rank", "--scenarios", "cobbles@10"}, "unknown scenario 'cobbles@10'"},
           {{"rank", "--scenarios", "iso8608:C@0"}, "the speed must be a number > 0"},
           {{"rank", "--scenarios", "iso8608:Z@20"}, "ISO 8608 class must be A to H"},
           // A road that cannot be made at the scenario's speed: the scenario is named.
           {{"rank", "--scenarios", "iso8608:C@20,iso8608:C@1e6"},
            "scenario ISO 8608 C at 1e+06 m/s: ISO 8608 band reaches"},
           {{"rank", "--scenarios", "iso8608:C@20,iso8608:C@20"}, "'iso8608:C@20' repeats 'iso8608:C@20' (item 1)"},
           {{"rank", "--weights", "comfort=-1,road=1"}, "weights must be finite and >= 0"},
           {{"rank", "--weights", "noise=1"}, "unknown weight 'noise'"},
           {{"rank", "--db", "/nonexistent/x.sqlite"}, "--db: no catalogue"},
           {{"rank", "--threads", "100000"}, "--threads must be in [0, 256] (0: one per core), got 100000"},
           // --top 0 checked none in the time domain and said "no feasible damper".
           {{"rank", "--top", "0"}, "--top must be >= 1 (the candidates that must pass the time-domain check), got 0"},
           {{"rank", "--pareto", "1"}, "--pareto: at least 2 weights (or 0 for none), got 1"},
           {{"rank", "--motion-ratio", "0"},
            "--motion-ratio: '0' must be > 0"},  // named neither the option nor the value
           {{"rank", "--pareto", "1000000"},
            "--pareto: at most 101 weights (steps of 1 % in the comfort weight), got 1000000"},
           {{"ride", "--linear-damping", "-100"}, "--linear-damping: '-100' must be > 0"}}) {
    const Result bad = Invoke(args);
    EXPECT_EQ(bad.code, kExitUsageError) << words;
    EXPECT_NE(bad.err.find(words), std::string::npos) << bad.err;
  }
}

// Everything from a job file; the command line wins over it.
TEST(RankCli, JobFileSetsOptionsAndFlagsWin) {
  const std::string job = (std::filesystem::temp_directory_path() / "dampsel_job.toml").string();
  std::ofstream(job) << "# a job\n[rank]\nscenarios = \"iso8608:C@20,bump:0.05@10\"\nweights = "
                        "\"comfort=2,road=1\"\ntop = 3\npareto = 3\n";
  const Result r = Invoke({"rank", "--job", job, "--top", "1", "--json"});
  ASSERT_EQ(r.code, kExitOk) << r.err;
  EXPECT_NE(r.out.find("\"scenarios\":[\"ISO 8608 C at 20 m/s\",\"50 mm bump at 10 m/s\"]"), std::string::npos)
      << r.out.substr(0, 200);
  EXPECT_NE(r.out.find("\"pareto\":["), std::string::npos);
  EXPECT_NE(r.out.find("\"ideal\":{"), std::string::npos);
  EXPECT_NE(r.out.find("\"ideal_front\":[{\"damper_id\":0,\"damper\":\"ideal parametric\""), std::string::npos);
  EXPECT_NE(r.out.find("\"rebound_damping_Nspm\":"), std::string::npos);
  EXPECT_EQ(r.out.find("\"time_domain\""), r.out.rfind("\"time_domain\""));  // --top 1 beat top = 3
  // After a byte-order mark too (it made the first key "\xEF\xBB\xBFtop", unknown).
  std::ofstream(job) << "\xEF\xBB\xBF"
                     << "top = 2\nwieghts = \"comfort=1\"\n";
  const Result bad = Invoke({"rank", "--job", job});
  EXPECT_EQ(bad.code, kExitUsageError);
  EXPECT_NE(bad.err.find(job + ":2: unknown key 'wieghts'"), std::string::npos) << bad.err;
  std::ofstream(job) << "top = 3\ntop = 4\n";
  const Result twice = Invoke({"rank", "--job", job});
  EXPECT_EQ(twice.code, kExitUsageError);
  EXPECT_NE(twice.err.find(job + ":2: top is given again (first at line 1); give each key once"), std::string::npos)
      << twice.err;
  // At the top level and again in [rank]: the first won without a word.
  std::ofstream(job) << "top = 3\n[rank]\ntop = 4\n";
  const Result top_and_table = Invoke({"rank", "--job", job});
  EXPECT_EQ(top_and_table.code, kExitUsageError);
  EXPECT_NE(top_and_table.err.find(job + ":3: top is given again (first at line 1, at the top level)"),
            std::string::npos)
      << top_and_table.err;
  std::ofstream(job) << "top = [3, 4]\n";
  const Result list = Invoke({"rank", "--job", job});
  EXPECT_EQ(list.code, kExitUsageError);
  EXPECT_NE(list.err.find(job + ":1: top takes one value; the file gives a list of 2"), std::string::npos) << list.err;
  // A value a validator refuses is named once, by its key ("top: --top: '3.5' …" named it twice).
  std::ofstream(job) << "top = 3.5\ntravel = 0.1\n";
  const Result fraction = Invoke({"rank", "--job", job});
  EXPECT_EQ(fraction.code, kExitUsageError);
  EXPECT_NE(fraction.err.find(job + ":1: top: '3.5' is not a whole number"), std::string::npos) << fraction.err;
  std::ofstream(job) << "travel = -1\n";
  EXPECT_NE(Invoke({"rank", "--job", job}).err.find(job + ":1: travel: '-1' must be in (0, 1] m"), std::string::npos);
  std::ofstream(job) << "pareto = 3\ntop = \n";  // a key without a value is an error, not the default
  const Result empty = Invoke({"rank", "--job", job});
  EXPECT_EQ(empty.code, kExitUsageError);
  EXPECT_NE(empty.err.find(job + ":2: top has no value"), std::string::npos) << empty.err;
  // A malformed table header is named at its own line, not read as a key or an odd table.
  for (const std::string header : {"[rank", "[rank]]", "[[rank]]", "[]", "[rank] x = 1"}) {
    std::ofstream(job) << "# a job\nvalues = [1,\n  2]\n" << header << "\ntop = 1\n";
    const Result malformed = Invoke({"rank", "--job", job});
    EXPECT_EQ(malformed.code, kExitUsageError) << header;
    EXPECT_NE(malformed.err.find(job + ":4: malformed table header '" + header + "'"), std::string::npos)
        << malformed.err;
  }
  // The verification's options without verify changed nothing, without a word; on the command line and in a file.
  std::ofstream(job) << "top = 1\nforce-limit = 100\n";
  const Result unverified = Invoke({"rank", "--job", job});
  EXPECT_EQ(unverified.code, kExitUsageError);
  EXPECT_NE(unverified.err.find(job + ":2: force-limit requires verify (in the file, or --verify)"), std::string::npos)
      << unverified.err;
  for (const char* flag : {"--controller", "--force-limit", "--power-limit", "--actuator-bandwidth"}) {
    const Result r = Invoke({"rank", flag, std::string(flag) == "--controller" ? "paper" : "100"});
    EXPECT_EQ(r.code, kExitUsageError) << flag;
    EXPECT_NE(r.err.find(std::string(flag) + " requires --verify"), std::string::npos) << r.err;
  }
  std::filesystem::remove(job);
}

TEST(RankCli, NoFeasibleDamperNamesTheBestAndItsConstraint) {
  const Result r = Invoke({"rank", "--travel", "0.005", "--top", "1", "--scenarios", "iso8608:D@10"});
  ASSERT_EQ(r.code, kExitOk) << r.err;
  EXPECT_NE(r.out.find("No feasible catalogue candidate: every one breaks a constraint (below); the best of them is "),
            std::string::npos)
      << r.out;
  // Nothing is feasible, the target included: the decision says the limits may be out of reach.
  EXPECT_EQ(r.out.rfind("Decision: BUILD the target curve below. Cost ", 0), 0u) << r.out;
  EXPECT_NE(r.out.find("the target breaks a constraint too"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(" worse than the installed 370 N·s/m damper"), std::string::npos) << r.out;
  const bool named = r.out.find("working space 3σ beyond the travel (ISO 8608 D at 10 m/s).") != std::string::npos ||
                     r.out.find("lift-off probability above its limit (ISO 8608 D at 10 m/s).") != std::string::npos;
  EXPECT_TRUE(named) << r.out;
  const Result j = Invoke({"rank", "--travel", "0.005", "--top", "1", "--scenarios", "iso8608:D@10", "--json"});
  EXPECT_NE(j.out.find("\"feasible_candidates\":0"), std::string::npos);
}

// Every line of the README's main job fits a 120-column terminal (UTF-8
// display columns); --wide prints the full table.
// per-candidate designs the feedback on each candidate's reference; when that
// design fails, the candidate is emulated with the nominal plant's feedback,
// and the ranking says so (it used it without a word). B̄ here is the strut's
// linearized rate through a motion ratio of 30: 3.8 MN·s/m (the limits are
// relaxed so that it is feasible: only feasible candidates are verified).
TEST(RankCli, APerCandidateDesignThatFailsIsNamed) {
  const std::vector<std::string> args = {
      "rank",  "--verify", "--controller", "per-candidate", "--kind",        "vehicle_model", "--motion-ratio", "30",
      "--top", "1",        "--scenarios",  "iso8608:C@20",  "--liftoff-max", "0.9",           "--travel",       "1"};
  std::vector<std::string> json = args;
  json.push_back("--json");
  const Result r = Invoke(json);
  ASSERT_EQ(r.code, kExitOk) << r.err;
  const auto first = nlohmann::json::parse(r.out).at("candidates").at(0);
  const std::string note = first.at("verification").at("controller_note");
  EXPECT_EQ(note.rfind("its own H2 design failed for the reference B̄ = 3.79156e+06 N·s/m", 0), 0u) << note;
  EXPECT_NE(note.find("; emulated with the nominal plant's feedback"), std::string::npos) << note;
  const Result text = Invoke(args);
  ASSERT_EQ(text.code, kExitOk) << text.err;
  EXPECT_NE(text.out.find(" at modelled: its own H2 design failed"), std::string::npos) << text.out;
}

TEST(RankCli, DefaultJobFitsOneHundredTwentyColumns) {
  const auto widest = testing::WidestLine;
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"rank", "--verify"},
        std::vector<std::string>{"rank", "--verify", "--max-extrapolation", "1", "--pareto", "3"}}) {
    const Result r = Invoke(args);
    ASSERT_EQ(r.code, kExitOk) << r.err;
    EXPECT_LE(widest(r.out), 120u) << r.out;
    EXPECT_NE(r.out.find("rank  damper"), std::string::npos);
  }
  const Result wide = Invoke({"rank", "--verify", "--wide"});
  EXPECT_GT(widest(wide.out), 120u);
  EXPECT_NE(wide.out.find("verification (emulated on the test vehicle)"), std::string::npos);
}

TEST(RankCli, RunsAreStoredInYourOwnCatalogueAndShownAgain) {
  const std::string db = (std::filesystem::temp_directory_path() / "dampsel_runs_test.sqlite").string();
  for (const char* s : {"", "-wal", "-shm"}) std::filesystem::remove(db + s);
  ASSERT_EQ(Invoke({"db", "init", "--db", db}).code, kExitOk);
  const Result r = Invoke({"rank", "--db", db, "--top", "1"});
  ASSERT_EQ(r.code, kExitOk) << r.err;
  EXPECT_NE(r.out.find("Stored as run #1"), std::string::npos) << r.out;
  // On the paper's car the feasible candidates are worse than the installed damper, and rank says to keep it.
  EXPECT_EQ(r.out.rfind("Decision: KEEP the installed 370 N·s/m damper (cost 1): no feasible candidate beats it", 0),
            0u)
      << r.out;
  // The list says what each run ranked and found; a run stored without what
  // the report needs says so (the list gave only ids and dates).
  ASSERT_EQ(Invoke({"rank", "--db", db, "--top", "1", "--kind", "measured", "--scenarios", "iso8608:C@20*2"}).code,
            kExitOk);
  {
    catalogue::Database d = catalogue::Database::Open(db, false);
    d.Exec(
        "INSERT INTO rank_run(created_at, dampsel_version, inputs, results) SELECT created_at, '0.0.9', '{}', "
        "'{}' FROM rank_run WHERE id = 1");
  }
  const Result list = Invoke({"runs", "--db", db});
  ASSERT_EQ(list.code, kExitOk) << list.err;
  EXPECT_LE(testing::WidestLine(list.out), 120u) << list.out;
  for (const std::string row : {"B@30 C@20 bump:0.05@10 ", "C@20*2 ", " all ", " measured ", "1 of 31",
                                "0 of 6    none", "3    2026", "stored by dampsel 0.0.9 without a summary"}) {
    EXPECT_NE(list.out.find(row), std::string::npos) << row << "\n" << list.out;
  }
  const Json runs = Json::parse(Invoke({"runs", "--db", db, "--json"}).out).at("rank_runs");
  ASSERT_EQ(runs.size(), 3u);
  EXPECT_EQ(runs[0].at("scenarios"), Json({"iso8608:B@30", "iso8608:C@20", "bump:0.05@10"}));
  EXPECT_EQ(runs[0].at("kinds"), "");
  EXPECT_EQ(runs[0].at("dampsel_version"), "0.1.0");
  ASSERT_TRUE(runs[0].at("best").is_object()) << runs[0];
  EXPECT_EQ(runs[0].at("best").at("damper_id"), 27);  // the BMW E90 front law, which rank named above
  EXPECT_EQ(runs[0].at("best").at("setting"), "modelled");
  EXPECT_NE(r.out.find("  " + ToText(runs[0].at("best").at("cost").get<double>(), 4) + "  "), std::string::npos);
  EXPECT_TRUE(runs[1].at("best").is_null());
  EXPECT_EQ(runs[1].at("kinds"), "measured");
  EXPECT_EQ(runs[2].at("unreadable"), "stored by dampsel 0.0.9 without a summary");
  // Shown again, the run prints what rank printed, under a line naming it.
  const Result again = Invoke({"runs", "--db", db, "--show", "1"});
  ASSERT_EQ(again.code, kExitOk) << again.err;
  EXPECT_EQ(again.out.rfind("Rank run 1, ", 0), 0u) << again.out;
  ASSERT_NE(again.out.find("\n\n"), std::string::npos);
  EXPECT_EQ(again.out.substr(again.out.find("\n\n") + 2), r.out);
  const Result shown = Invoke({"runs", "--db", db, "--show", "1", "--json"});
  ASSERT_EQ(shown.code, kExitOk) << shown.err;
  for (const char* key :
       {"\"inputs\":{\"vehicle\":", "\"weights\":\"comfort=1,road=1\"", "\"results\":{", "\"candidates\":"}) {
    EXPECT_NE(shown.out.find(key), std::string::npos) << key;
  }
  const Result missing = Invoke({"runs", "--db", db, "--show", "99"});
  EXPECT_EQ(missing.code, kExitUsageError);
  EXPECT_NE(missing.err.find("no rank run 99"), std::string::npos);
  for (const char* id : {"0", "-1"}) {  // were taken for "not given": the list, exit 0
    const Result none = Invoke({"runs", "--db", db, "--show", id});
    EXPECT_EQ(none.code, kExitUsageError) << id;
    EXPECT_NE(none.err.find(std::string("--show: '") + id + "' is not the id of a rank run"), std::string::npos)
        << none.err;
  }
  const Result shipped = Invoke({"rank", "--top", "1"});
  EXPECT_NE(shipped.out.find("Not stored: the shipped catalogue is read-only"), std::string::npos);
  for (const char* s : {"", "-wal", "-shm"}) std::filesystem::remove(db + s);
}

}  // namespace
// `dampsel emulate`: the issue-11 keys at the top level, the CSV traces,
// and the paper's controller on request with its own (larger) errors.
TEST(EmulateCli, ReportsBothErrorMeasuresAndTheActuatorDemand) {
  const std::string csv = ::testing::TempDir() + "/emulate.csv";
  const Result two = Invoke({"emulate", "--linear-damping", "1000", "--duration", "20", "--json", "--csv", csv});
  ASSERT_EQ(two.code, kExitOk) << two.err;
  const auto j = nlohmann::json::parse(two.out);
  EXPECT_EQ(j.at("controller"), "two-dof");
  for (const char* key : {"accel_error_pct", "accel_error_wk_pct", "rel_error_pct", "peak_actuator_force_N",
                          "rms_actuator_force_N", "peak_actuator_power_W", "lead_ratio"}) {
    EXPECT_TRUE(j.at(key).is_number()) << key;
  }
  EXPECT_TRUE(j.at("emulatable").get<bool>());
  EXPECT_EQ(j.at("seed"), 1);  // of the default ISO 8608 road
  std::ifstream f(csv);
  std::string header, row;
  std::getline(f, header);
  EXPECT_EQ(header, report::kEmulateCsvHeader);
  int rows = 0;
  while (std::getline(f, row)) ++rows;
  EXPECT_EQ(rows, 20001);
  const Result paper =
      Invoke({"emulate", "--linear-damping", "1000", "--duration", "20", "--controller", "paper", "--json"});
  ASSERT_EQ(paper.code, kExitOk) << paper.err;
  EXPECT_GT(nlohmann::json::parse(paper.out).at("accel_error_pct").get<double>(),
            3.0 * j.at("accel_error_pct").get<double>());
  // The USC dyno's stiffest run keeps N = 8, and says what 16 and 12 would give.
  const std::vector<std::string> usc = {"emulate", "--damper",  "4",       "--setting", "t1_2_2_24_24_s5_n10_100psi",
                                        "--road",  "iso8608:D", "--speed", "10",        "--duration",
                                        "10"};
  const Result steep = Invoke(usc);
  ASSERT_EQ(steep.code, kExitOk) << steep.err;
  EXPECT_NE(steep.out.find("Lead ratios tried: 8 was kept, the largest whose command the force limit clips in at most"),
            std::string::npos)
      << steep.out;
  std::vector<std::string> usc_json = usc;
  usc_json.push_back("--json");
  const auto trials = nlohmann::json::parse(Invoke(usc_json).out).at("lead_trials");
  ASSERT_EQ(trials.size(), 3u);
  EXPECT_EQ(trials[0].at("lead_ratio"), 16.0);
  EXPECT_GT(trials[0].at("command_saturated_fraction").get<double>(), 1e-3);
  EXPECT_LT(trials[0].at("accel_error_pct").get<double>(), trials[2].at("accel_error_pct").get<double>());
  const Result weak = Invoke({"emulate", "--damper", "2", "--setting", "0-4.3", "--force-limit", "50"});
  ASSERT_EQ(weak.code, kExitOk) << weak.err;
  EXPECT_NE(weak.out.find("Not emulatable on this rig: the actuator force limit 50 N"), std::string::npos) << weak.out;
  for (const auto& [args, words] : std::vector<std::pair<std::vector<std::string>, std::string>>{
           {{"emulate"}, "give exactly one of --damper ID and --linear-damping C"},
           {{"emulate", "--linear-damping", "-5"}, "--linear-damping: '-5' must be > 0"},
           {{"emulate", "--damper", "2", "--setting", "0-4.3", "--linear-stiffness", "1e4"},
            "goes with --linear-damping"},
           {{"emulate", "--linear-damping", "1000", "--lead-ratio", "0.5"}, "--lead-ratio: '0.5' must be >= 1"},
           {{"emulate", "--linear-damping", "1000", "--sensor-noise", "2"}, "--sensor-noise: '2' must be in [0, 1]"},
           {{"emulate", "--linear-damping", "1000", "--controller", "magic"}, "--controller"}}) {
    const Result r = Invoke(args);
    EXPECT_NE(r.code, kExitOk) << words;
    EXPECT_NE(r.err.find(words), std::string::npos) << r.err;
  }
}

// What the two-dof controller assumes can be set wrong on purpose, and its
// feedback weakened: the trade of sensor noise against an error in the
// assumed Bs, each figure from the same road. A flag the paper's controller
// would ignore is refused.
TEST(EmulateCli, TheTwoDofAssumptionsAndFeedbackGainTradeNoiseAgainstModelError) {
  const auto error = [](std::vector<std::string> extra) {
    std::vector<std::string> args = {"emulate", "--linear-damping", "1000", "--duration", "20", "--json"};
    args.insert(args.end(), extra.begin(), extra.end());
    const Result r = Invoke(args);
    EXPECT_EQ(r.code, kExitOk) << r.err;
    return nlohmann::json::parse(r.out);
  };
  const auto nominal = error({});
  EXPECT_EQ(nominal.at("assumed_damping_Nspm"), 370.0);  // the vehicle's, and the actuator's bandwidth
  EXPECT_EQ(nominal.at("assumed_bandwidth_hz"), 50.0);
  EXPECT_EQ(nominal.at("feedback_gain"), 1.0);
  const double base = nominal.at("accel_error_wk_pct").get<double>();
  const auto bs_low = error({"--assumed-damping", "296"});  // Bs 20 % low
  EXPECT_EQ(bs_low.at("assumed_damping_Nspm"), 296.0);
  const auto tau_off = error({"--assumed-bandwidth", "40"});
  EXPECT_GT(bs_low.at("accel_error_wk_pct").get<double>(), 3.0 * base);
  EXPECT_GT(tau_off.at("accel_error_wk_pct").get<double>(), base);
  // The feedback corrects most of the Bs error; a tenth of it, less; and it carries most of the noise.
  const double corrected = bs_low.at("accel_error_wk_pct").get<double>();
  const double weak = error({"--assumed-damping", "296", "--feedback-gain", "0.1"}).at("accel_error_wk_pct");
  EXPECT_GT(weak, 2.0 * corrected);
  const double noisy = error({"--sensor-noise", "0.01"}).at("accel_error_pct");
  const double noisy_weak = error({"--sensor-noise", "0.01", "--feedback-gain", "0.1"}).at("accel_error_pct");
  EXPECT_LT(noisy_weak, 0.5 * noisy);
  const Result text = Invoke({"emulate", "--linear-damping", "1000", "--duration", "5", "--assumed-damping", "296"});
  EXPECT_NE(text.out.find("two-dof controller assuming Bs = 296 N·s/m and a 50 Hz actuator, feedback gain 1\n"),
            std::string::npos)
      << text.out;
  for (const char* flag : {"--lead-ratio", "--assumed-damping", "--assumed-bandwidth", "--feedback-gain"}) {
    const Result r = Invoke({"emulate", "--linear-damping", "1000", "--controller", "paper", flag, "2"});
    EXPECT_EQ(r.code, kExitUsageError) << flag;
    EXPECT_NE(r.err.find(std::string(flag) + " applies to the two-dof controller"), std::string::npos) << r.err;
  }
  const Result ideal =
      Invoke({"emulate", "--linear-damping", "1000", "--actuator-bandwidth", "0", "--assumed-bandwidth", "40"});
  EXPECT_EQ(ideal.code, kExitUsageError);
  EXPECT_NE(ideal.err.find("--assumed-bandwidth applies to an actuator lag, which the ideal actuator "
                           "(--actuator-bandwidth 0) does not have"),
            std::string::npos)
      << ideal.err;
  const Result ideal_lead =
      Invoke({"emulate", "--linear-damping", "1000", "--actuator-bandwidth", "0", "--lead-ratio", "8"});
  EXPECT_NE(ideal_lead.err.find("--lead-ratio applies to an actuator lag"), std::string::npos) << ideal_lead.err;
  EXPECT_NE(Invoke({"emulate", "--linear-damping", "1000", "--feedback-gain", "-1"})
                .err.find("--feedback-gain: '-1' must be >= 0"),
            std::string::npos);
}

// The paper's commands keep the paper's loop unless asked.
// A damper too stiff for any car was accepted and ran for hours (the ride's
// substeps grow with its rate); it is now refused at once, with the rate.
TEST(EmulateCli, ADamperTooStiffToSimulateIsAnInputError) {
  for (const char* command : {"emulate", "ride"}) {
    const Result r = Invoke({command, "--linear-damping", "1e12"});
    EXPECT_EQ(r.code, kExitUsageError) << command;
    EXPECT_NE(r.err.find("too stiff to simulate: the damper's steepest rate, 1e+12 N·s/m"), std::string::npos)
        << command << ": " << r.err;
  }
}

// A negative bandwidth was taken as an ideal actuator by emulate and rank,
// and by design with the paper's controller; each limit is now refused by
// its rule, naming the option and the value, before any work.
TEST(EmulateCli, ActuatorLimitsAreCheckedOneByOne) {
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"emulate", "--linear-damping", "1000", "--force-limit", "-1"}, "--force-limit: '-1' must be > 0"},
      {{"emulate", "--linear-damping", "1000", "--power-limit", "0"}, "--power-limit: '0' must be > 0"},
      {{"emulate", "--linear-damping", "1000", "--actuator-bandwidth", "-5"},
       "--actuator-bandwidth: '-5' must be >= 0"},
      {{"rank", "--verify", "--power-limit", "-2"}, "--power-limit: '-2' must be > 0"},
      {{"design", "--controller", "two-dof", "--actuator-bandwidth", "-5"}, "--actuator-bandwidth: '-5' must be >= 0"},
      {{"design", "--actuator-bandwidth", "-1"}, "--actuator-bandwidth: '-1' must be >= 0"}};
  for (const auto& [args, message] : cases) {
    const Result r = Invoke(args);
    EXPECT_EQ(r.code, kExitUsageError) << args.back();
    EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
  }
}

// A car without an installed damper (Bs = 0) cannot carry the paper's
// controller, which is designed on I1 = 1/(s·Bs + Ks): emulate, design and
// simulate said "reference damping B̄ must be finite and > 0", rank "ideal
// damper: the installed rate must be > 0". ride needs no installed damper.
TEST(EmulateCli, ACarWithoutAnInstalledDamperIsNamedWhereTheCommandNeedsOne) {
  const std::string named = "suspension_damping_Nspm (Bs, --suspension-damping-Nspm) is 0 N·s/m: ";
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"emulate", "--linear-damping", "1000"}, std::vector<std::string>{"design"},
        std::vector<std::string>{"simulate"}, std::vector<std::string>{"rank", "--kind", "measured"}}) {
    std::vector<std::string> a = args;
    a.insert(a.end(), {"--suspension-damping-Nspm", "0"});
    const Result r = Invoke(a);
    EXPECT_EQ(r.code, kExitUsageError) << args[0];
    EXPECT_EQ(r.err.rfind("dampsel: error: " + named, 0), 0u) << r.err;
  }
  EXPECT_EQ(Invoke({"ride", "--linear-damping", "1000", "--duration", "10", "--suspension-damping-Nspm", "0"}).code,
            kExitOk);
}

TEST(EmulateCli, SimulateAndPaperKeepThePaperLoopByDefault) {
  const Result p = Invoke({"simulate", "--damping-scale", "0.5", "--json"});
  const Result t = Invoke({"simulate", "--damping-scale", "0.5", "--controller", "two-dof", "--json"});
  ASSERT_EQ(p.code, kExitOk) << p.err;
  ASSERT_EQ(t.code, kExitOk) << t.err;
  EXPECT_NEAR(nlohmann::json::parse(p.out).at("peak_fc_N").get<double>(), 78.07, 0.01 * 78.07);
  EXPECT_GT(nlohmann::json::parse(p.out).at("rel_match_error").get<double>(), 0.005);
  EXPECT_LT(nlohmann::json::parse(t.out).at("rel_match_error").get<double>(), 1e-6);
  const Result d = Invoke({"design", "--controller", "two-dof", "--json"});
  ASSERT_EQ(d.code, kExitOk) << d.err;
  EXPECT_TRUE(nlohmann::json::parse(d.out).at("loop_margins").at("stable").get<bool>());
  EXPECT_EQ(Invoke({"design", "--json"}).out.find("loop_margins"), std::string::npos);
}

// design's two-dof margins are those of the loop emulate runs: the feedback
// designed once on the nominal plant, the reference B̄ at run time (they were
// of a feedback redesigned for B̄: 19° at B̄ = 1000, where the emulated loop
// keeps 36°, as sim's TwoDofLoop test finds). --feedback-gain weakens it as
// emulate does; flags that the paper's design would ignore are refused.
TEST(EmulateCli, DesignGivesTheMarginsOfTheLoopEmulateRuns) {
  const auto margins = [](std::vector<std::string> extra) {
    std::vector<std::string> args = {"design", "--controller", "two-dof", "--damping-scale", "2.7027027", "--json"};
    args.insert(args.end(), extra.begin(), extra.end());
    const Result r = Invoke(args);
    EXPECT_EQ(r.code, kExitOk) << r.err;
    return nlohmann::json::parse(r.out).at("loop_margins");
  };
  const auto full = margins({});
  EXPECT_NEAR(full.at("phase_margin_deg").get<double>(), 36.5, 0.5);
  EXPECT_NEAR(full.at("sensitivity_peak").get<double>(), 1.95, 0.01);
  EXPECT_EQ(full.at("feedback_gain"), 1.0);
  const auto weak = margins({"--feedback-gain", "0.1"});
  EXPECT_EQ(weak.at("feedback_gain"), 0.1);
  EXPECT_GT(weak.at("phase_margin_deg").get<double>(), full.at("phase_margin_deg").get<double>());
  EXPECT_LT(weak.at("sensitivity_peak").get<double>(), full.at("sensitivity_peak").get<double>());
  for (const char* flag : {"--actuator-bandwidth", "--feedback-gain"}) {
    const Result r = Invoke({"design", flag, "1"});
    EXPECT_EQ(r.code, kExitUsageError) << flag;
    EXPECT_NE(r.err.find(std::string(flag) + " applies to the two-dof loop's margins"), std::string::npos) << r.err;
  }
}

}  // namespace dampsel::cli

namespace dampsel::cli {
namespace {

using testing::Invoke;
using testing::Result;
using Json = nlohmann::json;

// comfort rates a record that ride wrote, with ride's keys; a file it cannot
// rate exits 2 with the file named.
TEST(ComfortCli, RatesARideRecordWithTheKeysRideUses) {
  const std::string rec = (std::filesystem::temp_directory_path() / "dampsel_comfort.csv").string();
  const Result ride = Invoke({"ride", "--linear-damping", "1500", "--duration", "30", "--record", rec});
  ASSERT_EQ(ride.code, kExitOk) << ride.err;
  const Result r = Invoke({"comfort", rec, "--json"});
  ASSERT_EQ(r.code, kExitOk) << r.err;
  const Json j = Json::parse(r.out);
  for (const char* key : {"aw_mps2", "vdv_mps175", "mtvv_mps2", "crest_factor", "comfort_label"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["weighting"], "Wk");
  EXPECT_NEAR(j["sample_rate_hz"].get<double>(), 1000.0, 1e-6);
  EXPECT_GT(j["aw_mps2"].get<double>(), 0.1);
  EXPECT_EQ(j["notes"].back().get<std::string>().find("the record lasts 30"), 0u) << j["notes"];
  const Result text = Invoke({"comfort", rec, "--axis", "y"});
  EXPECT_NE(text.out.find("axis y, Wd"), std::string::npos) << text.out;
  const Result bad = Invoke({"comfort", rec, "--column", "acc=force_N:N"});
  EXPECT_EQ(bad.code, kExitUsageError);
  EXPECT_NE(bad.err.find("--column 'acc=force_N:N': unit 'N' is not one for acc"), std::string::npos) << bad.err;
  // A unit against the name's is the user's word, and the result says it was taken.
  const Json in_g = Json::parse(Invoke({"comfort", rec, "--json", "--column", "acc=acc_mps2:g"}).out);
  EXPECT_NEAR(in_g["aw_mps2"].get<double>() / j["aw_mps2"].get<double>(), 9.80665, 1e-9);
  EXPECT_EQ(in_g["notes"][0],
            "column 'acc_mps2' is read in g (--column acc=acc_mps2:g), not in the mps2 its name ends in");
  const Result missing = Invoke({"comfort", rec, "--column", "acc=az"});
  EXPECT_EQ(missing.code, kExitUsageError);
  EXPECT_NE(missing.err.find(rec + ":"), std::string::npos) << missing.err;
  EXPECT_NE(missing.err.find("missing column 'az'"), std::string::npos) << missing.err;
  // CLI11's own check printed the range up to 1.8e308 in full.
  const Result rate = Invoke({"comfort", rec, "--sample-rate", "0"});
  EXPECT_EQ(rate.code, kExitUsageError);
  EXPECT_NE(rate.err.find("--sample-rate: '0' must be > 0"), std::string::npos) << rate.err;
  // A directory is not a record (it read as an empty file: "no header row").
  const Result dir = Invoke({"comfort", ::testing::TempDir()});
  EXPECT_EQ(dir.code, kExitUsageError);
  EXPECT_NE(dir.err.find("directory"), std::string::npos) << dir.err;
  // A record it cannot rate names the file ("the record lasts 0.004 s" did not).
  const std::string brief = (std::filesystem::temp_directory_path() / "dampsel_comfort_brief.csv").string();
  std::ofstream(brief) << "t_s,acc_mps2\n0,1\n0.002,1\n0.004,1\n";
  const Result shortest = Invoke({"comfort", brief});
  EXPECT_EQ(shortest.code, kExitUsageError);
  EXPECT_EQ(shortest.err.rfind("dampsel: error: " + brief + ": the record lasts 0.006 s", 0), 0u) << shortest.err;
  std::filesystem::remove(brief);
  std::filesystem::remove(rec);
}

}  // namespace
}  // namespace dampsel::cli
