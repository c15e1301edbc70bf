// sim_mujoco: the physical world as a process (docs/simulator.md, "The physical world"):
// the same channels, tick protocol and node as sim_kinematic, with MuJoCo behind them; with
// --io can the robot's 18 motors for hw_bridge (docs/simulator.md, "CAN mode").
#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include <cstdio>
#include <exception>

#include "walknet/config_file.hpp"
#include "walknet/message_bus/lcm_bus.hpp"
#include "walknet/program/process_options.hpp"
#include "walknet/program/realtime.hpp"
#include "walknet/sim_kinematic/can_program.hpp"
#include "walknet/sim_kinematic/sim_node.hpp"
#include "walknet/sim_kinematic/world_program.hpp"
#include "walknet/sim_mujoco/mujoco_motors.hpp"
#include "walknet/sim_mujoco/mujoco_world.hpp"

int main(int argc, char** argv) {
  using namespace walknet;
  CLI::App app{"sim_mujoco: the physical world of Walknet (MuJoCo; joints driven by the MIT impedance law at 1 kHz). "
               "Publishes BODY_STATE and LEG_SENSOR_<leg> every tick, consumes LEG_COMMAND_<leg>, as sim_kinematic "
               "does; with --io can it is the robot's 18 motors for hw_bridge instead. Without --scenario: flat ground, "
               "standing start."};
  BusOptions bus_options;
  addBusOptions(app, bus_options);
  RealtimeOptions realtime_options;
  addRealtimeOptions(app, realtime_options);
  SimNodeOptions options;
  WorldProgramOptions world_options;
  options.process_name = "sim_mujoco";
  PhysicalModelOptions model;
  CanProgramOptions can;
  addWorldProgramOptions(app, world_options, options);
  app.add_option("--friction", model.friction, "sliding friction coefficient of the feet on the ground")
      ->check(CLI::Range(0.01, 10.0))
      ->capture_default_str();
  app.add_option("--alpha-kp", model.drive[0].kp,
                 "alpha kp [N m/rad]; the defaults are the joint map's (--io can: unused, the motors' commands carry the gains)")
      ->check(CLI::Range(0.0, 500.0))
      ->capture_default_str();
  app.add_option("--beta-kp", model.drive[1].kp, "beta kp [N m/rad]")->check(CLI::Range(0.0, 500.0))->capture_default_str();
  app.add_option("--gamma-kp", model.drive[2].kp, "gamma kp [N m/rad]")->check(CLI::Range(0.0, 500.0))->capture_default_str();
  addCanProgramOptions(app, can);
  CLI11_PARSE(app, argc, argv);
  setUpLogging("sim_mujoco", bus_options.log_level);
  applyAndLogRealtime(realtime_options);
  options.mode = world_options.mode == "lockstep" ? SimMode::Lockstep : SimMode::Realtime;

  try {
    WorldConfig config = loadWorldProgramScenario(world_options);
    const std::string& robot_file = world_options.robot_file;
    const double tick_rate = options.rate_hz > 0 ? options.rate_hz : 1.0 / config.dt;
    JointMap map;
    if (can.can()) {
      // The motors are the drive (--*-kp are not used), their servo loop the physics step:
      // the world ticks at physics_dt, the node steps it at the rate by its clock.
      map = loadJointMap(can.joint_map_file);
      model = withJointMapTorques(model, map);
      config.dt = model.physics_dt;
    }
    MujocoWorld world(loadRobotGeometry(robot_file), config, model);
    LcmBus bus(bus_options.lcm_url);
    applyKey(bus, bus_options);
    const Channels channels(bus_options.prefix);
    SteadyClock clock;
    installStopHandlers();
    spdlog::info("scenario '{}' ({}), robot {} ({:.2f} kg), {} mode, dt {} s ({} physics steps of {} s), duration {}",
                 config.name, config.description, robot_file, world.totalMass(), world_options.mode, config.dt,
                 world.physicsStepsPerTick(), model.physics_dt,
                 options.duration > 0 ? std::to_string(options.duration) + " s" : "unlimited");
    if (can.can()) {
      MujocoMotorWorld motor_world(world);
      runCanMotors(world, motor_world, map, can.joint_map_file, tick_rate, options.duration,
                   options.mode == SimMode::Lockstep, "sim_mujoco", bus, channels);
      return 0;
    }
    SimNode node(bus, clock, world, channels, options);
    node.run([] { return stopRequested(); });
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sim_mujoco: error: %s\n", e.what());
    return 2;
  }
  return 0;
}
