// Signed messages: genuine ones pass once; forged, altered, re-channelled, replayed,
// foreign-key and badly timed ones do not; key files are checked; and a bus with a key
// delivers only what verifies, once per message however many subscriptions see it.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>

#include "walknet/message_bus/lcm_bus.hpp"
#include "walknet/message_bus/message_auth.hpp"

namespace walknet {
namespace {

AuthKey keyOf(std::uint8_t fill) {
  AuthKey k;
  k.fill(fill);
  return k;
}

struct Clocked {
  std::int64_t now = 1'700'000'000'000'000;
  MessageAuthenticator::WallClock clock() {
    return [this] { return now; };
  }
};

std::vector<std::uint8_t> signedMessage(MessageAuthenticator& a, const std::string& channel,
                                        std::vector<std::uint8_t> payload = {1, 2, 3, 4}) {
  a.sign(channel, payload);
  return payload;
}

TEST(MessageAuth, AGenuineMessageVerifiesOnceAndReturnsItsPayloadSize) {
  Clocked t;
  MessageAuthenticator sender(keyOf(7), t.clock()), receiver(keyOf(7), t.clock());
  const auto m = signedMessage(sender, "LEG_COMMAND_L1");
  ASSERT_EQ(m.size(), 4 + kAuthTrailerBytes);
  std::string why;
  EXPECT_EQ(receiver.verify("LEG_COMMAND_L1", m.data(), m.size(), why), std::optional<std::size_t>(4)) << why;
  EXPECT_FALSE(receiver.verify("LEG_COMMAND_L1", m.data(), m.size(), why));
  EXPECT_NE(why.find("replayed"), std::string::npos);
  EXPECT_EQ(sizeWithoutTrailer(m.data(), m.size()), 4u);
}

TEST(MessageAuth, EveryAlteredByteAnotherChannelAndAnotherKeyFail) {
  Clocked t;
  MessageAuthenticator sender(keyOf(7), t.clock());
  const auto m = signedMessage(sender, "SUPERVISOR_COMMAND");
  std::string why;
  for (std::size_t i = 0; i + 4 < m.size(); ++i) {  // every byte but the magic
    auto altered = m;
    altered[i] ^= 0x01;
    MessageAuthenticator receiver(keyOf(7), t.clock());
    EXPECT_FALSE(receiver.verify("SUPERVISOR_COMMAND", altered.data(), altered.size(), why)) << i;
  }
  MessageAuthenticator receiver(keyOf(7), t.clock()), stranger(keyOf(8), t.clock());
  EXPECT_FALSE(receiver.verify("EMERGENCY_STOP", m.data(), m.size(), why));
  EXPECT_FALSE(stranger.verify("SUPERVISOR_COMMAND", m.data(), m.size(), why));
  const std::vector<std::uint8_t> unsigned_message = {1, 2, 3, 4};
  EXPECT_FALSE(receiver.verify("SUPERVISOR_COMMAND", unsigned_message.data(), unsigned_message.size(), why));
  EXPECT_NE(why.find("not signed"), std::string::npos);
}

TEST(MessageAuth, ReorderingWithinTheWindowPassesReplaysAndOldMessagesDoNot) {
  Clocked t;
  MessageAuthenticator sender(keyOf(1), t.clock()), receiver(keyOf(1), t.clock());
  std::vector<std::vector<std::uint8_t>> sent;
  for (int i = 0; i < 100; ++i) sent.push_back(signedMessage(sender, "C"));
  std::string why;
  EXPECT_TRUE(receiver.verify("C", sent[10].data(), sent[10].size(), why)) << why;
  EXPECT_TRUE(receiver.verify("C", sent[9].data(), sent[9].size(), why)) << why;  // late, not seen yet
  EXPECT_FALSE(receiver.verify("C", sent[9].data(), sent[9].size(), why));
  EXPECT_TRUE(receiver.verify("C", sent[99].data(), sent[99].size(), why)) << why;
  EXPECT_FALSE(receiver.verify("C", sent[20].data(), sent[20].size(), why));  // 79 behind: beyond the window
  EXPECT_TRUE(receiver.verify("C", sent[40].data(), sent[40].size(), why)) << why;  // 59 behind, unseen
}

TEST(MessageAuth, MessagesStampedFarFromTheReceiversClockFail) {
  Clocked sender_time, receiver_time;
  MessageAuthenticator sender(keyOf(1), sender_time.clock()), receiver(keyOf(1), receiver_time.clock());
  std::string why;
  const auto m = signedMessage(sender, "C");
  receiver_time.now += kMaxClockOffsetUs + 1;
  EXPECT_FALSE(receiver.verify("C", m.data(), m.size(), why));
  EXPECT_NE(why.find("clock"), std::string::npos);
  receiver_time.now = sender_time.now - kMaxClockOffsetUs;  // at the edge: still accepted
  EXPECT_TRUE(receiver.verify("C", m.data(), m.size(), why)) << why;
}

TEST(MessageAuth, ManySendersDoNotGrowTheTableBeyondItsBound) {
  Clocked t;
  MessageAuthenticator receiver(keyOf(1), t.clock());
  MessageAuthenticator first(keyOf(1), t.clock());
  const auto early = signedMessage(first, "C");
  const auto later = signedMessage(first, "C");
  std::string why;
  ASSERT_TRUE(receiver.verify("C", later.data(), later.size(), why));
  for (std::size_t i = 0; i < MessageAuthenticator::kMaxSenders; ++i) {
    MessageAuthenticator s(keyOf(1), t.clock());
    const auto m = signedMessage(s, "C");
    ASSERT_TRUE(receiver.verify("C", m.data(), m.size(), why)) << why;
  }
  // `first` was forgotten (heard from longest ago): its earlier message is new again. The
  // clock window bounds how old such a message can be.
  EXPECT_TRUE(receiver.verify("C", early.data(), early.size(), why)) << why;
}

class KeyFile : public ::testing::Test {
 protected:
  std::filesystem::path file = std::filesystem::temp_directory_path() / ("walknet_key_test_" + std::to_string(getpid()));
  void write(const std::string& text, mode_t mode) {
    std::ofstream(file) << text;
    chmod(file.c_str(), mode);
  }
  void TearDown() override { std::filesystem::remove(file); }
};

TEST_F(KeyFile, AGoodFileLoadsAndBadOnesSayWhatIsWrong) {
  const std::string hex = newAuthKeyHex();
  ASSERT_EQ(hex.size(), 64u);
  write(hex + "\n", 0600);
  const AuthKey key = loadAuthKey(file);
  EXPECT_EQ(keyId(key).size(), 8u);
  EXPECT_EQ(hex.find(keyId(key)), std::string::npos);  // the id does not give away the key

  auto error = [&](const std::string& text, mode_t mode) {
    write(text, mode);
    try {
      loadAuthKey(file);
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error(hex, 0644).find("chmod 600"), std::string::npos);
  EXPECT_NE(error(hex.substr(0, 60), 0600).find("found 60"), std::string::npos);
  EXPECT_NE(error(hex + "00", 0600).find("64 hexadecimal digits"), std::string::npos);
  EXPECT_NE(error("zz" + hex.substr(2), 0600).find("64 hexadecimal digits"), std::string::npos);
  std::filesystem::remove(file);
  EXPECT_THROW(loadAuthKey(file), std::runtime_error);
}

TEST(AuthenticatedBus, OnlySignedMessagesArriveEachOnceToEverySubscriber) {
  LcmBus bus("memq://");
  bus.setAuthenticator(std::make_unique<MessageAuthenticator>(keyOf(3)));
  LcmBus forger("memq://");  // another bus object: its own memq queue, so publish by hand
  const Channels channels;
  std::vector<double> first, second;
  auto a = bus.subscribe<supervisor_command_t>(channels.supervisorCommand(), [&](const auto& m) { first.push_back(m.v_ref); });
  auto b = bus.subscribe<supervisor_command_t>(channels.supervisorCommand(), [&](const auto& m) { second.push_back(m.v_ref); });
  std::vector<std::uint8_t> raw;
  std::size_t recorded_size = 0;
  const SubscriptionId recorder = bus.subscribeRaw(channels.supervisorCommand().channel,
                                                   [&](const std::string&, const void* data, std::size_t size) {
                                                     raw.assign(static_cast<const std::uint8_t*>(data),
                                                                static_cast<const std::uint8_t*>(data) + size);
                                                     recorded_size = size;
                                                   });
  supervisor_command_t genuine{};
  genuine.v_ref = 0.15;
  bus.publish(channels.supervisorCommand(), genuine);
  bus.handle(std::chrono::milliseconds(50));
  EXPECT_EQ(recorded_size, static_cast<std::size_t>(genuine.getEncodedSize()) + kAuthTrailerBytes);
  // The same bytes again (a replay), and an unsigned forgery.
  bus.publishRaw(channels.supervisorCommand().channel, raw.data(), raw.size());
  supervisor_command_t forged{};
  forged.v_ref = 0.6;
  const std::vector<std::uint8_t> forged_bytes = encodePayload(forged);
  bus.publishRaw(channels.supervisorCommand().channel, forged_bytes.data(), forged_bytes.size());
  bus.handle(std::chrono::milliseconds(50));
  bus.unsubscribe(recorder);
  EXPECT_EQ(first, std::vector<double>{0.15});
  EXPECT_EQ(second, std::vector<double>{0.15});
  EXPECT_EQ(bus.drops().on(channels.supervisorCommand().channel), 2u);
}

TEST(AuthenticatedBus, AReceiverWithoutAKeyStillReadsSignedMessages) {
  LcmBus bus("memq://");
  const Channels channels;
  std::vector<std::int64_t> seqs;
  auto sub = bus.subscribe<supervisor_command_t>(channels.supervisorCommand(), [&](const auto& m) { seqs.push_back(m.seq); });
  supervisor_command_t m{};
  m.seq = 5;
  std::vector<std::uint8_t> bytes = encodePayload(m);
  MessageAuthenticator(keyOf(9)).sign(channels.supervisorCommand().channel, bytes);
  bus.publishRaw(channels.supervisorCommand().channel, bytes.data(), bytes.size());
  bus.handle(std::chrono::milliseconds(50));
  EXPECT_EQ(seqs, std::vector<std::int64_t>{5});
}

}  // namespace
}  // namespace walknet
