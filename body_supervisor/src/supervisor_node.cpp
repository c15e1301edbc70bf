#include "walknet/body_supervisor/supervisor_node.hpp"

#include <spdlog/spdlog.h>

#include <cmath>

#include "walknet/message_bus/process_status.hpp"

namespace walknet {
namespace {
// A world silent for this long is gone: fall back to the own clock.
constexpr auto kWorldTimeout = std::chrono::milliseconds(500);
}  // namespace

SupervisorNode::SupervisorNode(MessageBus& bus, const Clock& clock, const Channels& channels, SetpointProfile profile,
                               double free_running_rate_hz, HealthPolicy health_policy)
    : bus_(bus),
      clock_(clock),
      channels_(channels),
      profile_(std::move(profile)),
      period_(fromSeconds(1.0 / free_running_rate_hz)),
      health_(health_policy) {
  body_subscription_ = bus_.subscribe<body_state_t>(channels_.bodyState(), [this](const body_state_t& m) { onBody(m); });
  health_subscriptions_.push_back(
      bus_.subscribe<process_status_t>(channels_.anyStatus(), [this](const process_status_t& m) { onStatus(m); }));
  for (LegId leg : kAllLegs)
    health_subscriptions_.push_back(bus_.subscribe<leg_coordination_t>(
        channels_.legCoordination(leg), [this, leg](const leg_coordination_t& m) { onCoordination(leg, m); }));
}

void SupervisorNode::onStatus(const process_status_t& msg) {
  static const std::string kAgentPrefix = "leg_agent_";
  if (msg.source.rfind(kAgentPrefix, 0) != 0) return;  // other processes' status is not the agents' health
  const auto leg = parseLeg(msg.source.substr(kAgentPrefix.size()));
  const std::string channel = channels_.status(msg.source).channel;
  if (!leg) return bus_.drops().drop(channel, "unknown leg agent '" + msg.source + "'");
  if (!statusStateFrom(msg.state)) return bus_.drops().drop(channel, "state " + std::to_string(msg.state) + " is not 0..5");
  health_.onStatus(*leg, msg.state, msg.controller_state, std::isfinite(msg.rate_hz) ? msg.rate_hz : 0.0,
                   seconds(clock_.now().time_since_epoch()));
}

void SupervisorNode::onCoordination(LegId leg, const leg_coordination_t& msg) {
  const std::string& channel = channels_.legCoordination(leg).channel;
  if (msg.leg != index(leg)) return bus_.drops().drop(channel, "leg field " + std::to_string(msg.leg) + " on another leg's channel");
  if (msg.tick < 0) return bus_.drops().drop(channel, "negative tick");
  health_.onCoordination(leg, msg.tick, seconds(clock_.now().time_since_epoch()));
}

void SupervisorNode::checkHealth() {
  for (const HealthEvent& e : health_.evaluate(seconds(clock_.now().time_since_epoch()))) {
    fault_t f{};
    f.utime = wallClockUtime();
    f.source = "body_supervisor";
    f.leg = static_cast<int8_t>(e.leg ? index(*e.leg) : -1);
    f.joint = -1;
    f.code = static_cast<int16_t>(e.code);
    f.severity = static_cast<int8_t>(e.severity);
    f.active = e.active;
    f.reason = e.reason;
    bus_.publish(channels_.fault(), f);
    ++faults_published_;
    if (e.active)
      spdlog::warn("fault {} raised: {}", e.code, e.reason);
    else
      spdlog::info("fault {} cleared: {}", e.code, e.reason);
  }
}

void SupervisorNode::onBody(const body_state_t& msg) {
  if (msg.utime < 0) {
    bus_.drops().drop(channels_.bodyState().channel, "negative utime");
    return;
  }
  world_heard_ = true;
  last_world_ = clock_.now();
  last_world_time_ = msg.utime * 1e-6;
  health_.onWorldTick(msg.tick, seconds(last_world_.time_since_epoch()));
  checkHealth();
  publish(last_world_time_, msg.tick, msg.utime);
}

void SupervisorNode::publish(double profile_time, int64_t tick, int64_t utime) {
  const Setpoint& s = profile_.at(profile_time);
  supervisor_command_t c{};
  c.utime = utime;
  c.seq = ++seq_;
  c.tick = tick;
  c.walking_on = s.walking_on && !health_.report().policy_tripped;
  c.v_ref = s.v_ref;
  c.yaw_rate_ref = s.yaw_rate_ref;
  bus_.publish(channels_.supervisorCommand(), c);
  last_sent_ = clock_.now();
}

double SupervisorNode::profileTime(TimePoint now, bool world_alive) const {
  if (!world_heard_) return 0.0;
  return world_alive ? last_world_time_ : last_world_time_ + seconds(now - last_world_);
}

void SupervisorNode::poll() {
  const TimePoint now = clock_.now();
  const bool world_alive = world_heard_ && now - last_world_ < kWorldTimeout;
  if (!world_alive) health_.onWorldSilent();
  checkHealth();
  if (!world_alive && now - last_sent_ >= period_)
    publish(profileTime(now, world_alive), -1, wallClockUtime());
  if (now - last_status_ >= std::chrono::seconds(1)) {
    ProcessStatus st;
    st.state = health_.report().policy_tripped ? StatusState::Degraded : StatusState::Running;
    st.messages_dropped = static_cast<int64_t>(bus_.drops().total());
    const Setpoint& s = profile_.at(profileTime(now, world_alive));
    // Health first: it is what an operator looks for, and what the launcher's view shows.
    st.detail = health_.summary() + "; walking_on " +
                (s.walking_on && !health_.report().policy_tripped ? "true" : "false") + ", v_ref " +
                std::to_string(s.v_ref) + " m/s, yaw_rate_ref " + std::to_string(s.yaw_rate_ref) + " rad/s, " +
                (world_alive ? "following the world clock" : "free-running");
    publishProcessStatus(bus_, channels_, "body_supervisor", st, wallClockUtime());
    spdlog::info("{}", st.detail);
    last_status_ = now;
  }
}

}  // namespace walknet
