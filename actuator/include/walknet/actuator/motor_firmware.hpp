#pragma once
// One motor's firmware, the one model of it in this repository: which frames it obeys,
// the impedance command it holds, and what it answers. Whatever turns the shaft gives the
// state a reply carries: MotorEmulator (motor_emulator.hpp) puts it on a shaft with inertia
// for the bridge's tests and the hardware-in-the-loop VM, sim_kinematic's WorldMotors on a
// joint of the kinematic world. Values are on the motor side (motor_codec.hpp). Pure:
// frames in, frames out.

#include <cstdint>
#include <optional>
#include <string>

#include "walknet/actuator/motor_codec.hpp"

namespace walknet {

// A failure the firmware can be told to show: no replies, an error code, over-temperature.
enum class EmulatedFault { None, Silent, ErrorCode, OverTemperature };
const char* toString(EmulatedFault fault);
EmulatedFault parseEmulatedFault(const std::string& text);  // "silent", "error", "overtemp"; throws otherwise

// What a frame addressed to the motor was to the firmware.
enum class FirmwareFrame {
  EnterMotorMode,  // motor mode, with no torque until the first command
  ExitMotorMode,
  SetZero,         // the shaft's present position becomes its zero: the caller's to apply
  Command,         // an impedance command, obeyed (in motor mode)
  IgnoredCommand,  // an impedance command outside motor mode
  Unknown,         // of the protocol but neither: not answered
};

// The shaft's state on the motor side, as a reply reports it.
struct ShaftState {
  double position = 0.0;  // [rad]
  double velocity = 0.0;  // [rad/s]
  double torque = 0.0;    // [N m] on the shaft (the reply carries torque / reply_torque_scale)
};

class MotorFirmware {
 public:
  // The winding temperature a healthy motor reports [deg C]: far from any max_temperature_c.
  static constexpr double kTemperature = 30.0;
  static constexpr int kInjectedErrorCode = 7;
  static constexpr double kInjectedTemperature = 120.0;  // [deg C]

  // `reply_with_status`: 8-byte replies with temperature and error code, else 6 bytes;
  // `reply_torque_scale`: the joint map's MotorModel::reply_torque_scale.
  MotorFirmware(int id, MotorRanges ranges, bool reply_with_status = true, double reply_torque_scale = 1.0);

  int id() const { return id_; }
  const MotorRanges& ranges() const { return ranges_; }
  // A frame for this motor (codec.commandMotorId(frame) == id()).
  FirmwareFrame receive(const MotorCodec& codec, const CanFrame& frame);
  // The reply to a frame that was not Unknown: the shaft's state, the temperature and the
  // error code; none while the motor is silent.
  std::optional<CanFrame> reply(const MotorCodec& codec, const ShaftState& shaft) const;

  bool motorMode() const { return motor_mode_; }
  // The command in force: all zero (no torque) from entering motor mode to the first command.
  const MotorCommand& command() const { return command_; }
  // The torque the command asks of a shaft at `position` moving at `velocity`, in the
  // torque range; 0 outside motor mode.
  double torque(double position, double velocity) const;
  std::uint64_t commands() const { return commands_; }  // commands obeyed
  void injectFault(EmulatedFault fault) { fault_ = fault; }
  EmulatedFault fault() const { return fault_; }

 private:
  int id_;
  MotorRanges ranges_;
  bool reply_with_status_;
  double reply_torque_scale_;
  bool motor_mode_ = false;
  MotorCommand command_;
  std::uint64_t commands_ = 0;
  EmulatedFault fault_ = EmulatedFault::None;
};

}  // namespace walknet
