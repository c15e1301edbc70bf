// Writes fuzz/corpus/message_bus/: one genuine datagram per channel of the robot, unsigned
// and signed with the harness's key at time 0 (fuzz_message_bus.cpp).
// Usage: walknet_make_message_seeds DIR
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "walknet/message_bus/lcm_packet.hpp"
#include "walknet/message_bus/message_auth.hpp"
#include "walknet/message_bus/topics.hpp"
#include "walknet/message_bus/wire_check.hpp"

namespace {

template <class Msg>
void write(const std::string& dir, walknet::MessageAuthenticator& signer, const walknet::Topic<Msg>& topic, const Msg& m) {
  for (bool sign : {false, true}) {
    std::vector<std::uint8_t> message = walknet::encodePayload(m), datagram;
    if (sign) signer.sign(topic.channel, message);
    walknet::writeLcmPacket(1, topic.channel, message.data(), message.size(), datagram);
    std::ofstream(dir + "/" + topic.channel + (sign ? ".signed" : ".plain"), std::ios::binary)
        .write(reinterpret_cast<const char*>(datagram.data()), static_cast<std::streamsize>(datagram.size()));
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: walknet_make_message_seeds DIR\n");
    return 2;
  }
  const std::string dir = argv[1];
  walknet::AuthKey key;
  key.fill(0x5a);
  walknet::MessageAuthenticator signer(key, [] { return std::int64_t{0}; });
  const walknet::Channels c;
  write(dir, signer, c.supervisorCommand(), walknet::supervisor_command_t{});
  write(dir, signer, c.bodyState(), walknet::body_state_t{});
  walknet::leg_sensor_t sensor{};
  sensor.leg = 1;
  write(dir, signer, c.legSensor(walknet::LegId::L2), sensor);
  walknet::leg_command_t command{};
  command.leg = 1;
  write(dir, signer, c.legCommand(walknet::LegId::L2), command);
  walknet::leg_coordination_t coordination{};
  coordination.leg = 1;
  write(dir, signer, c.legCoordination(walknet::LegId::L2), coordination);
  walknet::process_status_t status{};
  status.source = "leg_agent_L2";
  status.detail = "ok";
  write(dir, signer, c.status("leg_agent_L2"), status);
  walknet::fault_t fault{};
  fault.source = "hw_bridge";
  fault.reason = "over temperature";
  write(dir, signer, c.fault(), fault);
  walknet::emergency_stop_t estop{};
  estop.source = "operator";
  estop.reason = "test";
  write(dir, signer, c.emergencyStop(), estop);
  walknet::lifecycle_command_t lifecycle{};
  lifecycle.target = "hw_bridge";
  lifecycle.reason = "bring-up";
  write(dir, signer, c.lifecycleCommand(), lifecycle);
  return 0;
}
