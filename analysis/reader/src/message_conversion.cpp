#include "walknet/analysis/message_conversion.hpp"

#include <limits>

namespace walknet::analysis {

BodySample toBodySample(const body_state_t& msg) {
  BodySample s;
  s.tick = msg.tick;
  s.utime = msg.utime;
  s.position = Eigen::Vector3d(msg.position[0], msg.position[1], msg.position[2]);
  s.roll_pitch_yaw = Eigen::Vector3d(msg.orientation[0], msg.orientation[1], msg.orientation[2]);
  s.forward_speed = msg.forward_speed;
  s.yaw_rate = msg.yaw_rate;
  s.height = msg.height;
  s.legs_in_stance = msg.legs_in_stance;
  s.supported = msg.supported;
  s.fallen = msg.fallen;
  // The message says -1 m for "no support polygon" (it carries only finite numbers); the
  // record keeps that as -infinity, which no margin of a polygon can be.
  s.stability_margin = msg.legs_in_stance < 3 ? -std::numeric_limits<double>::infinity() : msg.stability_margin;
  s.slip = msg.slip;
  return s;
}

LegSensorSample toLegSensorSample(const leg_sensor_t& msg) {
  LegSensorSample s;
  s.tick = msg.tick;
  s.utime = msg.utime;
  s.angles = JointAngles(msg.angle[0], msg.angle[1], msg.angle[2]);
  s.ground_contact = msg.ground_contact;
  return s;
}

std::optional<LegCommandSample> toLegCommandSample(const leg_command_t& msg) {
  LegCommandSample s;
  s.tick = msg.tick;
  switch (msg.state) {
    case 0: s.state = ControllerState::Stance; break;
    case 1: s.state = ControllerState::Swing; break;
    case 2: s.state = ControllerState::Standing; break;
    default: return std::nullopt;
  }
  return s;
}

SupervisorSample toSupervisorSample(const supervisor_command_t& msg, std::int64_t last_body_tick) {
  SupervisorSample s;
  s.from_tick = msg.tick >= 0 ? msg.tick : last_body_tick;
  s.walking_on = msg.walking_on;
  s.v_ref = msg.v_ref;
  s.yaw_rate_ref = msg.yaw_rate_ref;
  return s;
}

}  // namespace walknet::analysis
