#pragma once
// Raw UDP datagrams to a udpm:// group, and the hostile ones the tests and the attacker
// send: LCM framing that LCM 1.3.1's own receiver mishandles, and walknet payloads that
// lcm-gen's decoders mishandle.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstdint>
#include <string>
#include <vector>

#include "walknet/message_bus/lcm_packet.hpp"

namespace walknet::test {

using Datagram = std::vector<std::uint8_t>;

// Sends datagrams as they are to the group and port of a udpm:// URL (TTL 0: this host).
class RawSender {
 public:
  explicit RawSender(const std::string& url) : address_(parseUdpmUrl(url)) {
    fd_ = socket(AF_INET, SOCK_DGRAM, 0);
    const unsigned char ttl = 0;
    setsockopt(fd_, IPPROTO_IP, IP_MULTICAST_TTL, &ttl, sizeof ttl);
    to_.sin_family = AF_INET;
    to_.sin_port = htons(address_.port);
    inet_pton(AF_INET, address_.group.c_str(), &to_.sin_addr);
  }
  ~RawSender() { close(fd_); }
  RawSender(const RawSender&) = delete;
  RawSender& operator=(const RawSender&) = delete;
  void send(const Datagram& d) { (void)!sendto(fd_, d.data(), d.size(), 0, reinterpret_cast<sockaddr*>(&to_), sizeof to_); }
  // An LCM short message with this payload on `channel`.
  void send(const std::string& channel, const Datagram& payload, std::uint32_t seqno = 1) {
    Datagram d;
    if (writeLcmPacket(seqno, channel, payload.data(), payload.size(), d)) send(d);
  }

 private:
  UdpmAddress address_;
  int fd_ = -1;
  sockaddr_in to_{};
};

inline void appendBigEndian(Datagram& d, std::uint64_t v, int bytes) {
  for (int i = bytes - 1; i >= 0; --i) d.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}

// Two datagrams that make LCM 1.3.1's udpm receive thread segfault (seen with lcm-logger):
// the first, with a bad magic, is discarded but leaves its bytes in LCM's receive buffer;
// the second carries the fragment magic and is shorter than a fragment header, so LCM
// reads the rest of the header from the first (offset 16, fragment 0 of 1, channel "X"),
// its fragment size wraps below zero, the bounds check wraps with it, and it copies 4 GiB.
inline std::vector<Datagram> lcmReceiverKiller() {
  Datagram stale = {'X', 'X', 'X', 'X', 0, 0, 0, 0, 0, 0, 0, 0};
  appendBigEndian(stale, 16, 4);  // fragment offset
  appendBigEndian(stale, 0, 2);   // fragment number
  appendBigEndian(stale, 1, 2);   // fragments in the message
  stale.push_back('X');
  stale.push_back(0);
  stale.resize(64, 0);
  Datagram short_fragment;
  appendBigEndian(short_fragment, kLcmFragmentMagic, 4);
  appendBigEndian(short_fragment, 1, 4);    // sequence number
  appendBigEndian(short_fragment, 100, 4);  // message size
  return {stale, short_fragment};
}

}  // namespace walknet::test
