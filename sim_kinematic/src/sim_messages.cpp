#include "walknet/sim_kinematic/sim_messages.hpp"

#include <algorithm>
#include <cmath>

namespace walknet {

std::int64_t simUtime(std::int64_t tick, double dt) { return std::llround(static_cast<double>(tick) * dt * 1e6); }

body_state_t toBodyStateMessage(const BodyOutput& body, std::int64_t tick, std::int64_t utime) {
  body_state_t m{};
  m.utime = utime;
  m.tick = tick;
  for (int k = 0; k < 3; ++k) {
    m.position[k] = body.pose.translation[k];
    m.orientation[k] = body.roll_pitch_yaw[k];
  }
  m.forward_speed = body.forward_speed;
  m.yaw_rate = body.yaw_rate;
  m.height = body.height;
  m.legs_in_stance = static_cast<int8_t>(body.legs_in_stance);
  m.supported = body.supported;
  m.fallen = body.fallen;
  // No message carries a non-finite number (wire_check.hpp): fewer than three feet down
  // (no support polygon, -infinity) is sent as -1 m, as the hardware bridge does.
  m.stability_margin = std::isfinite(body.stability_margin) ? body.stability_margin : -1.0;
  // Both are stance-foot residuals: strain (feet that disagree with a rigid motion) and
  // slip (feet the legs could not hold); the larger is what went wrong this tick.
  m.slip = std::max(body.strain, body.slip);
  return m;
}

leg_sensor_t toLegSensorMessage(const LegOutput& leg, LegId id, std::int64_t tick, std::int64_t utime) {
  leg_sensor_t m{};
  m.utime = utime;
  m.tick = tick;
  m.leg = static_cast<int8_t>(index(id));
  for (int k = 0; k < 3; ++k) {
    m.angle[k] = leg.angles[k];
    m.velocity[k] = leg.velocity[k];
    m.torque[k] = 0.0;
  }
  m.load = leg.load;
  m.ground_contact = leg.ground_contact;
  for (int k = 0; k < 4; ++k) m.obstacle[k] = leg.obstacle[k];
  return m;
}

LegCommandInput fromLegCommandMessage(const leg_command_t& msg) {
  LegCommandInput input;
  input.velocity = JointAngles(msg.velocity[0], msg.velocity[1], msg.velocity[2]);
  input.valid = input.velocity.allFinite();
  input.stance = msg.state == 0;
  if (!input.valid) input.velocity.setZero();
  return input;
}

}  // namespace walknet
