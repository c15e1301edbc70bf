// Every received datagram's path through the bus, as LcmBus::handle runs it: the LCM
// framing (parseLcmPacket), delivery to the subscriptions (MessageBus::deliver), the
// signature check of a bus with a key and the stripping of one without, the wire check
// and lcm-gen's decoder, for every channel and type of the robot. The input is one
// datagram; the seeds are genuine datagrams of every channel, signed and unsigned.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "walknet/message_bus/lcm_packet.hpp"
#include "walknet/message_bus/message_auth.hpp"
#include "walknet/message_bus/message_bus.hpp"

namespace walknet {
namespace {

// The bus without a transport: datagrams go in through inject().
class DatagramBus final : public MessageBus {
 public:
  void publishRaw(const std::string&, const void*, std::size_t) override {}
  int handle(std::chrono::microseconds) override { return 0; }
  void inject(const std::uint8_t* data, std::size_t size) {
    std::string why;
    if (const auto packet = parseLcmPacket(data, size, why))
      deliver(std::string(packet->channel), packet->payload, packet->size);
    else
      drops().drop("(udpm datagram)", why);
  }
};

AuthKey fuzzKey() {
  AuthKey k;
  k.fill(0x5a);  // the seeds' key (make_message_seeds.cpp)
  return k;
}

struct Receivers {
  DatagramBus keyed, open;
  std::vector<Subscription> subscriptions;
  std::uint64_t delivered = 0;

  template <class Msg>
  void listen(DatagramBus& bus, const Topic<Msg>& topic) {
    subscriptions.push_back(bus.subscribe<Msg>(topic, [this](const Msg&) { ++delivered; }));
  }
  void listenToAll(DatagramBus& bus, const Channels& c) {
    listen(bus, c.supervisorCommand());
    listen(bus, c.bodyState());
    listen(bus, c.simGroundTruth());
    for (LegId leg : kAllLegs) {
      listen(bus, c.legSensor(leg));
      listen(bus, c.legCommand(leg));
      listen(bus, c.legCoordination(leg));
    }
    listen(bus, c.anyStatus());
    listen(bus, c.fault());
    listen(bus, c.emergencyStop());
    listen(bus, c.lifecycleCommand());
  }
  Receivers() {
    keyed.setAuthenticator(std::make_unique<MessageAuthenticator>(fuzzKey(), [] { return std::int64_t{0}; }));
    const Channels channels;
    listenToAll(keyed, channels);
    listenToAll(open, channels);
  }
};

}  // namespace
}  // namespace walknet

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static walknet::Receivers receivers;  // one pair of buses: the replay state carries over
  receivers.keyed.inject(data, size);
  receivers.open.inject(data, size);
  return 0;
}
