// All eight components in one process on one memq:// bus: the simulator (lockstep), the
// supervisor and six leg agents, exactly the nodes the programs run, with no LCM network.
#include <gtest/gtest.h>

#include "in_process_system.hpp"

namespace walknet {
namespace {

TEST(EightComponentsOnMemq, TheRobotWalksForwardWithoutFalling) {
  const Outcome o = walkInOneProcess(20.0, 0.15);
  EXPECT_EQ(o.ticks, 2000);
  EXPECT_EQ(o.commands_missing, 0u) << "every agent answered every tick";
  EXPECT_EQ(o.counters.falls, 0u);
  EXPECT_GT(o.position.x(), 0.6 * 0.15 * 18.0) << "at least 60 % of v_ref after a start-up";
  EXPECT_LT(std::abs(o.position.y()), 0.2);
  EXPECT_LT(std::abs(o.yaw), 0.2);
  EXPECT_GT(o.counters.touch_downs, 6u * 10u) << "every leg steps about once a second";
}

TEST(EightComponentsOnMemq, TwoRunsAreIdentical) {
  const Outcome a = walkInOneProcess(5.0, 0.2);
  const Outcome b = walkInOneProcess(5.0, 0.2);
  EXPECT_EQ(a.position, b.position);
  EXPECT_EQ(a.yaw, b.yaw);
  EXPECT_EQ(a.counters.touch_downs, b.counters.touch_downs);
}

}  // namespace
}  // namespace walknet
