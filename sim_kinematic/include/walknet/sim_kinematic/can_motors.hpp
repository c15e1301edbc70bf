#pragma once
// A world as the robot's 18 motors on CAN (sim_kinematic --io can, sim_mujoco --io can;
// docs/simulator.md "CAN mode"): the full loop agents -> LCM -> hw_bridge -> CAN -> world
// -> CAN -> hw_bridge -> LCM -> agents runs without hardware.
//
// Each motor of the joint map runs the one firmware model (motor_firmware.hpp: every
// command or special frame gets one reply with the present angle, velocity and torque,
// impedance commands are obeyed only in motor mode); WorldMotors does the frames, a
// MotorWorld is what the motors turn: it steps with the commands in force and says what
// each joint's encoder and torque are. Two implement it: KinematicMotorWorld below (no
// dynamics: the command becomes a joint velocity, the torque is static balance) and the
// physical world's MujocoMotorWorld (sim_mujoco/mujoco_motors.hpp: the MIT law in
// physics). Set zero changes nothing here: the joint map's zero_offset is the world's zero.
//
// Pure: CAN buses in (CanBus&), no LCM, time only as the step length.

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <map>
#include <string>
#include <vector>

#include "walknet/actuator/can_bus.hpp"
#include "walknet/actuator/joint_map.hpp"
#include "walknet/actuator/motor_codec.hpp"
#include "walknet/actuator/motor_firmware.hpp"
#include "walknet/sim_kinematic/kinematic_world.hpp"

namespace walknet {

// The joint velocity [rad/s] a massless joint at angle `angle` reaches over `dt` [s] under
// `command`. With tau = kp (p* - q) + kd (v* - q') = 0 the joint follows
// q' = v* + (kp/kd)(p* - q); with p* held for the step (as the firmware holds the last
// command) this integrates exactly to dq = (p* - q + v* kd/kp)(1 - exp(-dt kp/kd)), which
// is stable at any step length. kd = 0 (pure stiffness): the joint reaches p* within the
// step. kp = 0 (damping only, the bridge's "hold"): q' = v*. kp = kd = 0: no torque, the
// joint stays (the kinematic world has no gravity on the legs).
// The feed-forward torque and the torque range play no part (no forces in that world).
double jointVelocity(const JointImpedance& command, double angle, double dt);

// What a motor measures of its joint, on the joint side.
struct JointState {
  double angle = 0.0;     // [rad]
  double velocity = 0.0;  // [rad/s]
  double torque = 0.0;    // the torque the motor produces [N m]
};

// A world behind the motors: what WorldMotors drives.
class MotorWorld {
 public:
  virtual ~MotorWorld() = default;
  // A step of `dt` [s] with the motors' commands in force, held over the step (the
  // firmware holds the last command); a joint without one gets no torque.
  virtual void step(const JointImpedances& commands, double dt) = 0;
  // The joint's state now, as its motor's reply reports it.
  virtual JointState joint(LegId leg, int joint) const = 0;
};

// The kinematic world behind the motors. It has no dynamics, so a motor is modelled
// without inertia: its joint moves at the velocity at which the firmware's PD torque
// tau = kp (p* - q) + kd (v* - q') would vanish, over the step (jointVelocity()); a joint
// without a command stays (the legs carry no weight of their own). The torque is
// synthesised (jointTorques()).
class KinematicMotorWorld : public MotorWorld {
 public:
  explicit KinematicMotorWorld(KinematicWorld& world) : world_(world) {}
  void step(const JointImpedances& commands, double dt) override;
  JointState joint(LegId leg, int joint) const override;
  // The commands the world steps with for these motor commands over `dt` [s].
  LegCommands jointVelocities(const JointImpedances& commands, double dt) const;
  // The torque [N m] each joint of `leg` reports: the static torque that holds the
  // world's share of the body weight on a foot on the ground, tau = -J^T f with f the
  // ground's vertical force mass g / feet on the ground, in the body frame; 0 for a foot
  // in the air (massless legs need no torque to swing). The kinematic world computes no
  // forces, so this is synthesised from its contacts; it is what lets the bridge's
  // foot-load estimate find ground contact.
  Eigen::Vector3d jointTorques(LegId leg) const;

 private:
  KinematicWorld& world_;
};

struct WorldMotorsCounters {
  std::uint64_t frames_received = 0;  // frames addressed to one of the motors
  std::uint64_t commands = 0;         // impedance commands obeyed (in motor mode)
  std::uint64_t ignored_commands = 0; // impedance commands outside motor mode (the firmware ignores them)
  std::uint64_t special_frames = 0;   // enter / exit motor mode, set zero
  std::uint64_t replies_sent = 0;
  std::uint64_t send_failures = 0;
  std::uint64_t unknown_frames = 0;   // frames of the protocol for no motor of the map, and foreign frames
  std::uint64_t steps = 0;
  std::uint64_t repeated_frames = 0;  // frames equal to the one their motor got before (state requests)
};

class WorldMotors {
 public:
  // `buses` maps the joint map's interface names to buses (all must be present); the
  // world, the codec and the buses must outlive this object. Sets each bus's filters to
  // the ids of its motors.
  WorldMotors(MotorWorld& world, JointMap map, const MotorCodec& codec, std::map<std::string, CanBus*> buses);
  // The kinematic world behind the motors (a KinematicMotorWorld of its own).
  WorldMotors(KinematicWorld& world, JointMap map, const MotorCodec& codec, std::map<std::string, CanBus*> buses);
  WorldMotors(const WorldMotors&) = delete;
  WorldMotors& operator=(const WorldMotors&) = delete;

  // Reads every frame waiting on the buses and answers each one addressed to a motor of
  // the map. `before_answering`, if given, is called once when frames were read, before
  // they are answered (CanMotorsNode steps the world there, so that the replies carry the
  // state of the moment the frames arrived). Returns the number of frames read.
  // `before_request`, if given, is called right before a state request (a frame that
  // repeats its motor's last one: hw_bridge's sample; a motor answers every frame, and the
  // same command again changes nothing) to a motor that got a new frame since the last
  // disarm() is answered, also in the middle of the frames read at once. A command that
  // happens to repeat the last one (a joint at rest) is a repeat too, but its motor got no
  // new frame in between. The lockstep world steps and disarms there.
  std::size_t serviceBuses(const std::function<void()>& before_answering = {},
                           const std::function<void()>& before_request = {});
  void disarm();
  // Steps the world by `dt` [s] with the motors' latest commands.
  void step(double dt);
  // The commands in force on the joint side: a motor's latest impedance command in motor
  // mode (all zero from entering it to the first command), none outside it.
  JointImpedances commands() const;

  // The torque [N m] each joint of `leg` reports (the world's: MotorWorld::joint()).
  Eigen::Vector3d jointTorques(LegId leg) const;

  bool inMotorMode(LegId leg, int joint) const { return motors_[slot(leg, joint)].firmware->motorMode(); }
  int motorsInMotorMode() const;
  const WorldMotorsCounters& counters() const { return counters_; }
  const JointMap& jointMap() const { return map_; }

 private:
  struct Motor {
    const JointConfig* config = nullptr;
    CanBus* bus = nullptr;
    std::optional<MotorFirmware> firmware;
    std::optional<CanFrame> last_frame;  // the frame this motor got last
    bool armed = false;                  // got a new frame (not a repeat) since disarm()
  };
  WorldMotors(std::unique_ptr<MotorWorld> owned, JointMap map, const MotorCodec& codec,
              std::map<std::string, CanBus*> buses);
  Motor* motorFor(const CanBus& bus, const CanFrame& frame);
  static std::size_t slot(LegId leg, int joint) { return static_cast<std::size_t>(index(leg) * kJointsPerLeg + joint); }
  void handle(CanBus& bus, const CanFrame& frame);
  // The command in force on the joint side.
  JointImpedance jointCommand(const Motor& motor) const;
  ShaftState shaft(const Motor& motor) const;

  std::unique_ptr<MotorWorld> owned_world_;  // the kinematic world's adapter, when made here
  MotorWorld& world_;
  JointMap map_;
  const MotorCodec& codec_;
  std::map<std::string, CanBus*> buses_;
  std::array<Motor, kJointCount> motors_{};
  std::vector<std::pair<CanBus*, CanFrame>> rx_;
  std::vector<CanFrame> bus_rx_;

  WorldMotorsCounters counters_;
};

}  // namespace walknet
