#include "walknet/viewer/mcap_writer.hpp"

#include <algorithm>
#include <stdexcept>

namespace walknet::viewer {
namespace {

constexpr char kMagic[] = {'\x89', 'M', 'C', 'A', 'P', '0', '\r', '\n'};
enum Opcode : std::uint8_t {
  kHeader = 0x01, kFooter = 0x02, kSchema = 0x03, kChannel = 0x04, kMessage = 0x05, kChunk = 0x06,
  kMessageIndex = 0x07, kChunkIndex = 0x08, kStatistics = 0x0B, kSummaryOffset = 0x0E, kDataEnd = 0x0F
};

// Little-endian fields into a record's content.
struct Content {
  std::string bytes;
  template <class T>
  Content& uint(T v) {
    for (std::size_t i = 0; i < sizeof(T); ++i) bytes.push_back(static_cast<char>((v >> (8 * i)) & 0xFF));
    return *this;
  }
  Content& text(const std::string& s) {  // string and bytes alike: uint32 length, then the bytes
    uint(static_cast<std::uint32_t>(s.size()));
    bytes += s;
    return *this;
  }
};

std::string recordBytes(std::uint8_t opcode, const std::string& content) {
  Content c;
  c.uint(opcode).uint(static_cast<std::uint64_t>(content.size()));
  return c.bytes + content;
}

}  // namespace

McapWriter::McapWriter(std::ostream& out) : out_(out) {
  out_.write(kMagic, sizeof kMagic);
  written_ = sizeof kMagic;
  record(kHeader, Content().text("").text("walknet_mcap").bytes);
}

McapWriter::~McapWriter() { finish(); }

std::uint64_t McapWriter::record(std::uint8_t opcode, const std::string& content) {
  const std::uint64_t at = written_;
  const std::string bytes = recordBytes(opcode, content);
  out_.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  written_ += bytes.size();
  return at;
}

ChannelId McapWriter::addChannel(ChannelSpec spec) {
  if (next_channel_ > 0xFFFF) throw std::length_error("more than 65535 MCAP channels");
  const std::string key = spec.schema_name + '\0' + spec.schema;
  auto schema = schema_ids_.find(key);
  if (schema == schema_ids_.end()) {
    // Schema id 0 means "no schema": ids start at 1.
    const auto id = static_cast<std::uint16_t>(schema_ids_.size() + 1);
    schema = schema_ids_.emplace(key, id).first;
    schema_records_.push_back(Content().uint(id).text(spec.schema_name).text("jsonschema").text(spec.schema).bytes);
    record(kSchema, schema_records_.back());
  }
  const ChannelId id = next_channel_++;
  channel_records_.push_back(Content()
                                 .uint(static_cast<std::uint16_t>(id))
                                 .uint(schema->second)
                                 .text(spec.topic)
                                 .text("json")
                                 .uint(std::uint32_t{0})  // metadata: an empty map
                                 .bytes);
  record(kChannel, channel_records_.back());
  sequence_[id] = 0;
  return id;
}

void McapWriter::publish(ChannelId channel, std::uint64_t log_time_ns, const std::string& json) {
  auto seq = sequence_.find(channel);
  if (seq == sequence_.end()) return;
  Content c;
  c.uint(static_cast<std::uint16_t>(channel)).uint(seq->second++).uint(log_time_ns).uint(log_time_ns);
  c.bytes += json;
  if (chunk_.empty()) chunk_start_ = chunk_end_ = log_time_ns;
  chunk_start_ = std::min(chunk_start_, log_time_ns);
  chunk_end_ = std::max(chunk_end_, log_time_ns);
  chunk_index_[static_cast<std::uint16_t>(channel)].emplace_back(log_time_ns, chunk_.size());
  chunk_ += recordBytes(kMessage, c.bytes);
  first_time_ = messages_ == 0 ? log_time_ns : std::min(first_time_, log_time_ns);
  last_time_ = std::max(last_time_, log_time_ns);
  ++messages_;
  ++counts_[channel];
  if (chunk_.size() >= kChunkBytes) closeChunk();
}

void McapWriter::closeChunk() {
  if (chunk_.empty()) return;
  ChunkIndex index{chunk_start_, chunk_end_, 0, 0, 0, chunk_.size(), {}};
  Content chunk;
  chunk.uint(chunk_start_).uint(chunk_end_).uint(static_cast<std::uint64_t>(chunk_.size())).uint(std::uint32_t{0});
  chunk.text("");  // no compression
  chunk.uint(static_cast<std::uint64_t>(chunk_.size()));
  chunk.bytes += chunk_;
  index.offset = record(kChunk, chunk.bytes);
  index.length = written_ - index.offset;
  const std::uint64_t indexes_start = written_;
  for (const auto& [channel, entries] : chunk_index_) {
    Content mi;
    mi.uint(channel).uint(static_cast<std::uint32_t>(entries.size() * 16));
    for (const auto& [time, offset] : entries) mi.uint(time).uint(offset);
    index.index_offsets[channel] = record(kMessageIndex, mi.bytes);
  }
  index.index_length = written_ - indexes_start;
  chunks_.push_back(std::move(index));
  chunk_.clear();
  chunk_index_.clear();
}

void McapWriter::finish() {
  if (finished_) return;
  finished_ = true;
  closeChunk();
  record(kDataEnd, Content().uint(std::uint32_t{0}).bytes);
  // The summary: each group of one opcode, and where it is (SummaryOffset).
  std::vector<std::tuple<std::uint8_t, std::uint64_t, std::uint64_t>> groups;
  const std::uint64_t summary_start = written_;
  auto group = [&](std::uint8_t opcode, const std::vector<std::string>& contents) {
    if (contents.empty()) return;
    const std::uint64_t start = written_;
    for (const std::string& c : contents) record(opcode, c);
    groups.emplace_back(opcode, start, written_ - start);
  };
  group(kSchema, schema_records_);
  group(kChannel, channel_records_);
  Content stats;
  stats.uint(messages_).uint(static_cast<std::uint16_t>(schema_records_.size()))
      .uint(static_cast<std::uint32_t>(channel_records_.size())).uint(std::uint32_t{0}).uint(std::uint32_t{0})
      .uint(static_cast<std::uint32_t>(chunks_.size())).uint(first_time_).uint(last_time_);
  Content counts;
  for (const auto& [channel, n] : counts_) counts.uint(static_cast<std::uint16_t>(channel)).uint(n);
  stats.text(counts.bytes);
  group(kStatistics, {stats.bytes});
  std::vector<std::string> chunk_indexes;
  for (const ChunkIndex& c : chunks_) {
    Content offsets;
    for (const auto& [channel, offset] : c.index_offsets) offsets.uint(channel).uint(offset);
    Content ci;
    ci.uint(c.start_time).uint(c.end_time).uint(c.offset).uint(c.length).text(offsets.bytes).uint(c.index_length);
    ci.text("").uint(c.records_size).uint(c.records_size);  // uncompressed: both sizes the same
    chunk_indexes.push_back(ci.bytes);
  }
  group(kChunkIndex, chunk_indexes);
  const std::uint64_t offsets_start = written_;
  for (const auto& [opcode, start, length] : groups)
    record(kSummaryOffset, Content().uint(opcode).uint(start).uint(length).bytes);
  record(kFooter, Content().uint(summary_start).uint(offsets_start).uint(std::uint32_t{0}).bytes);
  out_.write(kMagic, sizeof kMagic);
  out_.flush();
}

}  // namespace walknet::viewer
