// The MIT Mini-Cheetah protocol, bit-exact against hand-computed frames (the firmware's
// float_to_uint: clamp, scale to 2^bits - 1, truncate), at the range boundaries, with
// NaN and infinities, and the special frames.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "walknet/actuator/mit_motor_codec.hpp"
#include "ak_ranges.hpp"

namespace walknet {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

MotorRanges ak() { return test::akRanges(); }

CanFrame frame(std::uint32_t id, std::initializer_list<int> bytes) {
  CanFrame f;
  f.id = id;
  f.length = static_cast<std::uint8_t>(bytes.size());
  std::size_t i = 0;
  for (int b : bytes) f.data[i++] = static_cast<std::uint8_t>(b);
  return f;
}

std::string encoded(const MotorCommand& c, int id = 1) {
  const auto f = MitMotorCodec().encodeCommand(id, c, ak());
  return f ? toString(*f) : "nullopt";
}

TEST(MitScaling, BoundariesMapToTheEndsOfTheIntegerRange) {
  const ValueRange p{-12.5, 12.5};
  EXPECT_EQ(floatToUint(-12.5, p, 16), 0u);
  EXPECT_EQ(floatToUint(12.5, p, 16), 65535u);
  EXPECT_EQ(floatToUint(0.0, p, 16), 32767u);  // 32767.5 truncated, as the firmware does
  EXPECT_EQ(floatToUint(-1e9, p, 16), 0u);
  EXPECT_EQ(floatToUint(1e9, p, 16), 65535u);
  EXPECT_EQ(floatToUint(kInf, p, 16), 65535u);
  EXPECT_EQ(floatToUint(-kInf, p, 16), 0u);
  const ValueRange t{-18, 18};
  EXPECT_EQ(floatToUint(18.0, t, 12), 4095u);
  EXPECT_EQ(floatToUint(-18.0, t, 12), 0u);
  EXPECT_DOUBLE_EQ(uintToFloat(0, p, 16), -12.5);
  EXPECT_DOUBLE_EQ(uintToFloat(65535, p, 16), 12.5);
  EXPECT_DOUBLE_EQ(uintToFloat(4095, t, 12), 18.0);
}

TEST(MitCommand, ATypicalCommandIsBitExact) {
  // p 1.0 -> 35388 (0x8A3C); v -2.0 -> 1965 (0x7AD); kp 40 -> 327 (0x147);
  // kd 1.0 -> 819 (0x333); t 0.5 -> 2104 (0x838).
  EXPECT_EQ(encoded({1.0, -2.0, 40.0, 1.0, 0.5}), "001#8A3C7AD147333838");
}

TEST(MitCommand, ZeroAndTheRangeEndsAreBitExact) {
  EXPECT_EQ(encoded({0, 0, 0, 0, 0}), "001#7FFF7FF0000007FF");
  EXPECT_EQ(encoded({-12.5, -50, 0, 0, -18}), "001#0000000000000000");
  EXPECT_EQ(encoded({12.5, 50, 500, 5, 18}), "001#FFFFFFFFFFFFFFFF");
  EXPECT_EQ(encoded({0, 0, 0, 0, 0}, 0x7F), "07F#7FFF7FF0000007FF");
}

TEST(MitCommand, OutOfRangeAndInfiniteValuesAreClampedOnTheHost) {
  EXPECT_EQ(encoded({100, 1e6, 1e4, 99, 1e3}), "001#FFFFFFFFFFFFFFFF");
  EXPECT_EQ(encoded({-100, -1e6, -5, -1, -1e3}), "001#0000000000000000");
  EXPECT_EQ(encoded({kInf, kInf, kInf, kInf, kInf}), "001#FFFFFFFFFFFFFFFF");
  EXPECT_EQ(encoded({-kInf, -kInf, -kInf, -kInf, -kInf}), "001#0000000000000000");
}

TEST(MitCommand, NaNNeverReachesAFrame) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(encoded({nan, 0, 0, 0, 0}), "nullopt");
  EXPECT_EQ(encoded({0, nan, 0, 0, 0}), "nullopt");
  EXPECT_EQ(encoded({0, 0, nan, 0, 0}), "nullopt");
  EXPECT_EQ(encoded({0, 0, 0, nan, 0}), "nullopt");
  EXPECT_EQ(encoded({0, 0, 0, 0, nan}), "nullopt");
}

TEST(MitCommand, ACommandNeverLooksLikeASpecialFrame) {
  // Everything at its maximum and the torque at 4093 counts (0xFFD) would read as "exit
  // motor mode"; the codec gives up the top counts of the torque instead.
  const auto f = MitMotorCodec().encodeCommand(1, {12.5, 50, 500, 5, 17.985}, ak());
  ASSERT_TRUE(f);
  EXPECT_EQ(toString(*f), "001#FFFFFFFFFFFFFFFB");
  EXPECT_FALSE(MitMotorCodec().decodeSpecial(*f));
}

TEST(MitSpecial, EnterExitAndZeroFrames) {
  const MitMotorCodec codec;
  EXPECT_EQ(toString(codec.encodeSpecial(3, SpecialCommand::EnterMotorMode)), "003#FFFFFFFFFFFFFFFC");
  EXPECT_EQ(toString(codec.encodeSpecial(3, SpecialCommand::ExitMotorMode)), "003#FFFFFFFFFFFFFFFD");
  EXPECT_EQ(toString(codec.encodeSpecial(3, SpecialCommand::SetZero)), "003#FFFFFFFFFFFFFFFE");
  for (auto s : {SpecialCommand::EnterMotorMode, SpecialCommand::ExitMotorMode, SpecialCommand::SetZero}) {
    const CanFrame f = codec.encodeSpecial(9, s);
    EXPECT_EQ(codec.decodeSpecial(f), s);
    EXPECT_EQ(codec.commandMotorId(f), 9);
    EXPECT_FALSE(codec.decodeCommand(f, ak())) << "a special frame is not an impedance command";
  }
}

TEST(MitReply, SixByteReplyDecodes) {
  // id 1, p 0x8A3C, v 0x7AD, t 0x838.
  const auto r = MitMotorCodec().decodeReply(frame(0, {0x01, 0x8A, 0x3C, 0x7A, 0xD8, 0x38}), ak());
  ASSERT_TRUE(r);
  EXPECT_EQ(r->motor_id, 1);
  EXPECT_NEAR(r->position, 35388.0 * 25.0 / 65535.0 - 12.5, 1e-5);
  EXPECT_NEAR(r->velocity, 1965.0 * 100.0 / 4095.0 - 50.0, 1e-5);
  EXPECT_NEAR(r->torque, 2104.0 * 36.0 / 4095.0 - 18.0, 1e-5);
  EXPECT_FALSE(r->temperature);
  EXPECT_FALSE(r->error_code);
}

TEST(MitReply, EightByteReplyCarriesTemperatureAndErrorCode) {
  MotorRanges r = ak();
  const CanFrame f = frame(0, {0x02, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0x2D, 0x07});
  auto reply = MitMotorCodec().decodeReply(f, r);
  ASSERT_TRUE(reply);
  EXPECT_EQ(reply->motor_id, 2);
  EXPECT_DOUBLE_EQ(reply->position, 12.5);
  EXPECT_DOUBLE_EQ(reply->velocity, 50.0);
  EXPECT_DOUBLE_EQ(reply->torque, 18.0);
  EXPECT_EQ(reply->temperature, 45.0);
  EXPECT_EQ(reply->error_code, 7);
  r.temperature_offset = 40;  // firmware that sends deg C + 40
  EXPECT_EQ(MitMotorCodec().decodeReply(f, r)->temperature, 5.0);
}

TEST(MitReply, FramesThatAreNotRepliesAreRejected) {
  const MitMotorCodec codec(0);
  EXPECT_FALSE(codec.replyMotorId(frame(1, {1, 2, 3, 4, 5, 6})));      // not on the host id
  EXPECT_FALSE(codec.replyMotorId(frame(0, {1, 2, 3, 4, 5})));         // too short
  EXPECT_FALSE(codec.replyMotorId(frame(0, {1, 2, 3, 4, 5, 6, 7})));   // 7 bytes
  CanFrame err = frame(0, {1, 2, 3, 4, 5, 6});
  err.error = true;
  EXPECT_FALSE(codec.replyMotorId(err));
  EXPECT_EQ(MitMotorCodec(0x10).replyMotorId(frame(0x10, {5, 0, 0, 0, 0, 0})), 5);
  ASSERT_EQ(codec.replyFilters().size(), 1u);
  EXPECT_EQ(codec.replyFilters()[0].id, 0u);
}

TEST(MitMotorSide, TheEmulatorSideDecodesWhatTheHostEncodes) {
  const MitMotorCodec codec;
  const auto f = codec.encodeCommand(4, {1.0, -2.0, 40.0, 1.0, 0.5}, ak());
  ASSERT_TRUE(f);
  const auto c = codec.decodeCommand(*f, ak());
  ASSERT_TRUE(c);
  // Within one count of each field.
  EXPECT_NEAR(c->position, 1.0, 25.0 / 65535);
  EXPECT_NEAR(c->velocity, -2.0, 100.0 / 4095);
  EXPECT_NEAR(c->kp, 40.0, 500.0 / 4095);
  EXPECT_NEAR(c->kd, 1.0, 5.0 / 4095);
  EXPECT_NEAR(c->torque, 0.5, 36.0 / 4095);
  // Replies: encodeReply writes the fields decodeReply reads.
  MotorReply reply;
  reply.motor_id = 4;
  reply.position = -3.0;
  reply.velocity = 7.5;
  reply.torque = -2.0;
  reply.temperature = 61;
  reply.error_code = 0;
  const CanFrame rf = codec.encodeReply(reply, ak(), true);
  EXPECT_EQ(rf.id, 0u);
  EXPECT_EQ(rf.length, 8);
  const auto back = codec.decodeReply(rf, ak());
  ASSERT_TRUE(back);
  EXPECT_NEAR(back->position, -3.0, 25.0 / 65535);
  EXPECT_NEAR(back->velocity, 7.5, 100.0 / 4095);
  EXPECT_NEAR(back->torque, -2.0, 36.0 / 4095);
  EXPECT_EQ(back->temperature, 61.0);
  EXPECT_EQ(codec.encodeReply(reply, ak(), false).length, 6);
}

}  // namespace
}  // namespace walknet
