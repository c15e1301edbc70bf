#pragma once
// The states of process_status_t.state by name (header only, no bus: the pure cores that
// read a status, such as the supervisor's health monitor, use it too).

#include <cstdint>
#include <optional>

namespace walknet {

// The numbers are the wire values (lcmtypes/process_status_t.lcm).
enum class StatusState : std::int8_t {
  Starting = 0,  // not ready yet (a leg agent that has not heard the supervisor)
  Ready = 1,     // listening, before its first tick (a lockstep world starts on it)
  Running = 2,
  Degraded = 3,  // running, but something is wrong (fallen, e-stop, a silent neighbour, a leg not commanded)
  Fault = 4,     // stopped by a fault (the hardware bridge's e-stop)
  Stopping = 5,
};

// "starting" ... "stopping".
inline const char* toString(StatusState state) {
  switch (state) {
    case StatusState::Starting: return "starting";
    case StatusState::Ready: return "ready";
    case StatusState::Running: return "running";
    case StatusState::Degraded: return "degraded";
    case StatusState::Fault: return "fault";
    case StatusState::Stopping: return "stopping";
  }
  return "?";
}

// The state a received number names; none for a number outside 0..5.
inline std::optional<StatusState> statusStateFrom(int wire) {
  if (wire < static_cast<int>(StatusState::Starting) || wire > static_cast<int>(StatusState::Stopping))
    return std::nullopt;
  return static_cast<StatusState>(wire);
}

// Ready or running: a process that answers the next tick.
inline bool readyOrRunning(StatusState state) { return state == StatusState::Ready || state == StatusState::Running; }

}  // namespace walknet
