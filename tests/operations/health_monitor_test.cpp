// The supervisor's health monitor (body_supervisor/health_monitor.hpp): which agents
// answer, the policy "stop walking when fewer than N legs answer", and the faults it raises
// and clears, driven with exact times and ticks.
#include <gtest/gtest.h>

#include <algorithm>

#include "walknet/body_supervisor/health_monitor.hpp"

namespace walknet {
namespace {

// All six agents report and answer every tick of a 100 Hz world from t0 for `ticks` ticks.
void runWorld(HealthMonitor& m, double& t, int64_t& tick, int ticks, std::initializer_list<LegId> silent = {}) {
  for (int i = 0; i < ticks; ++i, ++tick, t += 0.01) {
    m.onWorldTick(tick, t);
    for (LegId leg : kAllLegs) {
      if (std::find(silent.begin(), silent.end(), leg) != silent.end()) continue;
      m.onCoordination(leg, tick, t + 0.002);
      if (tick % 100 == 0) m.onStatus(leg, 2, 0, 100.0, t + 0.003);
    }
  }
}

TEST(HealthMonitor, AgentsNotYetStartedAreNoFaultButTheRobotDoesNotWalk) {
  HealthMonitor m(HealthPolicy{});
  const auto events = m.evaluate(0.0);
  EXPECT_TRUE(events.empty()) << "no fault before anything ran";
  EXPECT_TRUE(m.report().policy_tripped);
  EXPECT_EQ(m.report().answering, 0);
  for (LegId leg : kAllLegs) m.onStatus(leg, 1, 2, 0.0, 0.1);
  EXPECT_TRUE(m.evaluate(0.2).empty());
  EXPECT_EQ(m.report().answering, 6);
  EXPECT_FALSE(m.report().policy_tripped);
  EXPECT_EQ(m.report().legs[index(LegId::R2)].state, 1);
}

TEST(HealthMonitor, AKilledAgentIsReportedAfterTheTickLagAndTheWalkResumesWhenItReturns) {
  HealthMonitor m(HealthPolicy{6, 2.5, 50});
  double t = 0;
  int64_t tick = 0;
  runWorld(m, t, tick, 200);
  EXPECT_TRUE(m.evaluate(t).empty());
  EXPECT_EQ(m.report().answering, 6);
  EXPECT_NEAR(m.report().legs[0].answer_rate_hz, 100.0, 1.0);
  EXPECT_EQ(m.report().legs[0].last_tick, tick - 1);

  // L2 dies: 50 ticks later it still counts, 51 ticks later it does not.
  runWorld(m, t, tick, 50, {LegId::L2});
  EXPECT_TRUE(m.evaluate(t).empty());
  runWorld(m, t, tick, 2, {LegId::L2});
  auto events = m.evaluate(t);
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].code, kFaultLegNotAnswering);
  EXPECT_EQ(events[0].leg, LegId::L2);
  EXPECT_TRUE(events[0].active);
  EXPECT_NE(events[0].reason.find("ticks behind the world"), std::string::npos) << events[0].reason;
  EXPECT_EQ(events[1].code, kFaultTooFewLegs);
  EXPECT_FALSE(events[1].leg.has_value());
  EXPECT_TRUE(events[1].active);
  EXPECT_EQ(events[1].severity, 3);
  EXPECT_TRUE(m.report().policy_tripped);
  EXPECT_FALSE(m.report().legs[index(LegId::L2)].answering);
  EXPECT_NEAR(m.report().legs[index(LegId::L2)].answer_rate_hz, 48.0, 1.0) << "the last second held 48 of its answers";
  EXPECT_NE(m.summary().find("L2 NOT ANSWERING"), std::string::npos) << m.summary();
  // Raised once, not every evaluation.
  runWorld(m, t, tick, 60, {LegId::L2});
  EXPECT_TRUE(m.evaluate(t).empty());
  EXPECT_EQ(m.report().legs[index(LegId::L2)].answer_rate_hz, 0.0);

  // Restarted: its first coordination message clears both faults.
  runWorld(m, t, tick, 1);
  events = m.evaluate(t);
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].code, kFaultLegNotAnswering);
  EXPECT_FALSE(events[0].active);
  EXPECT_EQ(events[1].code, kFaultTooFewLegs);
  EXPECT_FALSE(events[1].active);
  EXPECT_FALSE(m.report().policy_tripped);
}

TEST(HealthMonitor, FewerLegsAreToleratedDownToMinLegs) {
  HealthMonitor m(HealthPolicy{4, 2.5, 50});
  double t = 0;
  int64_t tick = 0;
  runWorld(m, t, tick, 100);
  m.evaluate(t);
  runWorld(m, t, tick, 100, {LegId::L1, LegId::R3});
  auto events = m.evaluate(t);
  EXPECT_EQ(events.size(), 2u) << "two leg faults, no policy fault";
  for (const auto& e : events) EXPECT_EQ(e.code, kFaultLegNotAnswering);
  EXPECT_EQ(m.report().answering, 4);
  EXPECT_FALSE(m.report().policy_tripped);
  runWorld(m, t, tick, 100, {LegId::L1, LegId::R3, LegId::L2});
  events = m.evaluate(t);
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[1].code, kFaultTooFewLegs);
  EXPECT_TRUE(m.report().policy_tripped);
}

TEST(HealthMonitor, MinLegsZeroNeverTrips) {
  HealthMonitor m(HealthPolicy{0, 2.5, 50});
  double t = 0;
  int64_t tick = 0;
  runWorld(m, t, tick, 100, {LegId::L1, LegId::L2, LegId::L3, LegId::R1, LegId::R2, LegId::R3});
  const auto events = m.evaluate(t);
  EXPECT_EQ(events.size(), 6u) << "each missing leg is still reported";
  EXPECT_FALSE(m.report().policy_tripped);
}

TEST(HealthMonitor, WithoutAWorldOnlyHeartbeatsCountAndTheyTimeOut) {
  HealthMonitor m(HealthPolicy{6, 2.5, 50});
  for (LegId leg : kAllLegs) m.onStatus(leg, 1, 2, 0.0, 0.0);
  m.evaluate(0.5);
  EXPECT_FALSE(m.report().policy_tripped);
  for (double t = 1.0; t <= 5.0; t += 1.0)
    for (LegId leg : kAllLegs)
      if (leg != LegId::R1) m.onStatus(leg, 1, 2, 0.0, t);
  EXPECT_TRUE(m.evaluate(2.5).empty()) << "silent for exactly the timeout still counts";
  const auto events = m.evaluate(2.6);
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].leg, LegId::R1);
  EXPECT_NE(events[0].reason.find("silent for"), std::string::npos) << events[0].reason;
  EXPECT_NEAR(m.report().legs[index(LegId::R1)].silent_for_s, 2.6, 1e-9);
}

TEST(HealthMonitor, AStalledWorldDoesNotTripTheAgentsThatWaitForIt) {
  // Lockstep: the world waits for the agents; a slow machine stalls everything for a second.
  HealthMonitor m(HealthPolicy{6, 2.5, 50});
  double t = 0;
  int64_t tick = 0;
  runWorld(m, t, tick, 100);
  m.evaluate(t);
  m.onWorldSilent();
  t += 1.2;
  EXPECT_TRUE(m.evaluate(t).empty());
  // The world goes on: its next BODY_STATE arrives before the agents' answers to it.
  m.onWorldTick(tick, t);
  EXPECT_TRUE(m.evaluate(t).empty());
  EXPECT_FALSE(m.report().policy_tripped);
}

TEST(HealthMonitor, ARestartedWorldForgetsTheOldRunsTicks) {
  HealthMonitor m(HealthPolicy{6, 2.5, 50});
  double t = 0;
  int64_t tick = 0;
  runWorld(m, t, tick, 300);
  m.evaluate(t);
  // The simulator restarts from tick 0; R2's agent died with it and says nothing more.
  int64_t tick2 = 0;
  runWorld(m, t, tick2, 60, {LegId::R2});
  const auto events = m.evaluate(t);
  ASSERT_FALSE(events.empty()) << "R2's tick 299 of the old run must not count as answering tick 59";
  EXPECT_EQ(events[0].leg, LegId::R2);
  EXPECT_EQ(m.report().legs[index(LegId::L1)].last_tick, 59);
}

TEST(HealthMonitor, BadPolicyIsRefusedWithAReason) {
  EXPECT_THROW(HealthMonitor(HealthPolicy{7, 2.5, 50}), std::invalid_argument);
  EXPECT_THROW(HealthMonitor(HealthPolicy{6, 0.0, 50}), std::invalid_argument);
  EXPECT_THROW(HealthMonitor(HealthPolicy{6, 2.5, 0}), std::invalid_argument);
  try {
    HealthMonitor bad(HealthPolicy{-1, 2.5, 50});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("min_legs"), std::string::npos);
  }
}

}  // namespace
}  // namespace walknet
