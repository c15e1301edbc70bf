#include "walknet/kinematics/leg_odometry.hpp"

#include <cmath>

#include "walknet/kinematics/angles.hpp"

namespace walknet {

LegOdometry::LegOdometry(const RobotGeometry& geometry) : geometry_(geometry) {
  for (LegId leg : kAllLegs) legs_.emplace_back(geometry_.leg(leg));
}

void LegOdometry::reset() {
  pinned_ = {};
  pose_ = Pose{};
  started_ = false;
}

PlanarMotion planarMotion(const Pose& from, const Pose& to, double dt) {
  if (!(dt > 0)) return {};
  const Eigen::Vector3d moved = from.rotation.transpose() * (to.translation - from.translation);
  const double dyaw = to.rollPitchYaw().z() - from.rollPitchYaw().z();
  return {moved.x() / dt, wrapAngle(dyaw) / dt};
}

OdometryEstimate LegOdometry::update(const std::array<JointAngles, kLegCount>& angles,
                                     const std::array<bool, kLegCount>& contact, double dt) {
  std::array<Eigen::Vector3d, kLegCount> body_feet;
  for (std::size_t i = 0; i < kLegCount; ++i) body_feet[i] = legs_[i].footPosition(angles[i]);

  int down = 0;
  double mean_z = 0.0;
  for (std::size_t i = 0; i < kLegCount; ++i)
    if (contact[i]) {
      ++down;
      mean_z += body_feet[i].z();
    }
  if (!started_ && down > 0) {
    pose_ = Pose{};
    pose_.translation.z() = -mean_z / down;
    for (std::size_t i = 0; i < kLegCount; ++i)
      if (contact[i]) pinned_[i] = pose_.toWorld(body_feet[i]);
    started_ = true;
  }

  const Pose previous = pose_;
  OdometryEstimate out;
  // Fit with the feet that were already pinned and are still down; a foot that has just
  // touched down has no world position yet and must not pull the body.
  std::vector<Eigen::Vector3d> body, world;
  for (std::size_t i = 0; i < kLegCount; ++i)
    if (contact[i] && pinned_[i]) {
      body.push_back(body_feet[i]);
      world.push_back(*pinned_[i]);
    }
  const BodyFit fit = fitBodyPose(body, world, pose_);
  out.determined = fit.determined;
  if (fit.determined) {
    pose_ = fit.pose;
    out.slip = fit.max_residual;
  }
  for (std::size_t i = 0; i < kLegCount; ++i) {
    if (!contact[i])
      pinned_[i].reset();
    else if (!pinned_[i])
      pinned_[i] = pose_.toWorld(body_feet[i]);
  }

  out.pose = pose_;
  out.feet_in_contact = down;
  const PlanarMotion motion = planarMotion(previous, pose_, dt);
  out.forward_speed = motion.forward_speed;
  out.yaw_rate = motion.yaw_rate;
  std::vector<Eigen::Vector2d> polygon;
  double ground_z = 0.0;
  for (std::size_t i = 0; i < kLegCount; ++i)
    if (pinned_[i]) {
      polygon.push_back(pinned_[i]->head<2>());
      ground_z += pinned_[i]->z();
    }
  out.height = polygon.empty() ? pose_.translation.z() : pose_.translation.z() - ground_z / double(polygon.size());
  out.stability_margin = stabilityMargin(polygon, pose_.toWorld(geometry_.body.centre_of_mass).head<2>());
  out.supported = out.determined && out.stability_margin > 0;
  return out;
}

}  // namespace walknet
