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
#include "walknet/sim_kinematic/world.hpp"

namespace walknet {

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

class KinematicWorld : public World {
 public:
  // Reported as stability_margin when fewer than three feet are on the ground.
  static constexpr double kNoSupportPolygon = -1.0;

  // Puts the robot in config.start on the terrain; throws std::invalid_argument naming
  // the leg if the starting posture cannot be reached within the joint limits.
  KinematicWorld(RobotGeometry robot, WorldConfig config);

  // One world step of length dt [s] (> 0). Throws std::invalid_argument for a bad dt.
  void step(const LegCommands& commands, double dt);
  void step(const LegCommands& commands) override { step(commands, config_.dt); }

  double time() const override { return double(time_ns_) / 1e9; }  // simulated time [s]
  std::int64_t tick() const override { return tick_; }    // steps taken
  const BodyOutput& body() const override { return body_; }
  const LegOutput& leg(LegId id) const override { return legs_[index(id)]; }
  const WorldCounters& counters() const override { return counters_; }
  const RobotGeometry& robot() const override { return robot_; }
  const WorldConfig& config() const override { return config_; }
  const Terrain& terrain() const override { return terrain_; }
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
