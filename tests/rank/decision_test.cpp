// The decision rank ends in (RankResult::decision) and the margins behind it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "catalogue/build.h"
#include "catalogue/catalogue.h"
#include "rank/rank.h"
#include "ride/metrics.h"

namespace dampsel::rank {
namespace {

// The cost of `f` with each random road's aw and DLC taken from the time
// domain (300 s, seed 7, the same road for the installed damper that
// normalizes it) and each bump's from the screening (a simulation already).
double TimeDomainCost(const sim::RideVehicle& v, const std::vector<Scenario>& scenarios,
                      const std::vector<road::RoadSignal>& roads, const sim::DamperForce& f, const Score& screened,
                      const Score& installed_screened, const std::vector<ride::RideMetrics>& installed_time) {
  double c = 0.0, r = 0.0, w = 0.0;
  for (std::size_t i = 0; i < scenarios.size(); ++i) {
    const double wi = scenarios[i].weight;
    if (scenarios[i].kind == Scenario::Kind::kBump) {
      c += wi * screened.scenarios[i].aw_mps2 / installed_screened.scenarios[i].aw_mps2;
      r += wi * screened.scenarios[i].dlc / installed_screened.scenarios[i].dlc;
    } else {
      const ride::RideMetrics m = ride::EvaluateRide(v, sim::SimulateRide(v, f, roads[i]), 5.0);
      c += wi * m.comfort.aw_mps2 / installed_time[i].comfort.aw_mps2;
      r += wi * m.dlc / installed_time[i].dlc;
    }
    w += wi;
  }
  return 0.5 * (c + r) / w;
}

// The screening's cost against the same cost from the time domain, on every
// complete curve of the shipped catalogue whose screening cost is below 2
// on the paper's car (the range a decision is taken in: 1 = as delivered)
// and on the ideal damper's family around its optimum. Two costs closer than
// the largest such error cannot be told apart by the screening, so
// Decision::kTieMargin must cover it; the figures are test properties
// (ctest -V).
TEST(Decision, TieMarginCoversTheScreeningsCostError) {
  const sim::RideVehicle v;
  const std::vector<Scenario> scenarios = DefaultScenarios();
  const ScreeningEvaluator e(v, scenarios, CostWeights{});
  std::vector<road::RoadSignal> roads;
  for (const Scenario& s : scenarios) {
    roads.push_back(s.kind == Scenario::Kind::kBump ? s.BumpSignal()
                                                    : road::SynthesizeIso8608(s.road, {s.speed_mps, 300.0, 1e-3}, 7));
  }
  const sim::DamperForce installed = sim::DamperForce::Linear(v.car.suspension_damping_Nspm);
  const Score installed_score = e.Evaluate(installed);
  std::vector<ride::RideMetrics> installed_time;
  for (std::size_t i = 0; i < scenarios.size(); ++i) {
    installed_time.push_back(scenarios[i].kind == Scenario::Kind::kBump
                                 ? ride::RideMetrics{}
                                 : ride::EvaluateRide(v, sim::SimulateRide(v, installed, roads[i]), 5.0));
  }

  std::vector<damper::Curve> curves;
  catalogue::Database db = catalogue::Database::Open(":memory:");
  catalogue::BuildFromManifest(db, std::string(DAMPSEL_SOURCE_DIR) + "/db/catalogue.json");
  for (const auto& d : catalogue::ListDampers(db))
    for (const auto& s : catalogue::LoadSettings(db, d.id))
      if (s.complete()) curves.push_back(s.ToCurve());
  const IdealDamperResult ideal = OptimizeIdealDamper(e, v.car.suspension_damping_Nspm);
  for (double fc : {0.7, 1.0, 1.4})
    for (double fr : {0.7, 1.0, 1.4}) {
      IdealDamperParameters p = ideal.parameters;
      p.compression_damping_Nspm *= fc;
      p.rebound_damping_Nspm *= fr;
      curves.push_back(p.ToCurve());
    }
  double worst = 0.0;
  int used = 0;
  for (const damper::Curve& curve : curves) {
    const sim::DamperForce f = sim::DamperForce::FromCurve(curve, 401);
    const Score s = e.Evaluate(f);
    if (!(s.cost < 2.0)) continue;
    const double t = TimeDomainCost(v, scenarios, roads, f, s, installed_score, installed_time);
    worst = std::max(worst, std::abs(t / s.cost - 1.0));
    ++used;
  }
  RecordProperty("curves", used);
  RecordProperty("worst_cost_error", std::to_string(worst));
  std::printf("tie margin check: %d curves, worst |J_time / J_screening - 1| = %.4f\n", used, worst);
  EXPECT_GE(used, 20);
  EXPECT_LE(worst, Decision::kTieMargin);
}

}  // namespace
}  // namespace dampsel::rank

namespace dampsel::rank {
namespace {

Candidate Feasible(int64_t id, double cost) {
  Candidate c;
  c.damper = DamperId{id};
  c.damper_name = "d" + std::to_string(id);
  c.setting = "s";
  c.score.cost = c.score.penalized = cost;
  return c;
}

RankResult Ranking(std::vector<Candidate> candidates, bool installed_feasible, double ideal_cost,
                   bool ideal_feasible = true) {
  RankResult r;
  r.candidates = std::move(candidates);
  r.installed = Score{};
  r.installed->cost = 1.0;
  r.installed->feasible = installed_feasible;
  r.ideal = IdealDamperResult{};
  r.ideal->score.cost = ideal_cost;
  r.ideal->score.feasible = ideal_feasible;
  return r;
}

TEST(Decision, FitKeepOrBuild) {
  // The best feasible candidate 10 % better: fit it, with the headroom to the target.
  Decision d = Decide(Ranking({Feasible(7, 0.90), Feasible(8, 0.91), Feasible(9, 0.95)}, true, 0.85));
  EXPECT_EQ(d.action, Action::kFit);
  ASSERT_TRUE(d.damper);
  EXPECT_EQ(d.damper->value, 7);
  EXPECT_NEAR(d.improvement_pct, 10.0, 1e-12);
  EXPECT_NEAR(d.headroom_pct, 100.0 * (0.90 - 0.85) / 0.90, 1e-12);
  ASSERT_EQ(d.ties.size(), 1u);  // 0.91 is within 2.5 % of 0.90; 0.95 is not
  EXPECT_EQ(d.ties[0].damper.value, 8);
  // Within the tie margin of the installed damper: keep it, and name the tie.
  d = Decide(Ranking({Feasible(7, 0.99)}, true, 0.97));
  EXPECT_EQ(d.action, Action::kKeep);
  EXPECT_FALSE(d.damper);
  EXPECT_EQ(d.cost, 1.0);
  ASSERT_EQ(d.ties.size(), 1u);
  EXPECT_EQ(d.ties[0].damper.value, 7);
  // The target beats both by more than the build threshold.
  d = Decide(Ranking({Feasible(7, 0.95)}, true, 0.80));
  EXPECT_EQ(d.action, Action::kBuild);
  EXPECT_FALSE(d.damper);
  EXPECT_EQ(d.setting, "target");
  EXPECT_NEAR(d.cost, 0.80, 1e-12);
  EXPECT_NEAR(d.improvement_pct, 20.0, 1e-12);
  EXPECT_NEAR(d.headroom_pct, 0.0, 1e-12);
  // The installed damper breaks a limit: a feasible candidate is fitted even when worse in cost.
  d = Decide(Ranking({Feasible(7, 1.05)}, false, 1.0));
  EXPECT_EQ(d.action, Action::kFit);
  EXPECT_LT(d.improvement_pct, 0.0);
  // Nothing feasible, the installed damper included: build, and say when the target is infeasible too.
  Candidate bad = Feasible(7, 0.9);
  bad.score.feasible = false;
  d = Decide(Ranking({bad}, false, 0.9));
  EXPECT_EQ(d.action, Action::kBuild);
  EXPECT_TRUE(d.ties.empty());  // an infeasible candidate is no tie
  d = Decide(Ranking({bad}, false, 0.9, false));
  EXPECT_EQ(d.action, Action::kBuild);
  EXPECT_TRUE(std::isnan(d.headroom_pct));
  EXPECT_NE(d.reason.find("the target breaks a constraint too"), std::string::npos) << d.reason;
  // No feasible candidate, the installed damper feasible: keep.
  d = Decide(Ranking({bad}, true, 0.97));
  EXPECT_EQ(d.action, Action::kKeep);
  EXPECT_EQ(d.reason, "no catalogue candidate meets the constraints");
  EXPECT_THROW(ActionFromString("swap"), std::invalid_argument);
  for (const Action a : {Action::kFit, Action::kKeep, Action::kBuild}) EXPECT_EQ(ActionFromString(ToString(a)), a);
}

}  // namespace
}  // namespace dampsel::rank
