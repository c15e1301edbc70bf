// The bus over one shared memq:// instance: typed delivery, regular-expression channels,
// unsubscription, prefix isolation, and corrupted buffers counted and dropped.
#include <gtest/gtest.h>

#include <stdexcept>

#include <vector>

#include "walknet/message_bus/lcm_bus.hpp"

namespace walknet {
namespace {

using std::chrono::milliseconds;

supervisor_command_t command(int64_t seq, double v_ref) {
  supervisor_command_t c{};
  c.seq = seq;
  c.tick = -1;
  c.walking_on = true;
  c.v_ref = v_ref;
  return c;
}

TEST(MemqBus, TypedMessagesArriveIntact) {
  LcmBus bus("memq://");
  const Channels channels;
  std::vector<supervisor_command_t> got;
  auto sub = bus.subscribe<supervisor_command_t>(channels.supervisorCommand(),
                                                 [&](const supervisor_command_t& m) { got.push_back(m); });
  bus.publish(channels.supervisorCommand(), command(1, 0.1));
  bus.publish(channels.supervisorCommand(), command(2, 0.2));
  EXPECT_EQ(bus.handle(milliseconds(100)), 2);
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(got[0].seq, 1);
  EXPECT_EQ(got[1].v_ref, 0.2);
  EXPECT_EQ(bus.handle(milliseconds(10)), 0);  // nothing left: times out
}

TEST(MemqBus, RegexChannelSeesEveryStatusSource) {
  LcmBus bus("memq://");
  const Channels channels;
  std::vector<std::string> sources;
  auto sub = bus.subscribe<process_status_t>(channels.anyStatus(),
                                             [&](const process_status_t& s) { sources.push_back(s.source); });
  for (const char* source : {"leg_agent_L1", "sim_kinematic"}) {
    process_status_t s{};
    s.source = source;
    bus.publish(channels.status(source), s);
  }
  bus.handle(milliseconds(100));
  EXPECT_EQ(sources, (std::vector<std::string>{"leg_agent_L1", "sim_kinematic"}));
}

TEST(MemqBus, DestroyedSubscriptionReceivesNothing) {
  LcmBus bus("memq://");
  const Channels channels;
  int n = 0;
  {
    auto sub = bus.subscribe<supervisor_command_t>(channels.supervisorCommand(), [&](const auto&) { ++n; });
    bus.publish(channels.supervisorCommand(), command(1, 0));
    bus.handle(milliseconds(50));
  }
  bus.publish(channels.supervisorCommand(), command(2, 0));
  bus.handle(milliseconds(50));
  EXPECT_EQ(n, 1);
}

TEST(MemqBus, PrefixesKeepRobotsApart) {
  LcmBus bus("memq://");
  const Channels a("HEX1_"), b("HEX2_");
  int on_a = 0, on_b = 0;
  auto sa = bus.subscribe<supervisor_command_t>(a.supervisorCommand(), [&](const auto&) { ++on_a; });
  auto sb = bus.subscribe<supervisor_command_t>(b.supervisorCommand(), [&](const auto&) { ++on_b; });
  bus.publish(a.supervisorCommand(), command(1, 0));
  bus.handle(milliseconds(50));
  EXPECT_EQ(on_a, 1);
  EXPECT_EQ(on_b, 0);
}

TEST(MemqBus, CorruptedBufferIsCountedDroppedAndTheSubscriberKeepsWorking) {
  LcmBus bus("memq://");
  const Channels channels;
  std::vector<int64_t> seqs;
  auto sub = bus.subscribe<supervisor_command_t>(channels.supervisorCommand(),
                                                 [&](const supervisor_command_t& m) { seqs.push_back(m.seq); });
  // A valid message with its fingerprint flipped, a truncated one, and noise.
  supervisor_command_t valid = command(7, 0.1);
  std::vector<unsigned char> buf(static_cast<std::size_t>(valid.getEncodedSize()));
  valid.encode(buf.data(), 0, static_cast<int>(buf.size()));
  std::vector<unsigned char> flipped = buf;
  flipped[3] ^= 0xFF;
  bus.publishRaw(channels.supervisorCommand().channel, flipped.data(), flipped.size());
  bus.publishRaw(channels.supervisorCommand().channel, buf.data(), buf.size() / 2);
  const unsigned char noise[3] = {1, 2, 3};
  bus.publishRaw(channels.supervisorCommand().channel, noise, sizeof noise);
  bus.publish(channels.supervisorCommand(), command(8, 0.1));
  bus.handle(milliseconds(100));
  EXPECT_EQ(seqs, std::vector<int64_t>{8});
  EXPECT_EQ(bus.drops().on(channels.supervisorCommand().channel), 3u);
  EXPECT_EQ(bus.drops().total(), 3u);
}

TEST(MemqBus, AHandlerThatThrowsIsCountedAndTheOthersStillRun) {
  LcmBus bus("memq://");
  const Channels channels;
  int after = 0;
  auto thrower = bus.subscribe<supervisor_command_t>(channels.supervisorCommand(), [](const auto&) {
    throw std::length_error("basic_string::_M_replace");
  });
  auto counter = bus.subscribe<supervisor_command_t>(channels.supervisorCommand(), [&](const auto&) { ++after; });
  bus.publish(channels.supervisorCommand(), command(1, 0.1));
  bus.publish(channels.supervisorCommand(), command(2, 0.1));
  EXPECT_EQ(bus.handle(milliseconds(100)), 2);
  EXPECT_EQ(after, 2);
  EXPECT_EQ(bus.drops().on(channels.supervisorCommand().channel), 2u);
}

TEST(MemqBus, BadUrlIsAClearError) {
  try {
    LcmBus bus("nonsense://what");
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot open LCM URL 'nonsense://what'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace walknet
