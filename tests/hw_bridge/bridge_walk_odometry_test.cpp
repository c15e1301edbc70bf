// Walking through the bridge in one process, on a fake clock: the CAN-mode world
// (WorldMotors on FakeCanNetworks) plays the 18 motors, hw_bridge's node drives them in its
// cycle (sample, sense, publish, the agents answer on memq://, actuate), and legs walk on
// the bridge's sensors. The bridge's leg odometry (its BODY_STATE) must see the body motion
// the world really makes: the agents' speed control runs on it. HwBridge.UmlFullLoop runs
// the same chain as processes in user-mode Linux with vcan.
//
// Before the cycle was split (docs/hardware.md, "The cycle") the chain fell within seconds
// at every rate: the agents answered a state one cycle old and their commands reached the
// motors one cycle later still, and the integrated targets of the stance legs fought the
// body's motion. The odometry itself was right all along: at 100 Hz it read 0.74 m where
// the world, falling again and again, moved 1.28 m, and within 1 % once the walk held.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "bridge_walk.hpp"

namespace walknet {
namespace {

using namespace bridge_walk;

void expectOdometryFollowsTruth(const WalkRecord& r, double min_distance) {
  SCOPED_TRACE(describe(r));
  std::cout << describe(r) << "\n";
  EXPECT_GT(r.true_distance, min_distance);
  EXPECT_NEAR(r.odometry_distance, r.true_distance, 0.1 * std::abs(r.true_distance));
  EXPECT_NEAR(r.reported_mean_speed, r.true_mean_speed, 0.1 * std::abs(r.true_mean_speed));
}

// The six Walknet agents and the supervisor at the shipped 100 Hz ...
TEST(BridgeWalkOdometry, WalknetAgentsAt100Hz) {
  AgentBridgeWalk walk(0.01, 1, 0.15);
  const WalkRecord r = walk.walk(12.0);
  expectOdometryFollowsTruth(r, 1.0);
  EXPECT_FALSE(r.fell);
  EXPECT_EQ(r.undetermined, 0);
}

// ... at 100 Hz on a 1 kHz CAN cycle (the motors commanded ten times per tick with the
// agents' latest answer, the ticks from the latest replies, the world stepping at 1 kHz),
// as far as at 100 Hz with one CAN cycle per tick (within a tenth) ...
TEST(BridgeWalkOdometry, WalknetAgentsAt100HzOnA1kHzCanCycle) {
  AgentBridgeWalk fast_can(0.001, 1, 0.15, Path::Sampled, 10);
  AgentBridgeWalk one_cycle_per_tick(0.01, 1, 0.15);
  const WalkRecord r = fast_can.walk(12.0), reference = one_cycle_per_tick.walk(12.0);
  std::cout << "one CAN cycle per tick: " << describe(reference) << "\n";
  expectOdometryFollowsTruth(r, 1.0);
  EXPECT_FALSE(r.fell);
  EXPECT_EQ(r.undetermined, 0);
  EXPECT_NEAR(r.true_distance, reference.true_distance, 0.1 * reference.true_distance);
}

// The reference path at 1 kHz: the agents straight on a world stepping every millisecond,
// at 100 Hz (each command held for ten steps) and at 1 kHz, walk as at 100 Hz. (Before the
// world's lift-off became a rate, neither lifted a leg: kinematic_world_test's
// ALiftingLegLeavesTheGroundAtAnyTickRate.)
TEST(BridgeWalkOdometry, TheAgentsWalkOnAWorldSteppingAt1kHzAsAt100Hz) {
  AgentBridgeWalk at_100_hz(0.01, 1, 0.15, Path::Direct), agents_at_100_hz(0.001, 10, 0.15, Path::Direct),
      agents_at_1_khz(0.001, 1, 0.15, Path::Direct);
  const WalkRecord reference = at_100_hz.walk(12.0);
  for (AgentBridgeWalk* walk : {&agents_at_100_hz, &agents_at_1_khz}) {
    const WalkRecord r = walk->walk(12.0);
    SCOPED_TRACE(describe(r));
    EXPECT_FALSE(r.fell);
    EXPECT_NEAR(r.true_distance, reference.true_distance, 0.05 * reference.true_distance);
  }
}

// ... and at the 10 Hz of HwBridge.UmlFullLoop (world and bridge at one rate, as there).
TEST(BridgeWalkOdometry, WalknetAgentsAtTheFullLoopRate) {
  AgentBridgeWalk walk(0.1, 1, 0.15);
  const WalkRecord r = walk.walk(12.0);
  expectOdometryFollowsTruth(r, 0.8);
  EXPECT_FALSE(r.fell);
}

// The reference: the same agents straight on the world, no bridge, at 10 Hz. The bridge
// loses less than a tenth of this distance.
TEST(BridgeWalkOdometry, TheBridgeWalksAsFarAsTheWorldDirectly) {
  AgentBridgeWalk direct(0.1, 1, 0.15, Path::Direct);
  AgentBridgeWalk bridged(0.1, 1, 0.15);
  const WalkRecord d = direct.walk(12.0), b = bridged.walk(12.0);
  std::cout << "direct: " << describe(d) << "\nbridge: " << describe(b) << "\n";
  EXPECT_FALSE(d.fell);
  EXPECT_GT(b.true_distance, 0.9 * d.true_distance);
}

}  // namespace
}  // namespace walknet
