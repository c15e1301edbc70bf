#include "walknet/leg_agent/messages.hpp"

#include <cmath>

namespace walknet {
namespace {

template <std::size_t N>
bool finite(const double (&values)[N]) {
  for (double v : values)
    if (!std::isfinite(v)) return false;
  return true;
}

bool knownState(int8_t s) { return s >= 0 && s <= 2; }

}  // namespace

std::optional<LegSensors> toLegSensors(const leg_sensor_t& msg, LegId expected_leg, std::string& why) {
  if (msg.leg != index(expected_leg)) {
    why = "leg id " + std::to_string(msg.leg) + " on the channel of " + std::string(name(expected_leg));
    return std::nullopt;
  }
  if (!finite(msg.angle) || !finite(msg.velocity) || !finite(msg.obstacle) || !std::isfinite(msg.load)) {
    why = "non-finite joint angle, velocity, load or obstacle input";
    return std::nullopt;
  }
  LegSensors s;
  s.angles = JointAngles(msg.angle[0], msg.angle[1], msg.angle[2]);
  s.velocity = JointAngles(msg.velocity[0], msg.velocity[1], msg.velocity[2]);
  s.ground_contact = msg.ground_contact;
  s.load = msg.load;
  for (int i = 0; i < 4; ++i) s.obstacle[i] = msg.obstacle[i];
  return s;
}

std::optional<BodyMotion> toBodyMotion(const body_state_t& msg, std::string& why) {
  if (!std::isfinite(msg.forward_speed) || !std::isfinite(msg.yaw_rate)) {
    why = "non-finite forward speed or yaw rate";
    return std::nullopt;
  }
  return BodyMotion{msg.forward_speed, msg.yaw_rate};
}

std::optional<SupervisorReference> toSupervisorReference(const supervisor_command_t& msg, std::string& why) {
  if (!std::isfinite(msg.v_ref) || !std::isfinite(msg.yaw_rate_ref)) {
    why = "non-finite v_ref or yaw_rate_ref";
    return std::nullopt;
  }
  return SupervisorReference{msg.walking_on != 0, msg.v_ref, msg.yaw_rate_ref};
}

std::optional<CoordinationSignal> toCoordinationSignal(const leg_coordination_t& msg, LegId expected_leg,
                                                       std::string& why) {
  if (msg.leg != index(expected_leg)) {
    why = "leg id " + std::to_string(msg.leg) + " on the channel of " + std::string(name(expected_leg));
    return std::nullopt;
  }
  if (!knownState(msg.state) || msg.hold_distance < 0 || !finite(msg.angle) || !finite(msg.foot) || !std::isfinite(msg.seconds_in_state) ||
      !std::isfinite(msg.step_position) || !std::isfinite(msg.foot_x) || !std::isfinite(msg.pep_shift)) {
    why = "unknown state, negative hold distance or non-finite value";
    return std::nullopt;
  }
  CoordinationSignal c;
  c.leg = expected_leg;
  c.state = static_cast<LegState>(msg.state);
  c.seconds_in_state = msg.seconds_in_state;
  c.step_position = msg.step_position;
  c.foot_x = msg.foot_x;
  c.pep_shift = msg.pep_shift;
  c.touch_down = msg.touch_down;
  c.lift_off = msg.lift_off;
  c.ground_contact = msg.ground_contact;
  c.hold_distance = msg.hold_distance;
  c.angles = JointAngles(msg.angle[0], msg.angle[1], msg.angle[2]);
  c.foot = Eigen::Vector3d(msg.foot[0], msg.foot[1], msg.foot[2]);
  return c;
}

leg_command_t toLegCommand(const LegOutputs& out, LegId leg, int64_t tick, int64_t utime) {
  leg_command_t msg{};
  msg.utime = utime;
  msg.tick = tick;
  msg.leg = static_cast<int8_t>(index(leg));
  for (int j = 0; j < 3; ++j) msg.velocity[j] = out.velocity[j];
  msg.state = static_cast<int8_t>(out.state);
  return msg;
}

leg_coordination_t toCoordinationMessage(const CoordinationSignal& c, int64_t tick, int64_t utime, int64_t heartbeat) {
  leg_coordination_t msg{};
  msg.utime = utime;
  msg.tick = tick;
  msg.leg = static_cast<int8_t>(index(c.leg));
  msg.state = static_cast<int8_t>(c.state);
  msg.seconds_in_state = c.seconds_in_state;
  msg.step_position = c.step_position;
  msg.foot_x = c.foot_x;
  msg.pep_shift = c.pep_shift;
  msg.touch_down = c.touch_down;
  msg.lift_off = c.lift_off;
  msg.ground_contact = c.ground_contact;
  msg.hold_distance = static_cast<int8_t>(c.hold_distance);
  for (int j = 0; j < 3; ++j) msg.angle[j] = c.angles[j];
  for (int j = 0; j < 3; ++j) msg.foot[j] = c.foot[j];
  msg.heartbeat = heartbeat;
  return msg;
}

}  // namespace walknet
