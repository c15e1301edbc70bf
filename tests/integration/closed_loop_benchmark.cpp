// The closed loop in lockstep: simulated seconds per wall second, all eight components in
// one process on memq:// (no network), so it measures the controller + world + bus code;
// and the same loop without a bus, as the robustness benchmark runs it (one thread).
#include <benchmark/benchmark.h>

#include "in_process_system.hpp"
#include "walknet/robustness/closed_loop.hpp"

static void BM_ClosedLoopLockstepMemq(benchmark::State& state) {
  const double seconds = 10.0;
  for (auto _ : state) {
    const walknet::Outcome o = walknet::walkInOneProcess(seconds, 0.15);
    benchmark::DoNotOptimize(o.position);
  }
  state.counters["sim_s_per_wall_s"] = benchmark::Counter(seconds * state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ClosedLoopLockstepMemq)->Unit(benchmark::kMillisecond)->Iterations(3)->UseRealTime();

static void BM_ClosedLoopWithoutBus(benchmark::State& state) {
  const double seconds = 10.0;
  walknet::robustness::ClosedLoopSetup setup;
  setup.world_robot = setup.controller_robot = walknet::loadRobotGeometry(walknet::kConfig + "robots/stick_insect.yaml");
  setup.parameters = walknet::loadControllerParameters(walknet::kConfig + "controller.yaml");
  setup.target_nets = walknet::loadTargetNets(walknet::kConfig + "target_net.yaml");
  setup.world = walknet::loadScenario(walknet::kConfig + "scenarios/flat.yaml");
  setup.profile = walknet::SetpointProfile::constant(true, 0.15, 0.0);
  setup.duration_s = seconds;
  for (auto _ : state) {
    const walknet::analysis::RunRecord record = walknet::robustness::runClosedLoop(setup);
    benchmark::DoNotOptimize(record.body.back().position);
  }
  state.counters["sim_s_per_wall_s"] = benchmark::Counter(seconds * state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ClosedLoopWithoutBus)->Unit(benchmark::kMillisecond)->Iterations(5)->UseRealTime();

BENCHMARK_MAIN();
