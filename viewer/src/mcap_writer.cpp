#include "walknet/viewer/mcap_writer.hpp"

#include <stdexcept>

namespace walknet::viewer {
namespace {

constexpr char kMagic[] = {'\x89', 'M', 'C', 'A', 'P', '0', '\r', '\n'};
enum Opcode : std::uint8_t { kHeader = 0x01, kFooter = 0x02, kSchema = 0x03, kChannel = 0x04, kMessage = 0x05,
                             kDataEnd = 0x0F };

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

}  // namespace

McapWriter::McapWriter(std::ostream& out) : out_(out) {
  out_.write(kMagic, sizeof kMagic);
  record(kHeader, Content().text("").text("walknet_mcap").bytes);
}

McapWriter::~McapWriter() { finish(); }

void McapWriter::record(std::uint8_t opcode, const std::string& content) {
  Content head;
  head.uint(opcode).uint(static_cast<std::uint64_t>(content.size()));
  out_.write(head.bytes.data(), static_cast<std::streamsize>(head.bytes.size()));
  out_.write(content.data(), static_cast<std::streamsize>(content.size()));
}

ChannelId McapWriter::addChannel(ChannelSpec spec) {
  if (next_channel_ > 0xFFFF) throw std::length_error("more than 65535 MCAP channels");
  const std::string key = spec.schema_name + '\0' + spec.schema;
  auto schema = schemas_.find(key);
  if (schema == schemas_.end()) {
    // Schema id 0 means "no schema": ids start at 1.
    const auto id = static_cast<std::uint16_t>(schemas_.size() + 1);
    schema = schemas_.emplace(key, id).first;
    record(kSchema, Content().uint(id).text(spec.schema_name).text("jsonschema").text(spec.schema).bytes);
  }
  const ChannelId id = next_channel_++;
  record(kChannel, Content()
                       .uint(static_cast<std::uint16_t>(id))
                       .uint(schema->second)
                       .text(spec.topic)
                       .text("json")
                       .uint(std::uint32_t{0})  // metadata: an empty map
                       .bytes);
  sequence_[id] = 0;
  return id;
}

void McapWriter::publish(ChannelId channel, std::uint64_t log_time_ns, const std::string& json) {
  auto seq = sequence_.find(channel);
  if (seq == sequence_.end()) return;
  Content c;
  c.uint(static_cast<std::uint16_t>(channel)).uint(seq->second++).uint(log_time_ns).uint(log_time_ns);
  c.bytes += json;
  record(kMessage, c.bytes);
  ++messages_;
}

void McapWriter::finish() {
  if (finished_) return;
  finished_ = true;
  record(kDataEnd, Content().uint(std::uint32_t{0}).bytes);  // no CRC of the data section
  record(kFooter, Content().uint(std::uint64_t{0}).uint(std::uint64_t{0}).uint(std::uint32_t{0}).bytes);  // no summary
  out_.write(kMagic, sizeof kMagic);
  out_.flush();
}

}  // namespace walknet::viewer
