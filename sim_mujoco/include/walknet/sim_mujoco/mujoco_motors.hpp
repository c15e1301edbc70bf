#pragma once
// The physical world behind the robot's 18 motors (sim_mujoco --io can; docs/simulator.md,
// "CAN mode"): WorldMotors does the frames and the firmware, this gives it MujocoWorld's
// joints. Each joint obeys exactly what its motor got on the wire, at every physics step
// (the motor's servo loop): tau = kp (p* - q) + kd (v* - q') + tau_ff within the motor's
// range, none out of motor mode (the joint hangs under gravity). The replies carry the
// joint's angle and velocity of the last physics step and the torque that was applied.
//
// Pure: no LCM, time only as the step length.

#include "walknet/actuator/joint_map.hpp"
#include "walknet/sim_kinematic/can_motors.hpp"
#include "walknet/sim_mujoco/mujoco_world.hpp"

namespace walknet {

class MujocoMotorWorld : public MotorWorld {
 public:
  explicit MujocoMotorWorld(MujocoWorld& world) : world_(world) {}

  // Whole ticks of the world's config().dt (physics_dt in sim_mujoco --io can), the rest
  // carried to the next step: steps of any length add up to the clock's time. Until a
  // motor first enters motor mode the robot is held in its settled start posture and the
  // physics does not run, as one holds a robot on its feet while its motors are switched
  // on (else it would lie on its belly before the bridge is active, and Walknet does not
  // stand up); from then on a motor out of motor mode gives no torque.
  void step(const JointImpedances& commands, double dt) override;
  JointState joint(LegId leg, int joint) const override;
  // Still held at the start (no motor has entered motor mode yet).
  bool held() const { return !released_; }

 private:
  MujocoWorld& world_;
  double carry_ = 0.0;  // [s] of steps not yet a whole tick
  bool released_ = false;
};

// `model` with each joint's motor limit (the MJCF's ctrlrange) raised to the largest
// torque the joint map's motors of that joint give on the joint side, so that in the CAN
// mode the motors' own range is the limit that acts.
PhysicalModelOptions withJointMapTorques(PhysicalModelOptions model, const JointMap& map);

}  // namespace walknet
