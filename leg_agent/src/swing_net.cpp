#include "walknet/leg_agent/swing_net.hpp"

#include <algorithm>
#include <cmath>

namespace walknet {

JointAngles SwingNet::velocity(const JointAngles& current, const JointAngles& target,
                               const std::array<double, 4>& obstacle, double time_in_swing, bool searching) const {
  const double alpha_to_go = target[0] - current[0];
  const double ramp = p_.protraction_ramp > 0 ? std::min(1.0, time_in_swing / p_.protraction_ramp) : 1.0;
  const double lift = p_.lift_velocity * std::exp(-time_in_swing / p_.lift_time);
  JointAngles w(ramp * p_.k_alpha * alpha_to_go,
                p_.k_beta * (target[1] + p_.beta_target_offset - current[1]) + p_.lift_beta * alpha_to_go + lift,
                p_.k_gamma * (target[2] - current[2]) + p_.lift_gamma * alpha_to_go);
  // Arrived without ground contact: the ground is lower than the leg expected (a lower
  // tile, a step down). The field alone would hold the foot at the aimed-at height for
  // ever, and its neighbours, waiting for its touch-down, with it; it searches down.
  if (searching) w[1] = std::min(w[1], -p_.search_velocity);
  for (int r = 0; r < 4; ++r)
    for (int j = 0; j < 3; ++j) w[j] += p_.avoidance[r][j] * obstacle[r];
  for (int j = 0; j < 3; ++j) w[j] = std::clamp(w[j], -p_.max_joint_speed, p_.max_joint_speed);
  return w;
}

}  // namespace walknet
