// The cost of one cycle of hw_bridge's node (ask 18 motors for their state and read the
// replies, check faults, estimate 6 foot loads and the body pose, publish them and take the
// six answers, integrate, encode and send 18 commands) against emulated motors on
// in-process buses, and the CAN bus load that cycle makes at several rates and bitrates.
#include <benchmark/benchmark.h>
#include <spdlog/spdlog.h>

#include <cstdio>
#include <memory>

#include "bridge_rig.hpp"
#include "walknet/actuator/fake_can_bus.hpp"
#include "walknet/actuator/mit_motor_codec.hpp"
#include "walknet/actuator/motor_emulator.hpp"
#include "walknet/config_dir.hpp"
#include "walknet/hw_bridge/bus_load.hpp"
#include "walknet/message_bus/lcm_bus.hpp"

namespace walknet {
namespace {

const std::string kJointMap = configFile("hardware/joint_map.yaml");

// The cycle hw_bridge runs (BridgeNode::cycle) on a memq:// bus and a fake clock, with
// constant-velocity legs answering every tick: sample(), the motors answer, sense(), the
// body state and six leg sensors published, the six answers dispatched, actuate() (two
// exchanges per motor). The motors' work is not timed. One period of the clock per cycle.
void runCycles(benchmark::State& state, BridgeNodeOptions options) {
  const JointMap map = loadJointMap(kJointMap);
  const RobotGeometry geometry = loadRobotGeometry(configFile("robots/stick_insect.yaml"));
  const MitMotorCodec codec(map.host_id);
  std::vector<std::unique_ptr<FakeCanNetwork>> nets;
  std::vector<std::pair<FakeCanEndpoint*, std::unique_ptr<MotorEmulator>>> motors;
  std::map<std::string, CanBus*> buses;
  for (const auto& name : map.buses()) {
    nets.push_back(std::make_unique<FakeCanNetwork>(name));
    buses[name] = &nets.back()->endpoint();
    motors.emplace_back(&nets.back()->endpoint(), std::make_unique<MotorEmulator>(codec, emulatedMotors(map, name)));
  }
  HardwareBridge bridge(map, geometry, codec, buses);
  auto respond = [&] {
    std::vector<CanFrame> frames;
    bool answered = false;
    for (auto& [endpoint, emulator] : motors) {
      endpoint->receive(frames);
      for (const auto& f : frames)
        if (auto r = emulator->handle(f)) answered = endpoint->send(*r) || answered;
      frames.clear();
    }
    for (auto& n : nets) n->clearLog();
    return answered;
  };
  LcmBus bus("memq://");
  const Channels channels("BENCH_");
  FakeClock clock;
  const Duration period = fromSeconds(1.0 / (options.can_rate_hz > 0 ? options.can_rate_hz : options.rate_hz));
  options.auto_activate = true;
  options.insecure = true;  // memq:// in this process only
  options.rest_height = geometry.body.rest_height;
  ConstantVelocityLegs legs(bus, channels);
  legs.setAll({0.1, -0.05, 0.02});
  BridgeNode node(bus, clock, bridge, channels, options, inProcessWaits(bus, clock, [&] {
                    state.PauseTiming();
                    const bool answered = respond();
                    state.ResumeTiming();
                    return answered;
                  }));
  respond();
  for (auto _ : state) {
    clock.advance(period);
    benchmark::DoNotOptimize(node.cycle());
    state.PauseTiming();
    respond();
    state.ResumeTiming();
  }
  state.counters["frames_per_cycle"] = double(bridge.counters().frames_sent) / double(bridge.counters().cycles);
  if (bridge.legMode(LegId::L1) != LegMode::Commanded) state.SkipWithError("the bridge left the commanded mode");
  if (node.lateTicks() > 0) state.SkipWithError("a tick went without every answer");
}

void BM_BridgeCycle(benchmark::State& state) { runCycles(state, {}); }
BENCHMARK(BM_BridgeCycle);

// The CAN cycle ten times faster than the ticks (--rate 100 --can-rate 1000): per CAN
// cycle one exchange per motor (the replies to the last commands read, the latest answers
// sent), every tenth publishes a tick and dispatches six answers.
void BM_BridgeCanCycleAt10xTheTickRate(benchmark::State& state) {
  BridgeNodeOptions options;
  options.can_rate_hz = 10 * options.rate_hz;
  runCycles(state, options);
}
BENCHMARK(BM_BridgeCanCycleAt10xTheTickRate);

void printBusLoad() {
  const JointMap map = loadJointMap(kJointMap);
  std::printf("CAN frame: 8 data bytes = %d bits (%d worst-case stuffing), 6 bytes = %d (%d)\n",
              canFrameBits(8, false), canFrameBits(8, true), canFrameBits(6, false), canFrameBits(6, true));
  std::printf("%-8s %-6s %-8s %-10s %-12s %-10s\n", "rate_Hz", "bus", "motors", "bitrate", "load_nominal", "load_worst");
  for (double rate : {100.0, 200.0, 500.0, 1000.0})
    for (double bitrate : {500e3, 1e6}) {
      const auto loads = busLoad(map, rate, bitrate);
      const BusLoad& b = loads.front();  // every bus of the shipped map carries 6 motors
      std::printf("%-8.0f %-6s %-8d %-10.0f %-12.3f %-10.3f\n", rate, b.bus.c_str(), b.motors, bitrate, b.load,
                  b.worst_case_load);
    }
}

}  // namespace
}  // namespace walknet

int main(int argc, char** argv) {
  // The node logs its status once a simulated second and warns that a 1 kHz cycle would not
  // fit a real bus of 6 motors: neither is the benchmark's output.
  spdlog::set_level(spdlog::level::err);
  walknet::printBusLoad();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
