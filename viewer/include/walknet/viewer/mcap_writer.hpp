#pragma once
// An MCAP file (mcap.dev's format, version 0) of the view's channels: JSON messages with a
// JSON Schema each, which Foxglove, Lichtblick and Rerun open. Written as a stream, without
// chunks, compression or a summary section (readers read it from the start):
//   magic | Header | Schema, Channel and Message records in the order they come | DataEnd |
//   Footer | magic
// Every record: opcode (uint8), content length (uint64), content; little-endian; strings
// and byte arrays with a uint32 length. Schemas and channels are written before their
// first use.

#include <cstdint>
#include <map>
#include <ostream>
#include <string>

#include "walknet/viewer/channel_sink.hpp"

namespace walknet::viewer {

class McapWriter final : public ChannelSink {
 public:
  // Writes the magic and the header to `out`, which must outlive the writer.
  explicit McapWriter(std::ostream& out);
  // Writes DataEnd, Footer and the closing magic (once; the destructor calls it).
  void finish();
  ~McapWriter() override;
  McapWriter(const McapWriter&) = delete;
  McapWriter& operator=(const McapWriter&) = delete;

  ChannelId addChannel(ChannelSpec spec) override;
  bool wanted(ChannelId) const override { return true; }
  void publish(ChannelId channel, std::uint64_t log_time_ns, const std::string& json) override;

  std::uint64_t messages() const { return messages_; }

 private:
  void record(std::uint8_t opcode, const std::string& content);

  std::ostream& out_;
  std::map<std::string, std::uint16_t> schemas_;  // by name and schema text
  std::map<ChannelId, std::uint32_t> sequence_;
  ChannelId next_channel_ = 1;
  std::uint64_t messages_ = 0;
  bool finished_ = false;
};

}  // namespace walknet::viewer
