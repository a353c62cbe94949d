// Ride evaluation figures (issue: roads, ISO 2631-1, nonlinear quarter car,
// exact path): one nonlinear catalogue damper on 120 s of road at 1 kHz, and
// exact-path evaluations per second; baselines in the same run.
#include <benchmark/benchmark.h>

#include "ride/metrics.h"
#include "ride/stochastic.h"

namespace {

using namespace dampsel;

// A digressive curve with the shape of the Öhlins charts (0.25 m/s range).
damper::Curve Curve() {
  std::vector<double> v, c, r;
  for (double s = 0.002; s <= 0.254; s += 0.002) {
    v.push_back(s);
    c.push_back(3000.0 * s / (1.0 + 12.0 * s));
    r.push_back(2200.0 * s / (1.0 + 10.0 * s));
  }
  return {damper::Branch(v, c), damper::Branch(v, r)};
}

const road::RoadSignal& Road() {
  static const road::RoadSignal r = [] {
    road::Iso8608 iso;
    road::SamplingOptions s;
    s.speed_mps = 20.0;
    s.duration_s = 120.0;
    return road::SynthesizeIso8608(iso, s, 1);
  }();
  return r;
}

void BM_RideSimulationNonlinear(benchmark::State& state) {
  const sim::RideVehicle v;
  const sim::DamperForce d = sim::DamperForce::FromCurve(Curve());
  for (auto _ : state) benchmark::DoNotOptimize(sim::SimulateRide(v, d, Road()));
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(Road().size()));
}
BENCHMARK(BM_RideSimulationNonlinear)->Unit(benchmark::kMillisecond);

void BM_RideEvaluationNonlinear(benchmark::State& state) {  // simulation + Wk filter + all metrics
  const sim::RideVehicle v;
  const sim::DamperForce d = sim::DamperForce::FromCurve(Curve());
  for (auto _ : state) benchmark::DoNotOptimize(ride::EvaluateRide(v, sim::SimulateRide(v, d, Road()), 0.0));
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(Road().size()));
}
BENCHMARK(BM_RideEvaluationNonlinear)->Unit(benchmark::kMillisecond);

void BM_RideSimulationLinear(benchmark::State& state) {  // baseline: the same integrator, linear damper
  const sim::RideVehicle v;
  const sim::DamperForce d = sim::DamperForce::Linear(1000.0);
  for (auto _ : state) benchmark::DoNotOptimize(sim::SimulateRide(v, d, Road()));
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(Road().size()));
}
BENCHMARK(BM_RideSimulationLinear)->Unit(benchmark::kMillisecond);

void BM_ExactPathEvaluate(benchmark::State& state) {
  const ride::ExactRidePath path(sim::RideVehicle{}, road::Iso8608{}, 20.0);
  double c = 1000.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(path.Evaluate(c));
    c = c < 3000.0 ? c + 1.0 : 1000.0;
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["nodes"] = static_cast<double>(path.nodes());
}
BENCHMARK(BM_ExactPathEvaluate);

void BM_ExactPathLinearizeNonlinear(benchmark::State& state) {
  const ride::ExactRidePath path(sim::RideVehicle{}, road::Iso8608{}, 20.0);
  const sim::DamperForce d = sim::DamperForce::FromCurve(Curve());
  for (auto _ : state) benchmark::DoNotOptimize(path.Evaluate(ride::Linearize(path, d).damper_rate_Nspm));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_ExactPathLinearizeNonlinear)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
