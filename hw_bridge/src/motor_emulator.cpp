#include "walknet/hw_bridge/motor_emulator.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace walknet {
namespace {
constexpr double kMaxSubstep = 0.001;  // [s]: stable for kp/I up to ~1e5 s^-2
constexpr int kInjectedErrorCode = 7;
constexpr double kInjectedTemperature = 120.0;  // [deg C]
}  // namespace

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

MotorEmulator::MotorEmulator(const MotorCodec& codec, std::vector<EmulatedMotorSpec> motors) : codec_(codec) {
  for (auto& spec : motors) {
    const int id = spec.id;
    if (!motors_.emplace(id, Motor{std::move(spec), {}}).second)
      throw std::invalid_argument("motor id " + std::to_string(id) + " given twice to the emulator");
  }
}

std::optional<CanFrame> MotorEmulator::handle(const CanFrame& frame) {
  const auto id = codec_.commandMotorId(frame);
  if (!id) return std::nullopt;
  auto it = motors_.find(*id);
  if (it == motors_.end()) return std::nullopt;
  Motor& m = it->second;
  EmulatedMotorState& s = m.state;
  if (const auto special = codec_.decodeSpecial(frame)) {
    switch (*special) {
      case SpecialCommand::EnterMotorMode:
        s.motor_mode = true;
        s.command = MotorCommand{s.position, 0, 0, 0, 0};
        break;
      case SpecialCommand::ExitMotorMode: s.motor_mode = false; break;
      case SpecialCommand::SetZero: s.position = 0.0; break;
    }
  } else if (const auto command = codec_.decodeCommand(frame, m.spec.ranges)) {
    // As the firmware: commands are obeyed only in motor mode.
    if (s.motor_mode) {
      s.command = *command;
      ++s.commands;
    }
  }
  if (s.fault == EmulatedFault::Silent) return std::nullopt;
  MotorReply reply;
  reply.motor_id = *id;
  reply.position = s.position;
  reply.velocity = s.velocity;
  reply.torque = s.torque;
  reply.temperature = s.fault == EmulatedFault::OverTemperature ? kInjectedTemperature : s.temperature;
  reply.error_code = s.fault == EmulatedFault::ErrorCode ? kInjectedErrorCode : 0;
  return codec_.encodeReply(reply, m.spec.ranges, m.spec.reply_with_status);
}

void MotorEmulator::step(double dt) {
  for (auto& [id, m] : motors_) {
    EmulatedMotorState& s = m.state;
    const EmulatedMotorSpec& spec = m.spec;
    for (double left = dt; left > 1e-12; left -= kMaxSubstep) {
      const double h = std::min(left, kMaxSubstep);
      double tau = 0.0;
      if (s.motor_mode) {
        const MotorCommand& c = s.command;
        tau = c.kp * (c.position - s.position) + c.kd * (c.velocity - s.velocity) + c.torque;
        tau = std::clamp(tau, spec.ranges.torque.min, spec.ranges.torque.max);
      }
      s.torque = tau;
      // Semi-implicit Euler: velocity first, then position with the new velocity.
      const double accel = (tau + spec.external_torque - spec.friction * s.velocity) / spec.inertia;
      s.velocity = std::clamp(s.velocity + accel * h, spec.ranges.velocity.min, spec.ranges.velocity.max);
      s.position += s.velocity * h;
      if (s.position < spec.position_limits.min || s.position > spec.position_limits.max) {
        s.position = std::clamp(s.position, spec.position_limits.min, spec.position_limits.max);
        s.velocity = 0.0;  // a hard stop
      }
    }
  }
}

void MotorEmulator::injectFault(int id, EmulatedFault fault) {
  auto it = motors_.find(id);
  if (it == motors_.end()) throw std::invalid_argument("the emulator has no motor with id " + std::to_string(id));
  it->second.state.fault = fault;
}

void MotorEmulator::setPosition(int id, double position) {
  auto it = motors_.find(id);
  if (it == motors_.end()) throw std::invalid_argument("the emulator has no motor with id " + std::to_string(id));
  it->second.state.position = position;
  it->second.state.velocity = 0.0;
}

const EmulatedMotorState& MotorEmulator::state(int id) const {
  auto it = motors_.find(id);
  if (it == motors_.end()) throw std::invalid_argument("the emulator has no motor with id " + std::to_string(id));
  return it->second.state;
}

int MotorEmulator::motorsInMotorMode() const {
  return static_cast<int>(std::count_if(motors_.begin(), motors_.end(), [](const auto& kv) { return kv.second.state.motor_mode; }));
}

}  // namespace walknet

namespace walknet {
std::vector<EmulatedMotorSpec> emulatedMotors(const JointMap& map, const std::string& bus) {
  std::vector<EmulatedMotorSpec> out;
  for (const JointConfig& c : map.joints) {
    if (c.bus != bus) continue;
    EmulatedMotorSpec spec;
    spec.id = c.motor_id;
    spec.ranges = c.model.ranges;
    const double a = c.motorPosition(c.limits.lo), b = c.motorPosition(c.limits.hi);
    spec.position_limits = {std::min(a, b), std::max(a, b)};
    out.push_back(spec);
  }
  return out;
}
}  // namespace walknet
