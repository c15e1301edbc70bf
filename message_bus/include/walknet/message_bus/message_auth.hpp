#pragma once
// Authenticated messages: who may command or inform the robot is whoever holds the
// deployment's key (docs/security.md).
//
// A signed message is the LCM payload as lcm-gen encodes it, followed by a 44-byte trailer:
//   sender id (8 random bytes, new each process start) | counter (uint64, +1 per message) |
//   send time (int64 µs since the Unix epoch) | MAC (16 bytes) | "WNA1"
// all big-endian. The MAC is keyed BLAKE2b (libsodium's crypto_generichash) over the
// channel name, the payload and the first three trailer fields, so a message is bound to
// its channel and cannot be replayed on another. LCM's decoders (C++, Java: lcm-spy, Python)
// stop at the end of their fields and never look at the trailer, and lcm-logger records it
// with the message: inspection, logging and replay into the analyser keep working.
//
// A receiver with the key accepts a message only if its MAC is right, its send time is
// within kMaxClockOffset of the receiver's clock, and its (sender, counter) pair is new:
// higher than any counter seen from that sender, or one of the last 64 below it not seen
// yet (datagrams may be reordered). A recorded or captured message replayed later, or on
// another channel, or altered in any byte, is dropped and counted.

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace walknet {

constexpr std::size_t kAuthTrailerBytes = 44;
constexpr std::int64_t kMaxClockOffsetUs = 5'000'000;

using AuthKey = std::array<std::uint8_t, 32>;

// A key file holds 64 hexadecimal digits (32 bytes) and optional white space; it must not
// be readable by group or others. Throws std::runtime_error naming the file and the fault.
AuthKey loadAuthKey(const std::string& path);
// 32 bytes from the operating system's random source, as 64 hex digits (for key files).
std::string newAuthKeyHex();
// Eight hex digits that name a key in logs without revealing it.
std::string keyId(const AuthKey& key);

// The payload size of a message that ends in a trailer, for readers without the key
// (logs, inspection); `size` itself when there is none.
std::size_t sizeWithoutTrailer(const std::uint8_t* data, std::size_t size);

class MessageAuthenticator {
 public:
  using WallClock = std::function<std::int64_t()>;  // µs since the Unix epoch
  // At most this many senders are remembered; the one heard from longest ago goes first.
  static constexpr std::size_t kMaxSenders = 256;

  explicit MessageAuthenticator(const AuthKey& key, WallClock wall_clock = {});

  // Appends the trailer for `channel` to `message` (which holds the payload).
  void sign(std::string_view channel, std::vector<std::uint8_t>& message);

  // The payload size of a genuine, fresh message; nullopt with the reason otherwise.
  std::optional<std::size_t> verify(std::string_view channel, const std::uint8_t* data, std::size_t size,
                                    std::string& why);
  // The payload size of a genuine message, fresh or not: for reading a recorded run,
  // whose messages are old and may have been recorded twice.
  std::optional<std::size_t> authentic(std::string_view channel, const std::uint8_t* data, std::size_t size,
                                       std::string& why) const;

  const std::string& keyName() const { return key_id_; }

 private:
  struct SenderWindow {
    std::uint64_t highest = 0;
    std::uint64_t seen = 0;  // bit i: highest - i was seen
    std::uint64_t last_heard = 0;
  };
  void mac(std::string_view channel, const std::uint8_t* data, std::size_t payload_size,
           const std::uint8_t* header, std::uint8_t* out) const;

  AuthKey key_;
  std::string key_id_;
  WallClock wall_clock_;
  std::array<std::uint8_t, 8> sender_id_{};
  std::uint64_t counter_ = 0;
  std::map<std::uint64_t, SenderWindow> senders_;
  std::uint64_t heard_ = 0;  // a logical clock for least-recently-heard eviction
};

}  // namespace walknet
