#include "walknet/kinematics/leg_kinematics.hpp"

#include <Eigen/Geometry>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <tuple>

#include "walknet/kinematics/angles.hpp"

namespace walknet {
namespace {

constexpr double kHalfPi = 1.5707963267948966;

Eigen::Matrix3d rotationFromError(const Eigen::Vector3d& rpy) {
  return (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

}  // namespace

bool LegGeometry::hasAxisError() const {
  return std::any_of(axis_error.begin(), axis_error.end(), [](const Eigen::Vector3d& e) { return !e.isZero(); });
}

JointAngles LegGeometry::clampToLimits(const JointAngles& q) const {
  return {limits[0].clamp(q[0]), limits[1].clamp(q[1]), limits[2].clamp(q[2])};
}

bool LegGeometry::withinLimits(const JointAngles& q, double tolerance) const {
  for (int j = 0; j < 3; ++j)
    if (q[j] < limits[j].lo - tolerance || q[j] > limits[j].hi + tolerance) return false;
  return true;
}

LegKinematics::LegKinematics(LegGeometry geometry) : geometry_(std::move(geometry)) {}

// Chain: insertion, azimuth, alpha about z (mirrored per side so + is always forward),
// coxa, beta about -y (+ lifts), femur, gamma about -y (0 = tibia normal to femur), tibia.
std::array<Eigen::Vector3d, 4> LegKinematics::jointPositions(const JointAngles& q) const {
  const LegGeometry& g = geometry_;
  const double s = sideSign(g.leg);
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX();
  std::array<Eigen::Vector3d, 4> points;
  Eigen::Matrix3d r = Eigen::AngleAxisd(g.azimuth, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  Eigen::Vector3d p = g.insertion;
  points[0] = p;
  r = r * rotationFromError(g.axis_error[0]) * Eigen::AngleAxisd(-s * q[0], Eigen::Vector3d::UnitZ());
  p += r * (g.coxa * x);
  points[1] = p;
  r = r * rotationFromError(g.axis_error[1]) * Eigen::AngleAxisd(-q[1], Eigen::Vector3d::UnitY());
  p += r * (g.femur * x);
  points[2] = p;
  r = r * rotationFromError(g.axis_error[2]) * Eigen::AngleAxisd(kHalfPi - q[2], Eigen::Vector3d::UnitY());
  p += r * (g.tibia * x);
  points[3] = p;
  return points;
}

Eigen::Vector3d LegKinematics::footPosition(const JointAngles& q) const { return jointPositions(q)[3]; }

Eigen::Matrix3d LegKinematics::jacobian(const JointAngles& q) const {
  constexpr double h = 1e-6;
  Eigen::Matrix3d j;
  for (int k = 0; k < 3; ++k) {
    JointAngles a = q, b = q;
    a[k] += h;
    b[k] -= h;
    j.col(k) = (footPosition(a) - footPosition(b)) / (2 * h);
  }
  return j;
}

IkSolution LegKinematics::inverseIdeal(const Eigen::Vector3d& target) const {
  const LegGeometry& g = geometry_;
  const double s = sideSign(g.leg);
  const Eigen::Vector3d d = target - g.insertion;
  const double horizontal = std::hypot(d.x(), d.y());
  const double psi = std::atan2(d.y(), d.x());
  const double f = g.femur, t = g.tibia;
  // Two ways to point the leg plane at the foot: coxa towards it, or away from it with the
  // foot folded back under the alpha axis. Prefer the one inside the joint limits.
  IkSolution best;
  std::tuple<bool, double, double> best_rank;
  bool have = false;
  for (int folded = 0; folded < 2; ++folded) {
    const double plane = folded ? psi + kPi : psi;
    const double r = (folded ? -horizontal : horizontal) - g.coxa;
    const double z = d.z();
    // |foot - beta joint|^2 = f^2 + t^2 + 2 f t sin(gamma)
    const double sin_gamma = (r * r + z * z - f * f - t * t) / (2 * f * t);
    const double gamma = std::asin(std::clamp(sin_gamma, -1.0, 1.0));
    const double beta = std::atan2(z, r) - std::atan2(-t * std::cos(gamma), f + t * std::sin(gamma));
    IkSolution c;
    c.angles = JointAngles(wrapAngle(s * (g.azimuth - plane)), wrapAngle(beta), gamma);
    c.reachable = std::abs(sin_gamma) <= 1.0;
    c.error = (footPosition(c.angles) - target).norm();
    c.within_limits = g.withinLimits(c.angles);
    // Of two answers outside the limits, the one nearer to them: clamped to the limits it
    // is the leg's nearest feasible pose (the other, clamped, would put the foot elsewhere).
    const auto rank = std::make_tuple(!(c.reachable && c.within_limits),
                                      (c.angles - g.clampToLimits(c.angles)).cwiseAbs().sum(), c.error);
    if (!have || rank < best_rank) {
      best = c;
      best_rank = rank;
    }
    have = true;
  }
  return best;
}

IkSolution LegKinematics::inverse(const Eigen::Vector3d& target) const {
  IkSolution out = inverseIdeal(target);
  if (!geometry_.hasAxisError()) return out;
  // Newton on the exact chain, from the ideal answer; damped so that a target at the edge
  // of the workspace converges to the nearest pose instead of diverging.
  JointAngles q = out.angles;
  for (int iteration = 0; iteration < 30; ++iteration) {
    const Eigen::Vector3d e = target - footPosition(q);
    if (e.norm() < 1e-10) break;
    const Eigen::Matrix3d j = jacobian(q);
    const Eigen::Matrix3d damped = j.transpose() * j + 1e-9 * Eigen::Matrix3d::Identity();
    q += damped.ldlt().solve(j.transpose() * e);
  }
  out.angles = JointAngles(wrapAngle(q[0]), wrapAngle(q[1]), wrapAngle(q[2]));
  out.error = (footPosition(out.angles) - target).norm();
  out.reachable = out.error < 1e-6;
  out.within_limits = geometry_.withinLimits(out.angles);
  return out;
}

}  // namespace walknet
