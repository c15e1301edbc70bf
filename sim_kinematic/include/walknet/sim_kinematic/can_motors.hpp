#pragma once
// The kinematic world as the robot's 18 motors on CAN (sim_kinematic --io can,
// docs/simulator.md "CAN mode"): the full loop agents -> LCM -> hw_bridge -> CAN -> world
// -> CAN -> hw_bridge -> LCM -> agents runs without hardware.
//
// Each motor of the joint map runs the one firmware model (motor_firmware.hpp: every
// command or special frame gets one reply with the present angle, velocity and torque,
// impedance commands are obeyed only in motor mode), and the world turns the commands into
// the joint velocities it steps with. Set zero changes nothing here: the joint map's
// zero_offset is the world's zero. The world has no dynamics, so a motor is modelled
// without inertia: its joint moves at the velocity at which the firmware's PD torque
// tau = kp (p* - q) + kd (v* - q') would vanish, over the step (see jointVelocity()).
//
// Pure: CAN buses in (CanBus&), no LCM, time only as the step length.

#include <array>
#include <cstdint>
#include <functional>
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

// One motor's impedance command, on the joint side (joint angles and gains, after the
// joint map's direction, zero offset and gear ratio).
struct JointImpedance {
  double position = 0.0;  // p* [rad]
  double velocity = 0.0;  // v* [rad/s]
  double kp = 0.0;        // [N m/rad]
  double kd = 0.0;        // [N m s/rad]
};

// The joint velocity [rad/s] a massless joint at angle `angle` reaches over `dt` [s] under
// `command`. With tau = kp (p* - q) + kd (v* - q') = 0 the joint follows
// q' = v* + (kp/kd)(p* - q); with p* held for the step (as the firmware holds the last
// command) this integrates exactly to dq = (p* - q + v* kd/kp)(1 - exp(-dt kp/kd)), which
// is stable at any step length. kd = 0 (pure stiffness): the joint reaches p* within the
// step. kp = 0 (damping only, the bridge's "hold"): q' = v*. kp = kd = 0: no torque, the
// joint stays (the kinematic world has no gravity on the legs).
double jointVelocity(const JointImpedance& command, double angle, double dt);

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
  WorldMotors(KinematicWorld& world, JointMap map, const MotorCodec& codec, std::map<std::string, CanBus*> buses);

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
  // Steps the world by `dt` [s] with the velocities the motors' latest commands give.
  void step(double dt);
  // The commands the world would step with now, for a step of `dt` [s].
  LegCommands jointVelocities(double dt) const;

  // The torque [N m] each joint of `leg` reports: the static torque that holds the
  // world's share of the body weight on a foot on the ground, tau = -J^T f with f the
  // ground's vertical force mass g / feet on the ground, in the body frame; 0 for a foot
  // in the air (massless legs need no torque to swing). The kinematic world computes no
  // forces, so this is synthesised from its contacts; it is what lets the bridge's
  // foot-load estimate find ground contact.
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
  Motor* motorFor(const CanBus& bus, const CanFrame& frame);
  static std::size_t slot(LegId leg, int joint) { return static_cast<std::size_t>(index(leg) * kJointsPerLeg + joint); }
  void handle(CanBus& bus, const CanFrame& frame);
  // The command in force on the joint side.
  JointImpedance jointCommand(const Motor& motor) const;
  ShaftState shaft(const Motor& motor) const;

  KinematicWorld& world_;
  JointMap map_;
  const MotorCodec& codec_;
  std::map<std::string, CanBus*> buses_;
  std::array<Motor, kJointCount> motors_{};
  std::vector<std::pair<CanBus*, CanFrame>> rx_;
  std::vector<CanFrame> bus_rx_;

  WorldMotorsCounters counters_;
};

}  // namespace walknet
