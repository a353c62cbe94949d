// Catalogue figures (issue: damper catalogue): building the shipped
// catalogue, `show ID` end to end, and `list` with a filter over a generated
// catalogue of 100,000 curves (built here, never shipped).
#include <benchmark/benchmark.h>

#include <filesystem>
#include <random>
#include <sstream>

#include "catalogue/build.h"
#include "catalogue/catalogue.h"
#include "cli/app.h"

namespace {

namespace fs = std::filesystem;
using namespace dampsel;

const std::string kManifest = std::string(DAMPSEL_SOURCE_DIR) + "/db/catalogue.json";

std::string TempFile(const std::string& name) { return (fs::temp_directory_path() / name).string(); }

void BM_BuildShippedCatalogue(benchmark::State& state) {
  const std::string out = TempFile("dampsel_bench_build.sqlite");
  for (auto _ : state) benchmark::DoNotOptimize(catalogue::BuildCatalogueFile(kManifest, out));
  fs::remove(out);
}
BENCHMARK(BM_BuildShippedCatalogue)->Unit(benchmark::kMillisecond);

// The whole command in-process: parse argv, open the file, load, compute the
// figures, read the fits, format. Output goes to a string.
void BM_ShowEndToEnd(benchmark::State& state) {
  const std::string db = TempFile("dampsel_bench_show.sqlite");
  catalogue::BuildCatalogueFile(kManifest, db);
  const std::vector<std::string> args = {"show", std::to_string(state.range(0)), "--db", db};
  for (auto _ : state) {
    std::ostringstream out, err;
    if (cli::Main(args, out, err) != 0) state.SkipWithError(err.str().c_str());
    benchmark::DoNotOptimize(out.str());
  }
  fs::remove(db);
}
BENCHMARK(BM_ShowEndToEnd)->Arg(1)->Arg(3)->Unit(benchmark::kMillisecond);

// 100,000 curves: 10,000 dampers of 10 settings, 2 × 8 points each, 20 makes.
const std::string& ScaleCatalogue() {
  static const std::string path = [] {
    const std::string p = TempFile("dampsel_bench_scale.sqlite");
    for (const char* s : {"", "-wal", "-shm"}) fs::remove(p + s);
    catalogue::Database db = catalogue::Database::Open(p);
    catalogue::Transaction t(db);
    auto damper = db.Prepare("INSERT INTO damper(make, model, valving, adjustable, kind) VALUES (?, ?, '', ?, 'user')");
    auto setting = db.Prepare("INSERT INTO setting(damper_id, label) VALUES (?, ?)");
    auto point = db.Prepare("INSERT INTO curve_point VALUES (?, ?, ?, ?)");
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> c(500.0, 5000.0);
    for (int d = 0; d < 10000; ++d) {
      std::string make = "Make", model = "M";
      make += std::to_string(d % 20);
      model += std::to_string(d);
      damper.Bind(1, make).Bind(2, model).Bind(3, d % 2).Run();
      const int64_t did = db.LastInsertRowId();
      for (int s = 0; s < 10; ++s) {
        setting.Bind(1, did).Bind(2, std::to_string(s)).Run();
        const int64_t sid = db.LastInsertRowId();
        const double k = c(rng);
        for (int i = 1; i <= 8; ++i) {
          const double v = 0.04 * i;
          point.Bind(1, sid).Bind(2, "compression").Bind(3, -v).Bind(4, -k * v).Run();
          point.Bind(1, sid).Bind(2, "rebound").Bind(3, v).Bind(4, 1.5 * k * v).Run();
        }
      }
    }
    t.Commit();
    return p;
  }();
  return path;
}

void BM_ListFilteredOf100kCurves(benchmark::State& state) {
  const std::vector<std::string> args = {"list", "--db", ScaleCatalogue(), "--make", "Make7", "--adjustable", "--csv"};
  for (auto _ : state) {
    std::ostringstream out, err;
    if (cli::Main(args, out, err) != 0) state.SkipWithError(err.str().c_str());
    benchmark::DoNotOptimize(out.str());
  }
}
BENCHMARK(BM_ListFilteredOf100kCurves)->Unit(benchmark::kMillisecond);

// Baseline in the same run: the unfiltered list of the shipped catalogue.
void BM_ListShipped(benchmark::State& state) {
  const std::string db = TempFile("dampsel_bench_list.sqlite");
  catalogue::BuildCatalogueFile(kManifest, db);
  const std::vector<std::string> args = {"list", "--db", db};
  for (auto _ : state) {
    std::ostringstream out, err;
    cli::Main(args, out, err);
    benchmark::DoNotOptimize(out.str());
  }
  fs::remove(db);
}
BENCHMARK(BM_ListShipped)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
