#pragma once
// The MIT Mini-Cheetah motor protocol (Ben Katz's motor controller firmware; also spoken by
// CubeMars/T-Motor AK motors in MIT mode and DAMIAO DM motors):
//
//   command, CAN id = motor id, 8 bytes, big-endian bit fields:
//     position 16 bit | velocity 12 | kp 12 | kd 12 | torque feed-forward 12
//   reply, CAN id = host id (default 0), 6 or 8 bytes:
//     motor id 8 | position 16 | velocity 12 | torque (current) 12 [| temperature 8 | error 8]
//   special frames, CAN id = motor id: FF FF FF FF FF FF FF FC enter motor mode,
//     ... FD exit motor mode, ... FE set the current position as zero.
//
// Each field maps linearly [min, max] -> [0, 2^bits - 1]; float -> integer truncates, as
// the firmware's float_to_uint does, so frames are bit-identical to the reference code.

#include <cstdint>

#include "walknet/actuator/motor_codec.hpp"

namespace walknet {

// float_to_uint / uint_to_float of the reference firmware, after clamping to [min, max].
std::uint32_t floatToUint(double x, const ValueRange& range, int bits);
double uintToFloat(std::uint32_t x, const ValueRange& range, int bits);

class MitMotorCodec final : public MotorCodec {
 public:
  // `host_id`: the CAN id the motors answer on.
  explicit MitMotorCodec(std::uint32_t host_id = 0) : host_id_(host_id) {}

  std::optional<CanFrame> encodeCommand(int motor_id, const MotorCommand& command,
                                        const MotorRanges& ranges) const override;
  CanFrame encodeSpecial(int motor_id, SpecialCommand command) const override;
  std::optional<int> replyMotorId(const CanFrame& frame) const override;
  std::optional<MotorReply> decodeReply(const CanFrame& frame, const MotorRanges& ranges) const override;
  std::vector<CanFilter> replyFilters() const override;

  std::optional<int> commandMotorId(const CanFrame& frame) const override;
  std::optional<SpecialCommand> decodeSpecial(const CanFrame& frame) const override;
  std::optional<MotorCommand> decodeCommand(const CanFrame& frame, const MotorRanges& ranges) const override;
  CanFrame encodeReply(const MotorReply& reply, const MotorRanges& ranges, bool with_status) const override;

  std::uint32_t hostId() const { return host_id_; }

 private:
  std::uint32_t host_id_;
};

}  // namespace walknet
