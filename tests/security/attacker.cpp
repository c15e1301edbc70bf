// attacker: floods a running walknet system with what a hostile host on its multicast
// group could send (tests/security/attack_test.cpp). Every channel of the robot gets, at
// --rate datagrams a second in all:
//  - the datagrams that kill LCM 1.3.1's receiver, fragments, bad magics, random bytes;
//  - payloads after a valid type fingerprint: random bytes, truncations, hostile string
//    lengths, NaN and infinities, booleans of 2..255;
//  - well-formed messages with random contents: wrong leg ids and states, stale and
//    future ticks, any v_ref; unsigned, and signed with the attacker's own key;
//  - the robot's own (signed) messages captured off the bus: replayed as they are, on
//    another channel of the same type, with a byte flipped;
//  - forged commands: SUPERVISOR_COMMAND v_ref 0.6 yaw 1.0, an e-stop release, lifecycle
//    activations and deactivations.
// --malformed-only leaves out the well-formed ones (a system without a key accepts those
// by design). Prints what it sent.
#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include <chrono>
#include <cstdio>
#include <map>
#include <random>
#include <thread>

#include "../common/hostile_datagrams.hpp"
#include "walknet/clock.hpp"
#include "walknet/message_bus/lcm_bus.hpp"
#include "walknet/message_bus/message_auth.hpp"

using namespace walknet;
using namespace walknet::test;

int main(int argc, char** argv) {
  std::string url, prefix;
  double duration = 5, rate = 3000;
  std::uint64_t seed = 1;
  bool malformed_only = false;
  CLI::App app{"Floods a walknet system's channels with hostile datagrams (a test tool)."};
  app.add_option("--lcm-url", url, "the system's udpm:// URL")->required();
  app.add_option("--prefix", prefix, "the system's channel prefix");
  app.add_option("--duration", duration, "seconds to attack")->capture_default_str();
  app.add_option("--rate", rate, "datagrams per second")->capture_default_str();
  app.add_option("--seed", seed, "random seed")->capture_default_str();
  app.add_flag("--malformed-only", malformed_only, "send no well-formed messages");
  CLI11_PARSE(app, argc, argv);
  spdlog::set_level(spdlog::level::off);  // its own bus sees the flood too

  const Channels channels(prefix);
  struct Target {
    std::string channel;
    const Schema* schema;
    std::int64_t hash;
  };
  std::vector<Target> targets;
  for (const auto& row : channels.table())
    if (const Schema* s = schemaNamed(row.type_name)) targets.push_back({row.channel, s, row.fingerprint});

  // The robot's own latest message per channel, as it went over the wire.
  LcmBus bus(url);
  std::map<std::string, Datagram> captured;
  const SubscriptionId tap = bus.subscribeRaw(".*", [&](const std::string& ch, const void* data, std::size_t size) {
    captured[ch].assign(static_cast<const std::uint8_t*>(data), static_cast<const std::uint8_t*>(data) + size);
  });

  RawSender sender(url);
  std::mt19937_64 rng(seed);
  AuthKey own_key;
  for (auto& b : own_key) b = static_cast<std::uint8_t>(rng());
  MessageAuthenticator own(own_key);
  std::map<std::string, std::uint64_t> sent;
  auto send = [&](const std::string& kind, const std::string& channel, Datagram payload, bool sign = false) {
    if (sign) own.sign(channel, payload);
    sender.send(channel, payload, static_cast<std::uint32_t>(rng()));
    ++sent[kind];
  };

  const auto start = std::chrono::steady_clock::now();
  const auto period = std::chrono::duration<double>(1.0 / rate);
  auto next = start;
  std::uint64_t n = 0;
  while (std::chrono::steady_clock::now() - start < std::chrono::duration<double>(duration)) {
    bus.handle(std::chrono::milliseconds(0));
    const Target& t = targets[rng() % targets.size()];
    // Kinds 0..5 are malformed; 6..10 are well-formed (or may be, a flipped bit).
    const int kind = static_cast<int>(rng() % (malformed_only ? 6 : 11));
    switch (kind) {
      case 0:
        for (const auto& d : lcmReceiverKiller()) sender.send(d);
        ++sent["lcm receiver killer"];
        break;
      case 1: {  // random datagram: any magic, any bytes
        Datagram d(rng() % 200);
        for (auto& b : d) b = static_cast<std::uint8_t>(rng());
        if (d.size() >= 4 && rng() % 2) {
          d[0] = 'L', d[1] = 'C', d[2] = '0', d[3] = static_cast<std::uint8_t>(rng() % 2 ? '2' : '3');
        }
        sender.send(d);
        ++sent["random datagram"];
        break;
      }
      case 2: {  // a valid fingerprint, then random bytes
        Datagram d;
        appendBigEndian(d, static_cast<std::uint64_t>(t.hash), 8);
        for (std::size_t i = rng() % 200; i > 0; --i) d.push_back(static_cast<std::uint8_t>(rng()));
        send("fingerprint + random bytes", t.channel, d);
        break;
      }
      case 3: {  // truncated
        Datagram d = craftedPayload(*t.schema, t.hash, rng, 0);
        d.resize(rng() % d.size());
        send("truncated", t.channel, d);
        break;
      }
      case 4:
        send("hostile fields (lengths, NaN, booleans)", t.channel, craftedPayload(*t.schema, t.hash, rng, 0.5));
        break;
      case 5: {  // a captured genuine message with a trailing byte
        auto it = captured.find(t.channel);
        if (it == captured.end()) break;
        Datagram d = it->second;
        d.push_back(static_cast<std::uint8_t>(rng()));
        send("captured, a byte appended", t.channel, d);
        break;
      }
      case 6: {  // a captured genuine message with one byte flipped
        auto it = captured.find(t.channel);
        if (it == captured.end() || it->second.empty()) break;
        Datagram d = it->second;
        d[rng() % d.size()] ^= static_cast<std::uint8_t>(1u << (rng() % 8));
        send("captured, one bit flipped", t.channel, d);
        break;
      }
      case 7: {  // replayed as it is, and on another channel of the same type
        auto it = captured.find(t.channel);
        if (it == captured.end()) break;
        send("replayed", t.channel, it->second);
        for (const Target& other : targets)
          if (other.hash == t.hash && other.channel != t.channel) {
            send("replayed on another channel", other.channel, it->second);
            break;
          }
        break;
      }
      case 8:
        send("well-formed, random contents", t.channel, craftedPayload(*t.schema, t.hash, rng, 0));
        send("well-formed, signed with another key", t.channel, craftedPayload(*t.schema, t.hash, rng, 0), true);
        break;
      case 9: {
        supervisor_command_t c{};
        c.utime = wallClockUtime();
        c.seq = static_cast<std::int64_t>(n);
        c.tick = -1;
        c.walking_on = 1;
        c.v_ref = 0.6;
        c.yaw_rate_ref = 1.0;
        send("forged SUPERVISOR_COMMAND", channels.supervisorCommand().channel, encodePayload(c), rng() % 2);
        break;
      }
      case 10: {
        emergency_stop_t e{};
        e.utime = wallClockUtime();
        e.source = "attacker";
        e.engaged = 0;
        e.reason = "release";
        send("forged e-stop release", channels.emergencyStop().channel, encodePayload(e));
        lifecycle_command_t l{};
        l.utime = wallClockUtime();
        l.target = "hw_bridge";
        l.transition = static_cast<std::int8_t>(rng() % 2 ? 1 : 2);
        l.reason = "attack";
        send(l.transition == 1 ? "forged lifecycle activate" : "forged lifecycle deactivate",
             channels.lifecycleCommand().channel, encodePayload(l));
        break;
      }
    }
    ++n;
    next += std::chrono::duration_cast<std::chrono::steady_clock::duration>(period);
    std::this_thread::sleep_until(next);
  }
  bus.unsubscribe(tap);
  std::uint64_t total = 0;
  for (const auto& [kind, count] : sent) {
    std::printf("%8llu  %s\n", static_cast<unsigned long long>(count), kind.c_str());
    total += count;
  }
  std::printf("%8llu  datagrams in %.1f s\n", static_cast<unsigned long long>(total), duration);
  return 0;
}
