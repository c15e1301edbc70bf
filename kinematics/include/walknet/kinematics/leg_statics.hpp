#pragma once
// Statics of the legs on the ground: how the body's weight is shared over the stance feet
// and the joint torques that carry a foot's share. The physical world's drive uses them for
// its gravity feed-forward (docs/simulator.md, "Motors"), the CAN-mode kinematic world for
// the torques its motors report; hw_bridge inverts the second for its load estimate.

#include <Eigen/Core>

#include <vector>

namespace walknet {

// The vertical forces [N] on the stance feet at `feet` (xy, world frame) that carry
// `weight` [N] with the moment about the centre of mass `com` (xy) balanced: the least-squares
// distribution f = A^T (A A^T)^-1 (W, 0, 0), A's columns (1, x_i - c_x, y_i - c_y). With
// fewer than three feet, or all on a line, an equal share; a foot the balance would pull
// down (the centre of mass outside the feet's polygon) gets none, the others share its part.
std::vector<double> staticSupportForces(const std::vector<Eigen::Vector2d>& feet, const Eigen::Vector2d& com,
                                        double weight);

// The joint torques [N m] that hold a foot against the ground's force `foot_force` on it
// (body frame), tau = -J^T f with J the leg's foot Jacobian at its angles (the legs' own
// weight is left out).
inline Eigen::Vector3d staticJointTorques(const Eigen::Matrix3d& jacobian, const Eigen::Vector3d& foot_force) {
  return -jacobian.transpose() * foot_force;
}

}  // namespace walknet
