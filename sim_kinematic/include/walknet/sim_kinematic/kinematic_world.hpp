#pragma once
// The kinematic world that closes Walknet's loop through the environment
// (docs/model.md, "The loop through the environment", steps 1-6): legs move by their
// commanded joint velocities, the body pose is fitted to the feet on the ground, and the
// stance legs' joint angles are then set so that their feet stay put. The difference
// between commanded and resulting angles is the passive movement the sensors report,
// which the stance net's positive feedback needs (Cruse et al. 1998, Fig. 4).
//
// Pure C++/Eigen: no bus, no clock; time advances only by step(commands, dt).

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <random>
#include <vector>

#include "walknet/kinematics/body_fit.hpp"
#include "walknet/kinematics/geometry.hpp"
#include "walknet/kinematics/leg_kinematics.hpp"
#include "walknet/scenario/scenario.hpp"
#include "walknet/sim_kinematic/terrain.hpp"

namespace walknet {

// One leg's command for one step. Invalid (absent, late, e-stopped) or non-finite
// commands keep the leg's joints still.
struct LegCommandInput {
  JointAngles velocity = JointAngles::Zero();  // alpha, beta, gamma [rad/s]
  bool valid = false;
};
using LegCommands = std::array<LegCommandInput, kLegCount>;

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

// A swing leg giving way to a face it is pressed against: the angles that put the foot
// at `on_face` (world; the commanded foot with its coordinate across the face put on the
// face), so that the foot slides along the face with what its command moves along it
// (damped least squares from the commanded angles). Then, if the foot is still beyond the
// face (out of reach, a joint at its limit), the angles nearest to those (least joint
// motion) that put it on or outside the face with outward normal `normal`: Gauss-Newton
// on that one constraint, a joint at its limit no longer taking part. (The least joint
// motion alone moves the foot along J Jᵀn, which is not the face's normal: it drifted up
// and away from the face as it was pressed against it.)
JointAngles yieldToFace(const LegKinematics& kin, const LegGeometry& geometry, const Pose& pose, JointAngles q,
                        const Eigen::Vector3d& on_face, const Eigen::Vector3d& normal);

class KinematicWorld {
 public:
  // Reported as stability_margin when fewer than three feet are on the ground.
  static constexpr double kNoSupportPolygon = -1.0;

  // Puts the robot in config.start on the terrain; throws std::invalid_argument naming
  // the leg if the starting posture cannot be reached within the joint limits.
  KinematicWorld(RobotGeometry robot, WorldConfig config);

  // One world step of length dt [s] (> 0). Throws std::invalid_argument for a bad dt.
  void step(const LegCommands& commands, double dt);
  void step(const LegCommands& commands) { step(commands, config_.dt); }

  double time() const { return double(time_ns_) / 1e9; }  // simulated time [s]
  std::int64_t tick() const { return tick_; }    // steps taken
  const BodyOutput& body() const { return body_; }
  const LegOutput& leg(LegId id) const { return legs_[index(id)]; }
  const WorldCounters& counters() const { return counters_; }
  const RobotGeometry& robot() const { return robot_; }
  const WorldConfig& config() const { return config_; }
  const Terrain& terrain() const { return terrain_; }
  const LegKinematics& kinematics(LegId id) const { return kinematics_[index(id)]; }
  // The fixed world point of a foot on the ground (meaningful while ground_contact).
  const Eigen::Vector3d& groundPoint(LegId id) const { return ground_point_[index(id)]; }

 private:
  struct LiftOffFit;
  JointAngles commandedAngles(int leg, const LegCommandInput& command, double dt);
  void moveCompliantGround(double dt);
  JointAngles whereThePathMeetsTheGround(int leg, const Pose& pose, const JointAngles& from,
                                         const JointAngles& to) const;
  void holdFrozenFeetUnderTheBody(const std::array<Eigen::Vector3d, kLegCount>& body_feet,
                                  const std::array<bool, kLegCount>& frozen, std::array<bool, kLegCount>& in_fit);
  LiftOffFit fitWithLiftOff(const std::array<Eigen::Vector3d, kLegCount>& body_feet,
                            const std::array<Eigen::Vector3d, kLegCount>& reach, std::array<bool, kLegCount> in_fit,
                            const std::array<bool, kLegCount>& may_lift, const std::array<bool, kLegCount>& frozen,
                            const Pose& fallback, double dt) const;
  double supportMargin(const Pose& pose, const std::array<bool, kLegCount>& feet) const;
  double heightAboveSurface(const Pose& pose) const;
  Pose fallenPose(const Pose& from) const;
  void settleFeetOnGround(const Pose& pose);
  bool active(const std::vector<LegWindow>& windows, int leg) const;
  void updateOutputs(const std::array<JointAngles, kLegCount>& previous, const Pose& previous_pose, double dt);

  RobotGeometry robot_;
  WorldConfig config_;
  Terrain terrain_;
  std::vector<LegKinematics> kinematics_;         // one per leg, by index
  std::vector<LegKinematics> femur_kinematics_;   // the same legs without tibia: knee positions

  // Whole nanoseconds: summing dt = 0.01 in a double falls behind (3.9999999999999587 s
  // after 400 steps), and a scenario window from 4.0 s then began and ended a tick late.
  std::int64_t time_ns_ = 0;
  std::int64_t tick_ = 0;
  Pose pose_;
  bool fallen_ = false;
  std::array<JointAngles, kLegCount> angles_{};
  std::array<bool, kLegCount> contact_{};
  std::array<Eigen::Vector3d, kLegCount> ground_point_{};
  std::array<double, kLegCount> sink_{};  // how far a foot has sunk into compliant ground [m]
  std::array<Eigen::Vector2d, kLegCount> drift_velocity_{};  // of a foot's ground point on compliant ground [m/s]
  // Each stance leg's tarsus spring: its deflection along the body z axis from the centre
  // of its travel (+ compressed: the foot nearer the body than the joints put it) [m].
  std::array<double, kLegCount> tarsus_{};
  std::mt19937_64 rng_;
  std::normal_distribution<double> unit_normal_{0.0, 1.0};

  std::array<LegOutput, kLegCount> legs_{};
  BodyOutput body_;
  WorldCounters counters_;
};

}  // namespace walknet
