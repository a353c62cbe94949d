// H2 synthesis and closed-loop simulation throughput (issue: model and controller).
#include <benchmark/benchmark.h>

#include "control/impedance.h"
#include "sim/closed_loop.h"
#include "sim/discretize.h"
#include "verify/emulation.h"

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
void SimulateSteps(benchmark::State& state, const lti::StateSpace& sys) {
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

// The two-degree-of-freedom loop (issue 11) with the 50 Hz actuator and the
// lead N = 4: 9 states (plant 4 + I1 1 + F 2 + lead 1 + actuator 1).
void BM_TwoDofLoopSteps(benchmark::State& state) {
  const auto design = control::DesignImpedanceController(kCar, control::ImpedanceReference::Scaled(kCar, 1.0, 1.0));
  sim::LoopOptions o;
  o.kind = sim::ControllerKind::kTwoDof;
  o.actuator_time_constant_s = verify::ActuatorLimits{}.time_constant_s();
  SimulateSteps(state,
                sim::ImpedanceLoop(kCar, {1000.0, kCar.suspension_stiffness_Npm}, design.synthesis.controller, o));
}
BENCHMARK(BM_TwoDofLoopSteps)->Arg(120000);

// The nonlinear emulation (verify::Emulate) of a knee curve on 10 s of
// ISO 8608 C at 20 m/s: items are RK4 steps of the loop (0.1 ms), the
// passive reference and the Wk weighting of the errors included.
void BM_NonlinearEmulationSteps(benchmark::State& state) {
  const sim::RideVehicle v;
  verify::EmulationController k;
  k.kind = static_cast<sim::ControllerKind>(state.range(0));
  k.feedback = control::DesignImpedanceController(kCar, control::ImpedanceReference::Scaled(kCar, 1.0, 1.0))
                   .synthesis.controller;
  k.lead_ratios = {4.0};
  const damper::Curve curve{damper::Branch({0.02, 0.1, 0.3}, {60, 150, 300}),
                            damper::Branch({0.02, 0.1, 0.3}, {40, 110, 250})};
  const sim::DamperForce force = sim::DamperForce::FromCurve(curve);
  const road::RoadSignal road = road::SynthesizeIso8608(road::Iso8608{}, {20.0, 10.0, 1e-3}, 1);
  const verify::EmulationOptions o;
  for (auto _ : state) benchmark::DoNotOptimize(verify::Emulate(v, force, k, road, o));
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(road.size() - 1) * 10);
}
BENCHMARK(BM_NonlinearEmulationSteps)
    ->Arg(static_cast<int>(sim::ControllerKind::kPaper))
    ->Arg(static_cast<int>(sim::ControllerKind::kTwoDof))
    ->Unit(benchmark::kMillisecond);

void BM_PassiveCarSteps(benchmark::State& state) {
  SimulateSteps(state, sim::EquivalentPassiveCar(kCar, control::ImpedanceReference::Scaled(kCar, 0.5, 1.0)));
}
BENCHMARK(BM_PassiveCarSteps)->Arg(120000);

}  // namespace

BENCHMARK_MAIN();
