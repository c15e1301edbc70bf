// Walking the physical world through hw_bridge in one process (fake CAN, fake clock): the
// real bridge core and node, the six leg agents and the supervisor, with MujocoWorld
// behind WorldMotors as the robot's 18 motors (docs/simulator.md, "CAN mode"). The
// harness is bridge_walk_odometry_test's (bridge_walk.hpp); here the motors are physical:
// the joints obey the bridge's impedance commands at every physics step, and the replies'
// torques, from which the bridge estimates the feet's loads, are the ones applied.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <memory>
#include <stdexcept>

#include "bridge_walk.hpp"
#include "walknet/sim_mujoco/mujoco_motors.hpp"

namespace walknet {
namespace {

using namespace bridge_walk;

// The physical world on flat ground at the tick `dt` [s] (a whole number of physics steps).
class MujocoWalkedWorld : public WalkedWorld {
 public:
  explicit MujocoWalkedWorld(double dt)
      : world_(robot(), flatAt(dt), withJointMapTorques({}, loadJointMap(kLoopMap))), motors_(world_) {}
  const World& world() const override { return world_; }
  MotorWorld& motors() override { return motors_; }
  void stepDirect(const LegCommands& commands, double dt) override {
    if (std::abs(dt - world_.config().dt) > 1e-12) throw std::invalid_argument("the direct path steps one tick");
    world_.step(commands);
  }

 private:
  static WorldConfig flatAt(double dt) {
    WorldConfig c = loadScenario(kConfig + "scenarios/flat.yaml");
    c.dt = dt;
    return c;
  }
  MujocoWorld world_;
  MujocoMotorWorld motors_;
};

// The full loop's map with the bridge's stance as `compliant` and its feed-forward.
JointMap loopMap(bool compliant, bool feed_forward) {
  JointMap map = loadJointMap(kLoopMap);
  map.settings.compliant_stance = compliant;
  map.settings.gravity_feed_forward = feed_forward;
  return map;
}

// The robot's 100 Hz: the bridge every 10 ms, the world ticking at its 1 ms servo rate.
AgentBridgeWalk throughCan(bool compliant_stance, bool feed_forward = false) {
  return AgentBridgeWalk(0.01, 1, 0.15, Path::Sampled, 1, std::make_unique<MujocoWalkedWorld>(0.001),
                         loopMap(compliant_stance, feed_forward));
}

// With integrated stance targets (compliant_stance false) the agents walk through the
// bridge, and the bridge's odometry and load estimate follow the physics. Measured
// (2026-12-25, swings starting from the measured angles in both paths): 1.424 m in 12 s
// through CAN against 1.845 m directly (77 %: the world's own drive has a gravity
// feed-forward the bridge does not, and the bridge's contact is its load estimate over
// 20 N, which disagrees with the world's in 898 of 7200 leg-cycles), odometry 1.373 m
// (-3.6 %), mean speed 0.115 reported against 0.119 m/s, 15 of 1200 cycles undetermined,
// the load estimate 2.2 N below the feet's true load on average (rms 3.9 N; the legs' own
// weight and their swing dynamics are not in its static balance).
TEST(MujocoBridgeWalk, TheAgentsWalkThePhysicalWorldThroughCanAndTheOdometryFollows) {
  AgentBridgeWalk bridged = throughCan(false);
  AgentBridgeWalk direct(0.01, 1, 0.15, Path::Direct, 1, std::make_unique<MujocoWalkedWorld>(0.01));
  const WalkRecord r = bridged.walk(12.0), d = direct.walk(12.0);
  SCOPED_TRACE(describe(r));
  std::cout << "bridge: " << describe(r) << "\ndirect: " << describe(d) << "\n";
  EXPECT_FALSE(r.fell);
  EXPECT_FALSE(d.fell);
  EXPECT_NEAR(r.true_distance, 1.42, 0.3);
  EXPECT_GT(r.true_distance, 0.7 * d.true_distance);
  EXPECT_NEAR(r.odometry_distance, r.true_distance, 0.1 * r.true_distance);
  EXPECT_NEAR(r.reported_mean_speed, r.true_mean_speed, 0.1 * r.true_mean_speed);
  EXPECT_NEAR(r.odometry_y, r.true_y, 0.1);
  EXPECT_NEAR(r.odometry_yaw, r.true_yaw, 0.15);
  EXPECT_LE(r.undetermined, 30);
  EXPECT_NEAR(r.load_error_mean, -2.2, 1.2);
  EXPECT_NEAR(r.load_error_rms, 3.9, 1.5);
}

// The bridge's shipped stance (compliant_stance true: each cycle's target is the measured
// angle + v dt) gives a stance leg no stiffness, only damping: harmless in the kinematic
// world, whose legs carry no weight through their motors, but in physics the body sinks
// under its weight onto its joint stops and does not walk (measured: 0.199 m to 0.124 m
// in 0.2 s, 0.097 m after 2 s, 5 mm moved in 12 s). Hence the test above without it.
TEST(MujocoBridgeWalk, TheCompliantStanceGivesTheStanceLegsNoStiffnessAndTheBodySinks) {
  AgentBridgeWalk bridged = throughCan(true);
  const WalkRecord r = bridged.walk(3.0);
  SCOPED_TRACE(describe(r));
  EXPECT_LT(std::abs(r.true_distance), 0.1);
  EXPECT_GT(r.undetermined, r.cycles / 2) << "the feet's loads are lost: the stance legs carry no torque";
}

// The bridge's gravity feed-forward (gravity_feed_forward, with integrated stance targets):
// the stance legs carry their share of the weight by torque, as the physical world's own
// drive does, and the walk through the bridge goes about as far as straight on the world.
// Measured (2026-12-25): 1.790 m in 12 s (straight on the world 1.845 m; without the
// feed-forward 1.424 m), no fall, odometry 1.760 m, 4 of 1200 cycles undetermined, the
// bridge's contact disagreeing with the world's in 519 of 7200 leg-cycles (898 without).
TEST(MujocoBridgeWalk, WithTheGravityFeedForwardTheBridgeWalksAboutAsFarAsTheWorldsOwnDrive) {
  AgentBridgeWalk bridged = throughCan(false, true);
  AgentBridgeWalk direct(0.01, 1, 0.15, Path::Direct, 1, std::make_unique<MujocoWalkedWorld>(0.01));
  const WalkRecord r = bridged.walk(12.0), d = direct.walk(12.0);
  SCOPED_TRACE(describe(r));
  EXPECT_FALSE(r.fell);
  EXPECT_NEAR(r.true_distance, 1.79, 0.25);
  EXPECT_GT(r.true_distance, 0.9 * d.true_distance);
  EXPECT_NEAR(r.odometry_distance, r.true_distance, 0.1 * r.true_distance);
  EXPECT_LE(r.undetermined, 30);
}

// Why the feed-forward is off by default: with the compliant stance (targets from the
// measured angles every cycle) the feed-forward alone holds the stance joints, nothing
// corrects its errors, and the robot topples (measured: it fell, 0.29 m in 12 s).
TEST(MujocoBridgeWalk, TheGravityFeedForwardWithTheCompliantStanceTopplesTheRobot) {
  AgentBridgeWalk bridged = throughCan(true, true);
  const WalkRecord r = bridged.walk(12.0);
  SCOPED_TRACE(describe(r));
  EXPECT_TRUE(r.fell);
}

}  // namespace
}  // namespace walknet
