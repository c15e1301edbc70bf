#pragma once
// Converters from the lcm-gen message types to the analyser's plain structs. No LCM
// library here (the generated types are plain structs); tested with hand-built messages.

#include <cstdint>
#include <optional>

#include "walknet/analysis/run_record.hpp"
#include "walknet/body_state_t.hpp"
#include "walknet/leg_command_t.hpp"
#include "walknet/leg_sensor_t.hpp"
#include "walknet/supervisor_command_t.hpp"

namespace walknet::analysis {

BodySample toBodySample(const body_state_t& msg);
LegSensorSample toLegSensorSample(const leg_sensor_t& msg);
// Empty if the state is not 0 (stance), 1 (swing) or 2 (standing).
std::optional<LegCommandSample> toLegCommandSample(const leg_command_t& msg);
// A command answering a world tick (tick >= 0) applies from that tick; a free-running
// one (tick = -1) from the last body tick logged before it, `last_body_tick`.
SupervisorSample toSupervisorSample(const supervisor_command_t& msg, std::int64_t last_body_tick);

}  // namespace walknet::analysis
