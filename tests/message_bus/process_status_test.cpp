// The status states by name keep their wire values, publishProcessStatus fills every
// field of process_status_t (a detail cut to what the wire carries), and a wait's timespec.
#include <gtest/gtest.h>

#include "walknet/clock.hpp"
#include "walknet/message_bus/lcm_bus.hpp"
#include "walknet/message_bus/process_status.hpp"

namespace walknet {
namespace {

TEST(StatusState, NamesTheWireValuesOfProcessStatus) {
  const std::vector<std::pair<StatusState, std::string>> states = {
      {StatusState::Starting, "starting"}, {StatusState::Ready, "ready"}, {StatusState::Running, "running"},
      {StatusState::Degraded, "degraded"}, {StatusState::Fault, "fault"}, {StatusState::Stopping, "stopping"}};
  for (std::size_t wire = 0; wire < states.size(); ++wire) {
    EXPECT_EQ(static_cast<int>(states[wire].first), static_cast<int>(wire));
    EXPECT_EQ(toString(states[wire].first), states[wire].second);
    EXPECT_EQ(statusStateFrom(static_cast<int>(wire)), states[wire].first);
  }
  EXPECT_FALSE(statusStateFrom(-1));
  EXPECT_FALSE(statusStateFrom(6));
  EXPECT_TRUE(readyOrRunning(StatusState::Ready));
  EXPECT_TRUE(readyOrRunning(StatusState::Running));
  EXPECT_FALSE(readyOrRunning(StatusState::Starting));
  EXPECT_FALSE(readyOrRunning(StatusState::Degraded));
}

// One memq:// bus and what arrives on one sender's status channel.
class ProcessStatusTest : public ::testing::Test {
 protected:
  void listenTo(const std::string& source) {
    sub_ = bus_.subscribe<process_status_t>(channels_.status(source), [this](const process_status_t& s) {
      seen_.push_back(s);
    });
  }
  // Publishes `status` as `source` and hands it over.
  void publish(const std::string& source, const ProcessStatus& status, std::int64_t utime) {
    publishProcessStatus(bus_, channels_, source, status, utime);
    bus_.handle(std::chrono::milliseconds(0));
  }
  LcmBus bus_{"memq://"};
  const Channels channels_{"PS_"};
  Subscription sub_;
  std::vector<process_status_t> seen_;
};

TEST_F(ProcessStatusTest, IsPublishedOnTheSendersStatusChannel) {
  listenTo("leg_agent_L2");
  ProcessStatus status;
  status.state = StatusState::Degraded;
  status.tick = 41;
  status.rate_hz = 99.5;
  status.messages_received = 7;
  status.messages_dropped = 2;
  status.controller_state = 1;
  status.detail = "swing, silent: L1";
  publish("leg_agent_L2", status, 1234);
  ASSERT_EQ(seen_.size(), 1u);
  const process_status_t& m = seen_[0];
  EXPECT_EQ(m.utime, 1234);
  EXPECT_EQ(m.source, "leg_agent_L2");
  EXPECT_EQ(m.state, 3);
  EXPECT_EQ(m.tick, 41);
  EXPECT_EQ(m.rate_hz, 99.5);
  EXPECT_EQ(m.messages_received, 7);
  EXPECT_EQ(m.messages_dropped, 2);
  EXPECT_EQ(m.controller_state, 1);
  EXPECT_EQ(m.detail, "swing, silent: L1");
  // The defaults: no tick yet, no controller state.
  publish("leg_agent_L2", ProcessStatus{}, 0);
  ASSERT_EQ(seen_.size(), 2u);
  EXPECT_EQ(seen_[1].state, 2);
  EXPECT_EQ(seen_[1].tick, -1);
  EXPECT_EQ(seen_[1].controller_state, -1);
}

// A detail longer than the wire's 255 bytes per string would be dropped by every receiver
// as malformed: it arrives cut, at a character's start, and marked.
TEST_F(ProcessStatusTest, ALongDetailArrivesCutToTheWiresLimitAtACharacter) {
  listenTo("hw_bridge");
  ProcessStatus status;
  status.detail = std::string(251, 'x') + "\u00b5s and more";  // µ's two bytes: 251 and 252, where the cut falls
  publish("hw_bridge", status, 0);
  status.detail = std::string(255, 'y');
  publish("hw_bridge", status, 0);
  ASSERT_EQ(seen_.size(), 2u) << "neither was dropped";
  EXPECT_EQ(seen_[0].detail, std::string(251, 'x') + "...") << "not half a character";
  EXPECT_EQ(seen_[1].detail, std::string(255, 'y')) << "255 bytes fit";
}

// Waits rounded up to the microsecond, never negative.
TEST(Clock, ATimeoutBecomesATimespecRoundedUpToTheMicrosecond) {
  const std::timespec a = timespecOf(std::chrono::nanoseconds(1500));
  EXPECT_EQ(a.tv_sec, 0);
  EXPECT_EQ(a.tv_nsec, 2000);
  const std::timespec b = timespecOf(std::chrono::microseconds(2345678));
  EXPECT_EQ(b.tv_sec, 2);
  EXPECT_EQ(b.tv_nsec, 345678000);
  const std::timespec c = timespecOf(std::chrono::microseconds(-5));
  EXPECT_EQ(c.tv_sec, 0);
  EXPECT_EQ(c.tv_nsec, 0);
}

}  // namespace
}  // namespace walknet
