#pragma once
// What a world presents to the process that runs it (SimNode) and to the closed loop
// (robustness): the six legs' joint-velocity commands in, one step of config().dt, the
// legs' sensors and the body's state out. Two worlds implement it: KinematicWorld (the
// paper's, docs/simulator.md) and MujocoWorld (the physical one, sim_mujoco/), so that
// the channels, the tick protocol and the node's code are the same for both.

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <limits>
#include <optional>

#include "walknet/kinematics/body_fit.hpp"
#include "walknet/kinematics/geometry.hpp"
#include "walknet/legs.hpp"
#include "walknet/scenario/scenario.hpp"
#include "walknet/sim_kinematic/terrain.hpp"

namespace walknet {

// One leg's command for one step. Invalid (absent, late, e-stopped) or non-finite
// commands keep the leg's joints still.
struct LegCommandInput {
  JointAngles velocity = JointAngles::Zero();  // alpha, beta, gamma [rad/s]
  bool valid = false;
  // The agent is in stance (leg_command_t.state 0). The kinematic world does not read it;
  // the physical world's motors start a swing's position targets from the measured angles.
  bool stance = false;
};
using LegCommands = std::array<LegCommandInput, kLegCount>;

// One motor's impedance command on the joint side (the joint map's direction, zero offset
// and gear ratio applied): the motor's torque is
// tau = clamp(kp (position - q) + kd (velocity - q') + torque, min_torque, max_torque).
// The CAN mode (docs/simulator.md) drives the worlds with what the motors got on the wire.
struct JointImpedance {
  double position = 0.0;  // p* [rad]
  double velocity = 0.0;  // v* [rad/s]
  double kp = 0.0;        // [N m/rad]
  double kd = 0.0;        // [N m s/rad]
  double torque = 0.0;    // feed-forward [N m]
  // The motor's torque range on the joint side, which the firmware clamps to [N m].
  double min_torque = -std::numeric_limits<double>::infinity();
  double max_torque = std::numeric_limits<double>::infinity();
};
// Per leg and joint (alpha, beta, gamma) the command in force; none: the motor is out of
// motor mode and gives no torque.
using JointImpedances = std::array<std::array<std::optional<JointImpedance>, 3>, kLegCount>;

// Obstacle inputs of the swing net's avoidance reflex (docs/model.md, "Avoidance reflex").
enum ObstacleInput : int {
  kFootBlockedForward = 0,  // r1: the foot presses against a face in front of it (normal back along the body axis), or a top
  kTibiaInBlock = 1,        // r2: the tibia segment passes through a block
  kKneeInBlock = 2,         // r3: the femur-tibia joint is inside a block
  kFootBlockedSideways = 3  // r4: ... a face whose normal is across the body axis
};

// What one leg's sensors report after a step.
struct LegOutput {
  JointAngles angles = JointAngles::Zero();    // [rad]
  JointAngles velocity = JointAngles::Zero();  // (angles - previous angles) / dt: commanded + passive [rad/s]
  double load = 0.0;     // its share of mass * g, by its spring's force (docs/simulator.md) [N]
  double tarsus = 0.0;   // deflection of its tarsus spring along the body z axis, + compressed [m]
  bool ground_contact = false;
  std::array<double, 4> obstacle{};            // r1..r4, 0 or 1
  Eigen::Vector3d foot_world = Eigen::Vector3d::Zero();  // where the foot (the spring's end) is [m]
  double slip = 0.0;                           // how far the foot slid on the ground this step [m]
};

struct BodyOutput {
  Pose pose;                                             // body frame -> world
  Eigen::Vector3d roll_pitch_yaw = Eigen::Vector3d::Zero();  // [rad]
  double forward_speed = 0.0;    // velocity along the body x axis over the last step [m/s]
  double yaw_rate = 0.0;         // [rad/s], + = turning left
  double height = 0.0;           // body origin above the surface under it [m]
  int legs_in_stance = 0;        // feet on the ground
  bool supported = false;        // >= 3 feet on the ground, centre of mass inside their polygon
  bool fallen = false;           // the body lies on the ground
  double stability_margin = 0.0; // of the centre of mass inside the support polygon; < 0 outside,
                                 // kNoSupportPolygon with fewer than three feet [m]
  double strain = 0.0;           // largest residual of the body fit (feet that disagree with a rigid motion) [m]
  double slip = 0.0;             // largest distance a foot slid on the ground this step [m]
};

// Counts of events since construction, for status lines and tests.
struct WorldCounters {
  std::uint64_t steps = 0;
  std::uint64_t non_finite_commands = 0;
  std::uint64_t touch_downs = 0;
  std::uint64_t lift_offs = 0;
  std::uint64_t falls = 0;
  std::uint64_t lifts = 0;            // the legs raised a fallen body
  std::uint64_t obstacle_hits = 0;    // swing-leg steps blocked by a block
  std::uint64_t slips = 0;            // foot-steps with slip > 1e-6 m
};

// The joint angles that put `leg`'s foot at `foot` (body frame) at the start of a world;
// throws std::invalid_argument naming the leg and the scenario's fields to change if it
// cannot reach it within its limits. Both worlds start their legs with it.
JointAngles startPostureAngles(const RobotGeometry& robot, LegId leg, const Eigen::Vector3d& foot);

class World {
 public:
  virtual ~World() = default;
  // One step of config().dt with these commands.
  virtual void step(const LegCommands& commands) = 0;
  virtual double time() const = 0;          // simulated time [s]
  virtual std::int64_t tick() const = 0;    // steps taken
  virtual const BodyOutput& body() const = 0;
  virtual const LegOutput& leg(LegId id) const = 0;
  virtual const WorldCounters& counters() const = 0;
  virtual const RobotGeometry& robot() const = 0;
  virtual const WorldConfig& config() const = 0;
  // The ground the scenario gives (the physical world builds its geometry from it).
  virtual const Terrain& terrain() const = 0;
};

}  // namespace walknet
