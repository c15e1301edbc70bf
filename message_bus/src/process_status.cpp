#include "walknet/message_bus/process_status.hpp"

namespace walknet {

void publishProcessStatus(MessageBus& bus, const Channels& channels, const std::string& source,
                          const ProcessStatus& status, std::int64_t utime) {
  process_status_t msg{};
  msg.utime = utime;
  msg.source = source;
  msg.state = static_cast<std::int8_t>(status.state);
  msg.tick = status.tick;
  msg.rate_hz = status.rate_hz;
  msg.messages_received = status.messages_received;
  msg.messages_dropped = status.messages_dropped;
  msg.controller_state = status.controller_state;
  msg.detail = status.detail;
  bus.publish(channels.status(source), msg);
}

}  // namespace walknet
