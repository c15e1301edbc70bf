#include "bridge_rig.hpp"

namespace walknet {

ConstantVelocityLegs::ConstantVelocityLegs(MessageBus& bus, const Channels& channels) : bus_(bus), channels_(channels) {
  for (LegId leg : kAllLegs)
    subscriptions_.push_back(bus_.subscribe<leg_sensor_t>(channels_.legSensor(leg), [this, leg](const leg_sensor_t& s) {
      const auto i = static_cast<std::size_t>(index(leg));
      if (silent_[i]) return;
      leg_command_t command{};
      command.utime = s.utime;
      command.tick = s.tick;
      command.leg = static_cast<int8_t>(i);
      for (std::size_t j = 0; j < 3; ++j) command.velocity[j] = velocity_[i][j];
      command.state = 1;
      bus_.publish(channels_.legCommand(leg), command);
    }));
}

BridgeWaits inProcessWaits(MessageBus& bus, FakeClock& clock, std::function<bool()> motors_answer,
                           std::function<bool()> meanwhile) {
  BridgeWaits waits;
  waits.can = [&clock, motors_answer = std::move(motors_answer)](Duration timeout) {
    if (!motors_answer()) clock.advance(timeout);
  };
  waits.messages = [&bus, &clock, meanwhile = std::move(meanwhile)](Duration timeout) {
    const bool dispatched = bus.handle(std::chrono::milliseconds(0)) > 0;
    const bool busy = meanwhile && meanwhile();
    if (!dispatched && !busy) clock.advance(timeout);
  };
  return waits;
}

}  // namespace walknet
