// Every message type survives encode -> decode unchanged, field by field.
#include <gtest/gtest.h>

#include <vector>

#include "walknet/body_state_t.hpp"
#include "walknet/emergency_stop_t.hpp"
#include "walknet/fault_t.hpp"
#include "walknet/leg_command_t.hpp"
#include "walknet/leg_coordination_t.hpp"
#include "walknet/leg_sensor_t.hpp"
#include "walknet/lifecycle_command_t.hpp"
#include "walknet/process_status_t.hpp"
#include "walknet/supervisor_command_t.hpp"

namespace {

template <class Msg>
Msg roundTrip(const Msg& in) {
  std::vector<unsigned char> buffer(static_cast<std::size_t>(in.getEncodedSize()));
  EXPECT_EQ(in.encode(buffer.data(), 0, static_cast<int>(buffer.size())), static_cast<int>(buffer.size()));
  Msg out;
  EXPECT_EQ(out.decode(buffer.data(), 0, static_cast<int>(buffer.size())), static_cast<int>(buffer.size()));
  return out;
}

TEST(LcmTypesRoundTrip, SupervisorCommand) {
  walknet::supervisor_command_t m{};
  m.utime = 1234567;
  m.seq = 42;
  m.tick = 17;
  m.walking_on = true;
  m.v_ref = 0.125;
  m.yaw_rate_ref = -0.3;
  auto r = roundTrip(m);
  EXPECT_EQ(r.utime, m.utime);
  EXPECT_EQ(r.seq, m.seq);
  EXPECT_EQ(r.tick, m.tick);
  EXPECT_EQ(r.walking_on, m.walking_on);
  EXPECT_EQ(r.v_ref, m.v_ref);
  EXPECT_EQ(r.yaw_rate_ref, m.yaw_rate_ref);
}

TEST(LcmTypesRoundTrip, LegSensor) {
  walknet::leg_sensor_t m{};
  m.utime = -5;
  m.tick = 99;
  m.leg = 4;
  for (int j = 0; j < 3; ++j) {
    m.angle[j] = 0.1 * j - 0.2;
    m.velocity[j] = -1.5 + j;
    m.torque[j] = 3.25 * j;
  }
  m.load = 17.5;
  m.ground_contact = true;
  for (int i = 0; i < 4; ++i) m.obstacle[i] = 0.25 * i;
  auto r = roundTrip(m);
  EXPECT_EQ(r.utime, m.utime);
  EXPECT_EQ(r.tick, m.tick);
  EXPECT_EQ(r.leg, m.leg);
  for (int j = 0; j < 3; ++j) {
    EXPECT_EQ(r.angle[j], m.angle[j]);
    EXPECT_EQ(r.velocity[j], m.velocity[j]);
    EXPECT_EQ(r.torque[j], m.torque[j]);
  }
  EXPECT_EQ(r.load, m.load);
  EXPECT_EQ(r.ground_contact, m.ground_contact);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(r.obstacle[i], m.obstacle[i]);
}

TEST(LcmTypesRoundTrip, LegCommand) {
  walknet::leg_command_t m{};
  m.utime = 10;
  m.tick = 11;
  m.leg = 5;
  m.velocity[0] = 0.5;
  m.velocity[1] = -6.2;
  m.velocity[2] = 1e-9;
  m.state = 1;
  auto r = roundTrip(m);
  EXPECT_EQ(r.tick, m.tick);
  EXPECT_EQ(r.leg, m.leg);
  for (int j = 0; j < 3; ++j) EXPECT_EQ(r.velocity[j], m.velocity[j]);
  EXPECT_EQ(r.state, m.state);
}

TEST(LcmTypesRoundTrip, LegCoordination) {
  walknet::leg_coordination_t m{};
  m.utime = 77;
  m.tick = 78;
  m.leg = 2;
  m.state = 0;
  m.seconds_in_state = 0.42;
  m.step_position = 0.66;
  m.foot_x = -0.07;
  m.pep_shift = 0.013;
  m.touch_down = true;
  m.lift_off = false;
  m.ground_contact = true;
  m.hold_distance = 2;
  m.angle[0] = 0.3;
  m.angle[1] = 0.4;
  m.angle[2] = -0.5;
  m.foot[0] = 0.21;
  m.foot[1] = 0.14;
  m.foot[2] = -0.12;
  m.heartbeat = 1000;
  auto r = roundTrip(m);
  EXPECT_EQ(r.tick, m.tick);
  EXPECT_EQ(r.leg, m.leg);
  EXPECT_EQ(r.state, m.state);
  EXPECT_EQ(r.seconds_in_state, m.seconds_in_state);
  EXPECT_EQ(r.step_position, m.step_position);
  EXPECT_EQ(r.foot_x, m.foot_x);
  EXPECT_EQ(r.pep_shift, m.pep_shift);
  EXPECT_EQ(r.touch_down, m.touch_down);
  EXPECT_EQ(r.lift_off, m.lift_off);
  EXPECT_EQ(r.ground_contact, m.ground_contact);
  EXPECT_EQ(r.hold_distance, m.hold_distance);
  for (int j = 0; j < 3; ++j) EXPECT_EQ(r.angle[j], m.angle[j]);
  for (int j = 0; j < 3; ++j) EXPECT_EQ(r.foot[j], m.foot[j]);
  EXPECT_EQ(r.heartbeat, m.heartbeat);
}

TEST(LcmTypesRoundTrip, BodyState) {
  walknet::body_state_t m{};
  m.utime = 5;
  m.tick = 6;
  for (int i = 0; i < 3; ++i) {
    m.position[i] = 1.5 * i;
    m.orientation[i] = -0.1 * i;
  }
  m.forward_speed = 0.1;
  m.yaw_rate = -0.02;
  m.height = 0.2;
  m.legs_in_stance = 4;
  m.supported = true;
  m.fallen = false;
  m.stability_margin = 0.05;
  m.slip = 1e-4;
  auto r = roundTrip(m);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(r.position[i], m.position[i]);
    EXPECT_EQ(r.orientation[i], m.orientation[i]);
  }
  EXPECT_EQ(r.forward_speed, m.forward_speed);
  EXPECT_EQ(r.yaw_rate, m.yaw_rate);
  EXPECT_EQ(r.height, m.height);
  EXPECT_EQ(r.legs_in_stance, m.legs_in_stance);
  EXPECT_EQ(r.supported, m.supported);
  EXPECT_EQ(r.fallen, m.fallen);
  EXPECT_EQ(r.stability_margin, m.stability_margin);
  EXPECT_EQ(r.slip, m.slip);
}

TEST(LcmTypesRoundTrip, ProcessStatus) {
  walknet::process_status_t m{};
  m.utime = 1;
  m.source = "leg_agent_R2";
  m.state = 2;
  m.tick = 300;
  m.rate_hz = 99.5;
  m.messages_received = 12345;
  m.messages_dropped = 3;
  m.controller_state = 1;
  m.detail = "swing, PEP shift -0.02 m";
  auto r = roundTrip(m);
  EXPECT_EQ(r.source, m.source);
  EXPECT_EQ(r.state, m.state);
  EXPECT_EQ(r.tick, m.tick);
  EXPECT_EQ(r.rate_hz, m.rate_hz);
  EXPECT_EQ(r.messages_received, m.messages_received);
  EXPECT_EQ(r.messages_dropped, m.messages_dropped);
  EXPECT_EQ(r.controller_state, m.controller_state);
  EXPECT_EQ(r.detail, m.detail);
}

TEST(LcmTypesRoundTrip, Fault) {
  walknet::fault_t m{};
  m.utime = 2;
  m.source = "hw_bridge";
  m.leg = 3;
  m.joint = 1;
  m.code = 301;
  m.severity = 2;
  m.active = true;
  m.reason = "R1 beta: motor over temperature (81 C > 80 C)";
  auto r = roundTrip(m);
  EXPECT_EQ(r.source, m.source);
  EXPECT_EQ(r.leg, m.leg);
  EXPECT_EQ(r.joint, m.joint);
  EXPECT_EQ(r.code, m.code);
  EXPECT_EQ(r.severity, m.severity);
  EXPECT_EQ(r.active, m.active);
  EXPECT_EQ(r.reason, m.reason);
}

TEST(LcmTypesRoundTrip, EmergencyStopAndLifecycle) {
  walknet::emergency_stop_t e{};
  e.utime = 3;
  e.source = "operator";
  e.engaged = true;
  e.reason = "test";
  auto re = roundTrip(e);
  EXPECT_EQ(re.source, e.source);
  EXPECT_EQ(re.engaged, e.engaged);
  EXPECT_EQ(re.reason, e.reason);

  walknet::lifecycle_command_t l{};
  l.utime = 4;
  l.target = "hw_bridge";
  l.transition = 1;
  l.reason = "enable";
  auto rl = roundTrip(l);
  EXPECT_EQ(rl.target, l.target);
  EXPECT_EQ(rl.transition, l.transition);
  EXPECT_EQ(rl.reason, l.reason);
}

}  // namespace
