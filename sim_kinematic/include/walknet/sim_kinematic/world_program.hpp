#pragma once
// What the two world programs (sim_kinematic, sim_mujoco) share: the options of a process
// that runs a World on SimNode, and the scenario and robot they name. Only the mains
// include this (it needs CLI11); the libraries stay free of it.

#include <CLI/CLI.hpp>

#include <string>

#include "walknet/config_file.hpp"
#include "walknet/scenario/scenario.hpp"
#include "walknet/sim_kinematic/sim_node.hpp"

namespace walknet {

struct WorldProgramOptions {
  std::string scenario_file;  // empty: flat ground, standing start
  std::string robot_file;     // empty: the scenario's, else defaultRobotFile()
  std::string mode = "realtime";
};

// --scenario, --robot, --mode, --duration, --rate, --wait-for-agents, --command-timeout.
inline void addWorldProgramOptions(CLI::App& app, WorldProgramOptions& world, SimNodeOptions& node) {
  app.add_option("--scenario", world.scenario_file, "scenario YAML (config/scenarios/*.yaml); default: flat ground")
      ->check(CLI::ExistingFile);
  app.add_option("--robot", world.robot_file, "robot geometry YAML, overrides the scenario's; default: " + defaultRobotFile())
      ->check(CLI::ExistingFile);
  app.add_option("--mode", world.mode,
                 "realtime: fixed rate by the wall clock, late commands = joints still; lockstep: next tick as soon as "
                 "all six commands arrived (deterministic)")
      ->check(CLI::IsMember({"realtime", "lockstep"}))
      ->capture_default_str();
  app.add_option("--duration", node.duration, "simulated seconds to run; 0 = until Ctrl-C")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--rate", node.rate_hz, "realtime steps per wall second; default 1/dt of the scenario")
      ->check(CLI::PositiveNumber);
  app.add_option("--wait-for-agents", node.wait_for_agents,
                 "lockstep: leg agents that must report ready (STATUS_leg_agent_<leg>) before tick 0")
      ->check(CLI::Range(0, 6))
      ->capture_default_str();
  app.add_option("--command-timeout", node.command_timeout,
                 "lockstep: a leg silent this long [s] is treated as absent (joints still) so the world does not hang")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
}

// The scenario the options name (flat ground without one), and the robot file: --robot,
// else the scenario's, else the default. Throws ConfigError naming the file and field.
inline WorldConfig loadWorldProgramScenario(WorldProgramOptions& world) {
  WorldConfig config = world.scenario_file.empty() ? WorldConfig{} : loadScenario(world.scenario_file);
  if (world.robot_file.empty()) world.robot_file = config.robot_file.empty() ? defaultRobotFile() : config.robot_file;
  return config;
}

}  // namespace walknet
