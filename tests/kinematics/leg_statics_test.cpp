// The legs' statics (kinematics/leg_statics.hpp): the weight shared over the stance feet
// with the centre of mass balanced, and the joint torques that hold a foot's force.
#include <gtest/gtest.h>

#include <numeric>
#include <string>

#include "walknet/kinematics/geometry.hpp"
#include "walknet/kinematics/leg_kinematics.hpp"
#include "walknet/kinematics/leg_statics.hpp"

namespace walknet {
namespace {

double sum(const std::vector<double>& f) { return std::accumulate(f.begin(), f.end(), 0.0); }

// The forces carry the weight and put no moment about the centre of mass.
void expectBalanced(const std::vector<Eigen::Vector2d>& feet, const Eigen::Vector2d& com, const std::vector<double>& f,
                    double weight) {
  ASSERT_EQ(f.size(), feet.size());
  EXPECT_NEAR(sum(f), weight, 1e-9);
  Eigen::Vector2d moment = Eigen::Vector2d::Zero();
  for (std::size_t i = 0; i < f.size(); ++i) moment += f[i] * (feet[i] - com);
  EXPECT_NEAR(moment.norm(), 0.0, 1e-9);
  for (double x : f) EXPECT_GE(x, 0.0);
}

TEST(StaticSupport, ATripodAroundTheCentreOfMassCarriesTheWeightBalanced) {
  // The centre of mass nearer the front foot: it carries more.
  const std::vector<Eigen::Vector2d> feet{{0.4, 0.3}, {0.0, -0.3}, {-0.4, 0.3}};
  const Eigen::Vector2d com(0.1, 0.05);
  const std::vector<double> f = staticSupportForces(feet, com, 135.0);
  expectBalanced(feet, com, f, 135.0);
  EXPECT_GT(f[0], f[2]);
}

TEST(StaticSupport, SixFeetSymmetricAboutTheCentreOfMassShareEqually) {
  const std::vector<Eigen::Vector2d> feet{{0.4, 0.3}, {0.0, 0.35}, {-0.4, 0.3}, {0.4, -0.3}, {0.0, -0.35}, {-0.4, -0.3}};
  const std::vector<double> f = staticSupportForces(feet, Eigen::Vector2d::Zero(), 120.0);
  expectBalanced(feet, Eigen::Vector2d::Zero(), f, 120.0);
  // Least squares: f_i = l0 + lx x_i + ly y_i, and symmetry leaves only l0.
  for (double x : f) EXPECT_NEAR(x, 20.0, 1e-9);
}

TEST(StaticSupport, FewerThanThreeFeetOrFeetOnALineShareEqually) {
  EXPECT_TRUE(staticSupportForces({}, Eigen::Vector2d::Zero(), 100.0).empty());
  const std::vector<double> two = staticSupportForces({{0.3, 0.2}, {-0.3, -0.2}}, {0.1, 0.0}, 100.0);
  EXPECT_EQ(two, (std::vector<double>{50.0, 50.0}));
  const std::vector<double> line = staticSupportForces({{0.3, 0.0}, {0.0, 0.0}, {-0.3, 0.0}}, {0.0, 0.1}, 90.0);
  EXPECT_EQ(line, (std::vector<double>{30.0, 30.0, 30.0}));
}

TEST(StaticSupport, AFootTheBalanceWouldPullGetsNothing) {
  // The centre of mass outside the three feet: the least-squares balance pulls one down.
  const std::vector<Eigen::Vector2d> feet{{0.4, 0.3}, {0.0, -0.3}, {-0.4, 0.3}};
  const std::vector<double> f = staticSupportForces(feet, {0.0, 0.6}, 100.0);
  EXPECT_NEAR(sum(f), 100.0, 1e-9);
  EXPECT_EQ(f[1], 0.0) << "the foot across from the centre of mass";
  EXPECT_GT(f[0], 0.0);
  EXPECT_GT(f[2], 0.0);
}

// tau = -J^T f: the torques do the work the foot's force would, so for any small joint
// motion dq the work tau . dq = -f . (J dq) — checked against the leg's own kinematics.
TEST(StaticJointTorques, AreTheVirtualWorkOfTheFootForce) {
  const RobotGeometry robot = loadRobotGeometry(std::string(WALKNET_SOURCE_DIR) + "/config/robots/stick_insect.yaml");
  const LegKinematics leg(robot.leg(LegId::R2));
  const JointAngles q(0.1, 0.4, -0.5);
  const Eigen::Vector3d f(3.0, -2.0, 40.0);
  const Eigen::Vector3d tau = staticJointTorques(leg.jacobian(q), f);
  const JointAngles dq(1e-6, -2e-6, 1.5e-6);
  const Eigen::Vector3d dfoot = leg.footPosition(q + dq) - leg.footPosition(q);
  EXPECT_NEAR(tau.dot(dq), -f.dot(dfoot), 1e-9);
  EXPECT_GT(std::abs(tau[1]), 1.0) << "beta carries the load";
}

}  // namespace
}  // namespace walknet
