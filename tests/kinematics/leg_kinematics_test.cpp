// Forward/inverse kinematics of one leg: round trips over the workspace, reachability
// reported instead of NaN, and the axis-error polish of the closed form.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "walknet/kinematics/angles.hpp"
#include "walknet/kinematics/geometry.hpp"
#include "walknet/kinematics/leg_kinematics.hpp"

namespace walknet {
namespace {

RobotGeometry robot() { return loadRobotGeometry(std::string(WALKNET_SOURCE_DIR) + "/config/robots/stick_insect.yaml"); }

TEST(LegKinematics, AlphaPositiveMovesTheFootForwardOnBothSides) {
  const RobotGeometry r = robot();
  for (LegId id : kAllLegs) {
    LegKinematics leg(r.leg(id));
    const JointAngles q(0.0, 0.3, -0.4);
    const double x0 = leg.footPosition(q).x();
    const double x1 = leg.footPosition(q + JointAngles(0.1, 0, 0)).x();
    EXPECT_GT(x1, x0) << name(id);
    // The foot lies on its own side of the body.
    EXPECT_GT(sideSign(id) * leg.footPosition(q).y(), 0.0) << name(id);
  }
}

// The chain the view draws: its segments have the leg's lengths and it ends at the foot.
TEST(LegKinematics, JointPositionsRunFromTheInsertionThroughTheSegmentsToTheFoot) {
  const RobotGeometry r = robot();
  for (LegId id : kAllLegs) {
    LegKinematics leg(r.leg(id));
    const JointAngles q(0.2, 0.3, -0.4);
    const auto p = leg.jointPositions(q);
    EXPECT_EQ(p[0], r.leg(id).insertion) << name(id);
    EXPECT_NEAR((p[1] - p[0]).norm(), r.leg(id).coxa, 1e-12) << name(id);
    EXPECT_NEAR((p[2] - p[1]).norm(), r.leg(id).femur, 1e-12) << name(id);
    EXPECT_NEAR((p[3] - p[2]).norm(), r.leg(id).tibia, 1e-12) << name(id);
    EXPECT_EQ(p[3], leg.footPosition(q)) << name(id);
  }
}

TEST(LegKinematics, BetaPositiveLiftsTheFootGammaPositiveExtendsIt) {
  LegKinematics leg(robot().leg(LegId::R2));
  const JointAngles q(0.0, 0.3, -0.4);
  EXPECT_GT(leg.footPosition(q + JointAngles(0, 0.1, 0)).z(), leg.footPosition(q).z());
  const double reach0 = std::abs(leg.footPosition(q).y());
  EXPECT_GT(std::abs(leg.footPosition(q + JointAngles(0, 0, 0.1)).y()), reach0);
}

TEST(LegKinematics, ClosedFormMatchesTheChainAtKnownPose) {
  // Ideal middle leg at alpha = beta = gamma = 0: femur horizontal, tibia straight down.
  const LegGeometry g = robot().leg(LegId::L2);
  LegKinematics leg(g);
  const Eigen::Vector3d foot = leg.footPosition(JointAngles::Zero());
  EXPECT_NEAR(foot.x(), g.insertion.x(), 1e-12);
  EXPECT_NEAR(foot.y(), g.insertion.y() + g.coxa + g.femur, 1e-12);
  EXPECT_NEAR(foot.z(), g.insertion.z() - g.tibia, 1e-12);
}

TEST(LegKinematics, RoundTripOverTheWorkspace) {
  const RobotGeometry r = robot();
  std::mt19937 rng(7);
  for (LegId id : kAllLegs) {
    const LegGeometry& g = r.leg(id);
    LegKinematics leg(g);
    std::uniform_real_distribution<double> a(g.limits[0].lo, g.limits[0].hi), b(g.limits[1].lo, g.limits[1].hi),
        c(std::max(g.limits[2].lo, -1.2), std::min(g.limits[2].hi, 1.2));
    for (int i = 0; i < 500; ++i) {
      const JointAngles q(a(rng), b(rng), c(rng));
      const Eigen::Vector3d p = leg.footPosition(q);
      const IkSolution ik = leg.inverse(p);
      ASSERT_TRUE(ik.reachable) << name(id) << " q=" << q.transpose();
      EXPECT_LT(ik.error, 1e-9) << name(id);
      EXPECT_LT((ik.angles - q).norm(), 1e-6) << name(id) << " q=" << q.transpose();
      EXPECT_TRUE(ik.within_limits);
    }
  }
}

// A foot just beyond the alpha limit has two exact answers outside the limits: the leg
// turned a little past its limit, and the leg folded back over the other side. Clamped to
// the limits, only the first puts the foot near the target; a world that clamped the
// second teleported a dragged front leg to the far end of its range.
TEST(LegKinematics, BeyondALimitTheAnswerIsTheOneNearestTheLimits) {
  const RobotGeometry r = robot();
  for (LegId id : kAllLegs) {
    const LegGeometry& g = r.leg(id);
    LegKinematics leg(g);
    JointAngles q = leg.inverse(g.insertion + Eigen::Vector3d(0.0, sideSign(id) * 0.15, -0.2)).angles;
    q[0] = g.limits[0].lo - 0.03;
    const IkSolution ik = leg.inverse(leg.footPosition(q));
    EXPECT_FALSE(ik.within_limits) << name(id);
    EXPECT_NEAR(ik.angles[0], q[0], 1e-6) << name(id);
  }
}

TEST(LegKinematics, UnreachableTargetIsReportedNotNaN) {
  LegKinematics leg(robot().leg(LegId::L1));
  const IkSolution far = leg.inverse(Eigen::Vector3d(0.3, 2.0, -0.2));
  EXPECT_FALSE(far.reachable);
  EXPECT_TRUE(far.angles.allFinite());
  EXPECT_GT(far.error, 1.0);
  // The answer is the leg stretched towards the target: nearer than any other pose.
  EXPECT_NEAR(far.error, (Eigen::Vector3d(0.3, 2.0, -0.2) - leg.footPosition(far.angles)).norm(), 1e-12);

  const IkSolution near = leg.inverse(leg.geometry().insertion + Eigen::Vector3d(0, 0.04, 0));
  // Only a knee folded past its limit could put the foot this close to the body.
  EXPECT_FALSE(near.reachable && near.within_limits);
  EXPECT_TRUE(near.angles.allFinite());
}

TEST(LegKinematics, ReachableButOutsideLimitsIsFlagged) {
  LegKinematics leg(robot().leg(LegId::L2));  // alpha limits -1..1
  const Eigen::Vector3d p = leg.footPosition(JointAngles(1.3, 0.3, -0.4));
  const IkSolution ik = leg.inverse(p);
  EXPECT_TRUE(ik.reachable);
  EXPECT_FALSE(ik.within_limits);
  EXPECT_NEAR(ik.angles[0], 1.3, 1e-9);
}

TEST(LegKinematics, AxisErrorsArePolishedToTheExactChain) {
  LegGeometry g = robot().leg(LegId::R3);
  const double deg = kDegToRad;
  g.axis_error = {Eigen::Vector3d(2 * deg, -1 * deg, 0), Eigen::Vector3d(0, 1.5 * deg, 1 * deg),
                  Eigen::Vector3d(-1 * deg, 0, 2 * deg)};
  LegKinematics leg(g);
  const JointAngles q(-0.2, 0.35, -0.5);
  const Eigen::Vector3d p = leg.footPosition(q);
  const IkSolution ideal = leg.inverseIdeal(p);
  EXPECT_GT(ideal.error, 1e-4);  // the drawing's answer misses the foot by millimetres
  const IkSolution exact = leg.inverse(p);
  EXPECT_TRUE(exact.reachable);
  EXPECT_LT(exact.error, 1e-9);
  EXPECT_LT((exact.angles - q).norm(), 1e-6);
}

TEST(LegKinematics, JacobianMatchesFiniteMotion) {
  LegKinematics leg(robot().leg(LegId::L3));
  const JointAngles q(0.1, 0.3, -0.5);
  const JointAngles dq(1e-4, -2e-4, 1.5e-4);
  const Eigen::Vector3d predicted = leg.footPosition(q) + leg.jacobian(q) * dq;
  EXPECT_LT((predicted - leg.footPosition(q + dq)).norm(), 1e-7);
}

}  // namespace
}  // namespace walknet
