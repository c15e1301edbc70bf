#pragma once
// Converters from the lcm-gen message types to the analyser's plain structs. No LCM
// library here (the generated types are plain structs); tested with hand-built messages.

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>

#include "walknet/analysis/run_record.hpp"
#include "walknet/body_state_t.hpp"
#include "walknet/leg_command_t.hpp"
#include "walknet/leg_sensor_t.hpp"
#include "walknet/legs.hpp"
#include "walknet/supervisor_command_t.hpp"

namespace walknet::analysis {

BodySample toBodySample(const body_state_t& msg);
LegSensorSample toLegSensorSample(const leg_sensor_t& msg);
// Empty if the state is not 0 (stance), 1 (swing) or 2 (standing).
std::optional<LegCommandSample> toLegCommandSample(const leg_command_t& msg);
// A command answering a world tick (tick >= 0) applies from that tick; a free-running
// one (tick = -1) from the last body tick logged before it, `last_body_tick`.
SupervisorSample toSupervisorSample(const supervisor_command_t& msg, std::int64_t last_body_tick);

// A BODY_STATE as the tick latency recorder (tick_latency.hpp) takes it.
struct TickEvent {
  std::int64_t tick = 0;
  // When the next tick is due in real time; none in lockstep (the world waits).
  std::optional<std::chrono::nanoseconds> period;
};
// The tick of a body state; in real time (lockstep false) with its period: 1/rate_hz when
// rate_hz > 0, else the world's step between `previous` and this body state (utime per
// tick; a real-time world steps at that rate unless told another), none without an earlier
// tick to compare. Empty, with the reason in `why`, for a tick below 0.
std::optional<TickEvent> toTickEvent(const body_state_t& msg, const std::optional<body_state_t>& previous,
                                     double rate_hz, std::string& why);
// The tick a command on LEG_COMMAND_<channel_leg> answers. Empty, with the reason in `why`,
// if its leg field names another leg or its tick is below 0.
std::optional<std::int64_t> toCommandTick(LegId channel_leg, const leg_command_t& msg, std::string& why);

}  // namespace walknet::analysis
