#include "walknet/kinematics/body_fit.hpp"

#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <limits>

namespace walknet {

Eigen::Vector3d Pose::rollPitchYaw() const {
  const Eigen::Matrix3d& r = rotation;
  const double pitch = std::asin(std::clamp(-r(2, 0), -1.0, 1.0));
  const double roll = std::atan2(r(2, 1), r(2, 2));
  const double yaw = std::atan2(r(1, 0), r(0, 0));
  return {roll, pitch, yaw};
}

Pose Pose::fromRollPitchYaw(const Eigen::Vector3d& rpy, const Eigen::Vector3d& translation) {
  Pose p;
  p.rotation = (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  p.translation = translation;
  return p;
}

BodyFit fitBodyPose(const std::vector<Eigen::Vector3d>& body_feet, const std::vector<Eigen::Vector3d>& world_feet,
                    const Pose& fallback) {
  BodyFit fit;
  fit.pose = fallback;
  const std::size_t n = std::min(body_feet.size(), world_feet.size());
  if (n < 3) return fit;
  Eigen::Vector3d cq = Eigen::Vector3d::Zero(), cp = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    cq += body_feet[i];
    cp += world_feet[i];
  }
  cq /= double(n);
  cp /= double(n);
  Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < n; ++i) h += (body_feet[i] - cq) * (world_feet[i] - cp).transpose();
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(h, Eigen::ComputeFullU | Eigen::ComputeFullV);
  // Feet on one line leave a rotation about that line free: the second singular value
  // of the cross-covariance vanishes.
  const Eigen::Vector3d sv = svd.singularValues();
  if (sv(1) < 1e-9 * std::max(1.0, sv(0))) return fit;
  fit.conditioning = sv(1) / sv(0);
  Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
  if ((svd.matrixV() * svd.matrixU().transpose()).determinant() < 0) d(2, 2) = -1;  // no reflections
  fit.pose.rotation = svd.matrixV() * d * svd.matrixU().transpose();
  fit.pose.translation = cp - fit.pose.rotation * cq;
  fit.determined = true;
  for (std::size_t i = 0; i < n; ++i) {
    const double r = (fit.pose.toWorld(body_feet[i]) - world_feet[i]).norm();
    fit.residuals.push_back(r);
    fit.max_residual = std::max(fit.max_residual, r);
  }
  return fit;
}

namespace {
double cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
}
}  // namespace

std::vector<Eigen::Vector2d> convexHull(std::vector<Eigen::Vector2d> pts) {
  if (pts.size() < 3) return pts;
  // Andrew's monotone chain.
  std::sort(pts.begin(), pts.end(), [](const auto& a, const auto& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  std::vector<Eigen::Vector2d> hull(2 * pts.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], pts[i]) <= 0) --k;
    hull[k++] = pts[i];
  }
  for (std::size_t i = pts.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(hull[k - 2], hull[k - 1], pts[i - 1]) <= 0) --k;
    hull[k++] = pts[i - 1];
  }
  hull.resize(k - 1);
  return hull;
}

double stabilityMargin(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& point) {
  if (polygon.size() < 3) return -std::numeric_limits<double>::infinity();
  const std::vector<Eigen::Vector2d> hull = convexHull(polygon);
  if (hull.size() < 3) return -std::numeric_limits<double>::infinity();
  // Inside a convex CCW polygon every edge has the point on its left; the margin is the
  // smallest such signed distance (negative when outside any edge).
  double margin = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const Eigen::Vector2d& a = hull[i];
    const Eigen::Vector2d& b = hull[(i + 1) % hull.size()];
    const double len = (b - a).norm();
    margin = std::min(margin, cross(a, b, point) / len);
  }
  return margin;
}

}  // namespace walknet
