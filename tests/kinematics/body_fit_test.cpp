// The stance-foot body fit (Kabsch) and the static stability margin.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "walknet/kinematics/body_fit.hpp"

namespace walknet {
namespace {

std::vector<Eigen::Vector3d> feet() {
  return {{0.4, 0.3, -0.2}, {0.0, 0.32, -0.2}, {-0.4, 0.3, -0.21}, {0.38, -0.3, -0.2}, {0.0, -0.31, -0.19}};
}

TEST(BodyFit, RecoversAKnownPoseExactly) {
  const Pose truth = Pose::fromRollPitchYaw({0.05, -0.03, 0.7}, {1.2, -0.4, 0.21});
  std::vector<Eigen::Vector3d> world;
  for (const auto& q : feet()) world.push_back(truth.toWorld(q));
  const BodyFit fit = fitBodyPose(feet(), world, Pose{});
  ASSERT_TRUE(fit.determined);
  EXPECT_LT((fit.pose.rotation - truth.rotation).norm(), 1e-12);
  EXPECT_LT((fit.pose.translation - truth.translation).norm(), 1e-12);
  EXPECT_LT(fit.max_residual, 1e-12);
  const Eigen::Vector3d rpy = fit.pose.rollPitchYaw();
  EXPECT_NEAR(rpy.x(), 0.05, 1e-12);
  EXPECT_NEAR(rpy.y(), -0.03, 1e-12);
  EXPECT_NEAR(rpy.z(), 0.7, 1e-12);
}

TEST(BodyFit, InconsistentFeetGiveTheLeastSquaresCompromiseAndResiduals) {
  std::vector<Eigen::Vector3d> world = feet();
  world[0].x() += 0.01;  // one foot pulled 1 cm forward
  const BodyFit fit = fitBodyPose(feet(), world, Pose{});
  ASSERT_TRUE(fit.determined);
  EXPECT_GT(fit.max_residual, 0.005);
  EXPECT_LT(fit.max_residual, 0.01);
  EXPECT_GT(fit.pose.translation.x(), 0.0);  // the body follows part of the way
  EXPECT_LT(fit.pose.translation.x(), 0.01);
}

TEST(BodyFit, FewerThanThreeOrCollinearFeetAreNotDetermined) {
  const Pose fallback = Pose::fromRollPitchYaw({0, 0, 0.3}, {5, 5, 5});
  std::vector<Eigen::Vector3d> two = {{0, 0.3, -0.2}, {0, -0.3, -0.2}};
  BodyFit fit = fitBodyPose(two, two, fallback);
  EXPECT_FALSE(fit.determined);
  EXPECT_EQ(fit.pose.translation, fallback.translation);
  std::vector<Eigen::Vector3d> line = {{0, 0.3, -0.2}, {0.1, 0.3, -0.2}, {0.3, 0.3, -0.2}};
  fit = fitBodyPose(line, line, fallback);
  EXPECT_FALSE(fit.determined);
}

TEST(BodyFit, ConditioningTellsFeetNearlyOnALineFromABroadPolygon) {
  const std::vector<Eigen::Vector3d> tripod = {{0.4, 0.3, -0.2}, {-0.3, 0.3, -0.2}, {0.0, -0.3, -0.2}};
  const std::vector<Eigen::Vector3d> one_side = {{0.4, 0.303, -0.2}, {0.0, 0.305, -0.2}, {-0.3, 0.295, -0.2}};
  const BodyFit broad = fitBodyPose(tripod, tripod, Pose{});
  const BodyFit narrow = fitBodyPose(one_side, one_side, Pose{});
  ASSERT_TRUE(broad.determined);
  ASSERT_TRUE(narrow.determined) << "1 cm off the line is still a determined fit";
  EXPECT_GT(broad.conditioning, 0.3);
  EXPECT_LT(narrow.conditioning, 0.01);
}

TEST(ConvexHull, CounterClockwiseWithoutInnerOrCollinearPoints) {
  const std::vector<Eigen::Vector2d> pts = {{0, 0}, {1, 0}, {0.5, 0.2}, {1, 1}, {0, 1}, {0.5, 1}};
  const auto hull = convexHull(pts);
  ASSERT_EQ(hull.size(), 4u);
  EXPECT_EQ(hull[0], Eigen::Vector2d(0, 0));
  EXPECT_EQ(hull[1], Eigen::Vector2d(1, 0));
  EXPECT_EQ(hull[2], Eigen::Vector2d(1, 1));
  EXPECT_EQ(hull[3], Eigen::Vector2d(0, 1));
}

TEST(StabilityMargin, InsideOutsideAndDegenerate) {
  const std::vector<Eigen::Vector2d> square = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}, {0, 0.5}};
  EXPECT_NEAR(stabilityMargin(square, {0, 0}), 1.0, 1e-12);
  EXPECT_NEAR(stabilityMargin(square, {0.5, 0}), 0.5, 1e-12);
  EXPECT_LT(stabilityMargin(square, {1.5, 0}), 0.0);
  EXPECT_TRUE(std::isinf(stabilityMargin({{0, 0}, {1, 0}}, {0, 0})));
  EXPECT_LT(stabilityMargin({{0, 0}, {1, 0}, {2, 0}}, {1, 0}), 0.0);  // collinear: no area
}

}  // namespace
}  // namespace walknet
