#pragma once
// SwingNet (Cruse et al. 1998, Fig. 4 and 5): joint velocities from the current joint
// angles and the target angles only, so that any disturbed swing is pulled back onto the
// normal trajectory (the vector-field attractor of Fig. 5). A sparse linear net:
//   w_alpha = k_a (alpha_t - alpha)
//   w_beta  = k_b (beta_t + offset - beta) + l_b (alpha_t - alpha)
//   w_gamma = k_g (gamma_t - gamma)        + l_g (alpha_t - alpha)
// The l terms lift the foot while it is far from the target; the offset aims the foot below
// the target so it searches for the ground at the end of the swing, and while the leg
// searches (LegController: from alpha's arrival to the touch-down) beta keeps lowering the
// foot at search_velocity until it touches. Obstacle inputs r1..r4
// add fixed joint velocities (the avoidance reflex: femur up, tibia extended, which raises
// the foot even with the femur at its upper limit; the face the foot presses against
// retracts the leg), after which the same field resumes the swing from wherever the leg
// now is. The leg controller feeds the inputs with a decaying trace (avoidance_time).

#include <array>
#include <cmath>

#include "walknet/kinematics/geometry.hpp"
#include "walknet/leg_agent/parameters.hpp"

namespace walknet {

class SwingNet {
 public:
  explicit SwingNet(const SwingParameters& p) : p_(p) {}
  // `time_in_swing` shapes the velocity profile: lift first, then protract.
  JointAngles velocity(const JointAngles& current, const JointAngles& target, const std::array<double, 4>& obstacle,
                       double time_in_swing, bool searching) const;
  // Alpha within kArrived of its target: the swing has arrived and, without ground
  // contact, begins to search down.
  static bool arrived(const JointAngles& current, const JointAngles& target) {
    return std::abs(target[0] - current[0]) < kArrived;
  }

 private:
  static constexpr double kArrived = 0.05;  // [rad]
  SwingParameters p_;
};

}  // namespace walknet
