// The sim_kinematic process logic on one in-process memq:// bus: tick protocol,
// lockstep determinism, absent legs, bad commands, emergency stop.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "walknet/message_bus/lcm_bus.hpp"
#include "walknet/message_bus/process_status.hpp"
#include "walknet/sim_kinematic/kinematic_world.hpp"
#include "walknet/sim_kinematic/sim_node.hpp"
#include "sim_node_harness.hpp"

namespace walknet {
namespace {

using sim_test::kRobotFile;
using sim_test::WorldMessageRecorder;
using Recorder = WorldMessageRecorder;
using sim_test::legCommandFor;

SimNodeOptions lockstep(double duration) { return sim_test::lockstepNodeOptions(duration); }

sim_test::MessageLog runWithScriptedLegs(double duration) {
  KinematicWorld world(loadRobotGeometry(kRobotFile), WorldConfig{});
  const sim_test::MessageLog log = sim_test::lockstepRunWithScriptedLegs(world, lockstep(duration));
  EXPECT_GT(world.body().pose.translation.x(), 0.1) << "the scripted tripod walks forward";
  return log;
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

// A duplicate, a command for another tick and one with the wrong leg id are counted and
// dropped, a non-finite one never reaches the world; the good ones move the legs.
TEST(SimNode, CommandsAreCheckedCountedAndAppliedOnlyForTheirTick) {
  KinematicWorld world(loadRobotGeometry(kRobotFile), WorldConfig{});
  sim_test::expectHostileCommandsCountedAndDropped(world, "sim_kinematic", -0.3, [&] {
    EXPECT_GT(world.body().pose.translation.x(), 0.0) << "all stance legs retracted: the body moved forward";
  });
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
      bus.publish(channels.legCommand(leg), legCommandFor(leg, s.tick, 0.0));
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
  for (LegId leg : kAllLegs) bus.publish(channels.legCommand(leg), legCommandFor(leg, 0, -0.5));
  bus.handle(std::chrono::milliseconds(10));
  node.stepWorld();
  for (LegId leg : kAllLegs) EXPECT_LT(world.leg(leg).velocity.norm(), 1e-9);
  stop.engaged = false;
  bus.publish(channels.emergencyStop(), stop);
  for (LegId leg : kAllLegs) bus.publish(channels.legCommand(leg), legCommandFor(leg, 1, -0.5));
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
