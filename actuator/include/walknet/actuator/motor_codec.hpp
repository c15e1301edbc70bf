#pragma once
// How joint actuators are spoken to on CAN, behind one interface so that another protocol
// (e.g. CANopen CiA 402) can sit beside the MIT Mini-Cheetah protocol (mit_motor_codec.hpp).
// Values here are on the motor's output shaft, in the motor's own direction and zero;
// joint_map.hpp converts to and from joint angles.

#include <optional>
#include <string>

#include "walknet/actuator/can_bus.hpp"

namespace walknet {

struct ValueRange {
  double min = 0.0;
  double max = 0.0;
};
// Protocol ranges beyond this are not a motor's [rad, rad/s, N m, ...]; they would not
// even fit a float, in which the firmware scales.
inline constexpr double kMaxRangeMagnitude = 1e6;
// ... nor narrower than this.
inline constexpr double kMinRangeSpan = 1e-3;
// min < max, both within kMaxRangeMagnitude, at least kMinRangeSpan wide, also in single
// precision (the firmware's arithmetic; [1e6, 1e6 + 0.01] is 0 wide in a float): the joint
// map accepts nothing else.
inline bool validRange(const ValueRange& r) {
  return r.min < r.max && r.min >= -kMaxRangeMagnitude && r.max <= kMaxRangeMagnitude &&
         r.max - r.min >= kMinRangeSpan && static_cast<float>(r.max) - static_cast<float>(r.min) > 0.0f;
}

// The ranges over which a motor's firmware scales each field to its integer; they differ
// between motor models and firmware versions, so they always come from configuration.
struct MotorRanges {
  ValueRange position;  // [rad]
  ValueRange velocity;  // [rad/s]
  ValueRange kp;        // [N m/rad]
  ValueRange kd;        // [N m s/rad]
  ValueRange torque;    // [N m]
  // Subtracted from the temperature byte of 8-byte replies: 0 for firmware that sends
  // deg C, 40 for firmware that sends deg C + 40 [deg C].
  double temperature_offset = 0.0;
};

// An impedance command: tau = kp (position - p) + kd (velocity - v) + torque.
struct MotorCommand {
  double position = 0.0;  // [rad]
  double velocity = 0.0;  // [rad/s]
  double kp = 0.0;        // [N m/rad]
  double kd = 0.0;        // [N m s/rad]
  double torque = 0.0;    // feed-forward [N m]
};

struct MotorReply {
  int motor_id = 0;
  double position = 0.0;  // [rad]
  double velocity = 0.0;  // [rad/s]
  double torque = 0.0;    // [N m] (or the current-scaled field, see MotorModel::reply_torque_scale)
  std::optional<double> temperature;  // [deg C], when the reply carries it
  std::optional<int> error_code;      // 0 = no error, when the reply carries it
};

enum class SpecialCommand { EnterMotorMode, ExitMotorMode, SetZero };
std::string toString(SpecialCommand command);

class MotorCodec {
 public:
  virtual ~MotorCodec() = default;

  // --- host side (the bridge) ---
  // The command frame for motor `motor_id`, values clamped into `ranges`. std::nullopt
  // when a value is NaN: such a command must never reach a motor.
  virtual std::optional<CanFrame> encodeCommand(int motor_id, const MotorCommand& command,
                                                const MotorRanges& ranges) const = 0;
  virtual CanFrame encodeSpecial(int motor_id, SpecialCommand command) const = 0;
  // Which motor a reply comes from, or nullopt if `frame` is not a reply of this protocol.
  virtual std::optional<int> replyMotorId(const CanFrame& frame) const = 0;
  virtual std::optional<MotorReply> decodeReply(const CanFrame& frame, const MotorRanges& ranges) const = 0;
  // The CAN ids on which replies arrive, for the bus filters.
  virtual std::vector<CanFilter> replyFilters() const = 0;

  // --- motor side (the emulator, the simulator acting as motors) ---
  // The motor a host frame addresses, or nullopt if it is not a frame of this protocol.
  virtual std::optional<int> commandMotorId(const CanFrame& frame) const = 0;
  virtual std::optional<SpecialCommand> decodeSpecial(const CanFrame& frame) const = 0;
  virtual std::optional<MotorCommand> decodeCommand(const CanFrame& frame, const MotorRanges& ranges) const = 0;
  // `with_status`: the 8-byte reply with temperature and error code, else the 6-byte one.
  virtual CanFrame encodeReply(const MotorReply& reply, const MotorRanges& ranges, bool with_status) const = 0;
};

}  // namespace walknet
