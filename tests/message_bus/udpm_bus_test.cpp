// The bus between two processes over udpm:// on a private port with ttl=0, including a
// corrupted buffer sent to the other process: it counts it, drops it and keeps answering.
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <chrono>
#include <optional>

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

}  // namespace
}  // namespace walknet
