#include "walknet/body_supervisor/health_monitor.hpp"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include "walknet/message_bus/status_state.hpp"

namespace walknet {
namespace {
constexpr double kRateWindow = 1.0;  // seconds of coordination messages the answer rate counts

const char* stateName(int state) {
  const auto named = statusStateFrom(state);
  return named ? toString(*named) : "no status";
}
}  // namespace

HealthMonitor::HealthMonitor(HealthPolicy policy) : policy_(policy) {
  if (policy_.min_legs < 0 || policy_.min_legs > kLegCount)
    throw std::invalid_argument("health policy: min_legs must be 0..6 (0 disables), got " +
                                std::to_string(policy_.min_legs));
  if (!(policy_.heartbeat_timeout > 0))
    throw std::invalid_argument("health policy: heartbeat_timeout must be a positive number of seconds");
  if (policy_.max_tick_lag < 1) throw std::invalid_argument("health policy: max_tick_lag must be at least 1 tick");
}

void HealthMonitor::onStatus(LegId leg, int state, int controller_state, double rate_hz, double now_s) {
  Track& t = tracks_[index(leg)];
  t.heard = true;
  t.last_heard_s = now_s;
  t.state = state;
  t.controller_state = controller_state;
  t.reported_rate_hz = rate_hz;
}

void HealthMonitor::onCoordination(LegId leg, int64_t tick, double now_s) {
  Track& t = tracks_[index(leg)];
  t.heard = true;
  t.last_heard_s = now_s;
  t.last_tick = std::max(t.last_tick, tick);
  t.answer_times_s.push_back(now_s);
}

void HealthMonitor::onWorldTick(int64_t tick, double /*now_s*/) {
  // A restarted world: the old run's ticks say nothing. The last tick is kept while the
  // world is silent, so a stalled world that goes on is not mistaken for a new one.
  if (last_world_tick_ && tick < *last_world_tick_)
    for (Track& t : tracks_) t.last_tick = -1;
  last_world_tick_ = tick;
  world_running_ = true;
}

void HealthMonitor::onWorldSilent() { world_running_ = false; }

std::vector<HealthEvent> HealthMonitor::evaluate(double now_s) {
  std::vector<HealthEvent> events;
  report_.answering = 0;
  for (LegId leg : kAllLegs) {
    Track& t = tracks_[index(leg)];
    auto& times = t.answer_times_s;
    times.erase(times.begin(), std::find_if(times.begin(), times.end(), [&](double s) { return s > now_s - kRateWindow; }));
    AgentHealth& a = report_.legs[index(leg)];
    a.heard = t.heard;
    a.state = t.state;
    a.controller_state = t.controller_state;
    a.last_tick = t.last_tick;
    a.reported_rate_hz = t.reported_rate_hz;
    a.answer_rate_hz = static_cast<double>(times.size()) / kRateWindow;
    a.silent_for_s = t.heard ? now_s - t.last_heard_s : -1.0;
    const bool alive = t.heard && now_s - t.last_heard_s <= policy_.heartbeat_timeout;
    const bool keeps_up = !world_running_ || *last_world_tick_ - t.last_tick <= policy_.max_tick_lag;
    a.answering = alive && keeps_up;
    if (a.answering) ++report_.answering;

    // A leg that never answered is reported once a world runs without it; before that, an
    // agent that has not started yet is no fault.
    const bool should_raise = !a.answering && (t.was_answering || world_running_);
    if (should_raise && !raised_leg_[index(leg)]) {
      std::string why = !t.heard ? "never heard"
                        : !alive ? "silent for " + std::to_string(now_s - t.last_heard_s) + " s"
                                 : std::to_string(*last_world_tick_ - t.last_tick) + " ticks behind the world";
      events.push_back({kFaultLegNotAnswering, leg, true, 1,
                        "leg_agent_" + std::string(name(leg)) + " is not answering: " + why});
      raised_leg_[index(leg)] = true;
    } else if (a.answering && raised_leg_[index(leg)]) {
      events.push_back({kFaultLegNotAnswering, leg, false, 1,
                        "leg_agent_" + std::string(name(leg)) + " answers again"});
      raised_leg_[index(leg)] = false;
    }
    t.was_answering = t.was_answering || a.answering;
  }
  report_.policy_tripped = report_.answering < policy_.min_legs;
  ever_satisfied_ = ever_satisfied_ || !report_.policy_tripped;
  if (report_.policy_tripped && !raised_policy_ && (ever_satisfied_ || world_running_)) {
    events.push_back({kFaultTooFewLegs, std::nullopt, true, 3,
                      std::to_string(report_.answering) + " of 6 legs answer, fewer than " +
                          std::to_string(policy_.min_legs) + ": walking stopped"});
    raised_policy_ = true;
  } else if (!report_.policy_tripped && raised_policy_) {
    events.push_back({kFaultTooFewLegs, std::nullopt, false, 3,
                      std::to_string(report_.answering) + " of 6 legs answer again: walking allowed"});
    raised_policy_ = false;
  }
  return events;
}

std::string HealthMonitor::summary() const {
  std::string s = "legs " + std::to_string(report_.answering) + "/6 answering (min " +
                  std::to_string(policy_.min_legs) + (report_.policy_tripped ? ", TRIPPED: standing)" : ")");
  for (LegId leg : kAllLegs) {
    const AgentHealth& a = report_.legs[index(leg)];
    char rate[32];
    std::snprintf(rate, sizeof rate, "%.0f Hz", a.answer_rate_hz);
    s += std::string(leg == LegId::L1 ? ": " : ", ") + std::string(name(leg)) + " " +
         (!a.heard ? "never heard" : !a.answering ? std::string("NOT ANSWERING (") + stateName(a.state) + ")"
                                                  : std::string(stateName(a.state)) + " " + rate);
  }
  return s;
}

}  // namespace walknet
