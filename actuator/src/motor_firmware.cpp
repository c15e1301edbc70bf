#include "walknet/actuator/motor_firmware.hpp"

#include <algorithm>
#include <stdexcept>

namespace walknet {

const char* toString(EmulatedFault fault) {
  switch (fault) {
    case EmulatedFault::None: return "none";
    case EmulatedFault::Silent: return "silent";
    case EmulatedFault::ErrorCode: return "error";
    case EmulatedFault::OverTemperature: return "overtemp";
  }
  return "?";
}

EmulatedFault parseEmulatedFault(const std::string& text) {
  for (EmulatedFault f : {EmulatedFault::None, EmulatedFault::Silent, EmulatedFault::ErrorCode,
                          EmulatedFault::OverTemperature})
    if (text == toString(f)) return f;
  throw std::invalid_argument("unknown fault '" + text + "': expected none, silent, error or overtemp");
}

MotorFirmware::MotorFirmware(int id, MotorRanges ranges, bool reply_with_status, double reply_torque_scale)
    : id_(id), ranges_(ranges), reply_with_status_(reply_with_status), reply_torque_scale_(reply_torque_scale) {}

FirmwareFrame MotorFirmware::receive(const MotorCodec& codec, const CanFrame& frame) {
  if (const auto special = codec.decodeSpecial(frame)) {
    switch (*special) {
      case SpecialCommand::EnterMotorMode:
        motor_mode_ = true;
        command_ = MotorCommand{};
        return FirmwareFrame::EnterMotorMode;
      case SpecialCommand::ExitMotorMode:
        motor_mode_ = false;
        return FirmwareFrame::ExitMotorMode;
      case SpecialCommand::SetZero: return FirmwareFrame::SetZero;
    }
  }
  const auto command = codec.decodeCommand(frame, ranges_);
  if (!command) return FirmwareFrame::Unknown;
  if (!motor_mode_) return FirmwareFrame::IgnoredCommand;
  command_ = *command;
  ++commands_;
  return FirmwareFrame::Command;
}

double MotorFirmware::torque(double position, double velocity) const {
  if (!motor_mode_) return 0.0;
  const MotorCommand& c = command_;
  const double tau = c.kp * (c.position - position) + c.kd * (c.velocity - velocity) + c.torque;
  return std::clamp(tau, ranges_.torque.min, ranges_.torque.max);
}

std::optional<CanFrame> MotorFirmware::reply(const MotorCodec& codec, const ShaftState& shaft) const {
  if (fault_ == EmulatedFault::Silent) return std::nullopt;
  MotorReply r;
  r.motor_id = id_;
  r.position = shaft.position;
  r.velocity = shaft.velocity;
  r.torque = shaft.torque / reply_torque_scale_;
  r.temperature = fault_ == EmulatedFault::OverTemperature ? kInjectedTemperature : kTemperature;
  r.error_code = fault_ == EmulatedFault::ErrorCode ? kInjectedErrorCode : 0;
  return codec.encodeReply(r, ranges_, reply_with_status_);
}

}  // namespace walknet
