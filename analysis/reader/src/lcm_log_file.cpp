#include "walknet/analysis/lcm_log_file.hpp"

#include <algorithm>

namespace walknet::analysis {
namespace {

constexpr std::size_t kChunk = 64 * 1024;

void put32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) out.push_back(static_cast<std::uint8_t>(v >> shift));
}
void put64(std::vector<std::uint8_t>& out, std::uint64_t v) {
  for (int shift = 56; shift >= 0; shift -= 8) out.push_back(static_cast<std::uint8_t>(v >> shift));
}

bool printable(const std::uint8_t* p, std::size_t n) {
  return std::all_of(p, p + n, [](std::uint8_t c) { return c >= 0x20 && c <= 0x7E; });
}

}  // namespace

std::string describe(const LcmLogDamage& d) {
  std::string out;
  auto add = [&](const std::string& s) { out += (out.empty() ? "" : ", ") + s; };
  if (d.rejected_events > 0) add(std::to_string(d.rejected_events) + " events rejected (impossible lengths or channel)");
  if (d.skipped_bytes > 0) add(std::to_string(d.skipped_bytes) + " bytes skipped");
  if (d.truncated) add("the last event cut off by the end of the file");
  return out;
}

LcmLogReader::LcmLogReader(std::istream& in, LcmLogLimits limits) : in_(in), limits_(limits) {}

bool LcmLogReader::ensure(std::size_t n) {
  if (available() >= n) return true;
  if (eof_) return false;
  if (pos_ > 0) {  // keep only what is still to be read
    buf_.erase(buf_.begin(), buf_.begin() + static_cast<std::ptrdiff_t>(pos_));
    pos_ = 0;
  }
  while (buf_.size() < n && !eof_) {
    const std::size_t want = std::max(kChunk, n - buf_.size());
    const std::size_t old = buf_.size();
    buf_.resize(old + want);
    in_.read(reinterpret_cast<char*>(buf_.data() + old), static_cast<std::streamsize>(want));
    const auto got = static_cast<std::size_t>(std::max<std::streamsize>(in_.gcount(), 0));
    buf_.resize(old + got);
    if (got < want) eof_ = true;  // end of the input, or a read error: both end the log
  }
  return buf_.size() >= n;
}

std::uint32_t LcmLogReader::u32(std::size_t at) const {
  const std::uint8_t* p = buf_.data() + pos_ + at;
  return (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) | p[3];
}

std::uint64_t LcmLogReader::u64(std::size_t at) const {
  return (std::uint64_t{u32(at)} << 32) | u32(at + 4);
}

bool LcmLogReader::next(LcmLogEvent& event) {
  for (;;) {
    // Resynchronise on the sync word, one byte at a time as LCM does.
    if (!ensure(4)) {
      damage_.skipped_bytes += available();  // a few trailing bytes: no event can start here
      pos_ = buf_.size();
      return false;
    }
    if (!syncAt(0)) {
      ++pos_;
      ++damage_.skipped_bytes;
      continue;
    }
    if (!ensure(kLcmLogHeaderBytes)) {
      damage_.truncated = true;
      damage_.skipped_bytes += available();
      pos_ = buf_.size();
      return false;
    }
    const auto channel_len = static_cast<std::int32_t>(u32(20));
    const auto data_len = static_cast<std::int32_t>(u32(24));
    if (channel_len <= 0 || static_cast<std::size_t>(channel_len) > limits_.max_channel_bytes || data_len < 0 ||
        static_cast<std::size_t>(data_len) > limits_.max_data_bytes) {
      // Not an event: look for the next sync word after this one (it cannot overlap itself).
      ++damage_.rejected_events;
      damage_.skipped_bytes += 4;
      pos_ += 4;
      continue;
    }
    const std::size_t channel_at = kLcmLogHeaderBytes;
    const std::size_t data_at = channel_at + static_cast<std::size_t>(channel_len);
    const std::size_t total = data_at + static_cast<std::size_t>(data_len);
    if (!ensure(total)) {
      // The end of the file inside the event. A sync word in what is there means the
      // lengths lied and more events follow: read on from there.
      std::size_t inner = 4;
      while (inner + 4 <= available() && !syncAt(inner)) ++inner;
      if (inner + 4 <= available()) {
        ++damage_.rejected_events;
        damage_.skipped_bytes += inner;
        pos_ += inner;
        continue;
      }
      damage_.truncated = true;
      damage_.skipped_bytes += available();
      pos_ = buf_.size();
      return false;
    }
    if (!printable(buf_.data() + pos_ + channel_at, static_cast<std::size_t>(channel_len))) {
      ++damage_.rejected_events;
      damage_.skipped_bytes += 4;
      pos_ += 4;
      continue;
    }
    // A real event is followed by the next sync word or by the end of the file. When it
    // is not, and a sync word lies inside its data, its length swallowed the next event.
    const bool end_follows = !ensure(total + 4);  // fewer than 4 bytes after it: the end (or a torn tail)
    if (!end_follows && !syncAt(total)) {
      std::size_t inner = 4;
      while (inner + 4 <= total && !syncAt(inner)) ++inner;
      if (inner + 4 <= total) {
        ++damage_.rejected_events;
        damage_.skipped_bytes += inner;
        pos_ += inner;
        continue;
      }
    }
    event.event_number = static_cast<std::int64_t>(u64(4));
    event.timestamp_us = static_cast<std::int64_t>(u64(12));
    const auto* base = buf_.data() + pos_;
    event.channel.assign(reinterpret_cast<const char*>(base + channel_at), static_cast<std::size_t>(channel_len));
    event.data.assign(base + data_at, base + total);
    pos_ += total;
    ++events_;
    return true;
  }
}

std::vector<std::uint8_t> encodeLcmLogEvent(const LcmLogEvent& event) {
  std::vector<std::uint8_t> out;
  out.reserve(kLcmLogHeaderBytes + event.channel.size() + event.data.size());
  put32(out, kLcmLogSync);
  put64(out, static_cast<std::uint64_t>(event.event_number));
  put64(out, static_cast<std::uint64_t>(event.timestamp_us));
  put32(out, static_cast<std::uint32_t>(event.channel.size()));
  put32(out, static_cast<std::uint32_t>(event.data.size()));
  out.insert(out.end(), event.channel.begin(), event.channel.end());
  out.insert(out.end(), event.data.begin(), event.data.end());
  return out;
}

}  // namespace walknet::analysis
