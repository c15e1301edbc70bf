#include "walknet/analysis/message_conversion.hpp"

#include <limits>

namespace walknet::analysis {
namespace {
// A world step longer than a minute is no real-time period (a gap in the ticks seen, or a
// made-up utime): such a tick carries none.
constexpr std::uint64_t kLongestPeriodUs = 60000000;
}  // namespace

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

std::optional<TickEvent> toTickEvent(const body_state_t& msg, const std::optional<body_state_t>& previous,
                                     double rate_hz, std::string& why) {
  if (msg.tick < 0) {
    why = "tick " + std::to_string(msg.tick) + " is below 0";
    return std::nullopt;
  }
  TickEvent event;
  event.tick = msg.tick;
  if (msg.lockstep) return event;
  if (rate_hz > 0) {
    event.period = std::chrono::nanoseconds(static_cast<std::int64_t>(1e9 / rate_hz));
  } else if (previous && previous->tick < msg.tick && previous->utime < msg.utime) {
    // In unsigned arithmetic: utime and tick are any 64-bit values a sender chose, and the
    // difference of two ordered ones always fits.
    const std::uint64_t step_us = (static_cast<std::uint64_t>(msg.utime) - static_cast<std::uint64_t>(previous->utime)) /
                                  (static_cast<std::uint64_t>(msg.tick) - static_cast<std::uint64_t>(previous->tick));
    if (step_us > 0 && step_us <= kLongestPeriodUs) event.period = std::chrono::microseconds(step_us);
  }
  return event;
}

std::optional<std::int64_t> toCommandTick(LegId channel_leg, const leg_command_t& msg, std::string& why) {
  if (msg.leg != index(channel_leg)) {
    why = "leg field is " + std::to_string(msg.leg) + ", expected " + std::to_string(index(channel_leg));
    return std::nullopt;
  }
  if (msg.tick < 0) {
    why = "tick " + std::to_string(msg.tick) + " is below 0";
    return std::nullopt;
  }
  return msg.tick;
}

}  // namespace walknet::analysis
