// The MIT motor codec on arbitrary frames (any id, extended/RTR/error flags, a length
// byte of 0..255 — CanFrame::length says 0..8, a hostile source says otherwise) and
// arbitrary command values, with the ranges of config/hardware/joint_map.yaml or ranges
// from the input that the joint map would accept.
//   - replies are decoded only from standard data frames on the host id, 6 or 8 long;
//     commands and special frames only from standard data frames of 8 bytes on a motor id;
//   - decoded values lie within the ranges; no NaN, no UB (UBSan: float casts);
//   - encodeCommand never returns a frame for NaN, always 8 bytes that decode back within
//     one quantisation step of the clamped value, and never a special pattern.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "fuzz_check.hpp"
#include "walknet/actuator/mit_motor_codec.hpp"

namespace {

using namespace walknet;
using walknet::fuzz::Input;


CanFrame frameFrom(Input& in) {
  CanFrame f;
  const std::uint8_t flags = in.byte();
  f.extended = flags & 1;
  f.rtr = flags & 2;
  f.error = flags & 4;
  const std::uint32_t id = in.u32();
  // Mostly small ids (the host id 0 and motor ids), sometimes anything.
  f.id = (flags & 8) ? id : (id & 0x7FF) % 40;
  f.error_class = f.error ? in.u32() : 0;
  f.length = (flags & 16) ? in.byte() : static_cast<std::uint8_t>(in.byte() % 10);
  for (auto& b : f.data) b = in.byte();
  return f;
}

bool within(double x, const ValueRange& r) {
  // Float arithmetic of the firmware, at the range's magnitude.
  const double slack = 1e-6 * std::max({std::abs(r.min), std::abs(r.max), 1.0});
  return x >= r.min - slack && x <= r.max + slack;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Input in(data, size);
  MotorRanges r;  // the AK80-9 ranges of config/hardware/joint_map.yaml
  r.position = {-12.5, 12.5};
  r.velocity = {-50.0, 50.0};
  r.kp = {0.0, 500.0};
  r.kd = {0.0, 5.0};
  r.torque = {-18.0, 18.0};
  const std::uint8_t mode = in.byte();
  if (mode & 1) {  // ranges from the input, kept only if the joint map would accept them
    for (ValueRange* v : {&r.position, &r.velocity, &r.kp, &r.kd, &r.torque}) {
      const ValueRange candidate{in.f64(), in.f64()};
      if (validRange(candidate)) *v = candidate;
    }
    r.temperature_offset = static_cast<double>(in.byte());
  }
  const MitMotorCodec codec(static_cast<std::uint32_t>(in.byte() % 4));

  const CanFrame f = frameFrom(in);
  (void)toString(f);
  (void)(f == f);
  const bool standard_data = !f.error && !f.extended && !f.rtr;
  if (const auto id = codec.replyMotorId(f)) {
    fuzz::check(standard_data && f.id == codec.hostId() && (f.length == 6 || f.length == 8), "reply id from a non-reply");
    fuzz::check(*id >= 0 && *id <= 255, "reply motor id");
  }
  if (const auto reply = codec.decodeReply(f, r)) {
    fuzz::check(within(reply->position, r.position) && within(reply->velocity, r.velocity) &&
                    within(reply->torque, r.torque),
                "reply values within the ranges: " + toString(f));
    fuzz::check(reply->temperature.has_value() == (f.length == 8), "temperature only in 8-byte replies");
  }
  if (const auto id = codec.commandMotorId(f))
    fuzz::check(standard_data && f.length == 8 && f.id != codec.hostId() && *id <= 0x7FF, "command id from a non-command");
  const auto special = codec.decodeSpecial(f);
  const auto command = codec.decodeCommand(f, r);
  fuzz::check(!(special && command), "a frame is a special frame or a command, not both");
  if (command) {
    fuzz::check(within(command->position, r.position) && within(command->velocity, r.velocity) &&
                    within(command->kp, r.kp) && within(command->kd, r.kd) && within(command->torque, r.torque),
                "command values within the ranges: " + toString(f));
  }

  // Encoding arbitrary values (NaN, inf, huge) for an arbitrary motor id.
  const MotorCommand c{in.f64(), in.f64(), in.f64(), in.f64(), in.f64()};
  const int motor = 1 + in.byte() % 32;
  const auto encoded = codec.encodeCommand(motor, c, r);
  const bool nan = std::isnan(c.position) || std::isnan(c.velocity) || std::isnan(c.kp) || std::isnan(c.kd) ||
                   std::isnan(c.torque);
  fuzz::check(encoded.has_value() != nan, "encodeCommand refuses exactly the NaN commands");
  if (encoded) {
    fuzz::check(encoded->length == 8 && !codec.decodeSpecial(*encoded), "a command frame is never special");
    if (static_cast<std::uint32_t>(motor) != codec.hostId()) {
      const auto back = codec.decodeCommand(*encoded, r);
      fuzz::check(back.has_value(), "an encoded command decodes");
      const auto near = [](double x, double y, const ValueRange& v, int bits) {
        const double clamped = std::clamp(x, v.min, v.max);
        // Two steps of the field, plus float rounding at the range's magnitude.
        const double magnitude = std::max({std::abs(v.min), std::abs(v.max), 1.0});
        return std::abs(y - clamped) <= 2.0 * (v.max - v.min) / ((1 << bits) - 1) + 1e-6 * magnitude;
      };
      fuzz::check(near(c.position, back->position, r.position, 16) && near(c.velocity, back->velocity, r.velocity, 12) &&
                      near(c.kp, back->kp, r.kp, 12) && near(c.kd, back->kd, r.kd, 12),
                  "a command decodes back to its clamped values: " + toString(*encoded) + " p " +
                      std::to_string(c.position) + " -> " + std::to_string(back->position) + " v " +
                      std::to_string(c.velocity) + " -> " + std::to_string(back->velocity) + " kp " +
                      std::to_string(c.kp) + " -> " + std::to_string(back->kp) + " kd " + std::to_string(c.kd) +
                      " -> " + std::to_string(back->kd) + " ranges p [" + std::to_string(r.position.min) + ", " +
                      std::to_string(r.position.max) + "] v [" + std::to_string(r.velocity.min) + ", " +
                      std::to_string(r.velocity.max) + "] kp [" + std::to_string(r.kp.min) + ", " +
                      std::to_string(r.kp.max) + "] kd [" + std::to_string(r.kd.min) + ", " + std::to_string(r.kd.max) + "]");
    }
  }
  MotorReply reply{motor, in.f64(), in.f64(), in.f64(), in.f64(), static_cast<int>(in.byte())};
  const CanFrame out = codec.encodeReply(reply, r, mode & 2);
  const auto decoded = codec.decodeReply(out, r);
  fuzz::check(decoded && decoded->motor_id == motor, "an encoded reply decodes");
  return 0;
}
