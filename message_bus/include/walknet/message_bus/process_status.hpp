#pragma once
// What every process says about itself on STATUS_<source>, about once a second
// (process_status_t, docs/channels.md), and the one way to publish it.

#include <cstdint>
#include <string>

#include "walknet/message_bus/message_bus.hpp"
#include "walknet/message_bus/status_state.hpp"
#include "walknet/message_bus/topics.hpp"

namespace walknet {

struct ProcessStatus {
  StatusState state = StatusState::Running;
  std::int64_t tick = -1;             // last world tick handled, -1 before the first
  double rate_hz = 0.0;               // ticks (or messages) handled per second
  std::int64_t messages_received = 0;
  std::int64_t messages_dropped = 0;
  std::int8_t controller_state = -1;  // leg agents: 0 stance, 1 swing, 2 standing; others -1
  std::string detail;                 // one human-readable line
};

// Publishes `status` of process `source` on STATUS_<source>, stamped `utime` (wall clock [us]).
void publishProcessStatus(MessageBus& bus, const Channels& channels, const std::string& source,
                          const ProcessStatus& status, std::int64_t utime);

}  // namespace walknet
