#include "walknet/message_bus/message_auth.hpp"

#include <sodium.h>
#include <sys/stat.h>

#include <cctype>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "walknet/clock.hpp"

namespace walknet {
namespace {

constexpr std::uint8_t kTrailerMagic[4] = {'W', 'N', 'A', '1'};
constexpr std::size_t kHeaderBytes = 24;  // sender id, counter, send time
constexpr std::size_t kMacBytes = 16;
constexpr std::uint64_t kWindow = 64;

void initSodium() {
  if (sodium_init() < 0) throw std::runtime_error("libsodium could not initialise (no random source?)");
}

void putBigEndian64(std::uint8_t* p, std::uint64_t v) {
  for (int i = 7; i >= 0; --i, v >>= 8) p[i] = static_cast<std::uint8_t>(v);
}
std::uint64_t getBigEndian64(const std::uint8_t* p) {
  std::uint64_t v = 0;
  for (int i = 0; i < 8; ++i) v = (v << 8) | p[i];
  return v;
}

std::string hex(const std::uint8_t* data, std::size_t n) {
  std::string out(2 * n + 1, '\0');
  sodium_bin2hex(out.data(), out.size(), data, n);
  out.pop_back();
  return out;
}

}  // namespace

AuthKey loadAuthKey(const std::string& path) {
  initSodium();
  struct stat st{};
  if (stat(path.c_str(), &st) != 0) throw std::runtime_error("key file " + path + ": cannot be read (does it exist?)");
  if ((st.st_mode & 077) != 0)
    throw std::runtime_error("key file " + path + ": readable by group or others; run chmod 600 " + path);
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  if (!in) throw std::runtime_error("key file " + path + ": cannot be read");
  std::string digits;
  for (char c : text.str()) {
    if (std::isspace(static_cast<unsigned char>(c))) continue;
    if (!std::isxdigit(static_cast<unsigned char>(c)) || digits.size() == 64)
      throw std::runtime_error("key file " + path + ": expected 64 hexadecimal digits (make one with walknet_keygen)");
    digits += c;
  }
  if (digits.size() != 64)
    throw std::runtime_error("key file " + path + ": expected 64 hexadecimal digits, found " +
                             std::to_string(digits.size()) + " (make one with walknet_keygen)");
  AuthKey key{};
  std::size_t written = 0;
  sodium_hex2bin(key.data(), key.size(), digits.data(), digits.size(), nullptr, &written, nullptr);
  sodium_memzero(digits.data(), digits.size());
  return key;
}

std::string newAuthKeyHex() {
  initSodium();
  AuthKey key{};
  randombytes_buf(key.data(), key.size());
  std::string out = hex(key.data(), key.size());
  sodium_memzero(key.data(), key.size());
  return out;
}

std::string keyId(const AuthKey& key) {
  std::uint8_t digest[4];
  static const char kContext[] = "walknet key id";
  crypto_generichash(digest, sizeof digest, reinterpret_cast<const unsigned char*>(kContext), sizeof kContext - 1,
                     key.data(), key.size());
  return hex(digest, sizeof digest);
}

std::size_t sizeWithoutTrailer(const std::uint8_t* data, std::size_t size) {
  if (size >= kAuthTrailerBytes && std::memcmp(data + size - 4, kTrailerMagic, 4) == 0) return size - kAuthTrailerBytes;
  return size;
}

MessageAuthenticator::MessageAuthenticator(const AuthKey& key, WallClock wall_clock)
    : key_(key), key_id_(keyId(key)), wall_clock_(wall_clock ? std::move(wall_clock) : WallClock(wallClockUtime)) {
  initSodium();
  randombytes_buf(sender_id_.data(), sender_id_.size());
}

void MessageAuthenticator::mac(std::string_view channel, const std::uint8_t* data, std::size_t payload_size,
                               const std::uint8_t* header, std::uint8_t* out) const {
  crypto_generichash_state state;
  crypto_generichash_init(&state, key_.data(), key_.size(), kMacBytes);
  const auto channel_size = static_cast<std::uint8_t>(channel.size());
  crypto_generichash_update(&state, &channel_size, 1);
  crypto_generichash_update(&state, reinterpret_cast<const unsigned char*>(channel.data()), channel.size());
  crypto_generichash_update(&state, data, payload_size);
  crypto_generichash_update(&state, header, kHeaderBytes);
  crypto_generichash_final(&state, out, kMacBytes);
}

void MessageAuthenticator::sign(std::string_view channel, std::vector<std::uint8_t>& message) {
  const std::size_t payload_size = message.size();
  message.resize(payload_size + kAuthTrailerBytes);
  std::uint8_t* trailer = message.data() + payload_size;
  std::memcpy(trailer, sender_id_.data(), 8);
  putBigEndian64(trailer + 8, ++counter_);
  putBigEndian64(trailer + 16, static_cast<std::uint64_t>(wall_clock_()));
  mac(channel, message.data(), payload_size, trailer, trailer + kHeaderBytes);
  std::memcpy(trailer + kHeaderBytes + kMacBytes, kTrailerMagic, 4);
}

std::optional<std::size_t> MessageAuthenticator::authentic(std::string_view channel, const std::uint8_t* data,
                                                           std::size_t size, std::string& why) const {
  if (size < kAuthTrailerBytes || std::memcmp(data + size - 4, kTrailerMagic, 4) != 0) {
    why = "not signed (this deployment authenticates every message: give the sender the key)";
    return std::nullopt;
  }
  const std::size_t payload_size = size - kAuthTrailerBytes;
  const std::uint8_t* trailer = data + payload_size;
  std::uint8_t expected[kMacBytes];
  mac(channel, data, payload_size, trailer, expected);
  if (sodium_memcmp(expected, trailer + kHeaderBytes, kMacBytes) != 0) {
    why = "authentication failed (forged, altered, another key, or sent on another channel)";
    return std::nullopt;
  }
  return payload_size;
}

std::optional<std::size_t> MessageAuthenticator::verify(std::string_view channel, const std::uint8_t* data,
                                                        std::size_t size, std::string& why) {
  const auto payload_size = authentic(channel, data, size, why);
  if (!payload_size) return std::nullopt;
  const std::uint8_t* trailer = data + *payload_size;
  const auto sent = static_cast<std::int64_t>(getBigEndian64(trailer + 16));
  const std::int64_t offset = wall_clock_() - sent;
  if (offset > kMaxClockOffsetUs || offset < -kMaxClockOffsetUs) {
    why = "stamped " + std::to_string(offset / 1000) +
          " ms from this host's clock: a replay, or clocks out of step (synchronise them, e.g. chrony)";
    return std::nullopt;
  }
  const std::uint64_t sender = getBigEndian64(trailer);
  const std::uint64_t counter = getBigEndian64(trailer + 8);
  auto it = senders_.find(sender);
  if (it == senders_.end()) {
    if (senders_.size() >= kMaxSenders) {
      auto oldest = senders_.begin();
      for (auto s = senders_.begin(); s != senders_.end(); ++s)
        if (s->second.last_heard < oldest->second.last_heard) oldest = s;
      senders_.erase(oldest);
    }
    it = senders_.emplace(sender, SenderWindow{counter, 1, 0}).first;
  } else {
    SenderWindow& w = it->second;
    if (counter > w.highest) {
      const std::uint64_t shift = counter - w.highest;
      w.seen = shift >= kWindow ? 1 : (w.seen << shift) | 1;
      w.highest = counter;
    } else {
      const std::uint64_t age = w.highest - counter;
      if (age >= kWindow || (w.seen >> age) & 1) {
        why = "replayed (this sender's message " + std::to_string(counter) + " was seen or is too old)";
        return std::nullopt;
      }
      w.seen |= std::uint64_t{1} << age;
    }
  }
  it->second.last_heard = ++heard_;
  return *payload_size;
}

}  // namespace walknet
