// What checking a received message costs, next to what the message costs anyway: the
// baselines are lcm-gen's own encode and decode of the same message, measured in the same
// run (docs/performance.md, "Message checks and authentication").
#include <benchmark/benchmark.h>

#include "walknet/message_bus/lcm_packet.hpp"
#include "walknet/message_bus/message_auth.hpp"
#include "walknet/message_bus/topics.hpp"
#include "walknet/message_bus/wire_check.hpp"

namespace walknet {
namespace {

leg_sensor_t sensor() {
  leg_sensor_t m{};
  m.tick = 1234;
  m.leg = 2;
  for (int j = 0; j < 3; ++j) m.angle[j] = 0.1 * (j + 1);
  m.ground_contact = 1;
  return m;
}

std::vector<std::uint8_t> encoded() { return encodePayload(sensor()); }

AuthKey key() {
  AuthKey k;
  k.fill(5);
  return k;
}

void BM_LcmGenEncode(benchmark::State& state) {
  const leg_sensor_t m = sensor();
  std::vector<std::uint8_t> buf(static_cast<std::size_t>(m.getEncodedSize()));
  for (auto _ : state) benchmark::DoNotOptimize(m.encode(buf.data(), 0, static_cast<int>(buf.size())));
}
BENCHMARK(BM_LcmGenEncode);

void BM_LcmGenDecode(benchmark::State& state) {
  const auto buf = encoded();
  leg_sensor_t m;
  for (auto _ : state) benchmark::DoNotOptimize(m.decode(buf.data(), 0, static_cast<int>(buf.size())));
}
BENCHMARK(BM_LcmGenDecode);

void BM_CheckWire(benchmark::State& state) {
  const auto buf = encoded();
  for (auto _ : state)
    benchmark::DoNotOptimize(checkWire(schemaOf<leg_sensor_t>(), leg_sensor_t::getHash(), buf.data(), buf.size()));
}
BENCHMARK(BM_CheckWire);

void BM_ParseDatagram(benchmark::State& state) {
  const auto payload = encoded();
  std::vector<std::uint8_t> datagram;
  writeLcmPacket(1, "HEX1_LEG_SENSOR_L3", payload.data(), payload.size(), datagram);
  std::string why;
  for (auto _ : state) benchmark::DoNotOptimize(parseLcmPacket(datagram.data(), datagram.size(), why));
}
BENCHMARK(BM_ParseDatagram);

void BM_Sign(benchmark::State& state) {
  MessageAuthenticator signer(key());
  const auto payload = encoded();
  std::vector<std::uint8_t> message;
  for (auto _ : state) {
    message = payload;
    signer.sign("HEX1_LEG_SENSOR_L3", message);
    benchmark::DoNotOptimize(message.data());
  }
}
BENCHMARK(BM_Sign);

void BM_Verify(benchmark::State& state) {
  // Distinct messages, as a receiver sees them (a repeated one is a replay).
  MessageAuthenticator signer(key()), receiver(key());
  std::vector<std::vector<std::uint8_t>> messages(1 << 16, encoded());
  for (auto& m : messages) signer.sign("HEX1_LEG_SENSOR_L3", m);
  std::size_t i = 0;
  std::string why;
  for (auto _ : state) {
    const auto& m = messages[i++ % messages.size()];
    benchmark::DoNotOptimize(receiver.verify("HEX1_LEG_SENSOR_L3", m.data(), m.size(), why));
  }
}
BENCHMARK(BM_Verify)->Iterations(1 << 16);

}  // namespace
}  // namespace walknet

BENCHMARK_MAIN();
