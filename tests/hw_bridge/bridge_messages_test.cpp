// The converters between lcm messages and the bridge core, with hand-built messages.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "walknet/actuator/socket_can_bus.hpp"
#include "walknet/hw_bridge/bridge_messages.hpp"

namespace walknet {
namespace {

TEST(BridgeMessages, LegCommandsAreCheckedForLegAndFiniteness) {
  leg_command_t msg{};
  msg.leg = 2;
  msg.tick = 41;
  msg.velocity[0] = 0.5;
  msg.velocity[2] = -1.0;
  std::string why;
  const auto ok = legCommandFrom(msg, LegId::L3, why);
  ASSERT_TRUE(ok);
  EXPECT_EQ(ok->tick, 41);
  EXPECT_EQ(ok->velocity[2], -1.0);
  EXPECT_FALSE(legCommandFrom(msg, LegId::R1, why));
  EXPECT_NE(why.find("leg field 2 on the channel of leg R1"), std::string::npos);
  msg.velocity[1] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(legCommandFrom(msg, LegId::L3, why));
  EXPECT_NE(why.find("non-finite beta"), std::string::npos);
}

TEST(BridgeMessages, LifecycleTransitions) {
  lifecycle_command_t msg{};
  std::string why;
  msg.transition = 1;
  EXPECT_EQ(transitionFrom(msg, why), LifecycleTransition::Activate);
  msg.transition = 7;
  EXPECT_FALSE(transitionFrom(msg, why));
  EXPECT_NE(why.find("transition 7"), std::string::npos);
}

TEST(BridgeMessages, SensorBodyAndFaultMessagesCarryTheCoreValuesAndNoNaN) {
  LegSensorState s;
  s.angle = {0.1, -0.2, 0.3};
  s.torque = {1, 2, std::numeric_limits<double>::quiet_NaN()};
  s.load = 33;
  s.ground_contact = true;
  const leg_sensor_t m = toMessage(LegId::R2, s, 7, 1234);
  EXPECT_EQ(m.leg, 4);
  EXPECT_EQ(m.tick, 7);
  EXPECT_EQ(m.angle[1], -0.2);
  EXPECT_EQ(m.torque[2], 0.0);
  EXPECT_TRUE(m.ground_contact);

  OdometryEstimate b;
  b.pose.translation = {1, 2, 0.3};
  b.height = 0.3;
  b.feet_in_contact = 6;
  b.supported = true;
  b.stability_margin = -std::numeric_limits<double>::infinity();
  const body_state_t bm = toMessage(b, 7, 1234, 0.05);
  EXPECT_EQ(bm.position[0], 1.0);
  EXPECT_EQ(bm.legs_in_stance, 6);
  EXPECT_FALSE(bm.fallen);
  EXPECT_TRUE(std::isfinite(bm.stability_margin));
  b.height = 0.02;
  EXPECT_TRUE(toMessage(b, 7, 1234, 0.05).fallen);

  const fault_t f = toMessage({3, 1, bridge_fault::kMotorError, fault_severity::kLegSafe, true, "why"}, 99, "hw_bridge");
  EXPECT_EQ(f.leg, 3);
  EXPECT_EQ(f.joint, 1);
  EXPECT_EQ(f.code, 601);
  EXPECT_EQ(f.severity, 2);
  EXPECT_EQ(f.source, "hw_bridge");
}

// Wherever this runs, opening a bus that does not exist fails with a message that says
// what to do: "no SocketCAN support" on a kernel without CAN (this project's machines),
// "does not exist" where the kernel has CAN.
TEST(SocketCanBus, AMissingInterfaceOrAMissingCanStackIsExplained) {
  try {
    SocketCanBus bus("walknet_none0");
    FAIL() << "opened a bus that does not exist";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    const bool no_stack = what.find("no SocketCAN support") != std::string::npos;
    const bool no_interface = what.find("CAN interface walknet_none0 does not exist (ip link show walknet_none0") !=
                              std::string::npos;
    EXPECT_TRUE(no_stack || no_interface) << what;
    EXPECT_NE(what.find("docs/hardware.md"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace walknet
