#pragma once
// Leg odometry: the body's pose from joint angles and ground contacts alone. Each foot
// that touches down is pinned at its world position; while it stays down the body pose is
// the stance-foot fit (fitBodyPose, the same fit the simulator uses, docs/model.md "The
// loop through the environment", step 3) of the pinned world feet to the feet the joint
// angles put in the body frame. Used by the hardware bridge for its body state.

#include <array>
#include <optional>
#include <vector>

#include "walknet/kinematics/body_fit.hpp"
#include "walknet/kinematics/geometry.hpp"
#include "walknet/kinematics/leg_kinematics.hpp"

namespace walknet {

struct OdometryEstimate {
  Pose pose;                     // body in the world (x forward at start, z up, ground at z = 0 at start)
  bool determined = false;       // this step's pose came from >= 3 feet not on one line
  double forward_speed = 0.0;    // along the body's x axis [m/s]
  double yaw_rate = 0.0;         // [rad/s]
  double height = 0.0;           // body origin above the mean height of the stance feet [m]
  int feet_in_contact = 0;
  double stability_margin = 0.0; // centre of mass inside the stance-foot polygon, < 0 outside [m]
  bool supported = false;        // determined and the centre of mass inside the polygon
  double slip = 0.0;             // largest stance-foot residual of the fit [m]
};

// The body's forward speed [m/s] (along its heading at `from`) and yaw rate [rad/s] from
// pose `from` to pose `to`, `dt` [s] apart (0 for dt <= 0).
struct PlanarMotion {
  double forward_speed = 0.0;
  double yaw_rate = 0.0;
};
PlanarMotion planarMotion(const Pose& from, const Pose& to, double dt);

class LegOdometry {
 public:
  explicit LegOdometry(const RobotGeometry& geometry);

  // Forgets the pinned feet; the next update starts with the body level over the origin,
  // at the height that puts its contact feet on z = 0.
  void reset();
  // One step: `angles` per leg, `contact` per leg, `dt` since the last step [s].
  OdometryEstimate update(const std::array<JointAngles, kLegCount>& angles, const std::array<bool, kLegCount>& contact,
                          double dt);
  const Pose& pose() const { return pose_; }
  // Where a pinned foot is in the world, if that foot is down.
  std::optional<Eigen::Vector3d> pinnedFoot(LegId leg) const { return pinned_[static_cast<std::size_t>(index(leg))]; }

 private:
  RobotGeometry geometry_;
  std::vector<LegKinematics> legs_;
  std::array<std::optional<Eigen::Vector3d>, kLegCount> pinned_{};
  Pose pose_;
  bool started_ = false;
};

}  // namespace walknet
