#pragma once
// Converters between the world's domain structs and the LCM message types: the only
// place where sim_kinematic's core meets lcm-gen types (no transport here).

#include <cstdint>

#include "walknet/body_state_t.hpp"
#include "walknet/leg_command_t.hpp"
#include "walknet/leg_sensor_t.hpp"
#include "walknet/legs.hpp"
#include "walknet/sim_kinematic/kinematic_world.hpp"

namespace walknet {

// Simulated time of a tick [us]: tick * dt, rounded, so that it never drifts.
std::int64_t simUtime(std::int64_t tick, double dt);

body_state_t toBodyStateMessage(const BodyOutput& body, std::int64_t tick, std::int64_t utime);
leg_sensor_t toLegSensorMessage(const LegOutput& leg, LegId id, std::int64_t tick, std::int64_t utime);

// A command with non-finite velocities comes back invalid (joints still).
LegCommandInput fromLegCommandMessage(const leg_command_t& msg);

}  // namespace walknet
