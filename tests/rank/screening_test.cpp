#include "rank/screening.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "catalogue/build.h"
#include "catalogue/catalogue.h"

namespace dampsel::rank {
namespace {

ScreeningEvaluator Default() { return ScreeningEvaluator(sim::RideVehicle{}, DefaultRandomRoadScenarios(), CostWeights{}); }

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
  ASSERT_LT(best_c, 4000.0);  // an interior optimum
  std::vector<std::pair<double, double>> ranked;  // (cost, |log(c/c*)|)
  for (double f : {0.4, 0.6, 0.8, 0.9, 1.0, 1.15, 1.4, 1.8, 2.5}) {
    ranked.emplace_back(e.Evaluate(sim::DamperForce::Linear(f * best_c)).cost, std::abs(std::log(f)));
  }
  std::sort(ranked.begin(), ranked.end());
  EXPECT_DOUBLE_EQ(ranked.front().second, 0.0);  // c* itself ranks first
  // On each side of c*, farther is worse.
  for (double side : {-1.0, 1.0}) {
    double prev = -1.0;
    for (double f : side < 0 ? std::vector<double>{1.0, 0.9, 0.8, 0.6, 0.4} : std::vector<double>{1.0, 1.15, 1.4, 1.8, 2.5}) {
      const double j = e.Evaluate(sim::DamperForce::Linear(f * best_c)).cost;
      EXPECT_GT(j, prev) << "factor " << f;
      prev = j;
    }
  }
}

TEST(Screening, NloptOptimumMatchesABruteForceGrid) {
  catalogue::Database db = catalogue::Database::Open(":memory:");
  catalogue::BuildFromManifest(db, std::string(DAMPSEL_SOURCE_DIR) + "/db/catalogue.json");
  const auto id = catalogue::FindDamperByName(db, "Öhlins", "TTX25", "c12/r12");
  const damper::AdjustableDamper adj(catalogue::MeasuredSettings(db, *id));
  const ScreeningEvaluator e = Default();
  const PositionResult r = OptimizeAdjusters(adj, e);
  ASSERT_GT(r.starts, 0);
  double grid_best = INFINITY;
  for (double ls = 0.0; ls <= 25.0; ls += 0.5) {
    for (double hs = 0.0; hs <= 4.3 + 1e-9; hs += 0.1) {
      grid_best = std::min(grid_best, e.Evaluate(adj.At({{"HS", std::min(hs, 4.3)}, {"LS", ls}})).penalized);
    }
  }
  RecordProperty("nlopt_cost", std::to_string(r.score.penalized));
  RecordProperty("grid_cost", std::to_string(grid_best));
  RecordProperty("evaluations", std::to_string(r.evaluations));
  EXPECT_LE(r.score.penalized, grid_best * (1.0 + 1e-3));
}

TEST(Screening, ScenarioParsing) {
  const auto s = ParseScenarios("iso8608:B@30,iso8608:E@8*2");
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[1].road.road_class, 'E');
  EXPECT_EQ(s[1].speed_mps, 8.0);
  EXPECT_EQ(s[1].weight, 2.0);
  EXPECT_THROW(ParseScenarios(""), std::invalid_argument);
  EXPECT_THROW(ParseScenarios("iso8608:C"), std::invalid_argument);
}

TEST(Screening, BadInputsAreNamed) {
  EXPECT_THROW(ScreeningEvaluator(sim::RideVehicle{}, {}, CostWeights{}), std::invalid_argument);
  EXPECT_THROW(ScreeningEvaluator(sim::RideVehicle{}, DefaultRandomRoadScenarios(), CostWeights{0.0, 0.0}), std::invalid_argument);
  EXPECT_THROW(ScreeningEvaluator(sim::RideVehicle{}, DefaultRandomRoadScenarios(), CostWeights{-1.0, 1.0}), std::invalid_argument);
  Constraints c;
  c.liftoff_probability_max = 0.0;
  EXPECT_THROW(ScreeningEvaluator(sim::RideVehicle{}, DefaultRandomRoadScenarios(), CostWeights{}, c), std::invalid_argument);
}

TEST(Screening, InfeasibleCandidatesSayWhichConstraint) {
  sim::RideVehicle v;
  v.travel_compression_m = v.travel_extension_m = 0.004;  // 4 mm of travel cannot hold class D
  const ScreeningEvaluator e(v, DefaultRandomRoadScenarios(), CostWeights{});
  const Score s = e.Evaluate(sim::DamperForce::Linear(370.0));
  EXPECT_FALSE(s.feasible);
  EXPECT_NE(s.violated.find("working space"), std::string::npos) << s.violated;
  EXPECT_GT(s.penalized, s.cost);
}

}  // namespace
}  // namespace dampsel::rank
