#pragma once
// Forward and inverse kinematics of one three-joint leg (Cruse et al. 1998, Fig. 3).
// Positions are in the body frame: x forward, y left, z up.

#include <Eigen/Core>

#include <array>

#include "walknet/kinematics/geometry.hpp"

namespace walknet {

struct IkSolution {
  JointAngles angles = JointAngles::Zero();
  bool reachable = false;      // the foot can be put at the target by some angles
  bool within_limits = false;  // ... and those angles respect the joint limits
  double error = 0.0;          // distance from the target of the foot at `angles` [m]
};

class LegKinematics {
 public:
  explicit LegKinematics(LegGeometry geometry);

  const LegGeometry& geometry() const { return geometry_; }

  // Foot position in the body frame, including any axis errors.
  Eigen::Vector3d footPosition(const JointAngles& q) const;
  // The chain's points in the body frame: the alpha joint (insertion), the beta joint
  // (end of the coxa), the gamma joint (end of the femur) and the foot; the last is
  // footPosition(q). For drawing the leg's three segments.
  std::array<Eigen::Vector3d, 4> jointPositions(const JointAngles& q) const;
  // d foot / d q, 3x3, by central differences of footPosition.
  Eigen::Matrix3d jacobian(const JointAngles& q) const;

  // Angles that put the foot at `target` (body frame). Closed form for the ideal leg,
  // polished by Newton steps on footPosition when the axes have errors. An unreachable
  // target gives the nearest reachable pose and reachable = false, never NaN.
  IkSolution inverse(const Eigen::Vector3d& target) const;

  // The ideal-leg closed form alone (no axis errors): what a controller that knows only
  // the drawing would compute.
  IkSolution inverseIdeal(const Eigen::Vector3d& target) const;

 private:
  LegGeometry geometry_;
};

}  // namespace walknet
