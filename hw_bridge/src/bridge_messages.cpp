#include "walknet/hw_bridge/bridge_messages.hpp"

#include <cmath>

namespace walknet {
namespace {
double finiteOr0(double x) { return std::isfinite(x) ? x : 0.0; }
}  // namespace

std::optional<LegVelocityCommand> legCommandFrom(const leg_command_t& msg, LegId leg, std::string& why) {
  if (msg.leg != index(leg)) {
    why = "leg field " + std::to_string(msg.leg) + " on the channel of leg " + std::string(name(leg));
    return std::nullopt;
  }
  LegVelocityCommand in;
  for (int j = 0; j < 3; ++j) {
    if (!std::isfinite(msg.velocity[j])) {
      why = std::string("non-finite ") + jointName(j) + " velocity";
      return std::nullopt;
    }
    in.velocity[static_cast<std::size_t>(j)] = msg.velocity[j];
  }
  in.tick = msg.tick;
  in.stance = msg.state == 0;
  return in;
}

std::optional<LifecycleTransition> transitionFrom(const lifecycle_command_t& msg, std::string& why) {
  if (msg.transition < 0 || msg.transition > 3) {
    why = "transition " + std::to_string(msg.transition) + " is not 0 configure, 1 activate, 2 deactivate, 3 cleanup";
    return std::nullopt;
  }
  return static_cast<LifecycleTransition>(msg.transition);
}

leg_sensor_t toMessage(LegId leg, const LegSensorState& s, std::int64_t tick, std::int64_t utime) {
  leg_sensor_t m{};
  m.utime = utime;
  m.tick = tick;
  m.leg = static_cast<int8_t>(index(leg));
  for (int j = 0; j < 3; ++j) {
    m.angle[j] = finiteOr0(s.angle[j]);
    m.velocity[j] = finiteOr0(s.velocity[j]);
    m.torque[j] = finiteOr0(s.torque[j]);
  }
  m.load = finiteOr0(s.load);
  m.ground_contact = s.ground_contact;
  for (double& r : m.obstacle) r = 0.0;  // a real leg has no obstacle sensors (yet)
  return m;
}

body_state_t toMessage(const OdometryEstimate& b, std::int64_t tick, std::int64_t utime, double rest_height) {
  body_state_t m{};
  m.utime = utime;
  m.tick = tick;
  const Eigen::Vector3d rpy = b.pose.rollPitchYaw();
  for (int i = 0; i < 3; ++i) {
    m.position[i] = finiteOr0(b.pose.translation[i]);
    m.orientation[i] = finiteOr0(rpy[i]);
  }
  m.forward_speed = finiteOr0(b.forward_speed);
  m.yaw_rate = finiteOr0(b.yaw_rate);
  m.height = finiteOr0(b.height);
  m.legs_in_stance = static_cast<int8_t>(b.feet_in_contact);
  m.supported = b.supported;
  m.fallen = b.feet_in_contact > 0 && b.height < rest_height;
  // -infinity (no polygon) is not finite either: report "outside" as a large negative margin.
  m.stability_margin = std::isfinite(b.stability_margin) ? b.stability_margin : -1.0;
  m.slip = finiteOr0(b.slip);
  return m;
}

fault_t toMessage(const BridgeFault& f, std::int64_t utime, const std::string& source) {
  fault_t m{};
  m.utime = utime;
  m.source = source;
  m.leg = static_cast<int8_t>(f.leg);
  m.joint = static_cast<int8_t>(f.joint);
  m.code = static_cast<int16_t>(f.code);
  m.severity = static_cast<int8_t>(f.severity);
  m.active = f.active;
  m.reason = f.reason;
  return m;
}

}  // namespace walknet
