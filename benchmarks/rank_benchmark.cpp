// Ranking figures (issue: dampsel rank): the README's main job end to end
// (shipped catalogue, default scenarios, verification of the top 10) on one
// thread and on every core in the same run, one screening evaluation, and
// the scale job: 10,000 generated dampers.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <random>
#include <sstream>

#include "catalogue/build.h"
#include "catalogue/catalogue.h"
#include "cli/app.h"
#include "rank/rank.h"

namespace {

namespace fs = std::filesystem;
using namespace dampsel;

std::string TempFile(const std::string& name) { return (fs::temp_directory_path() / name).string(); }

// `dampsel rank --verify` in-process; Arg = threads (0: every core).
void BM_DefaultJobWithVerification(benchmark::State& state) {
  const std::string db = TempFile("dampsel_bench_rank.sqlite");
  catalogue::BuildCatalogueFile(std::string(DAMPSEL_SOURCE_DIR) + "/db/catalogue.json", db);
  const std::vector<std::string> args = {"rank", "--verify", "--db", db, "--threads", std::to_string(state.range(0))};
  for (auto _ : state) {
    std::ostringstream out, err;
    if (cli::Main(args, out, err) != 0) state.SkipWithError(err.str().c_str());
    benchmark::DoNotOptimize(out.str());
  }
  for (const char* s : {"", "-wal", "-shm"}) fs::remove(db + s);
}
BENCHMARK(BM_DefaultJobWithVerification)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

// One screening evaluation of a tabulated curve on the default scenarios.
void BM_ScreeningEvaluation(benchmark::State& state) {
  const rank::ScreeningEvaluator e(sim::RideVehicle{}, rank::DefaultScenarios(), rank::CostWeights{});
  const rank::IdealDamperParameters p{800.0, 1600.0, 0.1, 0.4};
  const damper::Curve curve = p.ToCurve();
  for (auto _ : state) benchmark::DoNotOptimize(e.Evaluate(curve));
}
BENCHMARK(BM_ScreeningEvaluation)->Unit(benchmark::kMicrosecond);

// 10,000 dampers, 20 makes: 9,800 fixed (one asymmetric digressive curve,
// 8 + 8 points) and 200 adjustable (LS and HS sweeps of 4 settings each
// through a common base, 7 settings), rates log-uniform over 300–5000 N·s/m.
// settings_per_damper = 1: the 10k job; 10: 10⁵ curves (every fixed damper
// has ten settings at rates spread ±50 %, every adjustable one a cross of
// LS 0–5 at HS 0 and HS 1–4 at LS 0).
std::string BuildScaleCatalogue(int settings_per_damper) {
  {
    const std::string p = TempFile("dampsel_bench_rank_scale_" + std::to_string(settings_per_damper) + ".sqlite");
    for (const char* s : {"", "-wal", "-shm"}) fs::remove(p + s);
    catalogue::Database db = catalogue::Database::Open(p);
    catalogue::Transaction t(db);
    auto damper = db.Prepare("INSERT INTO damper(make, model, valving, adjustable, kind) VALUES (?, ?, '', ?, 'user')");
    auto adjuster =
        db.Prepare("INSERT INTO adjuster(damper_id, name, unit, meaning, step) VALUES (?, ?, 'clicks', '', 1)");
    auto setting = db.Prepare("INSERT INTO setting(damper_id, label) VALUES (?, ?)");
    auto position = db.Prepare("INSERT INTO setting_adjuster VALUES (?, ?, ?)");
    auto point = db.Prepare("INSERT INTO curve_point VALUES (?, ?, ?, ?)");
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> log_rate(std::log(300.0), std::log(5000.0)), ratio(1.2, 3.0),
        knee(0.05, 0.2);
    auto add_setting = [&](int64_t did, const std::string& label, double c, double rebound_ratio, double k) {
      setting.Bind(1, did).Bind(2, label).Run();
      const int64_t sid = db.LastInsertRowId();
      for (int i = 1; i <= 8; ++i) {
        const double v = 0.03 * i * i;
        const double f = v <= k ? c * v : c * k + 0.4 * c * (v - k);
        point.Bind(1, sid).Bind(2, "compression").Bind(3, -v).Bind(4, -f).Run();
        point.Bind(1, sid).Bind(2, "rebound").Bind(3, v).Bind(4, rebound_ratio * f).Run();
      }
      return sid;
    };
    for (int d = 0; d < 10000; ++d) {
      const bool adjustable = d % 50 == 0;
      std::string make = "Make", model = "M";
      make += std::to_string(d % 20);
      model += std::to_string(d);
      damper.Bind(1, make).Bind(2, model).Bind(3, adjustable ? 1 : 0).Run();
      const int64_t did = db.LastInsertRowId();
      const double c = std::exp(log_rate(rng)), r = ratio(rng), k = knee(rng);
      if (!adjustable) {
        for (int k_set = 0; k_set < settings_per_damper; ++k_set) {
          const double spread = settings_per_damper == 1 ? 1.0 : 0.5 + k_set / (settings_per_damper - 1.0);
          std::string label = settings_per_damper == 1 ? "fixed" : "s";  // appended: GCC 12's false -Wrestrict
          if (settings_per_damper > 1) label += std::to_string(k_set);
          add_setting(did, label, c * spread, r, k);
        }
        continue;
      }
      for (const char* a : {"LS", "HS"}) adjuster.Bind(1, did).Bind(2, a).Run();
      const int sweep = settings_per_damper == 1 ? 3 : 5;
      for (int ls = 0; ls <= sweep; ++ls) {
        for (int hs = 0; hs <= (settings_per_damper == 1 ? 3 : 4); ++hs) {
          if (ls != 0 && hs != 0) continue;  // a cross through (0, 0)
          const int64_t sid = add_setting(did, std::to_string(ls) + "-" + std::to_string(hs), c * (1.0 + 0.5 * ls), r,
                                          k * (1.0 + 0.3 * hs));
          position.Bind(1, sid).Bind(2, "LS").Bind(3, ls).Run();
          position.Bind(1, sid).Bind(2, "HS").Bind(3, hs).Run();
        }
      }
    }
    t.Commit();
    return p;
  }
}

const std::string& ScaleCatalogue() {
  static const std::string path = BuildScaleCatalogue(1);
  return path;
}

// The full job on the scale catalogue: screen and optimize every damper,
// time-domain check and verification of the top 10, on every core.
void BM_RankTenThousandDampers(benchmark::State& state) {
  catalogue::Database db = catalogue::Database::Open(ScaleCatalogue());
  rank::RankOptions o;
  o.verify = true;
  int evaluations = 0;
  for (auto _ : state) {
    const rank::RankResult r =
        rank::RankDampers(catalogue::LoadCandidates(db), sim::RideVehicle{}, rank::DefaultScenarios(), o);
    evaluations = r.evaluations;
    benchmark::DoNotOptimize(r.candidates.data());
  }
  state.counters["evaluations"] = evaluations;
}
BENCHMARK(BM_RankTenThousandDampers)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);

// 10⁵ curves: 10⁴ dampers of ten settings each, the same job.
void BM_RankHundredThousandCurves(benchmark::State& state) {
  static const std::string path = BuildScaleCatalogue(10);
  catalogue::Database db = catalogue::Database::Open(path);
  rank::RankOptions o;
  o.verify = true;
  int evaluations = 0;
  std::size_t curves = 0;
  for (auto _ : state) {
    const std::vector<damper::CatalogueDamper> dampers = catalogue::LoadCandidates(db);
    curves = 0;
    for (const auto& d : dampers) curves += d.measured.size();
    const rank::RankResult r = rank::RankDampers(dampers, sim::RideVehicle{}, rank::DefaultScenarios(), o);
    evaluations = r.evaluations;
    benchmark::DoNotOptimize(r.candidates.data());
  }
  state.counters["evaluations"] = evaluations;
  state.counters["curves"] = static_cast<double>(curves);
}
BENCHMARK(BM_RankHundredThousandCurves)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
