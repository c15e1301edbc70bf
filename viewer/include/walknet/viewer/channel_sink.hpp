#pragma once
// Where the view's converter sends its channels: the Foxglove WebSocket hub (live) or an
// MCAP file. Each channel is JSON with a JSON Schema.

#include <cstdint>
#include <string>

namespace walknet::viewer {

struct ChannelSpec {
  std::string topic;
  std::string schema_name;
  std::string schema;  // a JSON Schema, as text
  // The last message is sent to a client as soon as it subscribes (the terrain, sent once).
  bool latched = false;
};

using ChannelId = std::uint32_t;

class ChannelSink {
 public:
  virtual ~ChannelSink() = default;
  virtual ChannelId addChannel(ChannelSpec spec) = 0;
  // Whether a message published on `channel` now would go anywhere; callers encode a
  // message only then.
  virtual bool wanted(ChannelId channel) const = 0;
  // `json` at `log_time_ns` (nanoseconds since the Unix epoch). Call after wanted().
  virtual void publish(ChannelId channel, std::uint64_t log_time_ns, const std::string& json) = 0;
};

}  // namespace walknet::viewer
