#include "rank/rank.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "common/text.h"

namespace dampsel::rank {
namespace {

// A synthetic catalogue of linear dampers (as two-point curves) at factors of
// the cost optimum c*: the known answer is the order of |log(c/c*)| on each
// side, and c* first.
TEST(Rank, SyntheticCatalogueOfLinearDampersComesOutInOrder) {
  const ScreeningEvaluator e(sim::RideVehicle{}, DefaultRandomRoadScenarios(), CostWeights{});
  double best_c = 0.0, best = INFINITY;
  for (double c = 200.0; c <= 4000.0; c += 10.0) {
    const double j = e.Evaluate(sim::DamperForce::Linear(c)).cost;
    if (j < best) best = j, best_c = c;
  }
  catalogue::Database db = catalogue::Database::Open(":memory:");
  const std::vector<double> factors = {2.5, 1.0, 0.5, 1.6, 0.75};
  for (std::size_t i = 0; i < factors.size(); ++i) {
    const double c = factors[i] * best_c;
    catalogue::ParsedCurveFile f;
    f.path = "synthetic" + std::to_string(i);
    catalogue::ParsedSetting s;
    s.label = "linear";
    for (double v : {0.05, 0.5, 1.0, 2.0}) {
      s.compression.speed_mps.push_back(v), s.compression.force_N.push_back(c * v);
      s.rebound.speed_mps.push_back(v), s.rebound.force_N.push_back(c * v);
    }
    f.settings.push_back(s);
    catalogue::DamperInfo info;
    info.make = "Synthetic";
    info.model = "x" + ToText(factors[i]);
    catalogue::ImportCurves(db, {&f, f.path, "", info, false});
  }
  RankOptions o;
  o.top = 0;
  const RankResult r = RankCatalogue(db, sim::RideVehicle{}, DefaultRandomRoadScenarios(), o);
  ASSERT_EQ(r.candidates.size(), 5u);
  std::vector<std::string> order;
  for (const auto& c : r.candidates) order.push_back(c.damper_name);
  // c* first; then 0.75 (|log| 0.29) before 1.6 (0.47) is not implied by
  // symmetry, so check each side's order and the winner only.
  EXPECT_EQ(order[0], "Synthetic x1");
  auto pos = [&](const std::string& n) { return std::find(order.begin(), order.end(), n) - order.begin(); };
  EXPECT_LT(pos("Synthetic x0.75"), pos("Synthetic x0.5"));
  EXPECT_LT(pos("Synthetic x1.6"), pos("Synthetic x2.5"));
}

TEST(Rank, EmptyCatalogueAndBadOptionsAreErrors) {
  catalogue::Database db = catalogue::Database::Open(":memory:");
  EXPECT_THROW(RankCatalogue(db, sim::RideVehicle{}, DefaultRandomRoadScenarios(), {}), std::invalid_argument);
  RankOptions zero;
  zero.weights = {0.0, 0.0};
  EXPECT_THROW(zero.Validate(), std::invalid_argument);
  RankOptions negative;
  negative.top = -1;
  EXPECT_THROW(negative.Validate(), std::invalid_argument);
}

}  // namespace
}  // namespace dampsel::rank
