// Hostile CAN traffic (docs/fuzzing.md): remote requests, extended ids, lengths beyond 8,
// error frames and ids beyond 11 bits are counted and dropped at the codec, the bridge
// and the motor emulator — they never reach the motor state or a motor — and the codec's
// scaling is defined for every input, also for ranges the joint map refuses. Each case
// was found by the fuzz/ harnesses or by reading the receive path.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "walknet/actuator/fake_can_bus.hpp"
#include "walknet/actuator/mit_motor_codec.hpp"
#include "walknet/hw_bridge/hardware_bridge.hpp"
#include "ak_ranges.hpp"
#include "walknet/actuator/motor_emulator.hpp"

namespace walknet {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

MotorRanges ak() { return test::akRanges(); }

// A well-formed 8-byte reply of motor `motor` on host id 0, position mid-range.
CanFrame reply(int motor) {
  CanFrame f;
  f.id = 0;
  f.length = 8;
  f.data = {static_cast<std::uint8_t>(motor), 0x80, 0x00, 0x7F, 0xF8, 0x00, 30, 0};
  return f;
}

CanFrame command(std::uint32_t motor) {
  CanFrame f;
  f.id = motor;
  f.length = 8;
  f.data = {0x80, 0x00, 0x80, 0x00, 0x51, 0x33, 0x37, 0xFF};
  return f;
}

// The same frame made hostile in each way a receiver must drop.
std::vector<std::pair<std::string, CanFrame>> hostileVariants(const CanFrame& good) {
  std::vector<std::pair<std::string, CanFrame>> out;
  CanFrame f = good;
  f.rtr = true;
  out.emplace_back("remote request", f);
  f = good;
  f.extended = true;
  out.emplace_back("extended id", f);
  f = good;
  f.error = true;
  f.error_class = can_error::kBusError;
  out.emplace_back("error frame", f);
  f = good;
  f.length = 12;
  out.emplace_back("length 12", f);
  f = good;
  f.length = 255;
  out.emplace_back("length 255", f);
  f = good;
  f.length = 7;
  out.emplace_back("length 7", f);
  return out;
}

TEST(HostileFrames, ALengthBeyondEightReadsNoFurtherThanTheData) {
  CanFrame a = reply(1), b = reply(1);
  a.length = b.length = 200;
  a.timestamp_us = 1;  // bytes beyond the data differ
  b.timestamp_us = 2;
  EXPECT_TRUE(a == b);
  EXPECT_EQ(toString(a), "000#0180007FF8001E00 (length 200)");
}

TEST(HostileFrames, RemoteRequestsShowAsSuch) {
  CanFrame f = command(1);
  f.rtr = true;
  EXPECT_EQ(toString(f), "001#R");
  EXPECT_FALSE(f == command(1));
}

TEST(HostileFrames, TheCodecDecodesOnlyStandardDataFramesOfTheRightLength) {
  const MitMotorCodec codec;
  ASSERT_TRUE(codec.decodeReply(reply(1), ak()));
  ASSERT_TRUE(codec.decodeCommand(command(1), ak()));
  for (const auto& [what, f] : hostileVariants(reply(1))) {
    EXPECT_FALSE(codec.replyMotorId(f)) << what;
    EXPECT_FALSE(codec.decodeReply(f, ak())) << what;
  }
  for (const auto& [what, f] : hostileVariants(command(1))) {
    EXPECT_FALSE(codec.commandMotorId(f)) << what;
    EXPECT_FALSE(codec.decodeCommand(f, ak())) << what;
  }
  CanFrame enter = codec.encodeSpecial(1, SpecialCommand::EnterMotorMode);
  for (const auto& [what, f] : hostileVariants(enter)) EXPECT_FALSE(codec.decodeSpecial(f)) << what;
  // A standard frame cannot have an id beyond 11 bits; a CanFrame that says so is no command.
  EXPECT_FALSE(codec.commandMotorId(command(0x801)));
  EXPECT_FALSE(codec.commandMotorId(command(0xFFFFFFFF)));
}

TEST(HostileFrames, ScalingIsDefinedForEveryValueAndRange) {
  // A double beyond float's range is clamped as a double first (casting it is UB).
  EXPECT_EQ(floatToUint(1e300, {-1.0, 1.0}, 16), 65535u);
  EXPECT_EQ(floatToUint(-1e300, {-1.0, 1.0}, 16), 0u);
  // Ranges the joint map refuses give 0, never a NaN cast to an integer (UB).
  for (const ValueRange& r : {ValueRange{0.0, 0.0}, ValueRange{1.0, -1.0}, ValueRange{kNaN, 1.0},
                              ValueRange{1e-300, 1e-299}, ValueRange{-1e300, 1e300}}) {
    EXPECT_FALSE(validRange(r)) << r.min << " " << r.max;
    EXPECT_EQ(floatToUint(0.5, r, 16), 0u);
    EXPECT_EQ(uintToFloat(100, r, 16), 0.0);
  }
  EXPECT_EQ(floatToUint(kNaN, {-1.0, 1.0}, 16), 0u);
  EXPECT_TRUE(validRange({-12.5, 12.5}));
  EXPECT_TRUE(validRange({-kMaxRangeMagnitude, kMaxRangeMagnitude}));
  // A field value beyond its bits decodes as the top of the range.
  EXPECT_DOUBLE_EQ(uintToFloat(0xFFFFF, {-1.0, 1.0}, 12), 1.0);
}

// The bridge on the shipped joint map: hostile frames on the host id that name a motor of
// the bus in data[0] are unknown frames; the motor stays unmeasured.
TEST(HostileFrames, TheBridgeCountsAndDropsThemAndTheMotorStateStaysUntouched) {
  const JointMap map = loadJointMap(std::string(WALKNET_SOURCE_DIR) + "/config/hardware/joint_map.yaml");
  const RobotGeometry robot = loadRobotGeometry(std::string(WALKNET_SOURCE_DIR) + "/config/robots/stick_insect.yaml");
  const MitMotorCodec codec(map.host_id);
  std::map<std::string, std::unique_ptr<FakeCanNetwork>> networks;
  std::map<std::string, CanBus*> buses;
  for (const auto& name : map.buses()) {
    networks[name] = std::make_unique<FakeCanNetwork>(name);
    buses[name] = &networks[name]->endpoint();
  }
  HardwareBridge bridge(map, robot, codec, buses);
  TimePoint now{};
  ASSERT_TRUE(bridge.transition(LifecycleTransition::Configure, now).ok);
  const int motor = map.joint(LegId::L1, 0).motor_id;  // on can0
  std::uint64_t sent = 0;
  for (const auto& [what, f] : hostileVariants(reply(motor))) {
    if (f.error) continue;  // error frames are counted apart (and raise a fault)
    networks["can0"]->inject(f);
    ++sent;
  }
  CanFrame far = reply(motor);
  far.id = map.host_id | 0x800;  // the host id plus a 12th bit
  networks["can0"]->inject(far);
  ++sent;
  const CycleOutput out = bridge.sense(now);
  EXPECT_EQ(bridge.counters().unknown_frames, sent);
  EXPECT_EQ(bridge.counters().replies, 0u);
  EXPECT_FALSE(out.legs[0].measured);
  EXPECT_EQ(out.legs[0].angle, JointAngles::Zero());
  // The well-formed reply is taken.
  networks["can0"]->inject(reply(motor));
  bridge.sense(now);
  EXPECT_EQ(bridge.counters().replies, 1u);
}

TEST(HostileFrames, TheEmulatorNeitherObeysNorAnswersThem) {
  const MitMotorCodec codec;
  EmulatedMotorSpec spec;
  spec.id = 1;
  spec.ranges = ak();
  spec.position_limits = {-1.0, 1.0};
  MotorEmulator motors(codec, {spec});
  ASSERT_TRUE(motors.handle(codec.encodeSpecial(1, SpecialCommand::EnterMotorMode)));
  const EmulatedMotorState before = motors.state(1);
  for (const auto& [what, f] : hostileVariants(command(1))) {
    EXPECT_FALSE(motors.handle(f)) << what;
    EXPECT_EQ(motors.state(1).commands, before.commands) << what;
  }
  for (const auto& [what, f] : hostileVariants(codec.encodeSpecial(1, SpecialCommand::ExitMotorMode))) {
    EXPECT_FALSE(motors.handle(f)) << what;
    EXPECT_TRUE(motors.state(1).motor_mode) << what;
  }
  EXPECT_TRUE(motors.handle(command(1)));
  EXPECT_EQ(motors.state(1).commands, before.commands + 1);
}

}  // namespace
}  // namespace walknet
