// The supervisor node on one memq:// bus with a fake clock: free-running at its rate
// without a world (the profile's start until a world is heard, then the world's time
// carried on), one tick-tagged command per world tick with one, the profile evaluated at
// the world's simulated time.
#include <gtest/gtest.h>

#include <vector>

#include "walknet/body_supervisor/supervisor_node.hpp"
#include "walknet/message_bus/lcm_bus.hpp"

namespace walknet {
namespace {

using std::chrono::milliseconds;
// These tests are about the setpoints; no leg agents run, so the health policy is off
// (tests/operations/ tests it).
const HealthPolicy kNoHealthPolicy{0, 2.5, 50};

struct Fixture {
  LcmBus bus{"memq://"};
  FakeClock clock;
  Channels channels{"SUP_"};
  std::vector<supervisor_command_t> commands;
  Subscription sub = bus.subscribe<supervisor_command_t>(
      channels.supervisorCommand(), [this](const supervisor_command_t& c) { commands.push_back(c); });
};

TEST(SupervisorNode, FreeRunsAtItsRateWithoutAWorld) {
  Fixture f;
  SupervisorNode node(f.bus, f.clock, f.channels, SetpointProfile::constant(true, 0.15, 0.0), 20.0, kNoHealthPolicy);
  for (int i = 0; i < 100; ++i) {  // one second in 10 ms steps
    node.poll();
    f.bus.handle(milliseconds(0));
    f.clock.advance(milliseconds(10));
  }
  f.bus.handle(milliseconds(5));
  EXPECT_NEAR(static_cast<double>(f.commands.size()), 20.0, 1.0);
  for (const auto& c : f.commands) {
    EXPECT_EQ(c.tick, -1);
    EXPECT_TRUE(c.walking_on);
    EXPECT_DOUBLE_EQ(c.v_ref, 0.15);
  }
}

TEST(SupervisorNode, FollowsTheWorldClockOneCommandPerTick) {
  Fixture f;
  SupervisorNode node(f.bus, f.clock, f.channels,
                      SetpointProfile({{0.0, false, 0.0, 0.0}, {0.045, true, 0.2, 0.0}}), 20.0, kNoHealthPolicy);
  for (int64_t tick = 0; tick < 10; ++tick) {
    body_state_t b{};
    b.tick = tick;
    b.utime = tick * 10000;  // 10 ms per tick of simulated time
    f.bus.publish(f.channels.bodyState(), b);
    f.bus.handle(milliseconds(5));
    node.poll();
  }
  f.bus.handle(milliseconds(5));
  std::vector<supervisor_command_t> tagged;
  for (const auto& c : f.commands)
    if (c.tick >= 0) tagged.push_back(c);
  ASSERT_EQ(tagged.size(), 10u);
  for (int64_t tick = 0; tick < 10; ++tick) {
    EXPECT_EQ(tagged[tick].tick, tick);
    EXPECT_EQ(tagged[tick].walking_on, tick >= 5) << "the profile switches at 0.045 s of simulated time";
  }
}

TEST(SupervisorNode, BeforeAWorldTheProfileStandsAtItsStartAfterOneItCarriesOn) {
  Fixture f;
  SupervisorNode node(f.bus, f.clock, f.channels,
                      SetpointProfile({{0.0, false, 0.0, 0.0}, {0.5, true, 0.2, 0.0}, {3.0, true, 0.4, 0.0}}), 20.0,
                      kNoHealthPolicy);
  auto run = [&](int ms) {
    for (int i = 0; i < ms / 10; ++i) {
      node.poll();
      f.bus.handle(milliseconds(0));
      f.clock.advance(milliseconds(10));
    }
    f.bus.handle(milliseconds(5));
  };
  // Programs that take two seconds to start: a lockstep run's first tick must still see the
  // profile's first setpoint, whatever the start took.
  run(2000);
  ASSERT_FALSE(f.commands.empty());
  for (const auto& c : f.commands) EXPECT_FALSE(c.walking_on) << "before any world, the profile is at t = 0";
  // A world at 2.0 s of its time, then silent: the profile goes on from there.
  f.commands.clear();
  body_state_t b{};
  b.tick = 200;
  b.utime = 2000000;
  f.bus.publish(f.channels.bodyState(), b);
  f.bus.handle(milliseconds(5));
  run(1500);  // 0.5 s until the world counts as silent, then 1 s more: past 3.0 s
  ASSERT_FALSE(f.commands.empty());
  EXPECT_EQ(f.commands.front().tick, 200);
  EXPECT_EQ(f.commands.back().tick, -1);
  EXPECT_DOUBLE_EQ(f.commands.back().v_ref, 0.4);
}

}  // namespace
}  // namespace walknet
