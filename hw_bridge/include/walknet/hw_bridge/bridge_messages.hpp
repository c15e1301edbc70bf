#pragma once
// Converters between the lcm message types and the bridge core's structs: the only place
// where hw_bridge sees message types (besides its main).

#include <optional>
#include <string>

#include "walknet/body_state_t.hpp"
#include "walknet/fault_t.hpp"
#include "walknet/hw_bridge/hardware_bridge.hpp"
#include "walknet/leg_command_t.hpp"
#include "walknet/leg_sensor_t.hpp"
#include "walknet/lifecycle_command_t.hpp"

namespace walknet {

// A leg command for `leg`, or std::nullopt with `why` set (wrong leg, non-finite velocity).
std::optional<LegVelocityCommand> legCommandFrom(const leg_command_t& msg, LegId leg, std::string& why);
// The transition a lifecycle message asks for, or std::nullopt with `why` set.
std::optional<LifecycleTransition> transitionFrom(const lifecycle_command_t& msg, std::string& why);

leg_sensor_t toMessage(LegId leg, const LegSensorState& sensor, std::int64_t tick, std::int64_t utime);
// `rest_height`: below it the body counts as lying on the ground [m].
body_state_t toMessage(const OdometryEstimate& body, std::int64_t tick, std::int64_t utime, double rest_height);
fault_t toMessage(const BridgeFault& fault, std::int64_t utime, const std::string& source);

}  // namespace walknet
