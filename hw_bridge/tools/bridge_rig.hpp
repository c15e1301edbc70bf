#pragma once
// hw_bridge's node in one process, for tests and the benchmark: the waits of a BridgeNode
// on a fake clock, and legs that answer every tick with set joint velocities. The cycle
// is BridgeNode's own; only the world around it is scripted.

#include <array>
#include <cstdint>
#include <functional>
#include <vector>

#include "walknet/hw_bridge/bridge_node.hpp"
#include "walknet/legs.hpp"

namespace walknet {

// Legs that answer every LEG_SENSOR_<leg> tick at once, in the handler, with a
// LEG_COMMAND_<leg> for that tick at the set joint velocities (state swing). Not Walknet.
class ConstantVelocityLegs {
 public:
  ConstantVelocityLegs(MessageBus& bus, const Channels& channels);
  void set(LegId leg, const std::array<double, 3>& velocity) { velocity_[static_cast<std::size_t>(index(leg))] = velocity; }
  void setAll(const std::array<double, 3>& velocity) { velocity_.fill(velocity); }
  // A silent leg sends nothing, as a dead agent.
  void setSilent(LegId leg, bool silent) { silent_[static_cast<std::size_t>(index(leg))] = silent; }

 private:
  MessageBus& bus_;
  Channels channels_;
  std::array<std::array<double, 3>, kLegCount> velocity_{};
  std::array<bool, kLegCount> silent_{};
  std::vector<Subscription> subscriptions_;
};

// A BridgeNode's waits on an in-process bus and a fake clock. The CAN wait lets the motors
// answer (`motors_answer`: true if any frame was answered); the message wait dispatches the
// bus's messages and then runs `meanwhile` (the other in-process nodes; true if it did
// something). The clock moves by the timeout only when a wait found nothing to do, as a
// process that sleeps until its timeout.
BridgeWaits inProcessWaits(MessageBus& bus, FakeClock& clock, std::function<bool()> motors_answer,
                           std::function<bool()> meanwhile = {});

}  // namespace walknet
