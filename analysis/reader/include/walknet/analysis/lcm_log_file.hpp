#pragma once
// A bounds-checked reader of the LCM log format (what lcm-logger writes), in plain C++:
// every byte of a log file is hostile. Each event is
//
//   sync word 0xEDA1DA01 (32 bit) | event number (int64) | timestamp [us] (int64) |
//   channel length (int32) | data length (int32) | channel bytes | data bytes
//
// all integers big-endian (LCM 1.3.1, lcm/eventlog.c). LCM's own reader trusts the
// lengths: it allocates whatever the data length says (a data length of 2^31 - 1
// overflows `datalen + 1` and it reads into a failed allocation) and stops reading for
// good at the first damaged event. This one
//   - accepts a channel of 1..max_channel_bytes printable ASCII characters and a data
//     length of 0..max_data_bytes; a header outside these is a rejected event;
//   - resynchronises as LCM does, byte by byte on the sync word: bytes before a sync word
//     (garbage between events) are skipped and counted;
//   - rejects an event that is not followed by a sync word or the end of the file when a
//     sync word lies inside its claimed data (a data length that would swallow the next
//     events), and reads on from that sync word; an event followed by garbage without
//     such a sync word is kept, and the garbage skipped;
//   - reports an event cut off by the end of the file (a log whose writer died) as
//     `truncated`, not as an error.
// Memory stays bounded by the limits whatever the file says.

#include <cstddef>
#include <cstdint>
#include <istream>
#include <string>
#include <vector>

namespace walknet::analysis {

inline constexpr std::uint32_t kLcmLogSync = 0xEDA1DA01u;
inline constexpr std::size_t kLcmLogHeaderBytes = 28;  // sync, event number, timestamp, two lengths

struct LcmLogLimits {
  std::size_t max_channel_bytes = 63;       // LCM_MAX_CHANNEL_NAME_LENGTH
  std::size_t max_data_bytes = 1u << 20;    // 1 MiB; no walknet message comes near it
};

struct LcmLogEvent {
  std::int64_t event_number = 0;
  std::int64_t timestamp_us = 0;  // the logger's clock
  std::string channel;
  std::vector<std::uint8_t> data;
};

// What was wrong with a log, as counts (a damaged log is read as far as it can be).
struct LcmLogDamage {
  std::uint64_t skipped_bytes = 0;    // bytes in no accepted event: garbage, rejected events, a cut-off tail
  std::uint64_t rejected_events = 0;  // sync words with a bad header, or whose data would swallow the next event
  bool truncated = false;             // the last event is cut off by the end of the file
  bool any() const { return skipped_bytes > 0 || rejected_events > 0 || truncated; }
};
// "3 events rejected, 120 bytes skipped, the last event cut off", or "" when undamaged.
std::string describe(const LcmLogDamage& damage);

class LcmLogReader {
 public:
  // Reads from `in` (a file, a string stream) as far as needed; `in` must outlive the reader.
  explicit LcmLogReader(std::istream& in, LcmLogLimits limits = {});
  // The next accepted event into `event`; false at the end of the input.
  bool next(LcmLogEvent& event);
  std::uint64_t events() const { return events_; }
  const LcmLogDamage& damage() const { return damage_; }

 private:
  // At least `n` bytes from pos_ in buf_ (reading more as needed); false if the input
  // ends first (then buf_ holds all that is left).
  bool ensure(std::size_t n);
  std::size_t available() const { return buf_.size() - pos_; }
  std::uint32_t u32(std::size_t at) const;
  std::uint64_t u64(std::size_t at) const;
  bool syncAt(std::size_t at) const { return u32(at) == kLcmLogSync; }

  std::istream& in_;
  LcmLogLimits limits_;
  std::vector<std::uint8_t> buf_;
  std::size_t pos_ = 0;
  bool eof_ = false;
  std::uint64_t events_ = 0;
  LcmLogDamage damage_;
};

// One event in the log format (big-endian, the event number as given), for writers and tests.
std::vector<std::uint8_t> encodeLcmLogEvent(const LcmLogEvent& event);

}  // namespace walknet::analysis
