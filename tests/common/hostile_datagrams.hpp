#pragma once
// Raw UDP datagrams to a udpm:// group, and the hostile ones the tests and the attacker
// send: LCM framing that LCM 1.3.1's own receiver mishandles, and walknet payloads that
// lcm-gen's decoders mishandle.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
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

#include <random>

#include "walknet/message_bus/topics.hpp"
#include "walknet/message_bus/wire_check.hpp"

namespace walknet::test {

// The schema of a channel-table type name ("walknet.leg_command_t").
inline const Schema* schemaNamed(const std::string& type_name) {
  for (const Schema* s : {&schemaOf<body_state_t>(), &schemaOf<emergency_stop_t>(), &schemaOf<fault_t>(),
                          &schemaOf<leg_command_t>(), &schemaOf<leg_coordination_t>(), &schemaOf<leg_sensor_t>(),
                          &schemaOf<lifecycle_command_t>(), &schemaOf<process_status_t>(),
                          &schemaOf<supervisor_command_t>()})
    if (type_name == std::string("walknet.") + s->type_name) return s;
  return nullptr;
}

// A payload laid out as `schema` with random values: whole numbers anywhere in their range
// (wrong leg ids and states, stale and future ticks), doubles that are sometimes NaN or
// infinite, strings that sometimes have a hostile length. `hostile` = 0 gives a
// well-formed message; higher values give more broken fields.
// With `hostile` > 0 at least one field is broken, so the payload is never well-formed.
inline Datagram craftedPayload(const Schema& schema, std::int64_t hash, std::mt19937_64& rng, double hostile) {
  Datagram d;
  appendBigEndian(d, static_cast<std::uint64_t>(hash), 8);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<std::size_t> breakable;  // fields that can be broken: doubles, booleans, strings
  for (std::size_t k = 0; k < schema.fields.size(); ++k)
    if (schema.fields[k].type == WireType::Double || schema.fields[k].type == WireType::Boolean ||
        schema.fields[k].type == WireType::String)
      breakable.push_back(k);
  const std::size_t surely_broken = hostile > 0 && !breakable.empty() ? breakable[rng() % breakable.size()] : schema.fields.size();
  for (std::size_t k = 0; k < schema.fields.size(); ++k) {
    const WireField& f = schema.fields[k];
    const double p = k == surely_broken ? 1.0 : hostile;
    for (int i = 0; i < f.count; ++i) switch (f.type) {
        case WireType::Int8: appendBigEndian(d, rng(), 1); break;
        case WireType::Int16: appendBigEndian(d, rng(), 2); break;
        case WireType::Int32: appendBigEndian(d, rng(), 4); break;
        case WireType::Int64: appendBigEndian(d, rng(), 8); break;
        case WireType::Boolean: d.push_back(unit(rng) < p ? static_cast<std::uint8_t>(2 + rng() % 254) : rng() & 1); break;
        case WireType::Double: {
          double v = (unit(rng) - 0.5) * 20.0;
          if (unit(rng) < p) v = unit(rng) < 0.5 ? std::nan("") : std::numeric_limits<double>::infinity();
          std::uint64_t bits;
          std::memcpy(&bits, &v, sizeof bits);
          appendBigEndian(d, bits, 8);
          break;
        }
        case WireType::String: {
          const std::size_t n = rng() % 20;
          if (unit(rng) < p) {
            appendBigEndian(d, rng() | 0x80000000u, 4);  // a negative length
          } else {
            appendBigEndian(d, n + 1, 4);
          }
          for (std::size_t k = 0; k < n; ++k) d.push_back(static_cast<std::uint8_t>('a' + rng() % 26));
          d.push_back(0);
          break;
        }
      }
  }
  return d;
}

}  // namespace walknet::test
