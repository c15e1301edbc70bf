// motor_emulator: MIT-protocol motors on SocketCAN interfaces, for hardware-in-the-loop
// tests without hardware. Emulates every motor of the joint map (or of the --bus given),
// with PD dynamics and hard stops at the joint limits; --fault makes one motor fail.
#include <poll.h>
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <memory>
#include <optional>

#include "walknet/actuator/mit_motor_codec.hpp"
#include "walknet/actuator/motor_emulator.hpp"
#include "walknet/actuator/socket_can_bus.hpp"
#include "walknet/clock.hpp"
#include "walknet/config_dir.hpp"
#include "walknet/program/process_options.hpp"

using namespace walknet;

int main(int argc, char** argv) {
  CLI::App app{"motor_emulator: emulated MIT-protocol motors on CAN interfaces (docs/hardware.md)"};
  std::string joint_map_file = configFile("hardware/joint_map.yaml");
  std::vector<std::string> only_buses;
  std::string fail_bus;
  int fail_id = 0;
  std::string fault_name = "none";
  double fault_after = 0.0;
  std::string log_level = "info";
  app.add_option("--joint-map", joint_map_file, "joint map whose motors to emulate")->capture_default_str();
  app.add_option("--bus", only_buses, "emulate only the motors on this interface (repeatable); default: all");
  app.add_option("--fail-bus", fail_bus, "interface of the motor that fails (default: the first bus of the map)");
  app.add_option("--fail-id", fail_id, "motor id that fails");
  app.add_option("--fault", fault_name, "how it fails: none, silent (no replies), error (error code 7), overtemp (120 C)")
      ->check(CLI::IsMember({"none", "silent", "error", "overtemp"}))
      ->capture_default_str();
  app.add_option("--fault-after", fault_after,
                 "seconds after the motors first enter motor mode when the fault begins [s]")
      ->capture_default_str();
  app.add_option("--log-level", log_level, "trace, debug, info, warn, error or off");
  CLI11_PARSE(app, argc, argv);
  setUpLogging("motor_emulator", log_level);
  installStopHandlers();

  try {
    const JointMap map = loadJointMap(joint_map_file);
    if (only_buses.empty()) only_buses = map.buses();
    if (fail_bus.empty()) fail_bus = only_buses.front();
    const MitMotorCodec codec(map.host_id);
    struct Bus {
      std::unique_ptr<SocketCanBus> socket;
      std::unique_ptr<MotorEmulator> motors;
    };
    std::vector<Bus> buses;
    for (const auto& name : only_buses) {
      const auto specs = emulatedMotors(map, name);
      if (specs.empty()) throw std::runtime_error("the joint map has no motor on " + name);
      Bus b{std::make_unique<SocketCanBus>(name), std::make_unique<MotorEmulator>(codec, specs)};
      std::vector<CanFilter> filters;
      for (const auto& s : specs) filters.push_back({static_cast<std::uint32_t>(s.id), 0x7FF});
      b.socket->setFilters(filters);
      buses.push_back(std::move(b));
    }
    const EmulatedFault fault = parseEmulatedFault(fault_name);
    MotorEmulator* faulty = nullptr;
    if (fault != EmulatedFault::None) {
      for (auto& b : buses)
        if (b.socket->name() == fail_bus) faulty = b.motors.get();
      if (!faulty || !faulty->has(fail_id))
        throw std::runtime_error("--fail-bus " + fail_bus + " --fail-id " + std::to_string(fail_id) +
                                 " is not an emulated motor");
    }
    int total = 0;
    for (auto& b : buses) total += static_cast<int>(b.motors->size());
    spdlog::info("emulating {} motors on {} buses", total, buses.size());

    SteadyClock clock;
    const TimePoint start = clock.now();
    TimePoint last = start, next_status = start + std::chrono::seconds(1);
    std::optional<TimePoint> first_motor_mode;  // the fault timer runs from the first activation
    bool fault_injected = false;
    int in_motor_mode = 0;
    std::uint64_t rx = 0, tx = 0;
    std::vector<pollfd> fds;
    for (auto& b : buses) fds.push_back({b.socket->fd(), POLLIN, 0});
    std::vector<CanFrame> frames;
    while (!stopRequested()) {
      // Woken by frames; the shafts are integrated over the time since the last wake-up
      // (in sub-steps) before any request is answered, so waiting longer loses nothing.
      // 10 ms only bounds the status line's and the fault injection's lateness.
      ::poll(fds.data(), fds.size(), 10);
      const TimePoint now = clock.now();
      if (faulty && !fault_injected && first_motor_mode && seconds(now - *first_motor_mode) >= fault_after) {
        faulty->injectFault(fail_id, fault);
        fault_injected = true;
        spdlog::warn("fault injected: {} id {} now {}", fail_bus, fail_id, toString(fault));
      }
      int mode_count = 0;
      for (auto& b : buses) {
        b.motors->step(seconds(now - last));
        frames.clear();
        rx += b.socket->receive(frames);
        for (const auto& f : frames)
          if (auto reply = b.motors->handle(f)) tx += b.socket->send(*reply) ? 1 : 0;
        mode_count += b.motors->motorsInMotorMode();
      }
      last = now;
      if (mode_count != in_motor_mode) {
        // Printed for hardware-in-the-loop tests: when motors enter or leave motor mode.
        spdlog::info("motors in motor mode: {} -> {}", in_motor_mode, mode_count);
        in_motor_mode = mode_count;
        if (!first_motor_mode && mode_count > 0) first_motor_mode = now;
      }
      if (now >= next_status) {
        spdlog::info("{} motors, {} in motor mode, rx {} tx {}", total, in_motor_mode, rx, tx);
        next_status += std::chrono::seconds(1);
      }
    }
    return 0;
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
}
