// Google Benchmarks of the kinematic world: one world step (Time column = per step), and a lockstep
// run of the sim node with scripted legs on one in-process memq bus (simulated seconds
// per wall second). Numbers: docs/performance.md, "Simulator".
#include <benchmark/benchmark.h>

#include <cmath>
#include <string>

#include "scripted_legs.hpp"
#include "walknet/config_dir.hpp"
#include "walknet/message_bus/lcm_bus.hpp"
#include "walknet/sim_kinematic/kinematic_world.hpp"
#include "walknet/sim_kinematic/sim_node.hpp"

namespace walknet {
namespace {

const std::string kRobotFile = configFile("robots/stick_insect.yaml");

// Stance legs retracting, one leg swinging: the fit, lift-off test, IK and swing checks.
void BM_WorldStep(benchmark::State& state) {
  WorldConfig config;
  config.blocks.push_back({2.0, 2.2, -1, 1, 0.25});
  KinematicWorld world(loadRobotGeometry(kRobotFile), config);
  LegCommands commands;
  for (int k = 0; k < 200; ++k) {
    for (LegId leg : kAllLegs) commands[index(leg)] = {JointAngles(-0.1 * std::sin(0.05 * k), 0.0, 0.0), true};
    world.step(commands);
  }
  int k = 0;
  for (auto _ : state) {
    for (LegId leg : kAllLegs)
      commands[index(leg)] = {JointAngles(0.1 * std::sin(0.05 * k + index(leg)), 0.02 * std::cos(0.05 * k), 0.0), true};
    world.step(commands);
    ++k;
    benchmark::DoNotOptimize(world.body());
  }
}
BENCHMARK(BM_WorldStep);

void BM_LockstepRunScriptedLegs(benchmark::State& state) {
  const RobotGeometry robot = loadRobotGeometry(kRobotFile);
  double simulated = 0.0;
  for (auto _ : state) {
    LcmBus bus("memq://");
    const Channels channels("B_");
    SteadyClock clock;
    KinematicWorld world(robot, WorldConfig{});
    ScriptedLegs legs(bus, channels, robot, world.config().dt);
    SimNodeOptions options;
    options.mode = SimMode::Lockstep;
    options.duration = 10.0;
    options.wait_for_agents = 0;
    options.print_status = false;
    SimNode node(bus, clock, world, channels, options);
    node.run([] { return false; });
    simulated += world.time();
    benchmark::DoNotOptimize(world.body());
  }
  // Rates divide by the wall time of the run (UseRealTime), i.e. simulated s per wall s.
  state.counters["sim_s_per_wall_s"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_LockstepRunScriptedLegs)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace walknet

BENCHMARK_MAIN();
