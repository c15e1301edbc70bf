#pragma once
// Scripted legs for tests and benchmarks of the world: an open-loop tripod gait that
// answers every LEG_SENSOR_<leg> tick with a LEG_COMMAND_<leg> for that tick.
// It is NOT Walknet (no selector, no coordination); it only makes the world walk
// deterministically, so that lockstep runs can be compared bit for bit.

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "walknet/kinematics/geometry.hpp"
#include "walknet/kinematics/leg_kinematics.hpp"
#include "walknet/legs.hpp"
#include "walknet/message_bus/message_bus.hpp"
#include "walknet/message_bus/topics.hpp"

namespace walknet {

// Legs L1, R2, L3 swing together, then R1, L2, R3. Each foot follows a path in the body
// frame around where it stood at the first tick: in stance straight back along x at
// constant speed (so that all stance feet move as one rigid body would), in swing forward
// again on a half-sine arc that ends slightly below the ground, so that the foot finds it.
// Joint velocities come from the leg's inverse kinematics.
class ScriptedTripodGait {
 public:
  struct Params {
    double period = 1.0;      // one step cycle [s]
    double stroke = 0.08;     // foot travel along x per stance [m]
    double lift = 0.05;       // swing height [m]
    double search = 0.02;     // depth below the start height at the end of swing [m]
  };
  ScriptedTripodGait(const RobotGeometry& robot, Params params);

  // Joint velocities that bring `measured` to the path point of time t + dt. A swing
  // foot that has found the ground holds still until its stance begins.
  JointAngles velocity(LegId leg, double t, double dt, const JointAngles& measured, bool ground_contact);

 private:
  Eigen::Vector3d footTarget(LegId leg, double t) const;
  Params params_;
  std::vector<LegKinematics> kinematics_;
  std::array<std::optional<Eigen::Vector3d>, kLegCount> base_{};
  std::array<bool, kLegCount> left_ground_{};  // in this swing
};

class ScriptedLegs {
 public:
  ScriptedLegs(MessageBus& bus, const Channels& channels, const RobotGeometry& robot, double dt,
               ScriptedTripodGait::Params params = {});
  // Publishes "ready" (state 1 before the first tick, 2 after) on STATUS_leg_agent_<leg>.
  void announce(std::int64_t wall_utime);
  std::int64_t commandsSent() const { return commands_sent_; }
  std::int64_t lastTick() const { return last_tick_; }

 private:
  void onSensor(LegId leg, const leg_sensor_t& msg);
  MessageBus& bus_;
  Channels channels_;
  double dt_;
  ScriptedTripodGait gait_;
  std::int64_t commands_sent_ = 0;
  std::int64_t last_tick_ = -1;
  std::array<std::int64_t, kLegCount> answered_tick_{-1, -1, -1, -1, -1, -1};
  std::array<leg_command_t, kLegCount> last_command_{};
  std::vector<Subscription> subscriptions_;
};

}  // namespace walknet
