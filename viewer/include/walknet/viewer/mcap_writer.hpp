#pragma once
// An MCAP file (mcap.dev's format, version 0) of the view's channels: JSON messages with a
// JSON Schema each, the format Foxglove, Lichtblick and Rerun read. Indexed, so that a
// reader can seek by time, and uncompressed:
//   magic | Header | Schema and Channel records as they come, Chunk records of messages
//   (each followed by a MessageIndex per channel) | DataEnd |
//   summary: Schema, Channel, Statistics, ChunkIndex records | SummaryOffset records |
//   Footer | magic
// Every record: opcode (uint8), content length (uint64), content; little-endian; strings
// and byte arrays with a uint32 length, maps and arrays with a uint32 byte length. No CRCs
// (0: not computed).

#include <cstdint>
#include <map>
#include <ostream>
#include <string>
#include <vector>

#include "walknet/viewer/channel_sink.hpp"

namespace walknet::viewer {

class McapWriter final : public ChannelSink {
 public:
  // A chunk is closed when its messages reach this many bytes.
  static constexpr std::size_t kChunkBytes = 1u << 20;

  // Writes the magic and the header to `out`, which must outlive the writer.
  explicit McapWriter(std::ostream& out);
  // Writes the last chunk, DataEnd, the summary, Footer and the closing magic (once; the
  // destructor calls it).
  void finish();
  ~McapWriter() override;
  McapWriter(const McapWriter&) = delete;
  McapWriter& operator=(const McapWriter&) = delete;

  ChannelId addChannel(ChannelSpec spec) override;
  bool wanted(ChannelId) const override { return true; }
  void publish(ChannelId channel, std::uint64_t log_time_ns, const std::string& json) override;

  std::uint64_t messages() const { return messages_; }

 private:
  struct ChunkIndex {
    std::uint64_t start_time, end_time, offset, length, index_length, records_size;
    std::map<std::uint16_t, std::uint64_t> index_offsets;
  };
  // Writes a record to the file and returns the offset it starts at.
  std::uint64_t record(std::uint8_t opcode, const std::string& content);
  void closeChunk();

  std::ostream& out_;
  std::uint64_t written_ = 0;
  std::map<std::string, std::uint16_t> schema_ids_;  // by name and schema text
  std::vector<std::string> schema_records_, channel_records_;  // their contents, again in the summary
  std::map<ChannelId, std::uint32_t> sequence_;
  std::map<ChannelId, std::uint64_t> counts_;
  ChannelId next_channel_ = 1;
  // The open chunk: its records, and per channel (log time, offset in the records).
  std::string chunk_;
  std::map<std::uint16_t, std::vector<std::pair<std::uint64_t, std::uint64_t>>> chunk_index_;
  std::uint64_t chunk_start_ = 0, chunk_end_ = 0;
  std::vector<ChunkIndex> chunks_;
  std::uint64_t messages_ = 0, first_time_ = 0, last_time_ = 0;
  bool finished_ = false;
};

}  // namespace walknet::viewer
