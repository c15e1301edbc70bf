#include "walknet/hw_bridge/bridge_node.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "walknet/hw_bridge/bridge_messages.hpp"
#include "walknet/hw_bridge/bus_load.hpp"
#include "walknet/message_bus/process_status.hpp"

namespace walknet {
namespace {

StatusState statusState(const HardwareBridge& bridge) {
  if (bridge.emergencyStopEngaged()) return StatusState::Fault;
  if (bridge.state() != LifecycleState::Active) return StatusState::Ready;
  for (LegId leg : kAllLegs)
    if (bridge.legMode(leg) != LegMode::Commanded) return StatusState::Degraded;
  return StatusState::Running;
}

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

// CAN cycles per tick, from the options; throws naming the option.
int cyclesPerTick(const BridgeNodeOptions& o) {
  if (o.can_rate_hz == 0.0) return 1;
  const double ratio = o.can_rate_hz / o.rate_hz;
  const double whole = std::round(ratio);
  if (!std::isfinite(ratio) || whole < 1.0 || std::abs(ratio - whole) > 1e-9 * whole)
    throw std::invalid_argument("--can-rate " + number(o.can_rate_hz) + " must be a whole multiple of --rate " +
                                number(o.rate_hz) + " (each tick is published from one CAN cycle), e.g. " +
                                number(o.rate_hz * std::max(1.0, whole)));
  if (o.lockstep && whole > 1.0)
    throw std::invalid_argument("--can-rate above --rate needs real time: in --lockstep the simulated world steps "
                                "once per state request, so a CAN cycle is a tick");
  return static_cast<int>(whole);
}

std::chrono::microseconds micros(std::chrono::nanoseconds d) {
  return std::chrono::duration_cast<std::chrono::microseconds>(d);
}

}  // namespace

BridgeNode::BridgeNode(MessageBus& bus, const Clock& clock, HardwareBridge& bridge, const Channels& channels,
                       BridgeNodeOptions options, BridgeWaits waits)
    : bus_(bus), clock_(clock), bridge_(bridge), channels_(channels), options_(std::move(options)),
      waits_(std::move(waits)), cycles_per_tick_(cyclesPerTick(options_)),
      period_(fromSeconds(1.0 / (options_.rate_hz * cycles_per_tick_))),
      reply_wait_(options_.lockstep ? fromSeconds(options_.answer_timeout)
                                    : std::min<Duration>(period_ / 5, std::chrono::milliseconds(20))),
      command_wait_(options_.lockstep ? fromSeconds(options_.answer_timeout) : period_ * 4 / 10) {
  robot_clock_.set(clock_.now());
  robot_start_ = robot_clock_.now();
  utime_start_ = options_.wall_utime();
  answered_tick_.fill(-1);
  spdlog::info("{}", bridge_.transition(LifecycleTransition::Configure, bridgeNow()).message);
  subscribe();
  if (options_.auto_activate && motorModeAllowed()) {
    const TransitionResult r = bridge_.transition(LifecycleTransition::Activate, bridgeNow());
    spdlog::info("{}", r.message);
  } else {
    spdlog::info("inactive: waiting for LIFECYCLE_COMMAND target hw_bridge transition 1 (activate)");
  }
  if (options_.lockstep)
    spdlog::info("lockstep: the robot's time advances {} s per cycle; answers and replies waited for up to {} s",
                 seconds(period_), options_.answer_timeout);
  if (cycles_per_tick_ > 1)
    spdlog::info("CAN cycle at {} Hz, a tick every {} cycles ({} Hz): one exchange per motor and CAN cycle",
                 options_.rate_hz * cycles_per_tick_, cycles_per_tick_, options_.rate_hz);
  warnIfTheBusesCannotCarryTheCycle();
  next_status_ = clock_.now() + std::chrono::seconds(1);
  traffic_at_status_ = bridge_.busTraffic();
}

// The exchanges a cycle makes (a command and its reply per motor: one per CAN cycle, or
// two per tick, the state request and the command) against the buses' bitrate.
void BridgeNode::warnIfTheBusesCannotCarryTheCycle() const {
  const double exchanges = cycles_per_tick_ > 1 ? options_.rate_hz * cycles_per_tick_ : 2.0 * options_.rate_hz;
  const double bitrate = bridge_.jointMap().settings.bus_bitrate;
  for (const BusLoad& b : busLoad(bridge_.jointMap(), exchanges, bitrate))
    if (b.load > 0.8)
      spdlog::warn("{}: {} motors at {} exchanges/s need {:.0f} kbit/s, {:.0f} % of bridge.bus_bitrate_bps {}: "
                   "frames will queue and replies come late; lower --can-rate or --rate, or put fewer motors on "
                   "each bus (docs/hardware.md, \"Bus load\")",
                   b.bus, b.motors, exchanges, b.bits_per_second / 1e3, 100.0 * b.load, number(bitrate));
}

// Motor mode obeys the network: without a key, only when the user said so.
bool BridgeNode::motorModeAllowed() const {
  if (bus_.authenticator() || options_.insecure) return true;
  spdlog::error("not entering motor mode: no message key, so anyone on the network could command the motors; "
                "give --key-file (walknet_keygen makes one) or, on a closed bench, --insecure");
  return false;
}

void BridgeNode::subscribe() {
  for (LegId leg : kAllLegs) {
    const auto topic = channels_.legCommand(leg);
    subscriptions_.push_back(bus_.subscribe<leg_command_t>(topic, [this, leg, topic](const leg_command_t& msg) {
      ++received_;
      std::string why;
      if (const auto cmd = legCommandFrom(msg, leg, why)) {
        bridge_.setLegCommand(leg, *cmd, bridgeNow());
        const auto i = static_cast<std::size_t>(index(leg));
        answered_tick_[i] = std::max(answered_tick_[i], msg.tick);
        if (spdlog::should_log(spdlog::level::debug))
          answers_seen_[i] += " " + std::to_string(msg.tick) + "@" +
                              std::to_string(std::chrono::duration_cast<std::chrono::milliseconds>(clock_.now() - published_at_).count());
      } else {
        bus_.drops().drop(topic.channel, why);
      }
    }));
  }
  subscriptions_.push_back(bus_.subscribe<emergency_stop_t>(channels_.emergencyStop(), [this](const emergency_stop_t& msg) {
    ++received_;
    // Acted on here, in the handler, not at the next cycle: the exit frames go out now.
    bridge_.emergencyStop(msg.engaged, msg.source + ": " + msg.reason, bridgeNow());
    spdlog::warn("emergency stop {} by {}: {}", msg.engaged ? "engaged" : "released", msg.source, msg.reason);
  }));
  subscriptions_.push_back(
      bus_.subscribe<lifecycle_command_t>(channels_.lifecycleCommand(), [this](const lifecycle_command_t& msg) {
        ++received_;
        if (msg.target != kProcessName) return;
        std::string why;
        const auto t = transitionFrom(msg, why);
        if (!t) {
          bus_.drops().drop(channels_.lifecycleCommand().channel, why);
          return;
        }
        if (*t == LifecycleTransition::Activate && !motorModeAllowed()) return;
        const TransitionResult r = bridge_.transition(*t, bridgeNow());
        if (r.ok)
          spdlog::info("{} ({})", r.message, msg.reason);
        else
          spdlog::warn("{}", r.message);
      }));
}

std::int64_t BridgeNode::cycleUtime() const {
  if (!options_.lockstep) return options_.wall_utime();
  return utime_start_ + std::chrono::duration_cast<std::chrono::microseconds>(robot_clock_.now() - robot_start_).count();
}

void BridgeNode::run(const std::function<bool()>& stop) {
  TimePoint next = clock_.now();
  started_ = next;
  next_status_ = next + std::chrono::seconds(1);
  while (!stop()) {
    next += period_;
    for (TimePoint now = clock_.now(); now < next; now = clock_.now()) waits_.messages(next - now);
    // Whatever arrived while waiting or while the process was descheduled, the e-stop
    // above all, is handled before the cycle: a late bridge must not send a cycle of
    // commands on top of a stop request that is already here.
    waits_.messages(Duration::zero());
    const TimePoint now = clock_.now();
    // After a stall, no burst of catch-up cycles; in lockstep none at all: the world steps
    // on state requests at least 3/4 of a period apart.
    const Duration late = std::max(Duration::zero(), now - next);
    start_late_.add(late);
    start_late_total_.add(late);
    if (options_.lockstep ? now > next : now - next > period_) next = now;
    cycle();
  }
  const Timing t = timing(start_late_total_, can_cycles_, {}, seconds(clock_.now() - started_));
  spdlog::info("{} CAN cycles, {} ticks: {}; {}", can_cycles_, tick_, t.cycles, t.buses);
  if (bridge_.state() == LifecycleState::Active)
    spdlog::info("stopping: {}", bridge_.transition(LifecycleTransition::Deactivate, bridgeNow()).message);
}

CycleOutput BridgeNode::cycle() {
  const TimePoint now = clock_.now();
  const bool fast_can = cycles_per_tick_ > 1;
  const bool tick_due = !fast_can || tickDue(now);
  ++can_cycles_;
  ++can_cycles_since_status_;
  if (options_.lockstep) robot_clock_.advance(period_);
  // 1. Ask every motor for its state now and wait for the replies (on a real bus they are
  //    back within a millisecond; at most reply_wait). A faster CAN cycle has the replies
  //    to its last commands, at most one CAN period old: asking again would double the
  //    bus load for a state a fraction of a tick fresher.
  if (!fast_can) {
    bridge_.sample(bridgeNow());
    waitForReplies(now);
  }
  // 2. Sensors and body state of now, published as tick k.
  const int replies_missing = bridge_.repliesOutstanding();
  CycleOutput out = bridge_.sense(bridgeNow());
  const std::int64_t utime = cycleUtime();
  bool all_measured = true;
  for (const auto& leg : out.legs) all_measured = all_measured && leg.measured;
  const bool publish = all_measured && tick_due;
  if (publish) {
    // With a faster CAN cycle the answers are not waited for: those to the last tick had a
    // tick's period to come.
    if (fast_can && tick_ > 0) countLateAnswers(tick_ - 1, {true, true, true, true, true, true});
    published_at_ = clock_.now();
    if (fast_can) {
      // The speed and yaw rate over the tick, not over the last CAN cycle: a joint angle's
      // protocol step (0.4 mrad) moves a foot ~40 um, ±0.04 m/s over 1 ms but ±0.004 m/s
      // over the agents' 10 ms; the agents' speed control reads it.
      if (last_tick_pose_) {
        const PlanarMotion m = planarMotion(*last_tick_pose_, out.body.pose, seconds(bridgeNow() - last_tick_at_));
        out.body.forward_speed = m.forward_speed;
        out.body.yaw_rate = m.yaw_rate;
      }
      last_tick_pose_ = out.body.pose;
      last_tick_at_ = bridgeNow();
    }
    body_state_t body = toMessage(out.body, tick_, utime, options_.rest_height);
    body.lockstep = options_.lockstep;
    bus_.publish(channels_.bodyState(), body);
    for (LegId leg : kAllLegs)
      bus_.publish(channels_.legSensor(leg), toMessage(leg, out.legs[static_cast<std::size_t>(index(leg))], tick_, utime));
  }
  for (const auto& f : out.faults) {
    bus_.publish(channels_.fault(), toMessage(f, options_.wall_utime(), kProcessName));  // operator events: wall time
    if (f.active)
      spdlog::warn("fault {}: {}", f.code, f.reason);
    else
      spdlog::info("cleared {}: {}", f.code, f.reason);
  }
  // 3. The agents' answers to tick k, for at most command_wait: the commands go out as soon
  //    as they are all here, so a command acts on the state it answers, not one cycle
  //    later. A leg whose answer is late keeps its previous command. (A faster CAN cycle
  //    sends each answer with the first CAN cycle after it came.)
  if (publish) {
    if (!fast_can) waitForAnswers();
    if (spdlog::should_log(spdlog::level::debug)) {
      std::string line;
      for (LegId leg : kAllLegs) {
        const auto i = static_cast<std::size_t>(index(leg));
        line += std::string(" ") + std::string(name(leg)) + "[" + answers_seen_[i] + " ]";
        answers_seen_[i].clear();
      }
      spdlog::debug("tick {} answers (tick@ms after publishing):{}; replies missing {}; L1 {:.4f} {:.4f} {:.4f} body x {:.4f}",
                    tick_, line, replies_missing, out.legs[0].angle[0], out.legs[0].angle[1], out.legs[0].angle[2],
                    out.body.pose.translation.x());
    }
    ++tick_;
    ++ticks_since_status_;
  }
  waits_.messages(Duration::zero());  // an e-stop that came meanwhile goes before the commands
  // 4. The commands.
  bridge_.actuate(bridgeNow());
  if (now >= next_status_) publishStatus(now);
  return out;
}

// A faster CAN cycle publishes a tick from the first CAN cycle at or after the tick's time
// (half a CAN period early counts: the two schedules are the same clock's), so the agents
// get their rate even when CAN cycles are late or dropped; after a stall of more than a
// tick no burst of ticks follows.
bool BridgeNode::tickDue(TimePoint now) {
  const Duration tick_period = period_ * cycles_per_tick_;
  if (!next_tick_) next_tick_ = now;
  if (now < *next_tick_ - period_ / 2) return false;
  *next_tick_ = now - *next_tick_ > tick_period ? now + tick_period : *next_tick_ + tick_period;
  return true;
}

void BridgeNode::waitForReplies(TimePoint since) {
  const TimePoint replies_due = since + reply_wait_;
  while (bridge_.repliesOutstanding() > 0 && clock_.now() < replies_due) {
    waits_.can(std::chrono::milliseconds(1));
    bridge_.readReplies(bridgeNow());
  }
}

void BridgeNode::waitForAnswers() {
  const TimePoint commands_due = clock_.now() + command_wait_;
  // In lockstep an agent that missed the previous tick altogether (dead, or not started) is
  // not waited for, or a killed agent would stretch every cycle to the timeout; one that
  // answers again is waited for again.
  std::array<bool, kLegCount> waited;
  for (std::size_t i = 0; i < kLegCount; ++i) waited[i] = !options_.lockstep || answered_tick_[i] >= tick_ - 1;
  auto all_answered = [&] {
    for (std::size_t i = 0; i < kLegCount; ++i)
      if (waited[i] && answered_tick_[i] < tick_) return false;
    return true;
  };
  for (TimePoint t = clock_.now(); !all_answered() && t < commands_due; t = clock_.now())
    waits_.messages(std::max<Duration>(std::chrono::milliseconds(1), commands_due - t));
  countLateAnswers(tick_, waited);
}

void BridgeNode::countLateAnswers(std::int64_t tick, const std::array<bool, kLegCount>& waited) {
  bool late = false;
  for (std::size_t i = 0; i < kLegCount; ++i)
    if (answered_tick_[i] < tick) {
      ++late_by_leg_[i];
      late = late || waited[i];
    }
  if (late) ++late_ticks_;
}

BridgeNode::Timing BridgeNode::timing(const analysis::LatencyHistogram& late, std::uint64_t cycles,
                                      const std::map<std::string, BusTraffic>& since, double over) const {
  Timing t;
  if (!(over > 0.0)) return {"no time measured", ""};
  t.cycles = "CAN cycles " + number(std::round(static_cast<double>(cycles) / over)) + "/s, started late p50 " +
             std::to_string(micros(late.percentile(0.5)).count()) + " us, p99 " +
             std::to_string(micros(late.percentile(0.99)).count()) + " us, max " +
             std::to_string(micros(late.max()).count()) + " us";
  const double bitrate = bridge_.jointMap().settings.bus_bitrate;
  double busiest = -1.0;
  std::string busiest_name;
  for (const auto& [name, now] : bridge_.busTraffic()) {
    const auto before = since.find(name);
    const BusTraffic then = before == since.end() ? BusTraffic{} : before->second;
    const double load = static_cast<double>(now.bits - then.bits) / over / bitrate;
    char text[160];
    std::snprintf(text, sizeof text, "%s%s %.0f frames/s out, %.0f in, %.1f %%", t.buses.empty() ? "" : "; ",
                  name.c_str(), static_cast<double>(now.frames_sent - then.frames_sent) / over,
                  static_cast<double>(now.frames_received - then.frames_received) / over, 100.0 * load);
    t.buses += text;
    if (load > busiest) {
      busiest = load;
      busiest_name = name;
    }
  }
  t.buses += " of bridge.bus_bitrate_bps " + number(bitrate);
  if (busiest >= 0.0) {
    char text[96];
    std::snprintf(text, sizeof text, ", busiest bus %.1f %% (%s)", 100.0 * busiest, busiest_name.c_str());
    t.cycles += text;
  }
  return t;
}

void BridgeNode::publishStatus(TimePoint now) {
  ProcessStatus status;
  status.state = statusState(bridge_);
  status.tick = tick_ - 1;
  const double over = seconds(now - (next_status_ - std::chrono::seconds(1)));
  status.rate_hz = static_cast<double>(ticks_since_status_) / over;
  status.messages_received = static_cast<int64_t>(received_);
  status.messages_dropped = static_cast<int64_t>(bus_.drops().total() + bridge_.counters().rejected_commands);
  std::string by_leg;
  for (LegId leg : kAllLegs)
    by_leg += std::string(by_leg.empty() ? "" : " ") + std::string(name(leg)) + " " +
              std::to_string(late_by_leg_[static_cast<std::size_t>(index(leg))]);
  const Timing t = timing(start_late_, can_cycles_since_status_, traffic_at_status_, over);
  status.detail = bridge_.summary() + ", ticks without every answer " + std::to_string(late_ticks_) + " of " +
                  std::to_string(tick_) + " (" + by_leg + "); " + t.cycles;
  publishProcessStatus(bus_, channels_, kProcessName, status, options_.wall_utime());
  spdlog::info("{:.0f} Hz, tick {}, {}; {}", status.rate_hz, status.tick, status.detail, t.buses);
  next_status_ += std::chrono::seconds(1);
  ticks_since_status_ = 0;
  can_cycles_since_status_ = 0;
  start_late_ = {};
  traffic_at_status_ = bridge_.busTraffic();
}

}  // namespace walknet
