// Rig figures (issue: rig import, fit, match): the Ceres output-error fit of
// a 30 s record at 1 kHz (1 % sensor noise) for each reference model, and
// reading the record from its CSV file.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "rig/fit.h"
#include "rig/record.h"

namespace {

using namespace dampsel;

const rig::RigRecord& Record() {
  static const rig::RigRecord r = [] {
    sim::RideVehicle v;
    road::Iso8608 c;
    const road::RoadSignal road = road::SynthesizeIso8608(c, {20.0, 30.0, 1e-3}, 7);
    const damper::Curve curve{damper::Branch({0.05, 0.5, 1.0, 2.0}, {100.0, 500.0, 800.0, 1400.0}),
                              damper::Branch({0.05, 0.5, 1.0, 2.0}, {150.0, 1100.0, 1700.0, 2900.0})};
    rig::RigRecord rec = rig::RecordFromRide(v, road, sim::SimulateRide(v, sim::DamperForce::FromCurve(curve), road));
    rig::AddSensorNoise(&rec, 0.01, 1);
    return rec;
  }();
  return r;
}

void BM_FitThirtySecondsAt1kHz(benchmark::State& state) {
  const auto model = static_cast<rig::ReferenceModel>(state.range(0));
  int iterations = 0;
  for (auto _ : state) {
    const rig::ReferenceFit f = rig::FitReference(Record(), {model});
    iterations = f.iterations;
    if (!f.Converged()) state.SkipWithError(damper::ToString(f.termination));
  }
  state.SetLabel(rig::ToString(model));
  state.counters["ceres_iterations"] = iterations;
  state.counters["samples"] = static_cast<double>(Record().size());
}
BENCHMARK(BM_FitThirtySecondsAt1kHz)
    ->Arg(static_cast<int>(rig::ReferenceModel::kLinear))
    ->Arg(static_cast<int>(rig::ReferenceModel::kAsymmetric))
    ->Arg(static_cast<int>(rig::ReferenceModel::kBilinear))
    ->Unit(benchmark::kMillisecond);

void BM_ReadRecordCsv(benchmark::State& state) {
  const std::string path = (std::filesystem::temp_directory_path() / "dampsel_bench_rig.csv").string();
  rig::WriteRigRecord(path, Record());
  for (auto _ : state) benchmark::DoNotOptimize(rig::ReadRigRecord(path));
  std::filesystem::remove(path);
}
BENCHMARK(BM_ReadRecordCsv)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
