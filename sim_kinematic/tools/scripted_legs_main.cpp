// scripted_legs: six scripted legs (an open-loop tripod gait) that answer every world tick,
// for lockstep benchmarks and determinism tests of sim_kinematic. Not a Walknet controller.
#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include <cstdio>

#include "scripted_legs.hpp"
#include "walknet/clock.hpp"
#include "walknet/config_dir.hpp"
#include "walknet/message_bus/lcm_bus.hpp"
#include "walknet/program/process_options.hpp"

int main(int argc, char** argv) {
  using namespace walknet;
  CLI::App app{"scripted_legs: answers every LEG_SENSOR_<leg> tick with a scripted tripod-gait LEG_COMMAND_<leg> "
               "for all six legs and reports them ready on STATUS_leg_agent_<leg> (a test utility)."};
  BusOptions bus_options;
  addBusOptions(app, bus_options);
  double dt = 0.01;
  ScriptedTripodGait::Params params;
  app.add_option("--dt", dt, "world step of the simulator [s]")->check(CLI::PositiveNumber)->capture_default_str();
  app.add_option("--period", params.period, "step cycle [s]")->check(CLI::PositiveNumber)->capture_default_str();
  app.add_option("--stroke", params.stroke, "foot travel per stance [m]")->capture_default_str();
  app.add_option("--lift", params.lift, "swing height of the foot [m]")->capture_default_str();
  std::string robot_file = configFile("robots/stick_insect.yaml");
  app.add_option("--robot", robot_file, "robot geometry YAML (for the legs' inverse kinematics)")
      ->check(CLI::ExistingFile)
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  setUpLogging("scripted_legs", bus_options.log_level);
  try {
    LcmBus bus(bus_options.lcm_url);
    applyKey(bus, bus_options);
    const Channels channels(bus_options.prefix);
    ScriptedLegs legs(bus, channels, loadRobotGeometry(robot_file), dt, params);
    installStopHandlers();
    SteadyClock clock;
    TimePoint last_announce{}, last_status = clock.now();
    std::int64_t commands_at_status = 0;
    while (!stopRequested()) {
      const TimePoint now = clock.now();
      // Every 0.5 s before the first tick (so a lockstep world starts soon), then 1 Hz.
      if (now - last_announce >= (legs.lastTick() < 0 ? std::chrono::milliseconds(500) : std::chrono::seconds(1))) {
        legs.announce(wallClockUtime());
        last_announce = now;
      }
      if (now - last_status >= std::chrono::seconds(1)) {
        std::fprintf(stderr, "scripted_legs: tick %lld, %lld commands/s\n", static_cast<long long>(legs.lastTick()),
                     static_cast<long long>(legs.commandsSent() - commands_at_status));
        commands_at_status = legs.commandsSent();
        last_status = now;
      }
      bus.handle(std::chrono::milliseconds(50));
    }
    std::fprintf(stderr, "scripted_legs done: %lld commands sent, last tick %lld\n",
                 static_cast<long long>(legs.commandsSent()), static_cast<long long>(legs.lastTick()));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "scripted_legs: error: %s\n", e.what());
    return 2;
  }
  return 0;
}
