// The closed loop in lockstep: simulated seconds per wall second, all eight components in
// one process on memq:// (no network), so it measures the controller + world + bus code.
#include <benchmark/benchmark.h>

#include "in_process_system.hpp"

static void BM_ClosedLoopLockstepMemq(benchmark::State& state) {
  const double seconds = 10.0;
  for (auto _ : state) {
    const walknet::Outcome o = walknet::walkInOneProcess(seconds, 0.15);
    benchmark::DoNotOptimize(o.position);
  }
  state.counters["sim_s_per_wall_s"] = benchmark::Counter(seconds * state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ClosedLoopLockstepMemq)->Unit(benchmark::kMillisecond)->Iterations(3)->UseRealTime();

BENCHMARK_MAIN();
