#pragma once
// The closed loop of walknet in one thread, without a bus: six LegControllers, the
// KinematicWorld and the supervisor's setpoint profile, stepped by the tick rule of the
// lockstep programs (docs/channels.md, "Timing"): at tick k each leg computes from its
// sensors and the body state of tick k and from its neighbours' coordination messages and
// the supervisor command of tick k-1; the world then steps with the six commands of tick
// k. Every value passes through the same message converters as between the processes,
// and the run is recorded as the analyser's RunRecord, so that a run here and the same
// scenario run by the programs give the same summary (tests/robustness).

#include <functional>
#include <memory>

#include "walknet/analysis/run_record.hpp"
#include "walknet/body_supervisor/setpoint_profile.hpp"
#include "walknet/kinematics/geometry.hpp"
#include "walknet/leg_agent/parameters.hpp"
#include "walknet/leg_agent/target_net.hpp"
#include "walknet/scenario/scenario.hpp"
#include "walknet/sim_kinematic/kinematic_world.hpp"

namespace walknet::robustness {

// Builds the world a loop runs in, moving `robot` in `config`'s world.
using WorldFactory = std::function<std::unique_ptr<World>(const RobotGeometry& robot, const WorldConfig& config)>;

struct ClosedLoopSetup {
  RobotGeometry world_robot;       // the robot the world moves
  RobotGeometry controller_robot;  // the nominal geometry the leg controllers know
  ControllerParameters parameters;
  TargetNetSet target_nets;
  WorldConfig world;
  SetpointProfile profile = SetpointProfile::constant(true, 0.0, 0.0);
  double duration_s = 30.0;
  WorldFactory make_world;  // empty: the kinematic world
};

// Runs the loop in the world setup.make_world builds (of world_robot and world) until its
// time reaches duration_s (the last tick is recorded, as the world publishes it, but not
// stepped). `observe` sees the world after every step.
analysis::RunRecord runClosedLoop(const ClosedLoopSetup& setup, const std::function<void(const World&)>& observe = {});
// The same loop in a world built by the caller (the physical world of sim_mujoco);
// setup.world_robot and setup.world are then the caller's business, setup.world.dt must
// be the world's step.
analysis::RunRecord runClosedLoopIn(World& world, const ClosedLoopSetup& setup,
                                    const std::function<void(const World&)>& observe = {});

}  // namespace walknet::robustness
