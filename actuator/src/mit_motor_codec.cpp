#include "walknet/actuator/mit_motor_codec.hpp"

#include <algorithm>
#include <cmath>

namespace walknet {
namespace {

constexpr std::uint8_t kEnter = 0xFC, kExit = 0xFD, kZero = 0xFE;

bool anyNaN(const MotorCommand& c) {
  return std::isnan(c.position) || std::isnan(c.velocity) || std::isnan(c.kp) || std::isnan(c.kd) ||
         std::isnan(c.torque);
}

bool isSpecialPattern(const CanFrame& f) {
  if (f.length != 8) return false;
  for (int i = 0; i < 7; ++i)
    if (f.data[static_cast<std::size_t>(i)] != 0xFF) return false;
  return f.data[7] >= kEnter && f.data[7] <= kZero;
}

}  // namespace

std::string toString(SpecialCommand command) {
  switch (command) {
    case SpecialCommand::EnterMotorMode: return "enter motor mode";
    case SpecialCommand::ExitMotorMode: return "exit motor mode";
    case SpecialCommand::SetZero: return "set zero";
  }
  return "?";
}

// Single-precision arithmetic in the order of the firmware's float_to_uint, so that the
// frames are bit-identical to the reference implementation.
std::uint32_t floatToUint(double x, const ValueRange& range, int bits) {
  // A range the joint map would not accept (validRange) or a NaN gives 0, never UB.
  if (!validRange(range) || std::isnan(x) || bits < 1 || bits > 16) return 0;
  const float lo = static_cast<float>(range.min), hi = static_cast<float>(range.max);
  // Clamped as a double first: a double beyond float's range cannot be cast (UB).
  const float clamped = std::min(std::max(static_cast<float>(std::clamp(x, range.min, range.max)), lo), hi);
  const float span = hi - lo;
  const std::uint32_t top = (1u << bits) - 1u;
  const float scaled = (clamped - lo) * static_cast<float>(top) / span;
  if (!(scaled > 0.0f)) return 0;  // also NaN: never cast to an integer
  return scaled >= static_cast<float>(top) ? top : static_cast<std::uint32_t>(scaled);
}

double uintToFloat(std::uint32_t x, const ValueRange& range, int bits) {
  if (!validRange(range) || bits < 1 || bits > 16) return 0.0;
  x = std::min(x, (1u << bits) - 1u);
  const float lo = static_cast<float>(range.min), hi = static_cast<float>(range.max);
  const float span = hi - lo;
  return static_cast<double>(static_cast<float>(x) * span / static_cast<float>((1u << bits) - 1u) + lo);
}

std::optional<CanFrame> MitMotorCodec::encodeCommand(int motor_id, const MotorCommand& c,
                                                     const MotorRanges& r) const {
  if (anyNaN(c)) return std::nullopt;
  const std::uint32_t p = floatToUint(c.position, r.position, 16);
  const std::uint32_t v = floatToUint(c.velocity, r.velocity, 12);
  const std::uint32_t kp = floatToUint(c.kp, r.kp, 12);
  const std::uint32_t kd = floatToUint(c.kd, r.kd, 12);
  const std::uint32_t t = floatToUint(c.torque, r.torque, 12);
  CanFrame f;
  f.id = static_cast<std::uint32_t>(motor_id);
  f.length = 8;
  f.data = {static_cast<std::uint8_t>(p >> 8),
            static_cast<std::uint8_t>(p & 0xFF),
            static_cast<std::uint8_t>(v >> 4),
            static_cast<std::uint8_t>(((v & 0xF) << 4) | (kp >> 8)),
            static_cast<std::uint8_t>(kp & 0xFF),
            static_cast<std::uint8_t>(kd >> 4),
            static_cast<std::uint8_t>(((kd & 0xF) << 4) | (t >> 8)),
            static_cast<std::uint8_t>(t & 0xFF)};
  // All fields at their maximum with the torque in its top 3 counts would read as an
  // enter/exit/zero frame; the firmware would obey it as such. Give up those 3 counts.
  if (isSpecialPattern(f)) f.data[7] = kEnter - 1;
  return f;
}

CanFrame MitMotorCodec::encodeSpecial(int motor_id, SpecialCommand command) const {
  CanFrame f;
  f.id = static_cast<std::uint32_t>(motor_id);
  f.length = 8;
  f.data.fill(0xFF);
  f.data[7] = command == SpecialCommand::EnterMotorMode ? kEnter : command == SpecialCommand::ExitMotorMode ? kExit : kZero;
  return f;
}

std::optional<int> MitMotorCodec::replyMotorId(const CanFrame& f) const {
  if (f.error || f.extended || f.rtr || f.id != host_id_ || (f.length != 6 && f.length != 8)) return std::nullopt;
  return f.data[0];
}

std::optional<MotorReply> MitMotorCodec::decodeReply(const CanFrame& f, const MotorRanges& r) const {
  const auto id = replyMotorId(f);
  if (!id) return std::nullopt;
  MotorReply reply;
  reply.motor_id = *id;
  const std::uint32_t p = (std::uint32_t{f.data[1]} << 8) | f.data[2];
  const std::uint32_t v = (std::uint32_t{f.data[3]} << 4) | (f.data[4] >> 4);
  const std::uint32_t t = (std::uint32_t{f.data[4] & 0xFu} << 8) | f.data[5];
  reply.position = uintToFloat(p, r.position, 16);
  reply.velocity = uintToFloat(v, r.velocity, 12);
  reply.torque = uintToFloat(t, r.torque, 12);
  if (f.length == 8) {
    reply.temperature = static_cast<double>(f.data[6]) - r.temperature_offset;
    reply.error_code = f.data[7];
  }
  return reply;
}

std::vector<CanFilter> MitMotorCodec::replyFilters() const { return {CanFilter{host_id_, 0x7FF}}; }

std::optional<int> MitMotorCodec::commandMotorId(const CanFrame& f) const {
  if (f.error || f.extended || f.rtr || f.length != 8 || f.id == host_id_ || f.id > 0x7FF) return std::nullopt;
  return static_cast<int>(f.id);
}

std::optional<SpecialCommand> MitMotorCodec::decodeSpecial(const CanFrame& f) const {
  if (!commandMotorId(f) || !isSpecialPattern(f)) return std::nullopt;
  return f.data[7] == kEnter ? SpecialCommand::EnterMotorMode
         : f.data[7] == kExit ? SpecialCommand::ExitMotorMode
                              : SpecialCommand::SetZero;
}

std::optional<MotorCommand> MitMotorCodec::decodeCommand(const CanFrame& f, const MotorRanges& r) const {
  if (!commandMotorId(f) || isSpecialPattern(f)) return std::nullopt;
  const auto& d = f.data;
  const std::uint32_t p = (std::uint32_t{d[0]} << 8) | d[1];
  const std::uint32_t v = (std::uint32_t{d[2]} << 4) | (d[3] >> 4);
  const std::uint32_t kp = (std::uint32_t{d[3] & 0xFu} << 8) | d[4];
  const std::uint32_t kd = (std::uint32_t{d[5]} << 4) | (d[6] >> 4);
  const std::uint32_t t = (std::uint32_t{d[6] & 0xFu} << 8) | d[7];
  return MotorCommand{uintToFloat(p, r.position, 16), uintToFloat(v, r.velocity, 12), uintToFloat(kp, r.kp, 12),
                      uintToFloat(kd, r.kd, 12), uintToFloat(t, r.torque, 12)};
}

CanFrame MitMotorCodec::encodeReply(const MotorReply& reply, const MotorRanges& r, bool with_status) const {
  auto finite = [](double x) { return std::isnan(x) ? 0.0 : x; };
  const std::uint32_t p = floatToUint(finite(reply.position), r.position, 16);
  const std::uint32_t v = floatToUint(finite(reply.velocity), r.velocity, 12);
  const std::uint32_t t = floatToUint(finite(reply.torque), r.torque, 12);
  CanFrame f;
  f.id = host_id_;
  f.length = with_status ? 8 : 6;
  f.data[0] = static_cast<std::uint8_t>(reply.motor_id);
  f.data[1] = static_cast<std::uint8_t>(p >> 8);
  f.data[2] = static_cast<std::uint8_t>(p & 0xFF);
  f.data[3] = static_cast<std::uint8_t>(v >> 4);
  f.data[4] = static_cast<std::uint8_t>(((v & 0xF) << 4) | (t >> 8));
  f.data[5] = static_cast<std::uint8_t>(t & 0xFF);
  if (with_status) {
    const double temp = std::clamp(std::round(finite(reply.temperature.value_or(25.0)) + r.temperature_offset), 0.0, 255.0);
    f.data[6] = static_cast<std::uint8_t>(temp);
    f.data[7] = static_cast<std::uint8_t>(reply.error_code.value_or(0));
  }
  return f;
}

}  // namespace walknet
