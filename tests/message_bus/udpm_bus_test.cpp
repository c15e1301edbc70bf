// The bus between two processes over udpm:// on a private port with ttl=0, including a
// corrupted buffer sent to the other process: it counts it, drops it and keeps answering.
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <chrono>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "../common/hostile_datagrams.hpp"
#include "walknet/clock.hpp"
#include "walknet/message_bus/lcm_bus.hpp"

extern char** environ;

namespace walknet {
namespace {

constexpr const char* kUrl = "udpm://239.255.76.67:7711?ttl=0";
constexpr const char* kPrefix = "UDPMTEST_";

class Peer {
 public:
  Peer() {
    const char* argv[] = {BUS_ECHO_PEER, kUrl, kPrefix, nullptr};
    if (posix_spawn(&pid_, BUS_ECHO_PEER, nullptr, nullptr, const_cast<char**>(argv), environ) != 0) pid_ = -1;
  }
  ~Peer() {
    if (pid_ > 0) {
      kill(pid_, SIGTERM);
      waitpid(pid_, nullptr, 0);
    }
  }
  bool started() const { return pid_ > 0; }

 private:
  pid_t pid_ = -1;
};

// Sends `send` until a status with tick == seq comes back (the peer may still be starting).
std::optional<process_status_t> roundTrip(LcmBus& bus, const Channels& channels, int64_t seq,
                                          const std::function<void()>& send) {
  std::optional<process_status_t> reply;
  auto sub = bus.subscribe<process_status_t>(channels.status("bus_echo_peer"), [&](const process_status_t& s) {
    if (s.tick == seq) reply = s;
  });
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (!reply && std::chrono::steady_clock::now() < deadline) {
    send();
    bus.handle(std::chrono::milliseconds(100));
  }
  return reply;
}

TEST(UdpmBus, TwoProcessesExchangeMessagesAndSurviveCorruption) {
  Peer peer;
  ASSERT_TRUE(peer.started());
  LcmBus bus(kUrl);
  const Channels channels(kPrefix);
  supervisor_command_t command{};
  command.seq = 1;
  auto first = roundTrip(bus, channels, 1, [&] { bus.publish(channels.supervisorCommand(), command); });
  ASSERT_TRUE(first) << "no answer from the peer process over " << kUrl;
  EXPECT_EQ(first->source, "bus_echo_peer");
  EXPECT_EQ(first->messages_dropped, 0);

  const unsigned char garbage[5] = {0xde, 0xad, 0xbe, 0xef, 0x00};
  command.seq = 2;
  auto second = roundTrip(bus, channels, 2, [&] {
    bus.publishRaw(channels.supervisorCommand().channel, garbage, sizeof garbage);
    bus.publish(channels.supervisorCommand(), command);
  });
  ASSERT_TRUE(second) << "the peer stopped answering after a corrupted buffer";
  EXPECT_GE(second->messages_dropped, 1);
}

// The input that kills LCM's own udpm receiver (lcm-logger, from Debian's liblcm-bin, is
// LCM's C library receiving), sent to a walknet process: it survives, counts it, answers.
TEST(UdpmBus, TheDatagramThatKillsLcmsOwnReceiverIsCountedAndDropped) {
  const std::string url = "udpm://239.255.76.67:7713?ttl=0";
  const std::string log = ::testing::TempDir() + "walknet_killed_logger.lcm";
  pid_t logger = -1;
  const std::string url_option = "--lcm-url=" + url;
  const char* logger_argv[] = {"lcm-logger", url_option.c_str(), "--force", "-q", log.c_str(), nullptr};
  ASSERT_EQ(posix_spawnp(&logger, "lcm-logger", nullptr, nullptr, const_cast<char**>(logger_argv), environ), 0);
  test::RawSender sender(url);
  int status = 0;
  // Again and again until it is dead or 10 s have passed: it may still be starting.
  for (int i = 0; i < 100 && waitpid(logger, &status, WNOHANG) == 0; ++i) {
    for (const auto& d : test::lcmReceiverKiller()) {
      sender.send(d);
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(60));
  }
  const bool died = WIFSIGNALED(status);
  if (!died) {
    kill(logger, SIGKILL);
    waitpid(logger, nullptr, 0);
  }
  EXPECT_TRUE(died && WTERMSIG(status) == SIGSEGV) << "LCM's own receiver survived the datagrams: are they still hostile?";
  std::remove(log.c_str());

  Peer peer;  // on kUrl
  ASSERT_TRUE(peer.started());
  LcmBus bus(kUrl);
  const Channels channels(kPrefix);
  supervisor_command_t command{};
  command.seq = 1;
  ASSERT_TRUE(roundTrip(bus, channels, 1, [&] { bus.publish(channels.supervisorCommand(), command); }));
  test::RawSender attacker(kUrl);
  command.seq = 2;
  const auto reply = roundTrip(bus, channels, 2, [&] {
    for (const auto& d : test::lcmReceiverKiller()) attacker.send(d);
    bus.publish(channels.supervisorCommand(), command);
  });
  ASSERT_TRUE(reply) << "the walknet process stopped answering after the datagrams that kill LCM's receiver";
  EXPECT_GE(reply->messages_dropped, 2);
}

// The kernel's arrival stamp of each datagram, for programs that measure delays: on the
// wall clock, between the send and the handler, and in the order of sending.
TEST(UdpmBus, StampsEveryMessageWithItsArrivalWhenAsked) {
  const std::string url = "udpm://239.255.76.67:7714?ttl=0";
  const Channels channels("STAMPTEST_");
  LcmBus sender(url), stamped(url), plain(url);
  stamped.stampArrivals();
  // Linux turns its receive stamps on a moment later (a deferred static key); until then a
  // datagram is stamped when it is read.
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  std::vector<std::chrono::nanoseconds> arrivals;
  std::vector<std::int64_t> handled_at_us;
  bool plain_had_a_stamp = false;
  auto a = stamped.subscribe<supervisor_command_t>(channels.supervisorCommand(), [&](const supervisor_command_t&) {
    ASSERT_TRUE(stamped.arrivalTime());
    arrivals.push_back(*stamped.arrivalTime());
    handled_at_us.push_back(wallClockUtime());
  });
  auto b = plain.subscribe<supervisor_command_t>(channels.supervisorCommand(), [&](const supervisor_command_t&) {
    plain_had_a_stamp = plain_had_a_stamp || plain.arrivalTime().has_value();
  });
  const std::int64_t sent_us = wallClockUtime();
  supervisor_command_t command{};
  for (int i = 0; i < 3; ++i) sender.publish(channels.supervisorCommand(), command);
  // Read late, as a loaded process would: the stamps still tell when they came.
  std::this_thread::sleep_for(std::chrono::milliseconds(30));
  for (int i = 0; i < 20 && arrivals.size() < 3; ++i) stamped.handle(std::chrono::milliseconds(50));
  plain.handle(std::chrono::milliseconds(50));
  ASSERT_EQ(arrivals.size(), 3u);
  for (std::size_t i = 0; i < arrivals.size(); ++i) {
    const auto at_us = std::chrono::duration_cast<std::chrono::microseconds>(arrivals[i]).count();
    EXPECT_GE(at_us, sent_us - 1) << i;
    EXPECT_LE(at_us + 20000, handled_at_us[i]) << i << ": stamped on arrival, not when read 30 ms later";
    if (i > 0) {
      EXPECT_GE(arrivals[i], arrivals[i - 1]);
    }
  }
  EXPECT_FALSE(plain_had_a_stamp) << "a bus not asked to stamp has no arrival times";
}

// The kernel hands a process only the datagrams on the channels it reads (lcmChannelFilter),
// and everything that is not a short message, so hostile framing is still counted; a
// pattern subscription reads every channel again, and dropping it filters again.
TEST(UdpmBus, TheKernelHandsAProcessOnlyTheChannelsItReads) {
  const std::string url = "udpm://239.255.76.67:7715?ttl=0";
  LcmBus sender(url), reader(url);
  int wanted = 0, seen_by_pattern = 0;
  const std::uint8_t payload[12] = {};
  // Names of every length mod 4, and one that only extends the wanted name, to test the NUL.
  const std::vector<std::string> others = {"FILTERTEST_WANTEDX", "FILTERTEST_WANTE", "FILTERTEST_OTHER_1",
                                           "FILTERTEST_O", "X", "FILTERTEST_WANTED_"};
  const std::string wanted_channel = "FILTERTEST_WANTED";
  const SubscriptionId id = reader.subscribeRaw(wanted_channel, [&](const std::string&, const void*, std::size_t) { ++wanted; });
  const SubscriptionId also = reader.subscribeRaw("FILTERTEST_W3", [&](const std::string&, const void*, std::size_t) { ++wanted; });
  auto readAll = [&] {
    for (int i = 0; i < 10; ++i) reader.handle(std::chrono::milliseconds(20));
  };
  for (int round = 0; round < 10; ++round)
    for (const auto& channel : others) sender.publishRaw(channel, payload, sizeof payload);
  sender.publishRaw(wanted_channel, payload, sizeof payload);
  sender.publishRaw("FILTERTEST_W3", payload, sizeof payload);
  test::RawSender attacker(url);
  attacker.send(test::Datagram{'X', 'X', 'X', 'X', 0, 0, 0, 1});  // not LCM: passes, counted as dropped
  readAll();
  EXPECT_EQ(wanted, 2);
  EXPECT_EQ(reader.datagramsRead(), 3u) << "60 datagrams on channels it does not read reached the process";
  EXPECT_EQ(reader.drops().total(), 1u);

  const SubscriptionId all = reader.subscribeRaw(".*", [&](const std::string&, const void*, std::size_t) { ++seen_by_pattern; });
  for (const auto& channel : others) sender.publishRaw(channel, payload, sizeof payload);
  readAll();
  EXPECT_EQ(seen_by_pattern, static_cast<int>(others.size()));
  EXPECT_EQ(reader.datagramsRead(), 3u + others.size());

  reader.unsubscribe(all);
  reader.unsubscribe(also);
  for (const auto& channel : others) sender.publishRaw(channel, payload, sizeof payload);
  sender.publishRaw("FILTERTEST_W3", payload, sizeof payload);
  sender.publishRaw(wanted_channel, payload, sizeof payload);
  readAll();
  EXPECT_EQ(wanted, 3);
  EXPECT_EQ(reader.datagramsRead(), 4u + others.size());
  reader.unsubscribe(id);
}

}  // namespace
}  // namespace walknet
