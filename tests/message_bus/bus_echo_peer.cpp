// Test peer for udpm_bus_test: answers every supervisor command with a status message
// whose tick is the command's seq and which reports how many messages it had to drop.
#include <chrono>
#include <iostream>

#include "walknet/message_bus/lcm_bus.hpp"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: bus_echo_peer LCM_URL PREFIX\n";
    return 2;
  }
  walknet::LcmBus bus(argv[1]);
  const walknet::Channels channels(argv[2]);
  const auto started = std::chrono::steady_clock::now();
  auto sub = bus.subscribe<walknet::supervisor_command_t>(
      channels.supervisorCommand(), [&](const walknet::supervisor_command_t& command) {
        walknet::process_status_t status{};
        status.source = "bus_echo_peer";
        status.tick = command.seq;
        status.messages_dropped = static_cast<int64_t>(bus.drops().total());
        bus.publish(channels.status("bus_echo_peer"), status);
      });
  // Bounded life: the test kills it, and it never outlives a crashed test by long.
  while (std::chrono::steady_clock::now() - started < std::chrono::seconds(30)) bus.handle(std::chrono::milliseconds(100));
  return 0;
}
