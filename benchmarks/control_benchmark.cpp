// H2 synthesis and closed-loop simulation throughput (issue: model and controller).
#include <benchmark/benchmark.h>

#include "control/impedance.h"
#include "sim/closed_loop.h"
#include "sim/discretize.h"

namespace {

using namespace dampsel;

const model::QuarterCar kCar;

// The paper's design: PP (eq. 24) → augmented plant → SB10HD → reduction.
void BM_PaperH2Design(benchmark::State& state) {
  const auto nominal = control::ImpedanceReference::Scaled(kCar, 1.0, 1.0);
  for (auto _ : state) {
    benchmark::DoNotOptimize(control::DesignImpedanceController(kCar, nominal));
  }
}
BENCHMARK(BM_PaperH2Design)->Unit(benchmark::kMicrosecond);

// SB10HD alone on the augmented nominal plant.
void BM_Sb10hdOnly(benchmark::State& state) {
  const auto plant = control::AugmentMixedSensitivity(
      control::DesignPlant(kCar, control::ImpedanceReference::Scaled(kCar, 1.0, 1.0)), control::PaperWeights());
  for (auto _ : state) benchmark::DoNotOptimize(control::SynthesizeH2(plant));
}
BENCHMARK(BM_Sb10hdOnly)->Unit(benchmark::kMicrosecond);

// Steps per second of the 7-state emulation loop (plant 4 + I1 1 + F 2) and,
// as the baseline in the same run, the 4-state passive car.
void SimulateSteps(benchmark::State& state, const control::StateSpace& sys) {
  const sim::DiscreteLti d = sim::DiscretizeFirstOrderHold(sys, 1e-3);
  const std::vector<double> road(static_cast<std::size_t>(state.range(0)), 0.01);
  for (auto _ : state) benchmark::DoNotOptimize(sim::SimulateSingleInput(d, road));
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

void BM_EmulationLoopSteps(benchmark::State& state) {
  const auto design = control::DesignImpedanceController(kCar, control::ImpedanceReference::Scaled(kCar, 1.0, 1.0));
  SimulateSteps(state, sim::ImpedanceLoop(kCar, control::ImpedanceReference::Scaled(kCar, 0.5, 1.0),
                                          design.synthesis.controller));
}
BENCHMARK(BM_EmulationLoopSteps)->Arg(120000);

void BM_PassiveCarSteps(benchmark::State& state) {
  SimulateSteps(state, sim::EquivalentPassiveCar(kCar, control::ImpedanceReference::Scaled(kCar, 0.5, 1.0)));
}
BENCHMARK(BM_PassiveCarSteps)->Arg(120000);

}  // namespace

BENCHMARK_MAIN();
