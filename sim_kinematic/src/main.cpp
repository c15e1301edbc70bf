// sim_kinematic: the kinematic world as a process (docs/simulator.md).
#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include <cstdio>
#include <exception>
#include <memory>

#include "walknet/config_file.hpp"
#include "walknet/message_bus/lcm_bus.hpp"
#include "walknet/program/process_options.hpp"
#include "walknet/program/realtime.hpp"
#include "walknet/sim_kinematic/can_program.hpp"
#include "walknet/sim_kinematic/kinematic_world.hpp"
#include "walknet/sim_kinematic/sim_node.hpp"
#include "walknet/sim_kinematic/world_program.hpp"

int main(int argc, char** argv) {
  using namespace walknet;
  CLI::App app{"sim_kinematic: the kinematic world of Walknet. Publishes BODY_STATE and LEG_SENSOR_<leg> every tick, "
               "consumes LEG_COMMAND_<leg>. Without --scenario: flat ground, standing start."};
  BusOptions bus_options;
  addBusOptions(app, bus_options);
  RealtimeOptions realtime_options;
  addRealtimeOptions(app, realtime_options);
  CanProgramOptions can;
  SimNodeOptions options;
  WorldProgramOptions world_options;
  addWorldProgramOptions(app, world_options, options);
  app.add_option("--hold-stance-ticks", options.hold_stance_ticks,
                 "realtime: a stance leg whose command is missing (lost packet) keeps its last command for up to N "
                 "ticks instead of stopping; for lossy networks (docs/operations.md)")
      ->check(CLI::Range(0, 100))
      ->capture_default_str();
  addCanProgramOptions(app, can);
  CLI11_PARSE(app, argc, argv);
  setUpLogging("sim_kinematic", bus_options.log_level);
  applyAndLogRealtime(realtime_options);
  options.mode = world_options.mode == "lockstep" ? SimMode::Lockstep : SimMode::Realtime;

  try {
    const WorldConfig config = loadWorldProgramScenario(world_options);
    const std::string& robot_file = world_options.robot_file;
    KinematicWorld world(loadRobotGeometry(robot_file), config);
    LcmBus bus(bus_options.lcm_url);
    applyKey(bus, bus_options);
    const Channels channels(bus_options.prefix);
    SteadyClock clock;
    installStopHandlers();
    spdlog::info("scenario '{}' ({}), robot {}, {} mode, dt {} s, duration {}", config.name, config.description,
                 robot_file, world_options.mode, config.dt, options.duration > 0 ? std::to_string(options.duration) + " s" : "unlimited");
    if (can.can()) {
      KinematicMotorWorld motor_world(world);
      runCanMotors(world, motor_world, loadJointMap(can.joint_map_file), can.joint_map_file,
                   options.rate_hz > 0 ? options.rate_hz : 1.0 / config.dt, options.duration,
                   options.mode == SimMode::Lockstep, "sim_kinematic", bus, channels);
      return 0;
    }
    SimNode node(bus, clock, world, channels, options);
    node.run([] { return stopRequested(); });
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sim_kinematic: error: %s\n", e.what());
    return 2;
  }
  return 0;
}
