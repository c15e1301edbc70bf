#pragma once
// Watches the six leg agents and decides whether the robot may walk. Pure: it is told what
// was heard and when (monotonic seconds), and answers which agents are alive, what state
// they report, at which rate they answer the world, and whether the policy "stop walking
// when fewer than N legs answer" trips. The supervisor node feeds it from STATUS_leg_agent_*
// and LEG_COORD_* and turns its events into fault_t messages (docs/operations.md).
//
// A leg answers when
//  - its process is alive: a status or coordination message arrived within
//    heartbeat_timeout (wall time; agents send status at 1 Hz, so one lost packet is
//    tolerated), and
//  - while a world is running, its newest LEG_COORD is at most max_tick_lag ticks behind
//    the world's tick. Counting in ticks, not wall time, keeps a lockstep world (which waits
//    for the agents) from ever tripping the policy because the machine was slow.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "walknet/legs.hpp"

namespace walknet {

struct HealthPolicy {
  int min_legs = 6;                // fewer answering legs than this: walking_on false; 0 disables
  double heartbeat_timeout = 2.5;  // no status nor coordination for this long: the agent is gone [s]
  int max_tick_lag = 50;           // a leg this many ticks behind a running world is not answering [ticks]
};

// Fault codes of the supervisor (docs/channels.md, docs/operations.md).
inline constexpr int kFaultLegNotAnswering = 701;  // one leg agent is silent or behind the world
inline constexpr int kFaultTooFewLegs = 702;       // the policy tripped: walking stopped

struct AgentHealth {
  bool heard = false;          // anything from this agent since the supervisor started
  bool answering = false;      // see the header comment
  int state = -1;              // process_status_t.state last reported, -1 none
  int controller_state = -1;   // 0 stance, 1 swing, 2 standing, -1 none
  int64_t last_tick = -1;      // newest tick of its coordination messages in this world run
  double answer_rate_hz = 0;   // coordination messages per wall second over the last second
  double reported_rate_hz = 0; // the rate the agent itself reported in its status
  double silent_for_s = -1;    // since the last message of any kind, -1 never heard
};

struct HealthReport {
  std::array<AgentHealth, kLegCount> legs{};
  int answering = 0;
  bool policy_tripped = false;  // fewer than min_legs answer
};

// A change worth a fault_t: raised (active) or cleared.
struct HealthEvent {
  int code = 0;
  std::optional<LegId> leg;  // empty: the whole robot
  bool active = false;
  int severity = 0;          // fault_t.severity: 1 warning, 3 robot made safe
  std::string reason;
};

class HealthMonitor {
 public:
  explicit HealthMonitor(HealthPolicy policy);

  // A STATUS_leg_agent_<leg> message.
  void onStatus(LegId leg, int state, int controller_state, double rate_hz, double now_s);
  // A LEG_COORD_<leg> message computed for `tick`.
  void onCoordination(LegId leg, int64_t tick, double now_s);
  // A BODY_STATE of `tick`: a world is running. A tick going back means the world
  // restarted; the agents' ticks of the old run no longer count.
  void onWorldTick(int64_t tick, double now_s);
  // No world heard for a while: only liveness counts, not ticks.
  void onWorldSilent();

  // Re-evaluates at `now_s`; returns the faults raised or cleared since the last call.
  std::vector<HealthEvent> evaluate(double now_s);
  const HealthReport& report() const { return report_; }
  const HealthPolicy& policy() const { return policy_; }
  // One line for the status message and the log: "legs 5/6 answering (min 6): L1 running 100 Hz, ..."
  std::string summary() const;

 private:
  struct Track {
    bool heard = false;
    double last_heard_s = 0;
    int state = -1;
    int controller_state = -1;
    double reported_rate_hz = 0;
    int64_t last_tick = -1;
    std::vector<double> answer_times_s;  // arrivals of coordination messages in the last second
    bool was_answering = false;
  };

  HealthPolicy policy_;
  std::array<Track, kLegCount> tracks_{};
  std::optional<int64_t> last_world_tick_;
  bool world_running_ = false;
  std::array<bool, kLegCount> raised_leg_{};  // a 701 for this leg is active
  bool raised_policy_ = false;                // the 702 is active
  bool ever_satisfied_ = false;               // the policy was met once since start
  HealthReport report_;
};

}  // namespace walknet
