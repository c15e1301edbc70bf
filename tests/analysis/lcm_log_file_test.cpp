// LcmLogReader on hand-made byte streams: the LCM log format, its limits, resynchronising
// on the sync word, and damage reported as counts (never a crash, never an allocation
// the file asks for).
#include <gtest/gtest.h>

#include <sstream>

#include "walknet/analysis/lcm_log_file.hpp"

namespace walknet::analysis {
namespace {

using Bytes = std::vector<std::uint8_t>;

LcmLogEvent event(std::int64_t n, const std::string& channel, std::size_t data_bytes, std::uint8_t fill = 0x11) {
  LcmLogEvent e;
  e.event_number = n;
  e.timestamp_us = 1'700'000'000'000'000 + n;
  e.channel = channel;
  e.data.assign(data_bytes, fill);
  return e;
}

void append(Bytes& out, const Bytes& more) { out.insert(out.end(), more.begin(), more.end()); }
void append(Bytes& out, const LcmLogEvent& e) { append(out, encodeLcmLogEvent(e)); }

// A header with the given lengths (as the file says them, not as they are).
Bytes header(std::int32_t channel_len, std::int32_t data_len) {
  LcmLogEvent e = event(99, "", 0);
  Bytes out = encodeLcmLogEvent(e);
  for (int i = 0; i < 4; ++i) {
    out[20 + i] = static_cast<std::uint8_t>(static_cast<std::uint32_t>(channel_len) >> (24 - 8 * i));
    out[24 + i] = static_cast<std::uint8_t>(static_cast<std::uint32_t>(data_len) >> (24 - 8 * i));
  }
  return out;
}

struct ReadResult {
  std::vector<LcmLogEvent> events;
  LcmLogDamage damage;
};

ReadResult readAll(const Bytes& bytes, LcmLogLimits limits = {}) {
  std::istringstream in(std::string(bytes.begin(), bytes.end()));
  LcmLogReader reader(in, limits);
  ReadResult r;
  LcmLogEvent e;
  while (reader.next(e)) r.events.push_back(e);
  EXPECT_EQ(reader.events(), r.events.size());
  r.damage = reader.damage();
  return r;
}

std::vector<std::string> channels(const ReadResult& r) {
  std::vector<std::string> out;
  for (const auto& e : r.events) out.push_back(e.channel);
  return out;
}

TEST(LcmLogReader, ReadsEventsAsWritten) {
  Bytes bytes;
  append(bytes, event(0, "BODY_STATE", 93, 0xAB));
  append(bytes, event(1, "LEG_SENSOR_L1", 0));
  append(bytes, event(2, std::string(63, 'C'), 1000));
  const ReadResult r = readAll(bytes);
  ASSERT_EQ(r.events.size(), 3u);
  EXPECT_FALSE(r.damage.any()) << describe(r.damage);
  EXPECT_EQ(r.events[0].event_number, 0);
  EXPECT_EQ(r.events[0].timestamp_us, 1'700'000'000'000'000);
  EXPECT_EQ(r.events[0].channel, "BODY_STATE");
  EXPECT_EQ(r.events[0].data, Bytes(93, 0xAB));
  EXPECT_TRUE(r.events[1].data.empty());
  EXPECT_EQ(r.events[2].channel.size(), 63u);
  EXPECT_EQ(describe(r.damage), "");
}

TEST(LcmLogReader, EmptyInputHasNoEventsAndNoDamage) {
  const ReadResult r = readAll({});
  EXPECT_TRUE(r.events.empty());
  EXPECT_FALSE(r.damage.any());
}

TEST(LcmLogReader, ACutOffTailIsCountedNotFatal) {
  Bytes whole;
  append(whole, event(0, "A", 10));
  append(whole, event(1, "B", 10));
  const std::size_t one = encodeLcmLogEvent(event(0, "A", 10)).size();
  // Cut inside the second event's header, channel and data.
  for (std::size_t cut : {one + 2, one + 10, one + kLcmLogHeaderBytes, one + kLcmLogHeaderBytes + 1, whole.size() - 1}) {
    const Bytes bytes(whole.begin(), whole.begin() + static_cast<std::ptrdiff_t>(cut));
    const ReadResult r = readAll(bytes);
    ASSERT_EQ(r.events.size(), 1u) << "cut at " << cut;
    EXPECT_EQ(r.damage.skipped_bytes, cut - one) << "cut at " << cut;
    EXPECT_EQ(r.damage.truncated, cut - one >= 4) << "cut at " << cut;
    EXPECT_EQ(r.damage.rejected_events, 0u);
  }
}

TEST(LcmLogReader, GarbageBetweenEventsIsSkipped) {
  Bytes bytes = {1, 2, 3, 0xED, 0xA1, 0xDA};  // before the first event too
  append(bytes, event(0, "A", 10));
  append(bytes, Bytes(500, 0x55));
  append(bytes, event(1, "B", 10));
  append(bytes, Bytes{0xED, 0xA1, 0xDA, 0x00});
  append(bytes, event(2, "C", 10));
  const ReadResult r = readAll(bytes);
  EXPECT_EQ(channels(r), (std::vector<std::string>{"A", "B", "C"}));
  EXPECT_EQ(r.damage.skipped_bytes, 6u + 500u + 4u);
  EXPECT_EQ(r.damage.rejected_events, 0u);
  EXPECT_FALSE(r.damage.truncated);
}

TEST(LcmLogReader, ImpossibleLengthsAreRejectedAndReadingGoesOn) {
  for (const auto& [channel_len, data_len] : std::vector<std::pair<std::int32_t, std::int32_t>>{
           {0, 10}, {-1, 10}, {64, 10}, {999, 10}, {1000, 10}, {0x7FFFFFFF, 10}, {5, -1}, {5, INT32_MIN}}) {
    Bytes bytes;
    append(bytes, event(0, "A", 10));
    append(bytes, header(channel_len, data_len));
    append(bytes, event(1, "B", 10));
    const ReadResult r = readAll(bytes);
    EXPECT_EQ(channels(r), (std::vector<std::string>{"A", "B"})) << channel_len << " " << data_len;
    EXPECT_EQ(r.damage.rejected_events, 1u) << channel_len << " " << data_len;
    EXPECT_EQ(r.damage.skipped_bytes, kLcmLogHeaderBytes) << channel_len << " " << data_len;
  }
}

TEST(LcmLogReader, AHugeDataLengthAllocatesNothingAndIsRejected) {
  // LCM 1.3.1 allocates datalen + 1 bytes: 2^31 - 1 overflows and it reads into NULL.
  for (std::int32_t data_len : {0x7FFFFFFF, 0x40000000, (1 << 20) + 1}) {
    Bytes bytes;
    append(bytes, event(0, "A", 10));
    append(bytes, header(1, data_len));
    bytes.push_back('X');
    append(bytes, event(1, "B", 10));
    const ReadResult r = readAll(bytes);
    EXPECT_EQ(channels(r), (std::vector<std::string>{"A", "B"})) << data_len;
    EXPECT_EQ(r.damage.rejected_events, 1u);
  }
  // The limit is the reader's.
  Bytes bytes;
  append(bytes, event(0, "A", 200));
  EXPECT_EQ(readAll(bytes, LcmLogLimits{63, 199}).events.size(), 0u);
  EXPECT_EQ(readAll(bytes, LcmLogLimits{63, 200}).events.size(), 1u);
}

TEST(LcmLogReader, ADataLengthThatSwallowsTheNextEventsIsRejected) {
  Bytes bytes;
  append(bytes, event(0, "A", 10));
  Bytes liar = encodeLcmLogEvent(event(1, "L", 0));
  liar[24] = 0x00, liar[25] = 0x00, liar[26] = 0x01, liar[27] = 0x00;  // 256 bytes of data claimed
  append(bytes, liar);
  append(bytes, event(2, "B", 10));
  append(bytes, event(3, "C", 10));
  append(bytes, Bytes(300, 0x00));  // enough bytes after it that the end of the file is not inside it
  append(bytes, event(4, "D", 10));
  const ReadResult r = readAll(bytes);
  EXPECT_EQ(channels(r), (std::vector<std::string>{"A", "B", "C", "D"}));
  EXPECT_EQ(r.damage.rejected_events, 1u);
  EXPECT_EQ(r.damage.skipped_bytes, liar.size() + 300);

  // ... also when the claimed data runs past the end of the file.
  Bytes tail;
  append(tail, event(0, "A", 10));
  append(tail, liar);
  append(tail, event(2, "B", 10));
  const ReadResult t = readAll(tail);
  EXPECT_EQ(channels(t), (std::vector<std::string>{"A", "B"}));
  EXPECT_EQ(t.damage.rejected_events, 1u);
  EXPECT_FALSE(t.damage.truncated);
}

TEST(LcmLogReader, AnEventFollowedByGarbageIsKept) {
  Bytes bytes;
  append(bytes, event(0, "A", 10));
  append(bytes, Bytes(7, 0x42));
  append(bytes, event(1, "B", 10));
  const ReadResult r = readAll(bytes);
  EXPECT_EQ(channels(r), (std::vector<std::string>{"A", "B"}));
  EXPECT_EQ(r.damage.skipped_bytes, 7u);
}

TEST(LcmLogReader, ChannelsArePrintableAscii) {
  for (const std::string& bad : {std::string("A\nB"), std::string("A\0B", 3), std::string("\x1b[2J"), std::string("\xC3\xA9")}) {
    Bytes bytes;
    append(bytes, event(0, bad, 4));
    append(bytes, event(1, "OK", 4));
    const ReadResult r = readAll(bytes);
    EXPECT_EQ(channels(r), (std::vector<std::string>{"OK"}));
    EXPECT_EQ(r.damage.rejected_events, 1u);
  }
}

TEST(LcmLogReader, AStreamOfSyncWordsEndsCleanly) {
  Bytes bytes;
  for (int i = 0; i < 1000; ++i) append(bytes, Bytes{0xED, 0xA1, 0xDA, 0x01});
  const ReadResult r = readAll(bytes);
  EXPECT_TRUE(r.events.empty());
  EXPECT_EQ(r.damage.skipped_bytes, bytes.size());
}

}  // namespace
}  // namespace walknet::analysis
