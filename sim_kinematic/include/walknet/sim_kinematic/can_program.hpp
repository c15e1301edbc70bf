#pragma once
// What the two world programs (sim_kinematic, sim_mujoco) share in --io can (docs/simulator.md,
// "CAN mode"): the options, and the run: one SocketCAN socket per bus of the joint map,
// WorldMotors on them, CanMotorsNode on the wall clock waiting in poll() on the sockets.
// Only the mains include this (CLI11, SocketCAN, the steady clock); the libraries stay free of it.

#include <poll.h>

#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include <chrono>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "walknet/actuator/joint_map.hpp"
#include "walknet/actuator/mit_motor_codec.hpp"
#include "walknet/actuator/socket_can_bus.hpp"
#include "walknet/config_dir.hpp"
#include "walknet/program/process_options.hpp"
#include "walknet/sim_kinematic/can_motors_node.hpp"

namespace walknet {

struct CanProgramOptions {
  std::string io = "lcm";
  std::string joint_map_file = configFile("hardware/joint_map.yaml");
  bool can() const { return io == "can"; }
};

// --io, --joint-map.
inline void addCanProgramOptions(CLI::App& app, CanProgramOptions& can) {
  app.add_option("--io", can.io,
                 "lcm: talk to the leg agents over LCM; can: be the robot's motors on the CAN buses of --joint-map for "
                 "hw_bridge (the true body state goes to SIM_GROUND_TRUTH); with --mode lockstep the world steps one "
                 "period per state request of hw_bridge --lockstep")
      ->check(CLI::IsMember({"lcm", "can"}))
      ->capture_default_str();
  app.add_option("--joint-map", can.joint_map_file, "--io can: the joint map whose motors the world plays")
      ->check(CLI::ExistingFile)
      ->capture_default_str();
}

// --io can: `motor_world` (the adapter of `world`) answers the motors' CAN frames of `map`
// until stopRequested() or `duration`; hw_bridge publishes BODY_STATE and the leg sensors.
inline void runCanMotors(const World& world, MotorWorld& motor_world, const JointMap& map, const std::string& map_file,
                         double rate_hz, double duration, bool lockstep, const std::string& process_name,
                         MessageBus& bus, const Channels& channels) {
  SocketCanBuses buses = openSocketCanBuses(map.buses());
  const MitMotorCodec codec(map.host_id);
  WorldMotors motors(motor_world, map, codec, buses.by_name);
  SteadyClock clock;
  CanMotorsNodeOptions options;
  options.rate_hz = rate_hz;
  options.duration = duration;
  options.lockstep = lockstep;
  options.process_name = process_name;
  spdlog::info("CAN mode: {} motors on {} buses ({}), {} Hz{}; true body state on {}", kJointCount, buses.sockets.size(),
               map_file, rate_hz, lockstep ? ", lockstep (one step per state request)" : "",
               channels.simGroundTruth().channel);
  CanMotorsNode node(bus, clock, world, motors, channels, options);
  node.run([] { return stopRequested(); },
           [&](Duration timeout) {
             const auto ms = std::chrono::ceil<std::chrono::milliseconds>(timeout).count();
             ::poll(buses.readable.data(), buses.readable.size(), static_cast<int>(ms));
           });
}

}  // namespace walknet
