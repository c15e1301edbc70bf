#pragma once
// StanceNet (Cruse et al. 1998, Fig. 4, "Local positive feedback"):
// - alpha and gamma feed back their own measured angular velocity (positive feedback, the
//   "band-pass" of the paper) while the foot is on the ground, so that what they feed back
//   is the movement the body gives them, multiplied by a speed factor (speed_control.hpp) that
//   grows when the ground under the foot moves slower than the reference asks there and
//   shrinks when it moves faster;
// - "walking on": alpha retracts at least at a small constant velocity, which replaces the
//   feedback when that is weaker, so a standing leg starts and a tug never makes it walk
//   backwards (in this project's convention retraction is negative alpha velocity, so the
//   paper's max() is a min());
// - yaw: the error yaw_rate_ref - yaw_rate adds to the alpha velocity of front and hind legs,
//   with opposite signs on the two sides;
// - beta: negative feedback of the leg's own height towards the reference height; a stance
//   leg whose foot has lost the ground lowers it straight down (beta and gamma along
//   `foot_lowering`) until it touches again.

#include <optional>

#include "walknet/kinematics/geometry.hpp"
#include "walknet/leg_agent/parameters.hpp"
#include "walknet/leg_agent/types.hpp"

namespace walknet {

class StanceNet {
 public:
  StanceNet(LegId leg, const StanceParameters& p, double reference_height)
      : leg_(leg), p_(p), reference_height_(reference_height) {}

  // `height`: insertion above the foot, from the leg's own angles [m].
  // `first_tick`: the leg touched down this tick; its measured velocity is still the swing's.
  // `speed_factor`: multiplies the positive feedback (SpeedControl).
  // `foot_lowering`: the beta and gamma directions that lower the foot, the faster at 1
  // (LegController from the leg's Jacobian); used while the foot has no ground contact.
  JointAngles velocity(const LegSensors& sensors, double height, const BodyMotion& body,
                       const SupervisorReference& reference, bool first_tick, double speed_factor,
                       const JointAngles& foot_lowering) const;

 private:
  LegId leg_;
  StanceParameters p_;
  double reference_height_;
};

}  // namespace walknet
