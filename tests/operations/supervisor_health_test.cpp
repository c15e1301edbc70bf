// The body supervisor watching its agents, on one in-process memq:// bus with a fake clock:
// STATUS_leg_agent_* and LEG_COORD_* in, walking_on and FAULT out, bad messages counted.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "walknet/body_supervisor/supervisor_node.hpp"
#include "walknet/message_bus/lcm_bus.hpp"

namespace walknet {
namespace {

struct Fixture {
  LcmBus bus{"memq://"};
  FakeClock clock;
  Channels channels{"HEALTH_"};
  SupervisorNode node{bus, clock, channels, SetpointProfile::constant(true, 0.2, 0.0), 20.0, HealthPolicy{6, 2.5, 50}};
  std::vector<supervisor_command_t> commands;
  std::vector<fault_t> faults;
  Subscription c = bus.subscribe<supervisor_command_t>(channels.supervisorCommand(),
                                                       [this](const supervisor_command_t& m) { commands.push_back(m); });
  Subscription f = bus.subscribe<fault_t>(channels.fault(), [this](const fault_t& m) { faults.push_back(m); });
  int64_t tick = 0;

  void pump() {
    while (bus.handle(std::chrono::milliseconds(0)) > 0) {
    }
    node.poll();
    while (bus.handle(std::chrono::milliseconds(0)) > 0) {
    }
  }
  void status(LegId leg, int8_t state = 2) {
    process_status_t s{};
    s.source = "leg_agent_" + std::string(name(leg));
    s.state = state;
    s.tick = tick;
    s.rate_hz = 100;
    s.controller_state = 0;
    bus.publish(channels.status(s.source), s);
  }
  // One world tick answered by every leg not in `silent`.
  void worldTick(std::initializer_list<LegId> silent = {}) {
    body_state_t b{};
    b.utime = tick * 10000;
    b.tick = tick;
    bus.publish(channels.bodyState(), b);
    pump();
    for (LegId leg : kAllLegs) {
      if (std::find(silent.begin(), silent.end(), leg) != silent.end()) continue;
      leg_coordination_t m{};
      m.tick = tick;
      m.leg = static_cast<int8_t>(index(leg));
      bus.publish(channels.legCoordination(leg), m);
      if (tick % 100 == 0) status(leg);
    }
    pump();
    clock.advance(std::chrono::milliseconds(10));
    ++tick;
  }
};

TEST(SupervisorHealth, StopsWalkingWhileALegIsSilentAndSaysSoOnFault) {
  Fixture fx;
  for (LegId leg : kAllLegs) fx.status(leg, 1);
  fx.pump();
  for (int i = 0; i < 100; ++i) fx.worldTick();
  ASSERT_EQ(fx.commands.size(), 100u);
  EXPECT_TRUE(fx.commands.back().walking_on);
  EXPECT_TRUE(fx.faults.empty());

  for (int i = 0; i < 60; ++i) fx.worldTick({LegId::R3});
  EXPECT_FALSE(fx.commands.back().walking_on) << "fewer than 6 legs answer";
  EXPECT_TRUE(fx.commands[149].walking_on) << "50 ticks of lag are tolerated";
  ASSERT_EQ(fx.faults.size(), 2u);
  EXPECT_EQ(fx.faults[0].code, kFaultLegNotAnswering);
  EXPECT_EQ(fx.faults[0].leg, index(LegId::R3));
  EXPECT_TRUE(fx.faults[0].active);
  EXPECT_EQ(fx.faults[0].source, "body_supervisor");
  EXPECT_EQ(fx.faults[1].code, kFaultTooFewLegs);
  EXPECT_EQ(fx.faults[1].leg, -1);
  EXPECT_TRUE(fx.faults[1].active);
  EXPECT_EQ(fx.node.health().report().answering, 5);

  // The agent answers again: its answer to this tick clears the faults, and the next
  // tick's command walks.
  fx.worldTick();
  ASSERT_EQ(fx.faults.size(), 4u);
  EXPECT_FALSE(fx.faults[2].active);
  EXPECT_FALSE(fx.faults[3].active);
  fx.worldTick();
  EXPECT_TRUE(fx.commands.back().walking_on);
}

TEST(SupervisorHealth, ItsStatusNamesTheAgentsAndTheirState) {
  Fixture fx;
  process_status_t seen{};
  Subscription s = fx.bus.subscribe<process_status_t>(fx.channels.status("body_supervisor"),
                                                      [&](const process_status_t& m) { seen = m; });
  for (LegId leg : kAllLegs) fx.status(leg, 1);
  fx.pump();
  for (int i = 0; i < 120; ++i) fx.worldTick({LegId::L3});
  ASSERT_FALSE(seen.detail.empty());
  EXPECT_EQ(seen.state, 3) << "degraded while the policy trips";
  EXPECT_NE(seen.detail.find("walking_on false"), std::string::npos) << seen.detail;
  EXPECT_NE(seen.detail.find("legs 5/6 answering"), std::string::npos) << seen.detail;
  EXPECT_NE(seen.detail.find("L3 NOT ANSWERING"), std::string::npos) << seen.detail;
  EXPECT_NE(seen.detail.find("L1 running"), std::string::npos) << seen.detail;
}

TEST(SupervisorHealth, MalformedAgentMessagesAreCountedAndIgnored) {
  Fixture fx;
  process_status_t s{};
  s.source = "leg_agent_X9";
  s.state = 2;
  fx.bus.publish(fx.channels.status("leg_agent_X9"), s);
  s.source = "leg_agent_L1";
  s.state = 42;
  fx.bus.publish(fx.channels.status("leg_agent_L1"), s);
  leg_coordination_t c{};
  c.leg = 4;  // R2's message on L1's channel
  fx.bus.publish(fx.channels.legCoordination(LegId::L1), c);
  const char garbage[] = "not an lcm message";
  fx.bus.publishRaw(fx.channels.legCoordination(LegId::L2).channel, garbage, sizeof garbage);
  s.source = "sim_kinematic";  // another process's status: not an agent, not an error
  s.state = 2;
  fx.bus.publish(fx.channels.status("sim_kinematic"), s);
  fx.pump();
  EXPECT_EQ(fx.bus.drops().total(), 4u);
  EXPECT_EQ(fx.node.health().report().answering, 0);
  for (const auto& a : fx.node.health().report().legs) EXPECT_FALSE(a.heard);
}

TEST(SupervisorHealth, WithoutAWorldHeartbeatsDecide) {
  Fixture fx;
  for (LegId leg : kAllLegs) fx.status(leg, 1);
  fx.pump();
  fx.clock.advance(std::chrono::milliseconds(60));
  fx.pump();
  ASSERT_FALSE(fx.commands.empty());
  EXPECT_TRUE(fx.commands.back().walking_on);
  EXPECT_EQ(fx.commands.back().tick, -1);
  // Agents gone (e.g. all killed) for longer than the heartbeat timeout: stand.
  for (int i = 0; i < 30; ++i) {
    fx.clock.advance(std::chrono::milliseconds(100));
    fx.pump();
  }
  EXPECT_FALSE(fx.commands.back().walking_on);
  ASSERT_FALSE(fx.faults.empty());
  EXPECT_EQ(fx.faults.back().code, kFaultTooFewLegs);
}

}  // namespace
}  // namespace walknet
