// The JSON of a ranking round-trips: what `rank --json` prints and a stored
// run keeps reads back into the same RankResult, so `dampsel report RUN_ID`
// draws the report the run drew.
#include "report/rank_json.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "../cli/invoke.h"
#include "catalogue/build.h"

namespace dampsel::rank {
namespace {

RankResult SmallRanking() {
  catalogue::Database db = catalogue::Database::Open(":memory:");
  catalogue::BuildFromManifest(db, std::string(DAMPSEL_SOURCE_DIR) + "/db/catalogue.json");
  RankOptions o;
  o.top = 2;
  o.verify = true;
  o.pareto_points = 2;
  return RankDampers(catalogue::LoadCandidates(db), sim::RideVehicle{}, ParseScenarios("iso8608:C@20,bump:0.05@10"), o);
}

TEST(RankJson, EveryResultTypeRoundTripsThroughItsText) {
  const RankResult r = SmallRanking();
  ASSERT_FALSE(r.candidates.empty());
  ASSERT_TRUE(r.ideal);
  const std::string text = Json(r).dump();
  const RankResult back = Json::parse(text).get<RankResult>();
  EXPECT_EQ(Json(back).dump(), text);
  ASSERT_EQ(back.candidates.size(), r.candidates.size());
  bool nan_seen = false, verified = false;
  for (std::size_t i = 0; i < r.candidates.size(); ++i) {
    const Candidate &a = r.candidates[i], &b = back.candidates[i];
    EXPECT_EQ(b.damper.value, a.damper.value);
    EXPECT_EQ(b.position, a.position);
    EXPECT_EQ(b.score.cost, a.score.cost);  // exact: 17 significant digits
    ASSERT_EQ(b.score.scenarios.size(), a.score.scenarios.size());
    EXPECT_EQ(std::isnan(b.interpolation_error_pct), std::isnan(a.interpolation_error_pct));
    for (std::size_t k = 0; k < a.score.scenarios.size(); ++k) {
      const double x = a.score.scenarios[k].linearized_rate_Nspm;  // NaN on a bump: written as null
      nan_seen |= std::isnan(x);
      EXPECT_EQ(std::isnan(b.score.scenarios[k].linearized_rate_Nspm), std::isnan(x));
    }
    EXPECT_EQ(b.curve.compression.force_N(), a.curve.compression.force_N());
    EXPECT_EQ(b.verification.has_value(), a.verification.has_value());
    if (a.verification) {
      verified = true;
      EXPECT_EQ(b.verification->controller, a.verification->controller);
      EXPECT_EQ(b.verification->accel_error_wk_pct, a.verification->accel_error_wk_pct);
      EXPECT_GE(a.verification->lead_ratio, 1.0);  // two-dof, the default: the N kept is reported
      EXPECT_EQ(b.verification->lead_ratio, a.verification->lead_ratio);
    }
  }
  EXPECT_TRUE(nan_seen);
  EXPECT_TRUE(verified);
  EXPECT_EQ(back.ideal->parameters.knee_speed_mps, r.ideal->parameters.knee_speed_mps);
  EXPECT_EQ(back.pareto.size(), r.pareto.size());
}

TEST(RankJson, IdsAreIntegersNotDoubles) {
  Candidate c;
  c.damper.value = (int64_t{1} << 53) + 1;  // not representable as a double
  c.curve = {damper::Branch({0.1}, {100}), damper::Branch({0.1}, {80})};
  const Json j = c;
  EXPECT_TRUE(j.at("damper_id").is_number_integer());
  EXPECT_EQ(Json::parse(j.dump()).get<Candidate>().damper.value, c.damper.value);
}

TEST(RankJson, ScenarioSpecsReadBackAsTheSameScenarios) {
  for (const Scenario& s : ParseScenarios("iso8608:B@30*2,iso8608:D@12.5,bump:0.035@7*0.5")) {
    const Scenario back = ParseScenarios(s.ToSpec()).front();
    EXPECT_EQ(back.name, s.name);
    EXPECT_EQ(back.kind, s.kind);
    EXPECT_EQ(back.speed_mps, s.speed_mps);
    EXPECT_EQ(back.weight, s.weight);
    EXPECT_EQ(back.bump_height_m, s.bump_height_m);
  }
}

// `dampsel report RUN_ID` draws from the stored run the report the run drew.
TEST(ReportCli, StoredRunGivesTheSameReport) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(::testing::TempDir()) / "report_cli";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string db = (dir / "cat.sqlite").string();
  ASSERT_EQ(cli::testing::Invoke(
                {"db", "build", "--manifest", std::string(DAMPSEL_SOURCE_DIR) + "/db/catalogue.json", "--out", db})
                .code,
            0);
  const std::string first = (dir / "first.html").string(), again = (dir / "again.html").string();
  const cli::testing::Result r = cli::testing::Invoke({"rank", "--db", db, "--top", "2", "--html", first});
  ASSERT_EQ(r.code, 0) << r.err;
  ASSERT_NE(r.out.find("Stored as run #1"), std::string::npos) << r.out;
  const cli::testing::Result rep = cli::testing::Invoke({"report", "1", "--db", db, "--html", again});
  ASSERT_EQ(rep.code, 0) << rep.err;
  auto read = [](const std::string& p) {
    std::ifstream f(p);
    std::stringstream s;
    s << f.rdbuf();
    return s.str();
  };
  std::string a = read(first), b = read(again);
  const auto row = b.find("<tr><td>rank run</td>");
  ASSERT_NE(row, std::string::npos);
  b.erase(row, b.find("</tr>\n", row) + 6 - row);  // the row and its line break
  const auto diff = std::mismatch(a.begin(), a.end(), b.begin(), b.end()).first - a.begin();
  EXPECT_EQ(a.size(), b.size());
  EXPECT_EQ(static_cast<std::size_t>(diff), a.size())
      << "first difference at " << diff << ": " << a.substr(static_cast<std::size_t>(diff), 80) << " vs "
      << b.substr(static_cast<std::size_t>(diff), 80);
  const cli::testing::Result missing = cli::testing::Invoke({"report", "7", "--db", db, "--html", again});
  EXPECT_NE(missing.code, 0);
  EXPECT_NE(missing.err.find("no rank run 7"), std::string::npos) << missing.err;
}

}  // namespace
}  // namespace dampsel::rank
