#include "rank/screening.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "catalogue/build.h"
#include "catalogue/catalogue.h"
#include "common/text.h"

namespace dampsel::rank {
namespace {

ScreeningEvaluator Default() { return ScreeningEvaluator(sim::RideVehicle{}, DefaultScenarios(), CostWeights{}); }

TEST(Screening, InstalledDamperCostsOne) {
  const Score s = Default().Evaluate(sim::DamperForce::Linear(370.0));
  EXPECT_NEAR(s.cost, 1.0, 1e-12);
}

// Linear dampers around the optimum of the cost: the known answer is that the
// closer (in cost) a damper is to c*, the better it ranks, and the cost rises
// on both sides.
TEST(Screening, LinearDampersAroundTheOptimumRankInOrder) {
  const ScreeningEvaluator e = Default();
  double best_c = 0.0, best = INFINITY;
  for (double c = 200.0; c <= 4000.0; c += 10.0) {
    const double j = e.Evaluate(sim::DamperForce::Linear(c)).cost;
    if (j < best) best = j, best_c = c;
  }
  ASSERT_GT(best_c, 200.0);
  ASSERT_LT(best_c, 4000.0);                      // an interior optimum
  std::vector<std::pair<double, double>> ranked;  // (cost, |log(c/c*)|)
  for (double f : {0.4, 0.6, 0.8, 0.9, 1.0, 1.15, 1.4, 1.8, 2.5}) {
    ranked.emplace_back(e.Evaluate(sim::DamperForce::Linear(f * best_c)).cost, std::abs(std::log(f)));
  }
  std::sort(ranked.begin(), ranked.end());
  EXPECT_DOUBLE_EQ(ranked.front().second, 0.0);  // c* itself ranks first
  // On each side of c*, farther is worse.
  for (double side : {-1.0, 1.0}) {
    double prev = -1.0;
    for (double f :
         side < 0 ? std::vector<double>{1.0, 0.9, 0.8, 0.6, 0.4} : std::vector<double>{1.0, 1.15, 1.4, 1.8, 2.5}) {
      const double j = e.Evaluate(sim::DamperForce::Linear(f * best_c)).cost;
      EXPECT_GT(j, prev) << "factor " << f;
      prev = j;
    }
  }
}

// The recommendation is a realizable position inside the measured envelope,
// and no realizable position inside the envelope is better: checked by brute
// force over all 1144 of them, with the extrapolation limit off (so that the
// optimum is interior) and on (the default 5 %: there the continuous optimum
// lies past the limit, and the best feasible position is four clicks of HS
// away from it).
TEST(Screening, RecommendationIsTheBestRealizablePositionInsideTheEnvelope) {
  catalogue::Database db = catalogue::Database::Open(":memory:");
  catalogue::BuildFromManifest(db, std::string(DAMPSEL_SOURCE_DIR) + "/db/catalogue.json");
  const auto id = catalogue::FindDamperByName(db, "Öhlins", "TTX25", "c12/r12");
  const auto info = catalogue::FindDamper(db, *id)->info;
  const auto adj = catalogue::LoadAdjustable(info, catalogue::MeasuredSettings(db, *id));
  ASSERT_TRUE(adj);
  for (const double limit : {1.0, 0.05}) {
    const ScreeningEvaluator e(sim::RideVehicle{}, DefaultScenarios(), CostWeights{}, {1e-3, limit});
    const PositionResult r = OptimizeAdjusters(*adj, e);
    ASSERT_GT(r.starts, 0);
    EXPECT_FALSE(r.adjuster_extrapolation);
    EXPECT_FALSE(adj->IsAdjusterExtrapolation(r.position));
    for (const auto& range : adj->ranges()) {
      const double x = r.position.at(range.name);
      EXPECT_TRUE(std::any_of(range.grid.begin(), range.grid.end(), [&](double g) { return std::abs(g - x) < 1e-9; }))
          << range.name << " = " << x << " is not on the grid";
    }
    // Better: feasible where the other is not, else less penalized cost.
    std::pair<bool, double> grid_best{true, INFINITY};
    int inside = 0;
    for (const auto& p : adj->RealizablePositions()) {
      if (adj->IsAdjusterExtrapolation(p)) continue;
      ++inside;
      const Score sc = e.Evaluate(adj->At(p));
      grid_best = std::min(grid_best, std::pair(!sc.feasible, sc.penalized));
    }
    EXPECT_EQ(r.score.feasible, !grid_best.first) << "limit " << limit;
    RecordProperty("limit_" + ToText(limit) + "_recommended_cost", ToText(r.score.penalized, 8));
    RecordProperty("limit_" + ToText(limit) + "_brute_force_cost", ToText(grid_best.second, 8));
    EXPECT_GT(inside, 200);
    EXPECT_LE(r.score.penalized, grid_best.second * (1.0 + 2e-3)) << "limit " << limit;
    // The best measured setting is among the candidates, so the recommendation is never worse.
    EXPECT_LE(r.score.penalized, r.best_measured_score.penalized + 1e-12);
  }
}

TEST(Screening, ScenarioParsing) {
  const auto s = ParseScenarios("iso8608:B@30,iso8608:E@8*2");
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[1].road.road_class, 'E');
  EXPECT_EQ(s[1].speed_mps, 8.0);
  EXPECT_EQ(s[1].weight, 2.0);
  EXPECT_THROW(ParseScenarios(""), std::invalid_argument);
  EXPECT_THROW(ParseScenarios("iso8608:C"), std::invalid_argument);
  const auto b = ParseScenarios("bump:0.08@12*0.5");
  ASSERT_EQ(b.size(), 1u);
  EXPECT_EQ(b[0].kind, Scenario::Kind::kBump);
  EXPECT_EQ(b[0].bump_height_m, 0.08);
  EXPECT_EQ(b[0].name, "80 mm bump at 12 m/s");
  EXPECT_THROW(ParseScenarios("bump:-1@10"), std::invalid_argument);
  EXPECT_EQ(DefaultScenarios().size(), 3u);
  EXPECT_EQ(ParseScenarios(kDefaultScenarioSpec).size(), 3u);
  // The class in either case; "iso8608:c@20" was refused.
  EXPECT_EQ(ParseScenarios("iso8608:c@20")[0].road.road_class, 'C');
  EXPECT_EQ(ParseScenarios("iso8608:c@20")[0].name, ParseScenarios("iso8608:C@20")[0].name);
  try {
    ParseScenarios("iso8608:CC@20");  // was "unknown scenario"
    ADD_FAILURE() << "iso8608:CC@20: no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'iso8608:CC@20': ISO 8608 class must be A to H, got 'CC'"), std::string::npos)
        << e.what();
  }
}

// A scenario given twice was ranked twice: it counted double, and the table
// showed two equal columns. Its weight says how much it counts. A stored
// run's list, which an earlier dampsel let repeat, still reads back.
TEST(Screening, AScenarioGivenTwiceIsRefused) {
  for (const auto& [text, words] : std::vector<std::pair<std::string, std::string>>{
           {"iso8608:C@20,iso8608:C@20.0*2", "--scenarios: 'iso8608:C@20.0*2' repeats 'iso8608:C@20' (item 1)"},
           {"bump:0.05@10,iso8608:C@10,bump:0.050@10", "'bump:0.050@10' repeats 'bump:0.05@10' (item 1)"},
           {"iso8608:C@20,iso8608:c@20", "'iso8608:c@20' repeats 'iso8608:C@20' (item 1)"}}) {
    try {
      ParseScenarios(text);
      ADD_FAILURE() << text << ": no error";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
  }
  EXPECT_EQ(ParseScenarios("iso8608:C@20,iso8608:C@20*2", /*allow_repeats=*/true).size(), 2u);
  // Not repeats: another class, speed or height.
  EXPECT_EQ(ParseScenarios("iso8608:C@20,iso8608:D@20,iso8608:C@10,bump:0.05@10,bump:0.04@10").size(), 5u);
  const std::string path = (std::filesystem::temp_directory_path() / "dampsel_repeated_scenarios.txt").string();
  std::ofstream(path) << "iso8608:C@20\n# kerb\nbump:0.05@10\niso8608:C@20\n";
  try {
    ParseScenarios(path);
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(path + ":4: 'iso8608:C@20' repeats 'iso8608:C@20' (line 1)"),
              std::string::npos)
        << e.what();
  }
  std::filesystem::remove(path);
}

TEST(Screening, ScenarioFileWithLineNumberedErrors) {
  const std::string path = (std::filesystem::temp_directory_path() / "dampsel_scenarios.txt").string();
  std::ofstream(path) << "# the test track\niso8608:C@20*2\n\nbump:0.05@10  # kerb\n";
  const auto s = ParseScenarios(path);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0].weight, 2.0);
  EXPECT_EQ(s[1].kind, Scenario::Kind::kBump);
  // A spreadsheet's byte-order mark: "unknown scenario '\xEF\xBB\xBFiso8608:C@20'" before.
  std::ofstream(path) << "\xEF\xBB\xBF"
                      << "iso8608:C@20\n";
  EXPECT_EQ(ParseScenarios(path).at(0).speed_mps, 20.0);
  std::ofstream(path) << "iso8608:C@20\ncobbles@10\n";
  try {
    ParseScenarios(path);
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument& e) {
    std::string expected = path;
    expected.append(":2: unknown scenario 'cobbles@10'");
    EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
}

// The bump is simulated with the real curve: a softer damper lets the wheel
// travel further, and a travel limit below that peak is named as the bump's.
TEST(Screening, BumpDecidesThePeakWorkingSpace) {
  const ScreeningEvaluator e(sim::RideVehicle{}, ParseScenarios("bump:0.05@10"), CostWeights{});
  const Score soft = e.Evaluate(sim::DamperForce::Linear(150.0)), hard = e.Evaluate(sim::DamperForce::Linear(1500.0));
  ASSERT_EQ(soft.scenarios.size(), 1u);
  EXPECT_TRUE(soft.scenarios[0].bump);
  EXPECT_TRUE(std::isnan(soft.scenarios[0].linearized_rate_Nspm));
  EXPECT_GT(soft.scenarios[0].rel_peak_m, hard.scenarios[0].rel_peak_m);
  EXPECT_LT(soft.road_index, 10.0);
  sim::RideVehicle tight;
  tight.travel_compression_m = tight.travel_extension_m =
      0.5 * (soft.scenarios[0].rel_peak_m + hard.scenarios[0].rel_peak_m);
  const ScreeningEvaluator t(tight, ParseScenarios("bump:0.05@10"), CostWeights{});
  const Score s = t.Evaluate(sim::DamperForce::Linear(150.0));
  EXPECT_FALSE(s.feasible);
  EXPECT_EQ(s.violated, "peak working space beyond the travel (50 mm bump at 10 m/s)");
  EXPECT_TRUE(t.Evaluate(sim::DamperForce::Linear(1500.0)).feasible);
}

TEST(Screening, BadInputsAreNamed) {
  EXPECT_THROW(ScreeningEvaluator(sim::RideVehicle{}, {}, CostWeights{}), std::invalid_argument);
  EXPECT_THROW(ScreeningEvaluator(sim::RideVehicle{}, DefaultScenarios(), CostWeights{0.0, 0.0}),
               std::invalid_argument);
  EXPECT_THROW(ScreeningEvaluator(sim::RideVehicle{}, DefaultScenarios(), CostWeights{-1.0, 1.0}),
               std::invalid_argument);
  Constraints c;
  c.liftoff_probability_max = 0.0;
  EXPECT_THROW(ScreeningEvaluator(sim::RideVehicle{}, DefaultScenarios(), CostWeights{}, c), std::invalid_argument);
  EXPECT_THROW(ScreeningEvaluator(sim::RideVehicle{}, ParseScenarios("iso8608:C@20*0"), CostWeights{}),
               std::invalid_argument);
}

TEST(Screening, InfeasibleCandidatesSayWhichConstraint) {
  sim::RideVehicle v;
  v.travel_compression_m = v.travel_extension_m = 0.004;  // 4 mm of travel cannot hold class D
  const ScreeningEvaluator e(v, DefaultScenarios(), CostWeights{});
  const Score s = e.Evaluate(sim::DamperForce::Linear(370.0));
  EXPECT_FALSE(s.feasible);
  EXPECT_NE(s.violated.find("working space"), std::string::npos) << s.violated;
  EXPECT_GT(s.penalized, s.cost);
}

}  // namespace
}  // namespace dampsel::rank

namespace dampsel::rank {
namespace {

// The share of the ride beyond a curve's measured speeds: on a random road
// the Gaussian probability of the linearized damper velocity, checked here
// against the time share of a 300 s simulation; past --max-extrapolation the
// candidate is infeasible and says why.
TEST(Screening, ExtrapolatedFractionOfACurveMeasuredToLowSpeedsOnly) {
  std::vector<double> v{0.01, 0.02, 0.05, 0.08}, f;
  for (double s : v) f.push_back(1500.0 * s);  // linear, so the extrapolation rule continues it exactly
  const damper::Curve curve{damper::Branch(v, f), damper::Branch(v, f)};
  const ScreeningEvaluator e(sim::RideVehicle{}, ParseScenarios("iso8608:C@20"), CostWeights{});
  const Score s = e.Evaluate(curve);
  ASSERT_EQ(s.scenarios.size(), 1u);
  const double gaussian = s.scenarios[0].extrapolated_fraction;
  sim::RideVehicle linear_tyre;
  linear_tyre.tyre_lift_off = false;
  const auto road = road::SynthesizeIso8608(e.scenarios()[0].road, {20.0, 300.0, 1e-3}, 7);
  const ride::RideMetrics m =
      ride::EvaluateRide(linear_tyre, sim::SimulateRide(linear_tyre, sim::DamperForce::FromCurve(curve), road), 5.0);
  RecordProperty("gaussian", ToText(gaussian, 4));
  RecordProperty("time_share", ToText(m.extrapolated_fraction, 4));
  EXPECT_GT(gaussian, 0.2);
  EXPECT_NEAR(gaussian, m.extrapolated_fraction, 0.1 * gaussian);
  EXPECT_EQ(s.extrapolated_fraction, gaussian);
  EXPECT_FALSE(s.feasible);
  EXPECT_EQ(s.violated, "curve used beyond its measured speeds (ISO 8608 C at 20 m/s)");
  // A limit that allows it; and a linear rate is never beyond any data.
  const ScreeningEvaluator loose(sim::RideVehicle{}, ParseScenarios("iso8608:C@20"), CostWeights{}, {1e-3, 1.0});
  EXPECT_TRUE(loose.Evaluate(curve).feasible);
  EXPECT_EQ(e.Evaluate(sim::DamperForce::Linear(1500.0)).extrapolated_fraction, 0.0);
  EXPECT_THROW(ScreeningEvaluator(sim::RideVehicle{}, DefaultScenarios(), CostWeights{}, {1e-3, -0.1}),
               std::invalid_argument);
}

}  // namespace
}  // namespace dampsel::rank
