#pragma once
// The hw_bridge process without its main(): wires a HardwareBridge to a MessageBus, with
// the same tick protocol as the simulator's realtime mode (docs/hardware.md, "The cycle").
// Each cycle k asks the motors for their state, publishes BODY_STATE(k), then the six
// LEG_SENSOR_<leg>(k), waits (briefly) for the six LEG_COMMAND_<leg>(k) and sends them to
// the motors. In lockstep (a simulated robot only) the robot's time advances one period
// per cycle and the cycle waits for the agents. With a CAN cycle faster than the ticks
// (can_rate_hz, the servo loop of legged robots) the motors get the agents' latest
// commands every CAN cycle and the first cycle of each tick period publishes it. The bus, the clock and
// both waits are injected: main blocks on the CAN sockets and the bus on the wall clock,
// tests run the same cycle on memq:// with fake CAN buses and a fake clock.

#include <array>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "walknet/analysis/tick_latency.hpp"
#include "walknet/clock.hpp"
#include "walknet/hw_bridge/hardware_bridge.hpp"
#include "walknet/message_bus/message_bus.hpp"
#include "walknet/message_bus/topics.hpp"

namespace walknet {

struct BridgeNodeOptions {
  double rate_hz = 100.0;       // ticks (BODY_STATE and LEG_SENSOR_<leg> to the agents) per second of the clock
  // CAN cycles per second; 0: one per tick. Faster (an integer multiple of rate_hz, real
  // time only), each CAN cycle reads the motors' replies to the last cycle's commands —
  // their state at most one CAN period old —, integrates and sends the agents' latest
  // commands, and the first CAN cycle at or after each tick's time (every 1/rate_hz of
  // the clock) publishes its state as the tick: one exchange per motor and CAN cycle
  // instead of two per tick, the agents' answers not waited for.
  double can_rate_hz = 0.0;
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
  // Throws std::invalid_argument, naming the option, for a can_rate_hz that is not a
  // multiple of rate_hz or that is faster in lockstep.
  BridgeNode(MessageBus& bus, const Clock& clock, HardwareBridge& bridge, const Channels& channels,
             BridgeNodeOptions options, BridgeWaits waits);

  // Until `stop()`: one cycle per period of the clock, the messages dispatched in between;
  // then motor mode is left.
  void run(const std::function<bool()>& stop);
  // One CAN cycle, now: sample, the replies (waited for), sense, BODY_STATE and the six
  // LEG_SENSOR_<leg> of tick k when every leg is measured, the faults, the answers to tick
  // k (waited for), actuate, and about once a second the status. With a faster CAN cycle:
  // sense (the replies to the last commands), tick k in the first cycle of its period, actuate.
  // Returns what was sensed.
  CycleOutput cycle();

  // The next tick to publish (ticks published so far).
  std::int64_t tick() const { return tick_; }
  std::uint64_t canCycles() const { return can_cycles_; }
  std::uint64_t messagesReceived() const { return received_; }
  // Ticks without every leg's answer in time: before the tick's commands went out, or with
  // a faster CAN cycle, before the next tick.
  std::uint64_t lateTicks() const { return late_ticks_; }
  // How late run() started each CAN cycle after its due time [ns], over the whole run.
  const analysis::LatencyHistogram& cycleStartLateness() const { return start_late_total_; }

 private:
  void subscribe();
  bool motorModeAllowed() const;
  // The bridge's time (its dt, timeouts, odometry): the clock, or in lockstep the robot's
  // time, one period per cycle.
  TimePoint bridgeNow() const { return options_.lockstep ? robot_clock_.now() : clock_.now(); }
  std::int64_t cycleUtime() const;
  bool tickDue(TimePoint now);
  void waitForReplies(TimePoint since);
  void waitForAnswers();
  // Counts the legs whose latest answer is older than `tick`.
  void countLateAnswers(std::int64_t tick, const std::array<bool, kLegCount>& waited);
  void warnIfTheBusesCannotCarryTheCycle() const;
  // Of `cycles` cycles in `over` seconds, the traffic counted since `since`: CAN cycles per
  // second, how late they started and the busiest bus (short enough for the status), and
  // per bus the frames and the load (for the log).
  struct Timing {
    std::string cycles;
    std::string buses;
  };
  Timing timing(const analysis::LatencyHistogram& late, std::uint64_t cycles,
                     const std::map<std::string, BusTraffic>& since, double over) const;
  void publishStatus(TimePoint now);

  MessageBus& bus_;
  const Clock& clock_;
  HardwareBridge& bridge_;
  Channels channels_;
  BridgeNodeOptions options_;
  BridgeWaits waits_;
  int cycles_per_tick_ = 1;  // CAN cycles per tick
  Duration period_;          // of the CAN cycle
  // The cycle's deadlines: replies to the state request, then the agents' answers. In
  // lockstep the robot waits for both, up to answer_timeout each.
  Duration reply_wait_;
  Duration command_wait_;

  FakeClock robot_clock_;  // lockstep: advanced one period per cycle
  TimePoint robot_start_{};
  std::int64_t utime_start_ = 0;

  TimePoint started_{};  // run()'s start
  std::int64_t tick_ = 0;
  std::uint64_t can_cycles_ = 0;
  std::uint64_t received_ = 0;
  std::array<std::int64_t, kLegCount> answered_tick_{};  // the tick of each leg's latest command
  std::uint64_t late_ticks_ = 0;
  std::array<std::uint64_t, kLegCount> late_by_leg_{};
  // Per cycle, for the trace (--log-level debug): when each leg's answers came, relative to
  // the cycle's publication, and which tick they answered.
  TimePoint published_at_{};
  // A faster CAN cycle: when the next tick is due (none before the first cycle), the
  // body's pose at the last tick, and when.
  std::optional<TimePoint> next_tick_;
  std::optional<Pose> last_tick_pose_;
  TimePoint last_tick_at_{};
  std::array<std::string, kLegCount> answers_seen_;
  TimePoint next_status_{};
  std::uint64_t ticks_since_status_ = 0;
  std::uint64_t can_cycles_since_status_ = 0;
  analysis::LatencyHistogram start_late_;        // since the last status
  analysis::LatencyHistogram start_late_total_;  // the whole run
  std::map<std::string, BusTraffic> traffic_at_status_;
  std::vector<Subscription> subscriptions_;
};

}  // namespace walknet
