#pragma once
// What the node tests of both worlds (tests/sim_kinematic/sim_node_test.cpp,
// tests/sim_mujoco/mujoco_node_test.cpp) drive SimNode with, on one memq:// bus.

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "scripted_legs.hpp"
#include "walknet/message_bus/lcm_bus.hpp"
#include "walknet/sim_kinematic/sim_node.hpp"

namespace walknet::sim_test {

inline const std::string kRobotFile = std::string(WALKNET_SOURCE_DIR) + "/config/robots/stick_insect.yaml";

inline SimNodeOptions lockstepNodeOptions(double duration, std::string process_name = "sim_kinematic") {
  SimNodeOptions o;
  o.mode = SimMode::Lockstep;
  o.duration = duration;
  o.print_status = false;
  o.command_timeout = 0.3;
  o.process_name = std::move(process_name);
  return o;
}

using MessageLog = std::vector<std::pair<std::string, std::vector<unsigned char>>>;

// Every body_state / leg_sensor payload in arrival order.
struct WorldMessageRecorder {
  WorldMessageRecorder(MessageBus& bus, const Channels& channels)
      : subscription(bus.subscribeRaw(channels.prefix() + "(BODY_STATE|LEG_SENSOR_..)",
                                      [this](const std::string& channel, const void* data, std::size_t size) {
                                        const auto* bytes = static_cast<const unsigned char*>(data);
                                        log.push_back({channel, std::vector<unsigned char>(bytes, bytes + size)});
                                      })),
        bus(&bus) {}
  ~WorldMessageRecorder() { bus->unsubscribe(subscription); }
  MessageLog log;
  SubscriptionId subscription;
  MessageBus* bus;
};

inline leg_command_t legCommandFor(LegId leg, int64_t tick, double alpha) {
  leg_command_t c{};
  c.tick = tick;
  c.leg = static_cast<int8_t>(index(leg));
  c.velocity[0] = alpha;
  return c;
}

// `world` in lockstep for `duration` s with the scripted tripod answering every tick:
// every tick ran, no command missing, no fall; returns what the world published.
inline MessageLog lockstepRunWithScriptedLegs(World& world, const SimNodeOptions& options) {
  LcmBus bus("memq://");
  const Channels channels("T_");
  SteadyClock clock;
  ScriptedLegs legs(bus, channels, world.robot(), world.config().dt);
  WorldMessageRecorder recorder(bus, channels);
  SimNode node(bus, clock, world, channels, options);
  legs.announce(0);
  node.run([] { return false; });
  bus.handle(std::chrono::milliseconds(10));  // deliver the last tick to the recorder
  EXPECT_EQ(node.stats().ticks, static_cast<int64_t>(std::lround(options.duration / world.config().dt)));
  EXPECT_EQ(node.stats().commands_missing, 0u);
  EXPECT_EQ(world.counters().falls, 0u);
  return recorder.log;
}

// The hostile commands every world's node must count and drop: for tick 0 every leg's
// command with `alpha` for alpha, then a duplicate for L1, one for another tick (L2) and
// one with the wrong leg id (on L3's channel), each 5 rad/s; one tick stepped; then for
// tick 1 a non-finite command for R1, which the bus's wire check drops before the node
// sees it, and another tick stepped. What the world did with the good commands is the
// caller's to check after the first step (`after_first_step`). The node's summary names
// the process.
template <typename CheckFirstStep>
void expectHostileCommandsCountedAndDropped(World& world, const std::string& process_name, double alpha,
                                            const CheckFirstStep& after_first_step) {
  LcmBus bus("memq://");
  const Channels channels("T_");
  SteadyClock clock;
  SimNode node(bus, clock, world, channels, lockstepNodeOptions(0, process_name));
  for (LegId leg : kAllLegs) bus.publish(channels.legCommand(leg), legCommandFor(leg, 0, alpha));
  bus.publish(channels.legCommand(LegId::L1), legCommandFor(LegId::L1, 0, 5.0));  // duplicate
  bus.publish(channels.legCommand(LegId::L2), legCommandFor(LegId::L2, 7, 5.0));  // another tick
  bus.publish(channels.legCommand(LegId::L3), legCommandFor(LegId::R3, 0, 5.0));  // wrong leg id
  bus.handle(std::chrono::milliseconds(10));
  EXPECT_TRUE(node.commandsComplete());
  EXPECT_EQ(node.stats().duplicate_commands, 1u);
  EXPECT_EQ(node.stats().stale_commands, 1u);
  EXPECT_EQ(node.stats().rejected_commands, 1u);
  EXPECT_EQ(bus.drops().on("T_LEG_COMMAND_L3"), 1u);
  node.stepWorld();
  EXPECT_EQ(world.tick(), 1);
  EXPECT_NEAR(world.leg(LegId::L1).velocity.x(), alpha, 0.05) << "the duplicate's 5 rad/s was ignored";
  after_first_step();

  leg_command_t bad = legCommandFor(LegId::R1, 1, 0.0);
  bad.velocity[1] = std::nan("");
  bus.publish(channels.legCommand(LegId::R1), bad);
  bus.handle(std::chrono::milliseconds(10));
  EXPECT_EQ(bus.drops().on("T_LEG_COMMAND_R1"), 1u);
  EXPECT_EQ(node.stats().rejected_commands, 1u);
  node.stepWorld();
  EXPECT_TRUE(world.leg(LegId::R1).velocity.allFinite());
  EXPECT_EQ(world.counters().non_finite_commands, 0u) << "never reached the world";
  EXPECT_NE(node.summaryLine().find(process_name + " done"), std::string::npos) << node.summaryLine();
}

}  // namespace walknet::sim_test
