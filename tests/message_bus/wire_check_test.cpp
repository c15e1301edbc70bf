// checkWire: the schemas agree with lcm-gen's types (their fingerprints), genuine messages
// pass and decode unchanged, and every hostile payload lcm-gen's decoder would throw on,
// read past, or accept wrongly is refused before it runs.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>

#include "walknet/message_bus/topics.hpp"
#include "walknet/message_bus/wire_check.hpp"

namespace walknet {
namespace {

template <class Msg>
std::vector<std::uint8_t> encoded(const Msg& m) {
  return encodePayload(m);
}

template <class Msg>
std::string check(const std::vector<std::uint8_t>& buf) {
  return checkWire(schemaOf<Msg>(), Msg::getHash(), buf.data(), buf.size());
}

emergency_stop_t estop() {
  emergency_stop_t m{};
  m.utime = 42;
  m.source = "operator";
  m.engaged = 1;
  m.reason = "test";
  return m;
}

void putBigEndian32(std::vector<std::uint8_t>& buf, std::size_t at, std::int32_t v) {
  for (int i = 0; i < 4; ++i) buf[at + i] = static_cast<std::uint8_t>(static_cast<std::uint32_t>(v) >> (24 - 8 * i));
}

TEST(WireCheck, EverySchemaHasTheFingerprintLcmGenComputedFromItsLcmFile) {
  EXPECT_EQ(fingerprint(schemaOf<body_state_t>()), body_state_t::getHash());
  EXPECT_EQ(fingerprint(schemaOf<emergency_stop_t>()), emergency_stop_t::getHash());
  EXPECT_EQ(fingerprint(schemaOf<fault_t>()), fault_t::getHash());
  EXPECT_EQ(fingerprint(schemaOf<leg_command_t>()), leg_command_t::getHash());
  EXPECT_EQ(fingerprint(schemaOf<leg_coordination_t>()), leg_coordination_t::getHash());
  EXPECT_EQ(fingerprint(schemaOf<leg_sensor_t>()), leg_sensor_t::getHash());
  EXPECT_EQ(fingerprint(schemaOf<lifecycle_command_t>()), lifecycle_command_t::getHash());
  EXPECT_EQ(fingerprint(schemaOf<process_status_t>()), process_status_t::getHash());
  EXPECT_EQ(fingerprint(schemaOf<supervisor_command_t>()), supervisor_command_t::getHash());
}

TEST(WireCheck, AFieldRenamedOrRetypedChangesTheFingerprint) {
  Schema s = schemaOf<leg_command_t>();
  s.fields[3].count = 2;  // velocity[2]
  EXPECT_NE(fingerprint(s), leg_command_t::getHash());
  s = schemaOf<leg_command_t>();
  s.fields[2].type = WireType::Int16;
  EXPECT_NE(fingerprint(s), leg_command_t::getHash());
}

TEST(WireCheck, GenuineMessagesPassAndDecodeUnchanged) {
  leg_sensor_t sensor{};
  sensor.leg = 3;
  sensor.angle[1] = 0.4;
  sensor.ground_contact = 1;
  leg_sensor_t got{};
  std::string why;
  auto buf = encoded(sensor);
  ASSERT_TRUE(decodeChecked(buf.data(), buf.size(), got, why)) << why;
  EXPECT_EQ(got.leg, 3);
  EXPECT_EQ(got.angle[1], 0.4);

  process_status_t status{};
  status.source = "leg_agent_L1";
  status.detail = std::string(kMaxStringBytes, 'x');
  buf = encoded(status);
  process_status_t got_status{};
  ASSERT_TRUE(decodeChecked(buf.data(), buf.size(), got_status, why)) << why;
  EXPECT_EQ(got_status.detail.size(), kMaxStringBytes);
}

TEST(WireCheck, StringLengthsThatMakeLcmGensDecoderThrowAreRefused) {
  const auto genuine = encoded(estop());
  const std::size_t source_length_at = 8 + 8;  // fingerprint, utime
  for (std::int32_t length : {0, -1, -100000, std::numeric_limits<std::int32_t>::min()}) {
    auto buf = genuine;
    putBigEndian32(buf, source_length_at, length);
    if (length == 0 || length == -1) {
      // Without the check, LCM 1.3.1's decoder throws out of decode().
      emergency_stop_t m;
      EXPECT_THROW(m.decode(buf.data(), 0, static_cast<int>(buf.size())), std::length_error) << length;
    }
    EXPECT_NE(check<emergency_stop_t>(buf), "") << length;
  }
}

TEST(WireCheck, HostileStringsAreRefused) {
  const auto genuine = encoded(estop());
  const std::size_t source_at = 8 + 8 + 4;  // "operator\0"
  auto too_long = genuine;
  putBigEndian32(too_long, source_at - 4, 100000);
  EXPECT_NE(check<emergency_stop_t>(too_long).find("length"), std::string::npos);

  auto no_nul = genuine;
  no_nul[source_at + 8] = 'x';
  EXPECT_NE(check<emergency_stop_t>(no_nul).find("NUL"), std::string::npos);

  auto inner_nul = genuine;
  inner_nul[source_at + 2] = 0;
  EXPECT_NE(check<emergency_stop_t>(inner_nul).find("NUL"), std::string::npos);

  emergency_stop_t huge = estop();
  huge.reason = std::string(kMaxStringBytes + 1, 'r');
  EXPECT_NE(check<emergency_stop_t>(encoded(huge)), "");
}

TEST(WireCheck, EveryTruncationAndEveryTrailingByteIsRefused) {
  leg_coordination_t m{};
  m.leg = 2;
  const auto genuine = encoded(m);
  for (std::size_t n = 0; n < genuine.size(); ++n) {
    const std::vector<std::uint8_t> cut(genuine.begin(), genuine.begin() + static_cast<std::ptrdiff_t>(n));
    EXPECT_NE(check<leg_coordination_t>(cut), "") << n;
  }
  auto longer = genuine;
  longer.push_back(0);
  EXPECT_NE(check<leg_coordination_t>(longer).find("after the last field"), std::string::npos);
}

TEST(WireCheck, NonFiniteNumbersAndBooleansOtherThanZeroOrOneAreRefused) {
  for (double bad : {std::nan(""), std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()}) {
    supervisor_command_t c{};
    c.v_ref = bad;
    EXPECT_NE(check<supervisor_command_t>(encoded(c)).find("v_ref"), std::string::npos);
  }
  supervisor_command_t c{};
  auto buf = encoded(c);
  buf[8 + 24] = 2;  // walking_on, after fingerprint, utime, seq, tick
  EXPECT_NE(check<supervisor_command_t>(buf).find("walking_on"), std::string::npos);
}

TEST(WireCheck, AnotherTypesFingerprintAndOversizedPayloadsAreRefused) {
  const auto command = encoded(supervisor_command_t{});
  EXPECT_NE(check<leg_command_t>(command).find("fingerprint"), std::string::npos);
  std::vector<std::uint8_t> big(kMaxPayloadBytes + 1, 0);
  EXPECT_NE(check<leg_command_t>(big), "");
  EXPECT_NE(check<leg_command_t>({}), "");
}

}  // namespace
}  // namespace walknet
