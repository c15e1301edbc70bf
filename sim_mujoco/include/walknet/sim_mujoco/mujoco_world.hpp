#pragma once
// The physical world (docs/simulator.md, "The physical world"): the robot of a geometry
// file as rigid bodies in MuJoCo, its 18 joints driven as the hardware's motors are (the
// MIT impedance law), feet that touch, carry and slip on the ground. It presents the same
// World as the kinematic world (six legs' joint-velocity commands in, sensors and body
// state out, one step of config().dt), so the node, the channels and the tick protocol
// are the kinematic world's.
//
// Pure C++ on MuJoCo: no bus, no clock; time advances only by step(commands).

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <utility>
#include <vector>
#include <string>

#include "walknet/kinematics/geometry.hpp"
#include "walknet/kinematics/leg_kinematics.hpp"
#include "walknet/scenario/scenario.hpp"
#include "walknet/sim_kinematic/terrain.hpp"
#include "walknet/sim_kinematic/world.hpp"

namespace walknet {

// One joint's motor, as the joint map gives it (config/hardware/joint_map.yaml): the MIT
// law's gains on the joint side and the motor's torque limit.
struct JointDrive {
  double kp = 40.0;          // [N m/rad]
  double kd = 1.0;           // [N m s/rad]
  double max_torque = 18.0;  // |tau| cap [N m]
};

// What the physical model assumes beyond the geometry file (docs/simulator.md).
struct PhysicalModelOptions {
  double physics_dt = 0.001;  // MuJoCo's step, the servo rate of the MIT law [s]
  // alpha, beta, gamma: the joint map's defaults (kp 40, beta 60 on the AK70-10; kd 1;
  // torque 18 N m on the AK80-9, 25 on the AK70-10).
  std::array<JointDrive, 3> drive{{{40.0, 1.0, 18.0}, {60.0, 1.0, 25.0}, {40.0, 1.0, 18.0}}};
  // The integrated target stays within this of the measured angle (hw_bridge's
  // max_tracking_error): a blocked joint does not wind up a torque that jumps when it frees.
  double max_tracking_error = 0.3;  // [rad]
  // The stance legs' share of the weight as feed-forward torque (MujocoWorld::
  // gravityFeedForward): without it a loaded joint lags its target by tau / kp and the
  // body sags 2-4 cm through the motors.
  bool gravity_feed_forward = true;
  double armature = 0.01;           // reflected rotor inertia per joint [kg m^2]
  double leg_linear_density = 0.5;  // segment mass per length [kg/m]
  double segment_radius = 0.012;    // capsule radius of coxa, femur, tibia [m]
  double foot_radius = 0.015;       // sphere at the tibia's end [m]
  double friction = 1.0;            // sliding friction of foot (and body) on the ground
  // Elliptic cone, impratio 10: MuJoCo's advice for friction that holds (its soft contacts
  // otherwise let a loaded foot creep); halves the feet's slip in the walk (docs/simulator.md).
  std::string friction_cone = "elliptic";  // pyramidal or elliptic
  double impratio = 10.0;           // frictional over normal impedance (> 1: stiffer friction)
  int noslip_iterations = 0;        // MuJoCo's post-solver that removes the soft contacts' creep
  double contact_force = 3.0;       // a foot touches the ground above this vertical force [N]
  double release_force = 1.0;       // ... and leaves it below this one [N]
  // The body has fallen when its box carries more than this share of the robot's weight
  // (tick mean), or its origin is less than fallen_height above the surface under it [m].
  double fallen_weight_share = 0.25;
  double fallen_height = 0.08;
  double settle_time = 1.0;         // physics time the robot stands in its start posture before tick 0 [s]
  // A pull (scenario pull) draws the body along the pull's line to a point moving at the
  // pull's velocity: a critically damped spring of this time constant [s] (MujocoWorld::
  // applyPull), by a force of at most max_pull_weights times the robot's weight.
  double pull_time_constant = 0.02;
  double max_pull_weights = 3.0;
  // A foot touches a side face (r1, r4) where the ground's normal is within this of the
  // horizontal (|n_z| below it): steeper than 60 degrees.
  double face_normal_z = 0.5;
};

// The MJCF model of `robot` (body box, per leg coxa/femur/tibia capsules on hinges with
// the geometry's axes, axis errors and limits, foot spheres, one torque motor per joint
// named <leg>_<joint>, a clamp per foot) on `terrain`'s ground (the floor: a plane, boxes
// along a ramped profile, or boxes on the grid of the `compliant` patches, soft inside
// them; each column a box). Throws std::invalid_argument for an unusable geometry
// (non-positive lengths or masses, non-finite numbers) or a terrain of more columns than
// the physical world builds.
std::string mujocoModelXml(const RobotGeometry& robot, const PhysicalModelOptions& options,
                           const Terrain& terrain = Terrain(), const std::vector<CompliantPatch>& compliant = {});

class MujocoWorld : public World {
 public:
  static constexpr double kNoSupportPolygon = -1.0;

  // Puts the robot in config.start on the scenario's terrain and lets it settle. Throws
  // std::invalid_argument naming the problem for a scenario the physical world does not
  // model (ramps along both axes, compliant ground on a ramp), an unreachable start
  // posture or a model MuJoCo rejects.
  MujocoWorld(RobotGeometry robot, WorldConfig config, PhysicalModelOptions options = {});
  ~MujocoWorld() override;
  MujocoWorld(const MujocoWorld&) = delete;
  MujocoWorld& operator=(const MujocoWorld&) = delete;

  // config().dt of physics: dt / physics_dt MuJoCo steps, the MIT law at each. Throws
  // std::runtime_error if the simulation diverges (non-finite state).
  void step(const LegCommands& commands) override;
  // The CAN mode (docs/simulator.md, "CAN mode"): config().dt of physics with each joint
  // driven by its motor's own impedance command at every physics step (the motor's servo
  // loop), tau = clamp(kp (p* - q) + kd (v* - q') + tau_ff, the command's torque range,
  // the model's motor limit); a joint without a command gets no torque. A command with a
  // non-finite number is none (counted in non_finite_commands): NaN never reaches MuJoCo.
  void stepMotors(const JointImpedances& commands);

  double time() const override { return double(tick_) * config_.dt; }
  std::int64_t tick() const override { return tick_; }
  const BodyOutput& body() const override { return body_; }
  const LegOutput& leg(LegId id) const override { return legs_[index(id)]; }
  const WorldCounters& counters() const override { return counters_; }
  const RobotGeometry& robot() const override { return robot_; }
  const WorldConfig& config() const override { return config_; }
  const PhysicalModelOptions& options() const { return options_; }
  const Terrain& terrain() const override { return terrain_; }
  // Whether the clamp of scenario clamp_foot holds the leg's foot now.
  bool clamped(LegId id) const { return clamped_[index(id)]; }

  // The motors' torques of the last physics step [N m]; the targets of the MIT law [rad].
  const JointAngles& jointTorque(LegId id) const { return torque_[index(id)]; }
  // The joints' velocities at the last physics step (an encoder's, not the tick's mean) [rad/s].
  JointAngles jointVelocity(LegId id) const { return measuredVelocity(index(id)); }
  const JointAngles& jointTarget(LegId id) const { return target_[index(id)]; }
  std::int64_t physicsSteps() const { return physics_steps_; }
  int physicsStepsPerTick() const { return substeps_; }
  double totalMass() const;

 private:
  struct Mujoco;
  struct GroundContacts {
    std::array<double, kLegCount> load{};  // vertical force of the ground on each foot [N]
    std::array<Eigen::Vector3d, kLegCount> point{};  // where (meaningful where the load is > 0)
    // The outward normal of a side face the foot touches (zero if none), world frame.
    std::array<Eigen::Vector3d, kLegCount> face_normal{};
    std::array<bool, kLegCount> tibia_touches{}, femur_touches{};
    double body_load = 0.0;  // vertical force of the ground on the body box [N]
  };
  bool active(const std::vector<LegWindow>& windows, int leg) const;
  void clampFeet();
  void gravityFeedForward(const LegCommands& commands);
  void applyPull();
  GroundContacts groundContacts() const;
  // The motors' commands of one physics step.
  using Drive = std::function<JointImpedances()>;
  void advance(const Drive& drive);
  void runTick(const Drive& drive);
  void positionsOfTheState();
  // The velocity commands' drive: q_des advanced by one physics step, the joint map's gains.
  JointImpedances velocityDrive(const std::array<JointAngles, kLegCount>& velocity);
  void physicsStep(const JointImpedances& drive);
  void updateOutputs(const std::array<JointAngles, kLegCount>& previous_angles, const Pose& previous_pose,
                     bool count_events);
  JointAngles measuredAngles(int leg) const;
  JointAngles measuredVelocity(int leg) const;
  Pose bodyPose() const;

  RobotGeometry robot_;
  WorldConfig config_;
  PhysicalModelOptions options_;
  std::unique_ptr<Mujoco> mj_;
  int substeps_ = 10;
  std::int64_t tick_ = 0;
  std::int64_t physics_steps_ = 0;
  std::array<JointAngles, kLegCount> target_{};
  std::array<JointAngles, kLegCount> torque_{};
  std::array<double, kLegCount> slip_{};  // of each foot over the current tick [m]
  std::array<double, kLegCount> force_sum_{};  // vertical ground force on each foot summed over the tick's physics steps [N]
  double body_load_sum_ = 0.0;  // the ground's vertical force on the body box, summed over the tick [N]
  // Of the tick's physics steps: the last side face each foot touched (zero: none), and
  // whether its tibia or femur touched the ground.
  std::array<Eigen::Vector3d, kLegCount> face_normal_{};
  std::array<bool, kLegCount> tibia_touched_{}, femur_touched_{};
  std::array<bool, kLegCount> clamped_{};
  std::array<bool, kLegCount> commanded_stance_{};  // the leg's last valid command was a stance one
  std::array<JointAngles, kLegCount> feed_forward_{};  // tau_ff of the velocity drive [N m]
  std::vector<LegKinematics> kinematics_;
  Terrain terrain_;
  // Of each pull in its window: where the body was and the physics time when it began.
  std::vector<std::optional<std::pair<Eigen::Vector3d, double>>> pull_start_;
  std::array<LegOutput, kLegCount> legs_{};
  BodyOutput body_;
  WorldCounters counters_;
};

}  // namespace walknet
