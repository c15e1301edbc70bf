#pragma once
// The body pose that best fits the feet on the ground (docs/model.md, "The loop through
// the environment", step 3): find R, t minimising sum_i |R q_i + t - p_i|^2 for body-frame
// feet q_i and world feet p_i (Kabsch, by SVD). Shared by the simulator and by the
// hardware bridge's leg odometry.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <vector>

namespace walknet {

struct Pose {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();

  Eigen::Vector3d toWorld(const Eigen::Vector3d& body_point) const { return rotation * body_point + translation; }
  Eigen::Vector3d toBody(const Eigen::Vector3d& world_point) const {
    return rotation.transpose() * (world_point - translation);
  }
  // Roll, pitch, yaw (x-y'-z'' intrinsic = ZYX extrinsic) [rad].
  Eigen::Vector3d rollPitchYaw() const;
  static Pose fromRollPitchYaw(const Eigen::Vector3d& rpy, const Eigen::Vector3d& translation);
};

struct BodyFit {
  Pose pose;
  bool determined = false;       // >= 3 feet not on one line
  double max_residual = 0.0;     // largest |R q_i + t - p_i| [m]
  // How far the feet are from lying on one line: the second over the first singular value
  // of their cross-covariance (0 on a line, about 1 for a broad polygon). Nearly on a line,
  // the rotation about it follows millimetres of noise.
  double conditioning = 0.0;
  std::vector<double> residuals;  // per foot [m]
};

// With fewer than three feet, or feet on one line, the pose is not determined and
// `fallback` is returned with determined = false.
BodyFit fitBodyPose(const std::vector<Eigen::Vector3d>& body_feet, const std::vector<Eigen::Vector3d>& world_feet,
                    const Pose& fallback);

// The convex hull of `points` counter-clockwise (x, y), collinear points left out; fewer
// than three points are returned as they are.
std::vector<Eigen::Vector2d> convexHull(std::vector<Eigen::Vector2d> points);

// Signed distance of `point` from the boundary of the convex hull of `polygon` (x, y):
// positive inside, negative outside. Fewer than three points: -infinity.
double stabilityMargin(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& point);

}  // namespace walknet
