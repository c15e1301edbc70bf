// LCM's short-message wire format as walknet reads and writes it, and the datagrams that
// LCM 1.3.1's own receiver mishandles.
#include <gtest/gtest.h>

#include "walknet/message_bus/lcm_packet.hpp"

namespace walknet {
namespace {

std::vector<std::uint8_t> bytes(std::initializer_list<int> list) {
  std::vector<std::uint8_t> out;
  for (int b : list) out.push_back(static_cast<std::uint8_t>(b));
  return out;
}

TEST(LcmPacket, WrittenDatagramsParseBack) {
  const std::uint8_t payload[] = {1, 2, 3};
  std::vector<std::uint8_t> datagram;
  ASSERT_TRUE(writeLcmPacket(7, "HEX1_BODY_STATE", payload, sizeof payload, datagram));
  // LC02, sequence number 7, the channel and its NUL, the payload: LCM's own layout.
  EXPECT_EQ(datagram.size(), 8u + 15 + 1 + 3);
  EXPECT_EQ(std::vector<std::uint8_t>(datagram.begin(), datagram.begin() + 8), bytes({'L', 'C', '0', '2', 0, 0, 0, 7}));
  std::string why;
  const auto packet = parseLcmPacket(datagram.data(), datagram.size(), why);
  ASSERT_TRUE(packet) << why;
  EXPECT_EQ(packet->channel, "HEX1_BODY_STATE");
  ASSERT_EQ(packet->size, 3u);
  EXPECT_EQ(packet->payload[2], 3);
}

TEST(LcmPacket, MalformedDatagramsAreRefusedWithAReason) {
  std::string why;
  // The datagram that makes LCM 1.3.1's receive thread copy gigabytes (a fragment header
  // cut short): see UdpmBus.TheDatagramThatKillsLcmsOwnReceiver.
  const auto short_fragment = bytes({'L', 'C', '0', '3', 0, 0, 0, 1, 0, 0, 0, 100});
  EXPECT_FALSE(parseLcmPacket(short_fragment.data(), short_fragment.size(), why));
  EXPECT_NE(why.find("fragment"), std::string::npos);

  const auto no_nul = bytes({'L', 'C', '0', '2', 0, 0, 0, 1, 'A', 'B', 'C'});
  EXPECT_FALSE(parseLcmPacket(no_nul.data(), no_nul.size(), why));
  const auto empty_channel = bytes({'L', 'C', '0', '2', 0, 0, 0, 1, 0, 9});
  EXPECT_FALSE(parseLcmPacket(empty_channel.data(), empty_channel.size(), why));
  const auto control_byte = bytes({'L', 'C', '0', '2', 0, 0, 0, 1, 'A', 1, 0});
  EXPECT_FALSE(parseLcmPacket(control_byte.data(), control_byte.size(), why));
  const auto bad_magic = bytes({'X', 'C', '0', '2', 0, 0, 0, 1, 'A', 0});
  EXPECT_FALSE(parseLcmPacket(bad_magic.data(), bad_magic.size(), why));
  for (std::size_t n = 0; n < 8; ++n) EXPECT_FALSE(parseLcmPacket(bad_magic.data(), n, why)) << n;

  std::vector<std::uint8_t> long_channel = bytes({'L', 'C', '0', '2', 0, 0, 0, 1});
  long_channel.insert(long_channel.end(), kMaxChannelBytes + 1, 'C');
  long_channel.push_back(0);
  EXPECT_FALSE(parseLcmPacket(long_channel.data(), long_channel.size(), why));

  std::vector<std::uint8_t> oversized = bytes({'L', 'C', '0', '2', 0, 0, 0, 1, 'A', 0});
  oversized.resize(8 + kMaxShortMessage + 1);
  EXPECT_FALSE(parseLcmPacket(oversized.data(), oversized.size(), why));
}

TEST(LcmPacket, TooLongForOneDatagramIsNotWritten) {
  std::vector<std::uint8_t> datagram;
  std::vector<std::uint8_t> payload(kMaxShortMessage, 0);
  EXPECT_FALSE(writeLcmPacket(1, "A", payload.data(), payload.size(), datagram));
  EXPECT_FALSE(writeLcmPacket(1, "", payload.data(), 1, datagram));
  EXPECT_FALSE(writeLcmPacket(1, std::string(kMaxChannelBytes + 1, 'A'), payload.data(), 1, datagram));
}

TEST(LcmPacket, UdpmUrls) {
  const UdpmAddress a = parseUdpmUrl("udpm://239.255.76.67:7711?ttl=1&recv_buf_size=4194304");
  EXPECT_EQ(a.group, "239.255.76.67");
  EXPECT_EQ(a.port, 7711);
  EXPECT_EQ(a.ttl, 1);
  EXPECT_EQ(a.recv_buf_size, 4194304);
  EXPECT_EQ(parseUdpmUrl("udpm://").port, 7667);
  EXPECT_THROW(parseUdpmUrl("udpm://10.0.0.1:7667"), std::invalid_argument);   // not multicast
  EXPECT_THROW(parseUdpmUrl("udpm://239.255.76.67:99999"), std::invalid_argument);
  EXPECT_THROW(parseUdpmUrl("udpm://239.255.76.67:7667?ttl=x"), std::invalid_argument);
  EXPECT_THROW(parseUdpmUrl("memq://"), std::invalid_argument);
}

}  // namespace
}  // namespace walknet
