#pragma once
// Wires one LegController to the message bus. Its one rule about time: tick k is computed
// from this leg's sensors and the body state of tick k and from what the neighbours (and a
// tick-following supervisor; until the leg is calibrated, every other leg) sent for tick
// k-1, waiting for those as long as the sender is alive and at most timing.input_timeout.
// Packet order then does not matter, and a lockstep world gives the same run every time
// although every leg is its own process.

#include <cstdint>
#include <map>
#include <optional>
#include <string>

#include "walknet/clock.hpp"
#include "walknet/leg_agent/leg_controller.hpp"
#include "walknet/message_bus/message_bus.hpp"

namespace walknet {

// Messages from one sender, by the tick they were computed for (-1: not tick-tagged).
template <class T>
class TickHistory {
 public:
  void add(int64_t tick, const T& value, TimePoint now) {
    by_tick_[tick] = value;
    while (by_tick_.size() > kKept) by_tick_.erase(by_tick_.begin());
    last_heard_ = now;
    heard_ = true;
  }
  // The sender spoke (a status message counts) without a tick's data.
  void heard(TimePoint now) {
    last_heard_ = now;
    heard_ = true;
  }
  bool live(TimePoint now, Duration timeout) const { return heard_ && now - last_heard_ <= timeout; }
  bool empty() const { return by_tick_.empty(); }
  int64_t newestTick() const { return by_tick_.empty() ? INT64_MIN : by_tick_.rbegin()->first; }
  // The newest message computed for `tick` or earlier.
  const T* atOrBefore(int64_t tick) const {
    auto it = by_tick_.upper_bound(tick);
    if (it == by_tick_.begin()) return nullptr;
    return &std::prev(it)->second;
  }
  void clear() { by_tick_.clear(); }

 private:
  static constexpr std::size_t kKept = 16;
  std::map<int64_t, T> by_tick_;
  TimePoint last_heard_{};
  bool heard_ = false;
};

class LegAgentNode {
 public:
  LegAgentNode(MessageBus& bus, const Clock& clock, const Channels& channels, LegController controller,
               TimingParameters timing);

  // Call after every bus.handle(): computes the pending tick once its inputs are there (or
  // waited for long enough) and publishes the status about once a second.
  void poll();

  int64_t ticksComputed() const { return ticks_computed_; }
  int64_t lastTick() const { return last_tick_; }
  std::uint64_t dropped() const { return bus_.drops().total() + rejected_; }

 private:
  void onSensor(const leg_sensor_t& msg);
  void onBody(const body_state_t& msg);
  void onSupervisor(const supervisor_command_t& msg);
  void onCoordination(int slot, LegId sender, const leg_coordination_t& msg);
  void onOtherStatus(int slot, const process_status_t& msg);
  void reject(const std::string& channel, const std::string& why);
  // Computes the pending tick if it is ready; `give_up_waiting` uses whatever is there.
  bool tryCompute(bool give_up_waiting);
  void publishStatus(TimePoint now);
  void resetForRestartedWorld();

  MessageBus& bus_;
  const Clock& clock_;
  Channels channels_;
  LegController initial_controller_;
  LegController controller_;
  TimingParameters timing_;
  std::string process_name_;
  LegId leg_;
  // The other legs by slot: rostral, caudal, contralateral (the neighbours, kNeighbourSlots),
  // then the legs that are not neighbours (three for a front or hind leg, two for a middle
  // one), heard only for the height calibration.
  static constexpr int kNeighbourSlots = 3;
  std::array<std::optional<LegId>, kNeighbourSlots + 3> other_legs_;

  std::optional<leg_sensor_t> pending_;
  TimePoint pending_since_{};
  std::optional<int64_t> previous_utime_;
  TickHistory<BodyMotion> body_;
  TickHistory<SupervisorReference> supervisor_;
  std::array<TickHistory<CoordinationSignal>, kNeighbourSlots + 3> others_;

  bool world_lockstep_ = false;  // from BODY_STATE: the world waits for every command
  int64_t last_tick_ = -1;
  std::optional<leg_command_t> last_command_;
  std::optional<leg_coordination_t> last_coordination_;
  LegState last_state_ = LegState::Standing;
  int64_t heartbeat_ = 0;
  int64_t ticks_computed_ = 0;
  int64_t received_ = 0;
  std::uint64_t rejected_ = 0;
  TimePoint last_status_{};
  int64_t ticks_at_last_status_ = 0;
  bool status_sent_ = false;
  std::vector<Subscription> subscriptions_;
};

}  // namespace walknet
