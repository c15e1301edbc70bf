// The one firmware model of a motor (actuator/motor_firmware.hpp), which the emulator and
// the simulator's CAN mode both run: motor mode, which commands it obeys, its torque, its
// replies and the faults it can be told to show.
#include <gtest/gtest.h>

#include "ak_ranges.hpp"
#include "walknet/actuator/mit_motor_codec.hpp"
#include "walknet/actuator/motor_firmware.hpp"

namespace walknet {
namespace {

class MotorFirmwareTest : public ::testing::Test {
 protected:
  CanFrame command(double position, double velocity, double kp, double kd, double torque = 0.0) const {
    return codec_.encodeCommand(3, {position, velocity, kp, kd, torque}, test::akRanges()).value();
  }
  MotorReply decode(const std::optional<CanFrame>& frame) const {
    EXPECT_TRUE(frame.has_value());
    const auto r = frame ? codec_.decodeReply(*frame, test::akRanges()) : std::nullopt;
    EXPECT_TRUE(r.has_value());
    return r.value_or(MotorReply{});
  }

  MitMotorCodec codec_;
  MotorFirmware firmware_{3, test::akRanges()};
};

TEST_F(MotorFirmwareTest, ObeysCommandsOnlyInMotorModeAndEntersItWithoutTorque) {
  EXPECT_EQ(firmware_.receive(codec_, command(1.0, 0.0, 50.0, 1.0)), FirmwareFrame::IgnoredCommand);
  EXPECT_EQ(firmware_.commands(), 0u);
  EXPECT_DOUBLE_EQ(firmware_.torque(0.0, 0.0), 0.0);
  EXPECT_EQ(firmware_.receive(codec_, codec_.encodeSpecial(3, SpecialCommand::EnterMotorMode)),
            FirmwareFrame::EnterMotorMode);
  EXPECT_TRUE(firmware_.motorMode());
  EXPECT_DOUBLE_EQ(firmware_.torque(0.4, -2.0), 0.0) << "no torque until the first command";
  EXPECT_EQ(firmware_.receive(codec_, command(1.0, 0.0, 50.0, 1.0)), FirmwareFrame::Command);
  EXPECT_EQ(firmware_.commands(), 1u);
  EXPECT_NEAR(firmware_.command().position, 1.0, 1e-3);
  // tau = kp (p* - q) + kd (v* - q'), within the torque range.
  EXPECT_NEAR(firmware_.torque(0.9, 0.0), 50.0 * 0.1, 0.2);
  EXPECT_DOUBLE_EQ(firmware_.torque(-5.0, 0.0), test::akRanges().torque.max);
  EXPECT_EQ(firmware_.receive(codec_, codec_.encodeSpecial(3, SpecialCommand::ExitMotorMode)),
            FirmwareFrame::ExitMotorMode);
  EXPECT_DOUBLE_EQ(firmware_.torque(0.9, 0.0), 0.0);
  EXPECT_EQ(firmware_.receive(codec_, codec_.encodeSpecial(3, SpecialCommand::SetZero)), FirmwareFrame::SetZero);
}

TEST_F(MotorFirmwareTest, RepliesWithTheShaftsStateAndTheFaultsItIsToldToShow) {
  MotorFirmware scaled(3, test::akRanges(), true, 2.0);
  const MotorReply r = decode(scaled.reply(codec_, {0.5, -1.0, 4.0}));
  EXPECT_EQ(r.motor_id, 3);
  EXPECT_NEAR(r.position, 0.5, 1e-3);
  EXPECT_NEAR(r.velocity, -1.0, 0.05);
  EXPECT_NEAR(r.torque, 2.0, 0.02) << "the reply carries torque / reply_torque_scale";
  EXPECT_EQ(r.temperature.value_or(-1), MotorFirmware::kTemperature);
  EXPECT_EQ(r.error_code.value_or(-1), 0);

  firmware_.injectFault(EmulatedFault::ErrorCode);
  EXPECT_EQ(decode(firmware_.reply(codec_, {})).error_code.value_or(-1), MotorFirmware::kInjectedErrorCode);
  firmware_.injectFault(EmulatedFault::OverTemperature);
  EXPECT_EQ(decode(firmware_.reply(codec_, {})).temperature.value_or(-1), MotorFirmware::kInjectedTemperature);
  firmware_.injectFault(EmulatedFault::Silent);
  EXPECT_FALSE(firmware_.reply(codec_, {}));

  MotorFirmware short_replies(3, test::akRanges(), false);
  const MotorReply s = decode(short_replies.reply(codec_, {0.5, 0.0, 0.0}));
  EXPECT_FALSE(s.temperature) << "6-byte replies carry no temperature";
}

}  // namespace
}  // namespace walknet
