#pragma once
// Motors that speak a MotorCodec protocol, for hardware-in-the-loop tests without
// hardware: each runs the one firmware model (motor_firmware.hpp: it answers every frame
// addressed to it, obeys impedance commands in motor mode, can be told to fail) on a shaft
// with simple dynamics (the PD torque into an inertia with viscous friction, torque,
// velocity and position limits). Pure: frames in, frames out, time as an argument;
// motor_emulator wires it to SocketCAN.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "walknet/actuator/motor_firmware.hpp"

namespace walknet {

struct EmulatedMotorSpec {
  int id = 1;
  MotorRanges ranges;
  ValueRange position_limits;  // hard stops [rad], within ranges.position
  double inertia = 0.01;       // rotor + link about the axis [kg m^2]
  double friction = 0.05;      // viscous [N m s/rad]
  double external_torque = 0.0;  // a constant load on the shaft, e.g. a leg's weight [N m]
  bool reply_with_status = true;  // 8-byte replies with temperature and error code
  double reply_torque_scale = 1.0;  // MotorModel::reply_torque_scale
};

// One motor as the emulator has it: its firmware's part and its shaft's.
struct EmulatedMotorState {
  bool motor_mode = false;
  double position = 0.0, velocity = 0.0, torque = 0.0;
  EmulatedFault fault = EmulatedFault::None;
  MotorCommand command;
  std::uint64_t commands = 0;  // commands obeyed
};

class MotorEmulator {
 public:
  MotorEmulator(const MotorCodec& codec, std::vector<EmulatedMotorSpec> motors);
  // A frame from the host; the reply, if the frame addresses one of these motors and the
  // motor is not silent.
  std::optional<CanFrame> handle(const CanFrame& frame);
  // Advances the dynamics by `dt` [s] (in steps of at most 1 ms).
  void step(double dt);
  void injectFault(int id, EmulatedFault fault);
  // Moves the shaft to `position` [rad, motor side] at rest, as an outside force would
  // (the body pushing a stance leg).
  void setPosition(int id, double position);
  EmulatedMotorState state(int id) const;
  bool has(int id) const { return motors_.count(id) != 0; }
  int motorsInMotorMode() const;
  std::size_t size() const { return motors_.size(); }

 private:
  struct Motor {
    EmulatedMotorSpec spec;
    MotorFirmware firmware;
    ShaftState shaft;
  };
  Motor& motor(int id);
  const Motor& motor(int id) const;

  const MotorCodec& codec_;
  std::map<int, Motor> motors_;
};

}  // namespace walknet

#include "walknet/actuator/joint_map.hpp"

namespace walknet {
// The motors of `map` on CAN interface `bus`, with the map's motor ranges and hard stops
// at the joint limits (in motor coordinates).
std::vector<EmulatedMotorSpec> emulatedMotors(const JointMap& map, const std::string& bus);
}  // namespace walknet
