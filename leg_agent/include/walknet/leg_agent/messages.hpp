#pragma once
// The converter between the walknet LCM types and the leg controller's structs. Incoming
// messages that are not usable (wrong leg, non-finite numbers) give std::nullopt and are
// counted as dropped by the caller.

#include <optional>
#include <string>

#include "walknet/body_state_t.hpp"
#include "walknet/leg_agent/types.hpp"
#include "walknet/leg_command_t.hpp"
#include "walknet/leg_coordination_t.hpp"
#include "walknet/leg_sensor_t.hpp"
#include "walknet/supervisor_command_t.hpp"

namespace walknet {

// `why` receives the reason when the message is rejected.
std::optional<LegSensors> toLegSensors(const leg_sensor_t& msg, LegId expected_leg, std::string& why);
std::optional<BodyMotion> toBodyMotion(const body_state_t& msg, std::string& why);
std::optional<SupervisorReference> toSupervisorReference(const supervisor_command_t& msg, std::string& why);
std::optional<CoordinationSignal> toCoordinationSignal(const leg_coordination_t& msg, LegId expected_leg,
                                                       std::string& why);

leg_command_t toLegCommand(const LegOutputs& out, LegId leg, int64_t tick, int64_t utime);
leg_coordination_t toCoordinationMessage(const CoordinationSignal& c, int64_t tick, int64_t utime, int64_t heartbeat);

}  // namespace walknet
