#pragma once
// The hw_bridge process without its main(): wires a HardwareBridge to a MessageBus, with
// the same tick protocol as the simulator's realtime mode (docs/hardware.md, "The cycle").
// Each cycle k asks the motors for their state, publishes BODY_STATE(k), then the six
// LEG_SENSOR_<leg>(k), waits (briefly) for the six LEG_COMMAND_<leg>(k) and sends them to
// the motors. In lockstep (a simulated robot only) the robot's time advances one period
// per cycle and the cycle waits for the agents. The bus, the clock and both waits are
// injected: main blocks on the CAN sockets and the bus on the wall clock, tests run the
// same cycle on memq:// with fake CAN buses and a fake clock.

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "walknet/clock.hpp"
#include "walknet/hw_bridge/hardware_bridge.hpp"
#include "walknet/message_bus/message_bus.hpp"
#include "walknet/message_bus/topics.hpp"

namespace walknet {

struct BridgeNodeOptions {
  double rate_hz = 100.0;       // control cycles per second of the clock
  // For a simulated robot only (sim_kinematic --io can --mode lockstep): the robot's time is
  // the cycle count times the period, the cycle waits for every live agent's answer and for
  // the replies (each at most answer_timeout), BODY_STATE.lockstep is true.
  bool lockstep = false;
  double answer_timeout = 0.5;  // lockstep: longest wait for the answers, and for the replies [s of the clock]
  bool auto_activate = false;   // enter motor mode at start (if allowed); else on a LIFECYCLE_COMMAND
  // Motor mode without a message key: then anyone who can reach the bus moves the motors.
  bool insecure = false;
  double rest_height = 0.0;     // the robot's body rest height, for BODY_STATE [m]
  std::function<std::int64_t()> wall_utime = wallClockUtime;  // stamps faults, status and (not lockstep) the ticks
};

// What the node waits on.
struct BridgeWaits {
  // Until a CAN frame may be readable or `timeout` passed (ppoll() on the sockets in main).
  std::function<void(Duration timeout)> can;
  // Dispatches the bus's messages, waiting at most `timeout` for the first (bus.handle()
  // in main, to the microsecond).
  std::function<void(Duration timeout)> messages;
};

class BridgeNode {
 public:
  static constexpr const char* kProcessName = "hw_bridge";

  // Configures `bridge` (opening its buses is the configuration; lifecycle messages can
  // still clean up and configure again), subscribes, and with auto_activate activates it.
  BridgeNode(MessageBus& bus, const Clock& clock, HardwareBridge& bridge, const Channels& channels,
             BridgeNodeOptions options, BridgeWaits waits);

  // Until `stop()`: one cycle per period of the clock, the messages dispatched in between;
  // then motor mode is left.
  void run(const std::function<bool()>& stop);
  // One cycle, now: sample, the replies (waited for), sense, BODY_STATE and the six
  // LEG_SENSOR_<leg> of tick k when every leg is measured, the faults, the answers to tick
  // k (waited for), actuate, and about once a second the status. Returns what was sensed.
  CycleOutput cycle();

  // The next tick to publish (ticks published so far).
  std::int64_t tick() const { return tick_; }
  std::uint64_t messagesReceived() const { return received_; }
  // Cycles whose commands went out without every leg's answer.
  std::uint64_t lateCycles() const { return late_cycles_; }

 private:
  void subscribe();
  bool motorModeAllowed() const;
  // The bridge's time (its dt, timeouts, odometry): the clock, or in lockstep the robot's
  // time, one period per cycle.
  TimePoint bridgeNow() const { return options_.lockstep ? robot_clock_.now() : clock_.now(); }
  std::int64_t cycleUtime() const;
  void waitForReplies(TimePoint since);
  void waitForAnswers();
  void publishStatus(TimePoint now);

  MessageBus& bus_;
  const Clock& clock_;
  HardwareBridge& bridge_;
  Channels channels_;
  BridgeNodeOptions options_;
  BridgeWaits waits_;
  Duration period_;
  // The cycle's deadlines: replies to the state request, then the agents' answers. In
  // lockstep the robot waits for both, up to answer_timeout each.
  Duration reply_wait_;
  Duration command_wait_;

  FakeClock robot_clock_;  // lockstep: advanced one period per cycle
  TimePoint robot_start_{};
  std::int64_t utime_start_ = 0;

  std::int64_t tick_ = 0;
  std::uint64_t received_ = 0;
  std::array<std::int64_t, kLegCount> answered_tick_{};  // the tick of each leg's latest command
  std::uint64_t late_cycles_ = 0;
  std::array<std::uint64_t, kLegCount> late_by_leg_{};
  // Per cycle, for the trace (--log-level debug): when each leg's answers came, relative to
  // the cycle's publication, and which tick they answered.
  TimePoint published_at_{};
  std::array<std::string, kLegCount> answers_seen_;
  TimePoint next_status_{};
  std::uint64_t cycles_since_status_ = 0;
  std::vector<Subscription> subscriptions_;
};

}  // namespace walknet
