// Leg odometry: the body pose recovered from joint angles and contacts alone, with feet
// pinned at touch-down and the stance-foot fit shared with the simulator.
#include <gtest/gtest.h>

#include <cmath>

#include "walknet/kinematics/geometry.hpp"
#include "walknet/kinematics/leg_odometry.hpp"

namespace walknet {
namespace {

RobotGeometry robot() { return loadRobotGeometry(std::string(WALKNET_SOURCE_DIR) + "/config/robots/stick_insect.yaml"); }

// Joint angles that put every foot at its world position under `body` (what a robot whose
// feet do not slip would measure).
std::array<JointAngles, kLegCount> anglesFor(const RobotGeometry& g, const Pose& body,
                                             const std::array<Eigen::Vector3d, kLegCount>& world_feet) {
  std::array<JointAngles, kLegCount> q;
  for (LegId leg : kAllLegs) {
    const IkSolution ik = LegKinematics(g.leg(leg)).inverse(body.toBody(world_feet[index(leg)]));
    EXPECT_TRUE(ik.reachable) << name(leg);
    q[index(leg)] = ik.angles;
  }
  return q;
}

struct Standing {
  Pose body;
  std::array<Eigen::Vector3d, kLegCount> feet;
};

// Every leg at alpha = beta = gamma = 0: femur level, tibia straight down, body 0.30 m up.
Standing standing(const RobotGeometry& g) {
  Standing s;
  s.body.translation = {0, 0, 0.30};
  for (LegId leg : kAllLegs) s.feet[index(leg)] = s.body.toWorld(LegKinematics(g.leg(leg)).footPosition(JointAngles::Zero()));
  return s;
}

TEST(LegOdometry, StartsLevelWithTheContactFeetOnTheGround) {
  const RobotGeometry g = robot();
  LegOdometry odometry(g);
  const Standing s = standing(g);
  const auto est = odometry.update(anglesFor(g, s.body, s.feet), {true, true, true, true, true, true}, 0.01);
  EXPECT_TRUE(est.determined);
  EXPECT_NEAR(est.pose.translation.z(), 0.30, 1e-9);
  EXPECT_NEAR(est.height, 0.30, 1e-9);
  EXPECT_EQ(est.feet_in_contact, 6);
  EXPECT_TRUE(est.supported);
  EXPECT_GT(est.stability_margin, 0.05);
  ASSERT_TRUE(odometry.pinnedFoot(LegId::L1));
  EXPECT_NEAR(odometry.pinnedFoot(LegId::L1)->z(), 0.0, 1e-9);
}

TEST(LegOdometry, FollowsABodyThatWalksForwardAndTurnsOverPlantedFeet) {
  const RobotGeometry g = robot();
  LegOdometry odometry(g);
  const Standing s = standing(g);
  const std::array<bool, kLegCount> all{true, true, true, true, true, true};
  odometry.update(anglesFor(g, s.body, s.feet), all, 0.01);
  Pose truth = s.body;
  OdometryEstimate est;
  for (int k = 1; k <= 10; ++k) {  // 2 mm forward and 0.002 rad left per 10 ms step
    truth = Pose::fromRollPitchYaw({0, 0, 0.002 * k}, s.body.translation + Eigen::Vector3d(0.002 * k, 0, 0));
    est = odometry.update(anglesFor(g, truth, s.feet), all, 0.01);
  }
  EXPECT_LT((est.pose.translation - truth.translation).norm(), 1e-6);
  EXPECT_NEAR(est.pose.rollPitchYaw().z(), 0.02, 1e-6);
  EXPECT_NEAR(est.forward_speed, 0.2, 0.01);
  EXPECT_NEAR(est.yaw_rate, 0.2, 1e-4);
  EXPECT_LT(est.slip, 1e-6);
}

TEST(LegOdometry, ASwingFootDoesNotMoveTheBodyAndIsPinnedWhereItTouchesDown) {
  const RobotGeometry g = robot();
  LegOdometry odometry(g);
  Standing s = standing(g);
  std::array<bool, kLegCount> contact{true, true, true, true, true, true};
  odometry.update(anglesFor(g, s.body, s.feet), contact, 0.01);
  // L1 swings 5 cm forward and 3 cm up in the air: the body must stay where it is.
  contact[index(LegId::L1)] = false;
  std::array<Eigen::Vector3d, kLegCount> feet = s.feet;
  feet[index(LegId::L1)] += Eigen::Vector3d(0.05, 0, 0.03);
  auto est = odometry.update(anglesFor(g, s.body, feet), contact, 0.01);
  EXPECT_LT((est.pose.translation - s.body.translation).norm(), 1e-9);
  EXPECT_EQ(est.feet_in_contact, 5);
  EXPECT_FALSE(odometry.pinnedFoot(LegId::L1));
  // It touches down 5 cm ahead of where it left: pinned there, not at its old place.
  feet[index(LegId::L1)].z() = 0.0;
  contact[index(LegId::L1)] = true;
  est = odometry.update(anglesFor(g, s.body, feet), contact, 0.01);
  ASSERT_TRUE(odometry.pinnedFoot(LegId::L1));
  EXPECT_LT((*odometry.pinnedFoot(LegId::L1) - feet[index(LegId::L1)]).norm(), 1e-9);
}

TEST(LegOdometry, FewerThanThreeFeetKeepThePreviousPoseAndAreNotSupported) {
  const RobotGeometry g = robot();
  LegOdometry odometry(g);
  const Standing s = standing(g);
  odometry.update(anglesFor(g, s.body, s.feet), {true, true, true, true, true, true}, 0.01);
  const Pose moved = Pose::fromRollPitchYaw({0, 0, 0}, s.body.translation + Eigen::Vector3d(0.05, 0, 0));
  const auto est = odometry.update(anglesFor(g, moved, s.feet), {true, false, false, true, false, false}, 0.01);
  EXPECT_FALSE(est.determined);
  EXPECT_FALSE(est.supported);
  EXPECT_LT((est.pose.translation - s.body.translation).norm(), 1e-9);
  EXPECT_EQ(est.forward_speed, 0.0);
}

TEST(LegOdometry, FeetThatSlipShowAsResidual) {
  const RobotGeometry g = robot();
  LegOdometry odometry(g);
  const Standing s = standing(g);
  const std::array<bool, kLegCount> all{true, true, true, true, true, true};
  odometry.update(anglesFor(g, s.body, s.feet), all, 0.01);
  auto feet = s.feet;
  feet[index(LegId::R3)].x() -= 0.02;  // R3 slides back 2 cm
  const auto est = odometry.update(anglesFor(g, s.body, feet), all, 0.01);
  EXPECT_GT(est.slip, 0.01);
  EXPECT_LT(est.slip, 0.02);
}

}  // namespace
}  // namespace walknet
