#include "walknet/sim_mujoco/mujoco_motors.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace walknet {

void MujocoMotorWorld::step(const JointImpedances& commands, double dt) {
  if (!(dt > 0.0) || !std::isfinite(dt)) throw std::invalid_argument("MujocoMotorWorld: dt must be > 0");
  if (!released_)
    for (const auto& leg : commands)
      for (const auto& c : leg) released_ = released_ || c.has_value();
  if (!released_) return;
  const double tick = world_.config().dt;
  // A whole number of ticks up to a rounding error: 0.01 s is 10 ticks of 1 ms, not 9.
  const auto ticks = static_cast<long>(std::floor((carry_ + dt) / tick + 1e-9));
  carry_ = std::max(0.0, carry_ + dt - static_cast<double>(ticks) * tick);
  for (long k = 0; k < ticks; ++k) world_.stepMotors(commands);
}

JointState MujocoMotorWorld::joint(LegId leg, int joint) const {
  return {world_.leg(leg).angles[joint], world_.jointVelocity(leg)[joint], world_.jointTorque(leg)[joint]};
}

PhysicalModelOptions withJointMapTorques(PhysicalModelOptions model, const JointMap& map) {
  for (const JointConfig& c : map.joints) {
    const double cap = std::max(std::abs(c.jointTorque(c.model.ranges.torque.min)), std::abs(c.jointTorque(c.model.ranges.torque.max)));
    double& limit = model.drive[static_cast<std::size_t>(c.joint)].max_torque;
    limit = std::max(limit, cap);
  }
  return model;
}

}  // namespace walknet
