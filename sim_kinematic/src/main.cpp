// sim_kinematic: the kinematic world as a process (docs/simulator.md).
#include <poll.h>

#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include <cstdio>
#include <exception>
#include <memory>

#include "walknet/actuator/mit_motor_codec.hpp"
#include "walknet/actuator/socket_can_bus.hpp"
#include "walknet/config_dir.hpp"
#include "walknet/config_file.hpp"
#include "walknet/message_bus/lcm_bus.hpp"
#include "walknet/program/process_options.hpp"
#include "walknet/program/realtime.hpp"
#include "walknet/sim_kinematic/can_motors_node.hpp"
#include "walknet/sim_kinematic/kinematic_world.hpp"
#include "walknet/sim_kinematic/sim_node.hpp"
#include "walknet/sim_kinematic/world_program.hpp"

namespace {

// --io can: the world answers the motors' CAN frames of the joint map (docs/simulator.md,
// "CAN mode"); hw_bridge publishes BODY_STATE and the leg sensors.
void runCanMotors(walknet::KinematicWorld& world, const std::string& joint_map_file, double rate_hz, double duration,
                  bool lockstep, walknet::MessageBus& bus, const walknet::Channels& channels) {
  using namespace walknet;
  const JointMap map = loadJointMap(joint_map_file);
  std::vector<std::unique_ptr<SocketCanBus>> sockets;
  std::map<std::string, CanBus*> buses;
  std::vector<pollfd> fds;
  for (const auto& name : map.buses()) {
    sockets.push_back(std::make_unique<SocketCanBus>(name));
    buses[name] = sockets.back().get();
    fds.push_back({sockets.back()->fd(), POLLIN, 0});
  }
  const MitMotorCodec codec(map.host_id);
  WorldMotors motors(world, map, codec, buses);
  SteadyClock clock;
  CanMotorsNodeOptions options;
  options.rate_hz = rate_hz;
  options.duration = duration;
  options.lockstep = lockstep;
  spdlog::info("CAN mode: {} motors on {} buses ({}), {} Hz{}; true body state on {}", kJointCount, buses.size(),
               joint_map_file, rate_hz, lockstep ? ", lockstep (one step per state request)" : "",
               channels.simGroundTruth().channel);
  CanMotorsNode node(bus, clock, world, motors, channels, options);
  node.run([] { return stopRequested(); },
           [&](Duration timeout) {
             const auto ms = std::chrono::ceil<std::chrono::milliseconds>(timeout).count();
             ::poll(fds.data(), fds.size(), static_cast<int>(ms));
           });
}

}  // namespace

int main(int argc, char** argv) {
  using namespace walknet;
  CLI::App app{"sim_kinematic: the kinematic world of Walknet. Publishes BODY_STATE and LEG_SENSOR_<leg> every tick, "
               "consumes LEG_COMMAND_<leg>. Without --scenario: flat ground, standing start."};
  BusOptions bus_options;
  addBusOptions(app, bus_options);
  RealtimeOptions realtime_options;
  addRealtimeOptions(app, realtime_options);
  std::string io = "lcm";
  std::string joint_map_file = configFile("hardware/joint_map.yaml");
  SimNodeOptions options;
  WorldProgramOptions world_options;
  addWorldProgramOptions(app, world_options, options);
  app.add_option("--hold-stance-ticks", options.hold_stance_ticks,
                 "realtime: a stance leg whose command is missing (lost packet) keeps its last command for up to N "
                 "ticks instead of stopping; for lossy networks (docs/operations.md)")
      ->check(CLI::Range(0, 100))
      ->capture_default_str();
  app.add_option("--io", io,
                 "lcm: talk to the leg agents over LCM; can: be the robot's motors on the CAN buses of --joint-map for "
                 "hw_bridge (the true body state goes to SIM_GROUND_TRUTH); with --mode lockstep the world steps one "
                 "period per state request of hw_bridge --lockstep")
      ->check(CLI::IsMember({"lcm", "can"}))
      ->capture_default_str();
  app.add_option("--joint-map", joint_map_file, "--io can: the joint map whose motors the world plays")
      ->check(CLI::ExistingFile)
      ->capture_default_str();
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
    if (io == "can") {
      runCanMotors(world, joint_map_file, options.rate_hz > 0 ? options.rate_hz : 1.0 / config.dt, options.duration,
                   options.mode == SimMode::Lockstep, bus, channels);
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
