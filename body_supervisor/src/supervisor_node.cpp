#include "walknet/body_supervisor/supervisor_node.hpp"

#include <cmath>

namespace walknet {
namespace {
// A world silent for this long is gone: fall back to the own clock.
constexpr auto kWorldTimeout = std::chrono::milliseconds(500);
}  // namespace

SupervisorNode::SupervisorNode(MessageBus& bus, const Clock& clock, const Channels& channels, SetpointProfile profile,
                               double free_running_rate_hz)
    : bus_(bus),
      clock_(clock),
      channels_(channels),
      profile_(std::move(profile)),
      period_(fromSeconds(1.0 / free_running_rate_hz)),
      started_(clock.now()) {
  body_subscription_ = bus_.subscribe<body_state_t>(channels_.bodyState(), [this](const body_state_t& m) { onBody(m); });
}

void SupervisorNode::onBody(const body_state_t& msg) {
  if (msg.utime < 0) {
    bus_.drops().drop(channels_.bodyState().channel, "negative utime");
    return;
  }
  world_heard_ = true;
  last_world_ = clock_.now();
  last_world_time_ = msg.utime * 1e-6;
  publish(last_world_time_, msg.tick, msg.utime);
}

void SupervisorNode::publish(double profile_time, int64_t tick, int64_t utime) {
  const Setpoint& s = profile_.at(profile_time);
  supervisor_command_t c{};
  c.utime = utime;
  c.seq = ++seq_;
  c.tick = tick;
  c.walking_on = s.walking_on;
  c.v_ref = s.v_ref;
  c.yaw_rate_ref = s.yaw_rate_ref;
  bus_.publish(channels_.supervisorCommand(), c);
  last_sent_ = clock_.now();
}

void SupervisorNode::poll() {
  const TimePoint now = clock_.now();
  const bool world_alive = world_heard_ && now - last_world_ < kWorldTimeout;
  if (!world_alive && now - last_sent_ >= period_) publish(seconds(now - started_), -1, wallClockUtime());
  if (now - last_status_ >= std::chrono::seconds(1)) {
    process_status_t st{};
    st.utime = wallClockUtime();
    st.source = "body_supervisor";
    st.state = 2;
    st.tick = -1;
    st.messages_dropped = static_cast<int64_t>(bus_.drops().total());
    st.controller_state = -1;
    const Setpoint& s = profile_.at(world_alive ? last_world_time_ : seconds(now - started_));
    st.detail = std::string(world_alive ? "following the world clock" : "free-running") +
                ", walking_on " + (s.walking_on ? "true" : "false") + ", v_ref " + std::to_string(s.v_ref) +
                " m/s, yaw_rate_ref " + std::to_string(s.yaw_rate_ref) + " rad/s";
    bus_.publish(channels_.status("body_supervisor"), st);
    last_status_ = now;
  }
}

}  // namespace walknet
