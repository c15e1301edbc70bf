#pragma once
// LCM's UDP multicast wire format, read and written by walknet itself.
//
// LCM 1.3.1 (Debian's) receives udpm:// datagrams on a thread of its own and trusts their
// headers: a datagram with the fragment magic that is shorter than a fragment header makes
// the fragment size wrap below zero (a multi-gigabyte memcpy: a segmentation fault), and
// the fragment path frees ring-buffer records out of order (the lcm_ringbuf_dealloc
// assertion). No process can put a check in front of that thread, so walknet does not
// start it: LcmBus reads and writes udpm:// datagrams with the functions below, and every
// byte of a datagram is checked before a handler sees its payload. The format is LCM's, so
// lcm-spy, lcm-logger and lcm-logplayer see and send the same traffic.
//
// A short message (LCM's "LC02"): magic, sequence number (both 32-bit big-endian), the
// channel name and its NUL, the payload. walknet's messages are all short; fragmented
// messages ("LC03", payloads over kMaxShortPayload) from other programs are dropped.

#include <linux/filter.h>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace walknet {

constexpr std::uint32_t kLcmShortMagic = 0x4c433032;     // "LC02"
constexpr std::uint32_t kLcmFragmentMagic = 0x4c433033;  // "LC03"
constexpr std::size_t kLcmHeaderBytes = 8;
constexpr std::size_t kMaxChannelBytes = 63;              // LCM_MAX_CHANNEL_NAME_LENGTH
// LCM_SHORT_MESSAGE_MAX_SIZE: channel, its NUL and payload of a short message.
constexpr std::size_t kMaxShortMessage = 1435;

struct LcmPacket {
  std::string_view channel;
  const std::uint8_t* payload = nullptr;
  std::size_t size = 0;
};

// The channel and payload of a well-formed short message; nullopt, with the reason in
// `why`, for anything else: too short, another magic, a fragment, no NUL after the
// channel within the datagram, an empty or over-long channel, bytes outside printable
// ASCII in the channel, more than kMaxShortMessage bytes.
std::optional<LcmPacket> parseLcmPacket(const std::uint8_t* datagram, std::size_t size, std::string& why);

// The datagram of one short message into `out` (replacing its contents); false if the
// channel is empty or too long or the message too large for one datagram.
bool writeLcmPacket(std::uint32_t seqno, std::string_view channel, const void* payload, std::size_t size,
                    std::vector<std::uint8_t>& out);

// A udpm:// URL: udpm://GROUP:PORT?ttl=N&recv_buf_size=BYTES (both options optional; other
// options are ignored, as LCM does).
struct UdpmAddress {
  std::string group = "239.255.76.67";
  std::uint16_t port = 7667;
  int ttl = 0;
  int recv_buf_size = 0;  // 0: the kernel's default, raised where allowed
};

// Throws std::invalid_argument naming what is wrong with the URL.
UdpmAddress parseUdpmUrl(const std::string& url);

// A classic BPF socket filter (SO_ATTACH_FILTER on a UDP socket; it sees the datagram from
// its UDP header on) that lets a short message through only on one of `channels`, so the
// kernel drops the rest of the group's traffic before it wakes the process: a leg agent
// reads 5 of the 21 datagrams of a tick. Anything that is not a short message (another
// magic, a fragment) passes, for parseLcmPacket to count and drop. nullopt if the program
// would be too long for the kernel; then no filter.
std::optional<std::vector<sock_filter>> lcmChannelFilter(const std::vector<std::string>& channels);

}  // namespace walknet
