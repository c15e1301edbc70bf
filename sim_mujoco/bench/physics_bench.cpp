// Google Benchmarks of the physical world: one world tick of 10 ms (10 MuJoCo steps of
// 1 ms with the MIT law at each; Time column = per tick, physics_steps/s the counter),
// standing and walking under the real leg controllers. Numbers: docs/performance.md,
// "Physical world".
#include <benchmark/benchmark.h>

#include <string>

#include "walknet/config_dir.hpp"
#include "walknet/robustness/benchmark.hpp"
#include "walknet/robustness/closed_loop.hpp"
#include "walknet/sim_mujoco/mujoco_world.hpp"

namespace walknet {
namespace {

void BM_PhysicsTickStanding(benchmark::State& state) {
  MujocoWorld world(loadRobotGeometry(configFile("robots/stick_insect.yaml")), WorldConfig{});
  const LegCommands still{};
  const std::int64_t first = world.physicsSteps();
  for (auto _ : state) {
    world.step(still);
    benchmark::DoNotOptimize(world.body());
  }
  state.counters["physics_steps/s"] =
      benchmark::Counter(double(world.physicsSteps() - first), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_PhysicsTickStanding);

// 10 simulated seconds of the closed loop (six LegControllers and the physical world);
// the counter is simulated seconds per wall second, the real-time factor.
void BM_ClosedLoopWalk10s(benchmark::State& state) {
  const auto setup = robustness::loadBenchmarkSetup(configFile("controller.yaml"), configFile("target_net.yaml"),
                                                    configFile("robots/stick_insect.yaml"));
  const auto loop = robustness::scenarioLoopSetup(setup, configFile("scenarios/flat.yaml"), 0.15, 0.0, 10.0);
  double simulated = 0;
  std::int64_t steps = 0;
  for (auto _ : state) {
    MujocoWorld world(loop.world_robot, loop.world);
    robustness::runClosedLoopIn(world, loop);
    simulated += world.time();
    steps += world.physicsSteps();
  }
  state.counters["sim_s/wall_s"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
  state.counters["physics_steps/s"] = benchmark::Counter(double(steps), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ClosedLoopWalk10s)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace walknet

BENCHMARK_MAIN();
