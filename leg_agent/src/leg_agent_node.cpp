#include "walknet/leg_agent/leg_agent_node.hpp"

#include <spdlog/spdlog.h>

#include "walknet/leg_agent/messages.hpp"
#include "walknet/message_bus/process_status.hpp"

namespace walknet {
namespace {
constexpr int kRostral = 0, kCaudal = 1, kContralateral = 2;
}

LegAgentNode::LegAgentNode(MessageBus& bus, const Clock& clock, const Channels& channels, LegController controller,
                           TimingParameters timing)
    : bus_(bus),
      clock_(clock),
      channels_(channels),
      initial_controller_(controller),
      controller_(std::move(controller)),
      timing_(timing),
      process_name_("leg_agent_" + std::string(name(controller_.leg()))),
      leg_(controller_.leg()) {
  other_legs_ = {rostral(leg_), caudal(leg_), contralateral(leg_)};
  int slot = kNeighbourSlots;
  for (LegId other : kAllLegs)
    if (other != leg_ && other != rostral(leg_) && other != caudal(leg_) && other != contralateral(leg_))
      other_legs_[std::size_t(slot++)] = other;
  subscriptions_.push_back(
      bus_.subscribe<leg_sensor_t>(channels_.legSensor(leg_), [this](const leg_sensor_t& m) { onSensor(m); }));
  subscriptions_.push_back(
      bus_.subscribe<body_state_t>(channels_.bodyState(), [this](const body_state_t& m) { onBody(m); }));
  subscriptions_.push_back(bus_.subscribe<supervisor_command_t>(
      channels_.supervisorCommand(), [this](const supervisor_command_t& m) { onSupervisor(m); }));
  for (slot = 0; slot < static_cast<int>(other_legs_.size()); ++slot) {
    if (!other_legs_[std::size_t(slot)]) continue;
    const LegId sender = *other_legs_[std::size_t(slot)];
    subscriptions_.push_back(bus_.subscribe<leg_coordination_t>(
        channels_.legCoordination(sender), [this, slot, sender](const leg_coordination_t& m) { onCoordination(slot, sender, m); }));
    // A leg that has announced itself is waited for from its first tick on, so the first
    // ticks of a lockstep run are as reproducible as the others.
    subscriptions_.push_back(bus_.subscribe<process_status_t>(
        channels_.status("leg_agent_" + std::string(name(sender))),
        [this, slot](const process_status_t& m) { onOtherStatus(slot, m); }));
  }
}

void LegAgentNode::reject(const std::string& channel, const std::string& why) {
  ++rejected_;
  if (rejected_ <= 10 || rejected_ % 1000 == 0) spdlog::warn("dropped message #{} on {}: {}", rejected_, channel, why);
}

void LegAgentNode::onSensor(const leg_sensor_t& msg) {
  ++received_;
  std::string why;
  if (!toLegSensors(msg, leg_, why)) return reject(channels_.legSensor(leg_).channel, why);
  if (msg.tick == last_tick_ && last_command_) {
    // The world re-sent this tick (it missed our answer): answer again, identically.
    bus_.publish(channels_.legCoordination(leg_), *last_coordination_);
    bus_.publish(channels_.legCommand(leg_), *last_command_);
    return;
  }
  if (msg.tick < last_tick_) resetForRestartedWorld();
  if (pending_ && msg.tick > pending_->tick)
    spdlog::debug("tick {} superseded by {} before its inputs arrived", pending_->tick, msg.tick);
  pending_ = msg;
  pending_since_ = clock_.now();
  tryCompute(false);
}

void LegAgentNode::onBody(const body_state_t& msg) {
  ++received_;
  std::string why;
  auto body = toBodyMotion(msg, why);
  if (!body) return reject(channels_.bodyState().channel, why);
  body_.add(msg.tick, *body, clock_.now());
  world_lockstep_ = msg.lockstep;
  if (pending_) tryCompute(false);
}

void LegAgentNode::onSupervisor(const supervisor_command_t& msg) {
  ++received_;
  std::string why;
  auto reference = toSupervisorReference(msg, why);
  if (!reference) return reject(channels_.supervisorCommand().channel, why);
  supervisor_.add(msg.tick, *reference, clock_.now());
  if (pending_) tryCompute(false);
}

void LegAgentNode::onCoordination(int slot, LegId sender, const leg_coordination_t& msg) {
  ++received_;
  std::string why;
  auto signal = toCoordinationSignal(msg, sender, why);
  if (!signal) return reject(channels_.legCoordination(sender).channel, why);
  others_[std::size_t(slot)].add(msg.tick, *signal, clock_.now());
  if (pending_) tryCompute(false);
}

void LegAgentNode::onOtherStatus(int slot, const process_status_t& msg) {
  ++received_;
  if (msg.state >= 1 && msg.state <= 3) others_[std::size_t(slot)].heard(clock_.now());
}

void LegAgentNode::resetForRestartedWorld() {
  spdlog::info("the world restarted (tick went back from {}): starting over", last_tick_);
  controller_ = initial_controller_;
  body_.clear();
  supervisor_.clear();
  for (auto& n : others_) n.clear();
  previous_utime_.reset();
  last_command_.reset();
  last_coordination_.reset();
  last_tick_ = -1;
}

bool LegAgentNode::tryCompute(bool give_up_waiting) {
  if (!pending_) return false;
  const TimePoint now = clock_.now();
  const int64_t k = pending_->tick;
  const BodyMotion* body = body_.atOrBefore(k);
  // A real-time world (BODY_STATE.lockstep false) does not wait, so a lost body state is not
  // waited for either: the newest one is nearly as good.
  const bool body_ready = body && (body_.newestTick() >= k || !world_lockstep_);
  // What a live tick-tagged sender computed for k-1 must be there; silent senders are not
  // waited for. An agent that itself skipped tick k-1 does not wait either: its neighbours
  // likely skipped it too, and waiting for each other would stall them all until the input
  // timeout. In real time this waiting also brakes the neighbours of an agent that died
  // until it is declared silent and the supervisor stops the walk (without it, they walked
  // on beside a frozen leg and the robot fell in the kill -9 test).
  const bool contiguous = last_tick_ == k - 1;
  auto previousTickReady = [&](const auto& history, Duration timeout) {
    if (k == 0 || !contiguous || !history.live(now, timeout)) return true;
    return history.newestTick() >= k - 1;
  };
  const Duration neighbour_timeout = fromSeconds(timing_.neighbour_timeout);
  const Duration supervisor_timeout = fromSeconds(timing_.supervisor_timeout);
  // A free-running supervisor (tick -1: no world clock to follow) is never waited for.
  const bool supervisor_free_running = !supervisor_.empty() && supervisor_.newestTick() < 0;
  bool ready = body_ready && (supervisor_free_running || previousTickReady(supervisor_, supervisor_timeout));
  // The legs that are not neighbours only until this leg is calibrated (their feet are
  // its reference: the first tick or two).
  const int waited_for = controller_.calibrated() ? kNeighbourSlots : static_cast<int>(others_.size());
  for (int slot = 0; slot < waited_for; ++slot)
    ready = ready && previousTickReady(others_[std::size_t(slot)], neighbour_timeout);
  if (!ready && !give_up_waiting) return false;

  LegInputs in;
  std::string why;
  in.sensors = *toLegSensors(*pending_, leg_, why);
  if (body) in.body = *body;
  if (supervisor_.live(now, supervisor_timeout))
    if (const SupervisorReference* s = supervisor_.atOrBefore(std::max<int64_t>(k - 1, -1))) in.supervisor = *s;
  std::optional<CoordinationSignal>* slots[3] = {&in.neighbours.rostral, &in.neighbours.caudal,
                                                 &in.neighbours.contralateral};
  bool* silent[3] = {&in.neighbours.rostral_silent, &in.neighbours.caudal_silent,
                     &in.neighbours.contralateral_silent};
  for (int slot = 0; slot < kNeighbourSlots; ++slot) {
    if (others_[std::size_t(slot)].live(now, neighbour_timeout)) {
      if (const CoordinationSignal* c = others_[std::size_t(slot)].atOrBefore(k - 1)) *slots[slot] = *c;
    } else {
      // Silent after it walked: its leg may be in the air. One only announced (status) has
      // not moved its leg, and status alone comes at about the timeout: counting such a
      // neighbour made the first ticks of a lockstep run depend on wall-clock timing.
      *silent[slot] = !others_[std::size_t(slot)].empty();
    }
  }
  if (!controller_.calibrated())
    for (const auto& other : others_)
      if (other.live(now, neighbour_timeout))
        if (const CoordinationSignal* c = other.atOrBefore(k - 1); c && c->ground_contact)
          in.other_feet_on_ground.push_back(c->foot);
  in.dt = (previous_utime_ && pending_->utime > *previous_utime_) ? (pending_->utime - *previous_utime_) * 1e-6 : 0.01;

  const LegOutputs out = controller_.step(in);
  last_coordination_ = toCoordinationMessage(out.coordination, k, pending_->utime, ++heartbeat_);
  last_command_ = toLegCommand(out, leg_, k, pending_->utime);
  // Coordination first: a neighbour computing tick k+1 needs it before the world moves on.
  bus_.publish(channels_.legCoordination(leg_), *last_coordination_);
  bus_.publish(channels_.legCommand(leg_), *last_command_);
  last_state_ = out.state;
  previous_utime_ = pending_->utime;
  last_tick_ = k;
  ++ticks_computed_;
  pending_.reset();
  return true;
}

void LegAgentNode::poll() {
  const TimePoint now = clock_.now();
  if (pending_ && now - pending_since_ >= fromSeconds(timing_.input_timeout)) {
    spdlog::debug("tick {}: inputs incomplete after {} s, acting on what is there", pending_->tick,
                  timing_.input_timeout);
    tryCompute(true);
  }
  const Duration period = last_tick_ < 0 ? std::chrono::milliseconds(500) : std::chrono::seconds(1);
  if (!status_sent_ || now - last_status_ >= period) publishStatus(now);
}

void LegAgentNode::publishStatus(TimePoint now) {
  ProcessStatus s;
  const bool have_supervisor = supervisor_.live(now, fromSeconds(timing_.supervisor_timeout));
  const Duration neighbour_timeout = fromSeconds(timing_.neighbour_timeout);
  std::string silent;
  for (int slot = 0; slot < kNeighbourSlots; ++slot)
    if (other_legs_[std::size_t(slot)] && !others_[std::size_t(slot)].live(now, neighbour_timeout))
      silent += (silent.empty() ? "" : " ") + std::string(name(*other_legs_[std::size_t(slot)]));
  if (last_tick_ < 0)
    s.state = have_supervisor ? StatusState::Ready : StatusState::Starting;
  else
    s.state = silent.empty() && have_supervisor ? StatusState::Running : StatusState::Degraded;
  s.tick = last_tick_;
  const double elapsed = status_sent_ ? seconds(now - last_status_) : 0.0;
  s.rate_hz = elapsed > 0 ? (ticks_computed_ - ticks_at_last_status_) / elapsed : 0.0;
  s.messages_received = received_;
  s.messages_dropped = static_cast<int64_t>(dropped());
  s.controller_state = static_cast<int8_t>(last_state_);
  s.detail = std::string(last_state_ == LegState::Swing ? "swing" : last_state_ == LegState::Stance ? "stance" : "standing") +
             ", PEP shift " + std::to_string(controller_.lastPepShift().total()) + " m" +
             (have_supervisor ? "" : ", no supervisor") + (silent.empty() ? "" : ", silent: " + silent);
  publishProcessStatus(bus_, channels_, process_name_, s, wallClockUtime());
  last_status_ = now;
  ticks_at_last_status_ = ticks_computed_;
  status_sent_ = true;
}

}  // namespace walknet
