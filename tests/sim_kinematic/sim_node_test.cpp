// The sim_kinematic process logic on one in-process memq:// bus: tick protocol,
// lockstep determinism, absent legs, bad commands, emergency stop.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "scripted_legs.hpp"
#include "walknet/message_bus/lcm_bus.hpp"
#include "walknet/message_bus/process_status.hpp"
#include "walknet/sim_kinematic/kinematic_world.hpp"
#include "walknet/sim_kinematic/sim_node.hpp"

namespace walknet {
namespace {

const std::string kRobotFile = std::string(WALKNET_SOURCE_DIR) + "/config/robots/stick_insect.yaml";

SimNodeOptions lockstep(double duration) {
  SimNodeOptions o;
  o.mode = SimMode::Lockstep;
  o.duration = duration;
  o.print_status = false;
  o.command_timeout = 0.3;
  return o;
}

// Every body_state / leg_sensor payload in arrival order.
struct Recorder {
  Recorder(MessageBus& bus, const Channels& channels)
      : subscription(bus.subscribeRaw(channels.prefix() + "(BODY_STATE|LEG_SENSOR_..)",
                                      [this](const std::string& channel, const void* data, std::size_t size) {
                                        const auto* bytes = static_cast<const unsigned char*>(data);
                                        log.push_back({channel, std::vector<unsigned char>(bytes, bytes + size)});
                                      })),
        bus(&bus) {}
  ~Recorder() { bus->unsubscribe(subscription); }
  std::vector<std::pair<std::string, std::vector<unsigned char>>> log;
  SubscriptionId subscription;
  MessageBus* bus;
};

std::vector<std::pair<std::string, std::vector<unsigned char>>> runWithScriptedLegs(double duration) {
  LcmBus bus("memq://");
  const Channels channels("T_");
  SteadyClock clock;
  const RobotGeometry robot = loadRobotGeometry(kRobotFile);
  KinematicWorld world(robot, WorldConfig{});
  ScriptedLegs legs(bus, channels, robot, 0.01);
  Recorder recorder(bus, channels);
  SimNode node(bus, clock, world, channels, lockstep(duration));
  legs.announce(0);
  node.run([] { return false; });
  bus.handle(std::chrono::milliseconds(10));  // deliver the last tick to the recorder
  EXPECT_EQ(node.stats().ticks, static_cast<int64_t>(std::lround(duration / 0.01)));
  EXPECT_EQ(node.stats().commands_missing, 0u);
  EXPECT_GT(world.body().pose.translation.x(), 0.1) << "the scripted tripod walks forward";
  EXPECT_EQ(world.counters().falls, 0u);
  return recorder.log;
}

TEST(SimNode, LockstepRunsAreIdenticalBitForBit) {
  const auto a = runWithScriptedLegs(2.0);
  const auto b = runWithScriptedLegs(2.0);
  ASSERT_EQ(a.size(), 201u * 7u) << "ticks 0..200, body state + six sensors each";
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].first, b[i].first) << i;
    ASSERT_EQ(a[i].second, b[i].second) << "message " << i << " on " << a[i].first;
  }
}

TEST(SimNode, EachTickPublishesBodyStateFirstThenSixSensorsWithSimTime) {
  LcmBus bus("memq://");
  const Channels channels("T_");
  SteadyClock clock;
  KinematicWorld world(loadRobotGeometry(kRobotFile), WorldConfig{});
  Recorder recorder(bus, channels);
  SimNode node(bus, clock, world, channels, lockstep(0));
  node.publishTick();
  bus.handle(std::chrono::milliseconds(10));
  ASSERT_EQ(recorder.log.size(), 7u);
  EXPECT_EQ(recorder.log[0].first, "T_BODY_STATE");
  for (int i = 0; i < kLegCount; ++i)
    EXPECT_EQ(recorder.log[1 + i].first, "T_LEG_SENSOR_" + std::string(name(legFromIndex(i))));
  body_state_t body;
  ASSERT_GT(body.decode(recorder.log[0].second.data(), 0, static_cast<int>(recorder.log[0].second.size())), 0);
  EXPECT_EQ(body.tick, 0);
  EXPECT_EQ(body.utime, 0);
  EXPECT_EQ(body.legs_in_stance, 6);
}

leg_command_t commandFor(LegId leg, int64_t tick, double alpha) {
  leg_command_t c{};
  c.tick = tick;
  c.leg = static_cast<int8_t>(index(leg));
  c.velocity[0] = alpha;
  return c;
}

TEST(SimNode, CommandsAreCheckedCountedAndAppliedOnlyForTheirTick) {
  LcmBus bus("memq://");
  const Channels channels("T_");
  SteadyClock clock;
  KinematicWorld world(loadRobotGeometry(kRobotFile), WorldConfig{});
  SimNode node(bus, clock, world, channels, lockstep(0));
  for (LegId leg : kAllLegs) bus.publish(channels.legCommand(leg), commandFor(leg, 0, -0.3));
  bus.publish(channels.legCommand(LegId::L1), commandFor(LegId::L1, 0, 5.0));   // duplicate
  bus.publish(channels.legCommand(LegId::L2), commandFor(LegId::L2, 7, 5.0));   // another tick
  bus.publish(channels.legCommand(LegId::L3), commandFor(LegId::R3, 0, 5.0));   // wrong leg id
  bus.handle(std::chrono::milliseconds(10));
  EXPECT_TRUE(node.commandsComplete());
  EXPECT_EQ(node.stats().duplicate_commands, 1u);
  EXPECT_EQ(node.stats().stale_commands, 1u);
  EXPECT_EQ(node.stats().rejected_commands, 1u);
  EXPECT_EQ(bus.drops().on("T_LEG_COMMAND_L3"), 1u);
  node.stepWorld();
  EXPECT_EQ(world.tick(), 1);
  EXPECT_GT(world.body().pose.translation.x(), 0.0) << "all stance legs retracted: the body moved forward";
  EXPECT_NEAR(world.leg(LegId::L1).velocity.x(), -0.3, 0.05) << "the duplicate was ignored";

  // A non-finite command is dropped by the bus's wire check before the node sees it: that
  // leg keeps its joints still.
  leg_command_t bad = commandFor(LegId::R1, 1, 0.0);
  bad.velocity[1] = std::nan("");
  bus.publish(channels.legCommand(LegId::R1), bad);
  bus.handle(std::chrono::milliseconds(10));
  EXPECT_EQ(bus.drops().on("T_LEG_COMMAND_R1"), 1u);
  EXPECT_EQ(node.stats().rejected_commands, 1u);
  node.stepWorld();
  EXPECT_TRUE(world.leg(LegId::R1).velocity.allFinite());
  EXPECT_EQ(world.counters().non_finite_commands, 0u) << "never reached the world";
}

TEST(SimNode, ASilentLegIsTreatedAsAbsentAfterTheTimeout) {
  LcmBus bus("memq://");
  const Channels channels("T_");
  SteadyClock clock;
  KinematicWorld world(loadRobotGeometry(kRobotFile), WorldConfig{});
  SimNodeOptions options = lockstep(0.05);
  options.wait_for_agents = 0;
  options.command_timeout = 0.15;
  SimNode node(bus, clock, world, channels, options);
  // Five legs answer every tick; R3 never does.
  std::vector<Subscription> answers;
  for (LegId leg : kAllLegs) {
    if (leg == LegId::R3) continue;
    answers.push_back(bus.subscribe<leg_sensor_t>(channels.legSensor(leg), [&bus, &channels, leg](const leg_sensor_t& s) {
      bus.publish(channels.legCommand(leg), commandFor(leg, s.tick, 0.0));
    }));
  }
  const TimePoint start = clock.now();
  node.run([] { return false; });
  EXPECT_EQ(world.tick(), 5);
  EXPECT_GE(seconds(clock.now() - start), 0.15) << "waited for R3 up to the timeout";
  EXPECT_LT(seconds(clock.now() - start), 2.0) << "then stopped waiting for it";
  EXPECT_EQ(node.stats().commands_missing, 5u);
  EXPECT_EQ(node.stats().absent_leg_ticks, 5u);
}

TEST(SimNode, EmergencyStopKeepsAllJointsStill) {
  LcmBus bus("memq://");
  const Channels channels("T_");
  SteadyClock clock;
  KinematicWorld world(loadRobotGeometry(kRobotFile), WorldConfig{});
  SimNode node(bus, clock, world, channels, lockstep(0));
  emergency_stop_t stop{};
  stop.engaged = true;
  stop.source = "test";
  bus.publish(channels.emergencyStop(), stop);
  for (LegId leg : kAllLegs) bus.publish(channels.legCommand(leg), commandFor(leg, 0, -0.5));
  bus.handle(std::chrono::milliseconds(10));
  node.stepWorld();
  for (LegId leg : kAllLegs) EXPECT_LT(world.leg(leg).velocity.norm(), 1e-9);
  stop.engaged = false;
  bus.publish(channels.emergencyStop(), stop);
  for (LegId leg : kAllLegs) bus.publish(channels.legCommand(leg), commandFor(leg, 1, -0.5));
  bus.handle(std::chrono::milliseconds(10));
  node.stepWorld();
  EXPECT_LT(world.leg(LegId::L1).velocity.x(), -0.1);
}

TEST(SimNode, LockstepWaitsForReadyAgents) {
  LcmBus bus("memq://");
  const Channels channels("T_");
  SteadyClock clock;
  KinematicWorld world(loadRobotGeometry(kRobotFile), WorldConfig{});
  SimNode node(bus, clock, world, channels, lockstep(0));
  int polls = 0;
  EXPECT_FALSE(node.waitForAgents([&] { return ++polls > 3; })) << "nobody is ready: it keeps waiting";
  ProcessStatus ready;
  ready.state = StatusState::Ready;
  for (LegId leg : kAllLegs) publishProcessStatus(bus, channels, "leg_agent_" + std::string(name(leg)), ready, 0);
  publishProcessStatus(bus, channels, "leg_agent_X9", ready, 0);  // not a leg
  EXPECT_TRUE(node.waitForAgents([] { return false; }));
  EXPECT_EQ(node.readyAgents(), 6);
}

}  // namespace
}  // namespace walknet
