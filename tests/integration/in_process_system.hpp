#pragma once
// All eight components of walknet in one process on one memq:// bus — the simulator in
// lockstep, the supervisor and six leg agents, the same nodes the programs run. Shared by
// eight_components_memq_test, obstacle_sweep_test and closed_loop_benchmark.

#include <functional>
#include <memory>
#include <vector>

#include "walknet/body_supervisor/supervisor_node.hpp"
#include "walknet/leg_agent/leg_agent_node.hpp"
#include "walknet/message_bus/lcm_bus.hpp"
#include "walknet/sim_kinematic/kinematic_world.hpp"
#include "walknet/sim_kinematic/sim_node.hpp"

namespace walknet {

inline const std::string kConfig = std::string(WALKNET_SOURCE_DIR) + "/config/";

struct Outcome {
  Eigen::Vector3d position;
  double yaw = 0;
  WorldCounters counters;
  std::int64_t ticks = 0;
  std::uint64_t commands_missing = 0;
};

// On flat ground unless `world` says otherwise (the robot is the nominal one); `observe`
// sees the world between polls of the nodes.
inline Outcome walkInOneProcess(double seconds, double v_ref,
                                const WorldConfig& world_config = loadScenario(kConfig + "scenarios/flat.yaml"),
                                const std::function<void(const KinematicWorld&)>& observe = {}) {
  LcmBus bus("memq://");
  SteadyClock clock;
  const Channels channels("MEMQ_");
  const RobotGeometry robot = loadRobotGeometry(kConfig + "robots/stick_insect.yaml");
  const ControllerParameters parameters = loadControllerParameters(kConfig + "controller.yaml");
  const TargetNetSet nets = loadTargetNets(kConfig + "target_net.yaml");

  SupervisorNode supervisor(bus, clock, channels, SetpointProfile::constant(true, v_ref, 0.0), 20.0);
  std::vector<std::unique_ptr<LegAgentNode>> agents;
  for (LegId leg : kAllLegs)
    agents.push_back(std::make_unique<LegAgentNode>(
        bus, clock, channels, LegController(robot.leg(leg), parameters, nets.for_leg[index(leg)]), parameters.timing));
  KinematicWorld world(robot, world_config);
  SimNodeOptions options;
  options.mode = SimMode::Lockstep;
  options.duration = seconds;
  options.print_status = false;
  SimNode sim(bus, clock, world, channels, options);
  sim.run([&] {
    supervisor.poll();
    for (auto& agent : agents) agent->poll();
    if (observe) observe(world);
    return false;
  });
  return {world.body().pose.translation, world.body().roll_pitch_yaw.z(), world.counters(), sim.stats().ticks,
          sim.stats().commands_missing};
}

}  // namespace walknet
