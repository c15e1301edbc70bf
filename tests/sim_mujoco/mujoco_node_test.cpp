// The physical world behind sim_kinematic's node (SimNode on a World), on one in-process
// memq:// bus: the tick protocol, lockstep determinism and hostile commands as in the
// kinematic world.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "scripted_legs.hpp"
#include "walknet/message_bus/lcm_bus.hpp"
#include "walknet/sim_kinematic/sim_node.hpp"
#include "walknet/sim_mujoco/mujoco_world.hpp"

namespace walknet {
namespace {

const std::string kRobotFile = std::string(WALKNET_SOURCE_DIR) + "/config/robots/stick_insect.yaml";

SimNodeOptions lockstep(double duration) {
  SimNodeOptions o;
  o.mode = SimMode::Lockstep;
  o.duration = duration;
  o.print_status = false;
  o.command_timeout = 0.3;
  o.process_name = "sim_mujoco";
  return o;
}

using Log = std::vector<std::pair<std::string, std::vector<unsigned char>>>;

Log runWithScriptedLegs(double duration, double* x_end) {
  LcmBus bus("memq://");
  const Channels channels("M_");
  SteadyClock clock;
  const RobotGeometry robot = loadRobotGeometry(kRobotFile);
  MujocoWorld world(robot, WorldConfig{});
  ScriptedLegs legs(bus, channels, robot, 0.01);
  Log log;
  const SubscriptionId recorder = bus.subscribeRaw(channels.prefix() + "(BODY_STATE|LEG_SENSOR_..)",
                                                   [&](const std::string& channel, const void* data, std::size_t size) {
                                                     const auto* bytes = static_cast<const unsigned char*>(data);
                                                     log.push_back({channel, {bytes, bytes + size}});
                                                   });
  SimNode node(bus, clock, world, channels, lockstep(duration));
  legs.announce(0);
  node.run([] { return false; });
  bus.handle(std::chrono::milliseconds(10));
  bus.unsubscribe(recorder);
  EXPECT_EQ(node.stats().ticks, static_cast<int64_t>(std::lround(duration / 0.01)));
  EXPECT_EQ(node.stats().commands_missing, 0u);
  EXPECT_EQ(world.counters().falls, 0u);
  *x_end = world.body().pose.translation.x();
  return log;
}

TEST(MujocoNode, LockstepWithTheScriptedTripodIsDeterministicBitForBit) {
  double xa = 0, xb = 0;
  const Log a = runWithScriptedLegs(2.0, &xa);
  const Log b = runWithScriptedLegs(2.0, &xb);
  ASSERT_EQ(a.size(), 201u * 7u) << "ticks 0..200, body state + six sensors each";
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) ASSERT_EQ(a[i].second, b[i].second) << "message " << i << " on " << a[i].first;
  EXPECT_EQ(xa, xb);
  // The open-loop tripod pushes its stance legs back: the body moves forward, though the
  // feet also slip (the scripted legs do not agree with each other as a rigid body would).
  EXPECT_GT(xa, 0.02);
  EXPECT_LT(xa, 0.5);
}

leg_command_t commandFor(LegId leg, int64_t tick, double alpha) {
  leg_command_t c{};
  c.tick = tick;
  c.leg = static_cast<int8_t>(index(leg));
  c.velocity[0] = alpha;
  return c;
}

TEST(MujocoNode, BadCommandsAreCountedAndDroppedAsInTheKinematicWorld) {
  LcmBus bus("memq://");
  const Channels channels("M_");
  SteadyClock clock;
  MujocoWorld world(loadRobotGeometry(kRobotFile), WorldConfig{});
  SimNode node(bus, clock, world, channels, lockstep(0));
  for (LegId leg : kAllLegs) bus.publish(channels.legCommand(leg), commandFor(leg, 0, 0.0));
  bus.publish(channels.legCommand(LegId::L1), commandFor(LegId::L1, 0, 5.0));  // duplicate
  bus.publish(channels.legCommand(LegId::L2), commandFor(LegId::L2, 7, 5.0));  // another tick
  bus.publish(channels.legCommand(LegId::L3), commandFor(LegId::R3, 0, 5.0));  // wrong leg id
  bus.handle(std::chrono::milliseconds(10));
  EXPECT_TRUE(node.commandsComplete());
  EXPECT_EQ(node.stats().duplicate_commands, 1u);
  EXPECT_EQ(node.stats().stale_commands, 1u);
  EXPECT_EQ(node.stats().rejected_commands, 1u);
  EXPECT_EQ(bus.drops().on("M_LEG_COMMAND_L3"), 1u);
  node.stepWorld();
  EXPECT_EQ(world.tick(), 1);
  EXPECT_LT(std::abs(world.leg(LegId::L1).velocity.x()), 0.05) << "the duplicate's 5 rad/s was ignored";

  leg_command_t bad = commandFor(LegId::R1, 1, 0.0);
  bad.velocity[1] = std::nan("");
  bus.publish(channels.legCommand(LegId::R1), bad);
  bus.handle(std::chrono::milliseconds(10));
  EXPECT_EQ(bus.drops().on("M_LEG_COMMAND_R1"), 1u);
  node.stepWorld();
  EXPECT_TRUE(world.leg(LegId::R1).velocity.allFinite());
  EXPECT_EQ(world.counters().non_finite_commands, 0u) << "never reached the world";
  EXPECT_NE(node.summaryLine().find("sim_mujoco done"), std::string::npos) << node.summaryLine();
}

}  // namespace
}  // namespace walknet
