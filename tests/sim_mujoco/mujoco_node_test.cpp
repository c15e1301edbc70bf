// The physical world behind sim_kinematic's node (SimNode on a World), on one in-process
// memq:// bus: the tick protocol, lockstep determinism and hostile commands as in the
// kinematic world.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "walknet/message_bus/lcm_bus.hpp"
#include "walknet/sim_kinematic/sim_node.hpp"
#include "walknet/sim_mujoco/mujoco_world.hpp"
#include "sim_node_harness.hpp"

namespace walknet {
namespace {

using sim_test::kRobotFile;
using sim_test::legCommandFor;

SimNodeOptions lockstep(double duration) { return sim_test::lockstepNodeOptions(duration, "sim_mujoco"); }

sim_test::MessageLog runWithScriptedLegs(double duration, double* x_end) {
  MujocoWorld world(loadRobotGeometry(kRobotFile), WorldConfig{});
  const sim_test::MessageLog log = sim_test::lockstepRunWithScriptedLegs(world, lockstep(duration));
  *x_end = world.body().pose.translation.x();
  return log;
}

TEST(MujocoNode, LockstepWithTheScriptedTripodIsDeterministicBitForBit) {
  double xa = 0, xb = 0;
  const sim_test::MessageLog a = runWithScriptedLegs(2.0, &xa);
  const sim_test::MessageLog b = runWithScriptedLegs(2.0, &xb);
  ASSERT_EQ(a.size(), 201u * 7u) << "ticks 0..200, body state + six sensors each";
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) ASSERT_EQ(a[i].second, b[i].second) << "message " << i << " on " << a[i].first;
  EXPECT_EQ(xa, xb);
  // The open-loop tripod pushes its stance legs back: the body moves forward, though the
  // feet also slip (the scripted legs do not agree with each other as a rigid body would).
  EXPECT_GT(xa, 0.02);
  EXPECT_LT(xa, 0.5);
}

TEST(MujocoNode, BadCommandsAreCountedAndDroppedAsInTheKinematicWorld) {
  MujocoWorld world(loadRobotGeometry(kRobotFile), WorldConfig{});
  sim_test::expectHostileCommandsCountedAndDropped(world, "sim_mujoco", 0.0, [] {});
}

}  // namespace
}  // namespace walknet
