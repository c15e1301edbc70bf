#pragma once
// Publishes the supervisor's setpoints. While a world publishes BODY_STATE, the supervisor
// follows its clock: one command per world tick, tagged with that tick and computed for the
// tick's simulated time, so the profile lands on the same tick in every run. Without a world
// it publishes at a fixed rate, tagged tick -1, for the profile's time 0 until a world is
// first heard (so the command the agents see at a lockstep run's first tick does not depend
// on how long the programs took to start), and after a world went silent for the world's
// last time plus the wall time since.
// It also watches the leg agents (HealthMonitor, fed from STATUS_leg_agent_* and
// LEG_COORD_*): while fewer than policy.min_legs answer, walking_on is false, and every
// fault raised or cleared is published on FAULT.

#include <optional>

#include "walknet/body_supervisor/health_monitor.hpp"
#include "walknet/body_supervisor/setpoint_profile.hpp"
#include "walknet/clock.hpp"
#include "walknet/message_bus/message_bus.hpp"

namespace walknet {

class SupervisorNode {
 public:
  SupervisorNode(MessageBus& bus, const Clock& clock, const Channels& channels, SetpointProfile profile,
                 double free_running_rate_hz, HealthPolicy health_policy = HealthPolicy{});
  // Call after every bus.handle(): publishes on the own clock when no world is heard.
  void poll();
  int64_t published() const { return seq_; }
  const HealthMonitor& health() const { return health_; }
  int64_t faultsPublished() const { return faults_published_; }

 private:
  void onBody(const body_state_t& msg);
  void publish(double profile_time, int64_t tick, int64_t utime);
  // The profile's time: the world's while it runs; 0 before any world; after one went
  // silent, its last time plus the wall time since (see the header comment).
  double profileTime(TimePoint now, bool world_alive) const;
  void onStatus(const process_status_t& msg);
  void onCoordination(LegId leg, const leg_coordination_t& msg);
  // Re-evaluates the agents' health and publishes the faults it raised or cleared.
  void checkHealth();

  MessageBus& bus_;
  const Clock& clock_;
  Channels channels_;
  SetpointProfile profile_;
  Duration period_;
  TimePoint last_sent_{};
  TimePoint last_world_{};
  bool world_heard_ = false;
  double last_world_time_ = 0.0;
  int64_t seq_ = 0;
  TimePoint last_status_{};
  Subscription body_subscription_;
  HealthMonitor health_;
  int64_t faults_published_ = 0;
  std::vector<Subscription> health_subscriptions_;
};

}  // namespace walknet
