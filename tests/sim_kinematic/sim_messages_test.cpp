// Converters between the world's structs and the lcm types, with hand-built values.
#include <gtest/gtest.h>

#include <cmath>

#include "walknet/sim_kinematic/sim_messages.hpp"

namespace walknet {
namespace {

TEST(SimMessages, BodyStateCarriesPoseMotionAndSupport) {
  BodyOutput body;
  body.pose = Pose::fromRollPitchYaw(Eigen::Vector3d(0.01, -0.02, 0.3), Eigen::Vector3d(1.0, 2.0, 0.19));
  body.roll_pitch_yaw = body.pose.rollPitchYaw();
  body.forward_speed = 0.12;
  body.yaw_rate = -0.05;
  body.height = 0.19;
  body.legs_in_stance = 4;
  body.supported = true;
  body.stability_margin = 0.07;
  body.strain = 0.002;
  body.slip = 0.001;
  const body_state_t m = toBodyStateMessage(body, 42, 420000);
  EXPECT_EQ(m.tick, 42);
  EXPECT_EQ(m.utime, 420000);
  EXPECT_DOUBLE_EQ(m.position[0], 1.0);
  EXPECT_DOUBLE_EQ(m.position[2], 0.19);
  EXPECT_NEAR(m.orientation[0], 0.01, 1e-12);
  EXPECT_NEAR(m.orientation[1], -0.02, 1e-12);
  EXPECT_NEAR(m.orientation[2], 0.3, 1e-12);
  EXPECT_EQ(m.forward_speed, 0.12);
  EXPECT_EQ(m.yaw_rate, -0.05);
  EXPECT_EQ(m.legs_in_stance, 4);
  EXPECT_TRUE(m.supported);
  EXPECT_FALSE(m.fallen);
  EXPECT_EQ(m.stability_margin, 0.07);
  EXPECT_EQ(m.slip, 0.002) << "the larger of strain and slip";
}

TEST(SimMessages, LegSensorCarriesAnglesVelocitiesContactAndObstacles) {
  LegOutput leg;
  leg.angles = JointAngles(0.1, 0.2, -0.3);
  leg.velocity = JointAngles(-0.5, 0.0, 0.25);
  leg.load = 19.6;
  leg.ground_contact = true;
  leg.obstacle = {1, 0, 0, 1};
  const leg_sensor_t m = toLegSensorMessage(leg, LegId::R2, 7, 70000);
  EXPECT_EQ(m.leg, 4);
  EXPECT_EQ(m.tick, 7);
  EXPECT_EQ(m.angle[2], -0.3);
  EXPECT_EQ(m.velocity[0], -0.5);
  EXPECT_EQ(m.torque[1], 0.0);
  EXPECT_EQ(m.load, 19.6);
  EXPECT_TRUE(m.ground_contact);
  EXPECT_EQ(m.obstacle[0], 1.0);
  EXPECT_EQ(m.obstacle[1], 0.0);
  EXPECT_EQ(m.obstacle[3], 1.0);
}

TEST(SimMessages, CommandsWithNonFiniteVelocitiesAreInvalid) {
  leg_command_t m{};
  m.velocity[0] = 0.3;
  m.velocity[1] = -0.2;
  m.velocity[2] = 0.1;
  const LegCommandInput ok = fromLegCommandMessage(m);
  EXPECT_TRUE(ok.valid);
  EXPECT_EQ(ok.velocity, JointAngles(0.3, -0.2, 0.1));
  m.velocity[1] = std::nan("");
  const LegCommandInput bad = fromLegCommandMessage(m);
  EXPECT_FALSE(bad.valid);
  EXPECT_TRUE(bad.velocity.allFinite());
  m.velocity[1] = INFINITY;
  EXPECT_FALSE(fromLegCommandMessage(m).valid);
}

TEST(SimMessages, SimTimeIsTickTimesDtWithoutDrift) {
  EXPECT_EQ(simUtime(0, 0.01), 0);
  EXPECT_EQ(simUtime(1, 0.01), 10000);
  EXPECT_EQ(simUtime(360000, 0.01), 3600000000);
  EXPECT_EQ(simUtime(3, 0.005), 15000);
}

}  // namespace
}  // namespace walknet
