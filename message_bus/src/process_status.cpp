#include "walknet/message_bus/process_status.hpp"

#include "walknet/message_bus/wire_check.hpp"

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
  // The wire carries at most kMaxStringBytes per string, and a receiver drops a longer one
  // as malformed: a long line is cut (at a character's start) rather than lost.
  msg.detail = status.detail;
  if (msg.detail.size() > kMaxStringBytes) {
    std::size_t cut = kMaxStringBytes - 3;
    while (cut > 0 && (static_cast<unsigned char>(msg.detail[cut]) & 0xC0) == 0x80) --cut;
    msg.detail = msg.detail.substr(0, cut) + "...";
  }
  bus.publish(channels.status(source), msg);
}

}  // namespace walknet
