#pragma once
// The world process without its main(): wires a World (the kinematic one of sim_kinematic,
// the physical one of sim_mujoco) to a MessageBus.
// Publishes BODY_STATE then the six LEG_SENSOR_<leg> for every tick, consumes
// LEG_COMMAND_<leg>, in one of two modes (docs/simulator.md, "Tick protocol"):
//  - realtime: one step every 1/rate s of the injected clock; a leg whose command for the
//    last published tick has not arrived keeps its joints still for that step;
//  - lockstep: the next step starts as soon as all six commands for this tick arrived,
//    so a run is as fast as the agents allow and the same scenario gives the same log.

#include <array>
#include <cstdint>
#include <functional>
#include <string>

#include "walknet/clock.hpp"
#include "walknet/message_bus/message_bus.hpp"
#include "walknet/message_bus/topics.hpp"
#include "walknet/sim_kinematic/world.hpp"

namespace walknet {

enum class SimMode { Realtime, Lockstep };

struct SimNodeOptions {
  SimMode mode = SimMode::Realtime;
  double duration = 0.0;         // simulated seconds to run; 0 = until stopped
  double rate_hz = 0.0;          // realtime step rate; 0 = 1 / world dt
  int wait_for_agents = 6;       // lockstep: legs that must announce themselves before tick 0
  double command_timeout = 1.0;  // lockstep: a leg silent this long is treated as absent [s]
  double republish_after = 0.2;  // lockstep: re-send a tick whose commands are incomplete [s]
  // realtime: a stance leg whose command is missing keeps moving with its last command for
  // up to this many ticks (lost packets on a lossy network); 0 = joints still at once.
  int hold_stance_ticks = 0;
  double status_period = 1.0;    // status message and stderr line [s of the clock]
  bool print_status = true;      // the once-a-second line on stderr
  std::function<std::int64_t()> wall_utime = wallClockUtime;  // stamps the status messages
  std::string process_name = "sim_kinematic";  // of its STATUS messages and summary line
};

struct SimNodeStats {
  std::int64_t ticks = 0;               // world steps taken
  std::uint64_t commands_used = 0;      // commands that drove a step
  std::uint64_t commands_missing = 0;   // leg-steps without a command (late, absent, e-stop)
  std::uint64_t stale_commands = 0;     // commands for another tick, ignored
  std::uint64_t duplicate_commands = 0; // second command of a leg for one tick, ignored
  std::uint64_t rejected_commands = 0;  // wrong leg id or non-finite velocities: dropped
  std::uint64_t republished_ticks = 0;  // lockstep re-sends
  std::uint64_t absent_leg_ticks = 0;   // lockstep: leg-steps a silent leg was not waited for
  std::uint64_t realtime_overruns = 0;  // realtime: steps that started late by a whole period
  std::uint64_t held_commands = 0;      // realtime: leg-steps driven by a stance leg's last command
  std::uint64_t messages_received = 0;
};

class SimNode {
 public:
  SimNode(MessageBus& bus, const Clock& clock, World& world, const Channels& channels,
          SimNodeOptions options);

  // Runs until options.duration is reached or `stop()` returns true; prints a summary.
  void run(const std::function<bool()>& stop);

  // Lockstep, before tick 0: waits until `wait_for_agents` legs have said they are ready
  // (StatusState Ready or Running on STATUS_leg_agent_<leg>). False if stopped first.
  bool waitForAgents(const std::function<bool()>& stop);
  // Publishes the current tick: body state first, then the six leg sensors.
  void publishTick();
  // True when every leg that is not absent has answered the current tick. A leg that has
  // not answered command_timeout after the tick was first published becomes absent: it is
  // not waited for until it sends a command again.
  bool commandsComplete();
  // Steps the world with the commands received for the current tick (missing => still).
  void stepWorld();

  const SimNodeStats& stats() const { return stats_; }
  std::string statusLine() const;
  std::string summaryLine() const;
  int readyAgents() const;

 private:
  void onCommand(LegId leg, const leg_command_t& msg);
  void onStatus(const process_status_t& msg);
  void maybeReportStatus(bool force = false);
  bool durationReached() const;
  double simRate() const;

  MessageBus& bus_;
  const Clock& clock_;
  World& world_;
  Channels channels_;
  SimNodeOptions options_;

  std::array<LegCommandInput, kLegCount> commands_{};
  std::array<bool, kLegCount> answered_{};
  std::array<LegCommandInput, kLegCount> last_stance_command_{};  // valid only while the leg is in stance
  std::array<int, kLegCount> held_for_{};
  std::array<bool, kLegCount> ready_{};
  std::array<bool, kLegCount> absent_{};
  std::int64_t published_tick_ = -1;
  TimePoint tick_published_{};  // first publication of the current tick
  bool emergency_stop_ = false;
  bool waiting_for_agents_ = false;

  TimePoint started_{};
  TimePoint last_status_{};
  std::int64_t ticks_at_last_status_ = 0;
  double tick_rate_ = 0.0;
  SimNodeStats stats_;
  std::vector<Subscription> subscriptions_;
};

}  // namespace walknet
