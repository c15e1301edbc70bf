#include "walknet/actuator/motor_emulator.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace walknet {
namespace {
constexpr double kMaxSubstep = 0.001;  // [s]: stable for kp/I up to ~1e5 s^-2
}  // namespace

MotorEmulator::MotorEmulator(const MotorCodec& codec, std::vector<EmulatedMotorSpec> motors) : codec_(codec) {
  for (auto& spec : motors) {
    const int id = spec.id;
    MotorFirmware firmware(id, spec.ranges, spec.reply_with_status, spec.reply_torque_scale);
    if (!motors_.emplace(id, Motor{std::move(spec), firmware, {}}).second)
      throw std::invalid_argument("motor id " + std::to_string(id) + " given twice to the emulator");
  }
}

std::optional<CanFrame> MotorEmulator::handle(const CanFrame& frame) {
  const auto id = codec_.commandMotorId(frame);
  if (!id) return std::nullopt;
  auto it = motors_.find(*id);
  if (it == motors_.end()) return std::nullopt;
  Motor& m = it->second;
  const FirmwareFrame what = m.firmware.receive(codec_, frame);
  if (what == FirmwareFrame::Unknown) return std::nullopt;
  if (what == FirmwareFrame::SetZero) m.shaft.position = 0.0;  // the encoder's zero moves to here
  return m.firmware.reply(codec_, m.shaft);
}

void MotorEmulator::step(double dt) {
  for (auto& [id, m] : motors_) {
    ShaftState& s = m.shaft;
    const EmulatedMotorSpec& spec = m.spec;
    for (double left = dt; left > 1e-12; left -= kMaxSubstep) {
      const double h = std::min(left, kMaxSubstep);
      s.torque = m.firmware.torque(s.position, s.velocity);
      // Semi-implicit Euler: velocity first, then position with the new velocity.
      const double accel = (s.torque + spec.external_torque - spec.friction * s.velocity) / spec.inertia;
      s.velocity = std::clamp(s.velocity + accel * h, spec.ranges.velocity.min, spec.ranges.velocity.max);
      s.position += s.velocity * h;
      if (s.position < spec.position_limits.min || s.position > spec.position_limits.max) {
        s.position = std::clamp(s.position, spec.position_limits.min, spec.position_limits.max);
        s.velocity = 0.0;  // a hard stop
      }
    }
  }
}

MotorEmulator::Motor& MotorEmulator::motor(int id) {
  auto it = motors_.find(id);
  if (it == motors_.end()) throw std::invalid_argument("the emulator has no motor with id " + std::to_string(id));
  return it->second;
}

const MotorEmulator::Motor& MotorEmulator::motor(int id) const { return const_cast<MotorEmulator*>(this)->motor(id); }

void MotorEmulator::injectFault(int id, EmulatedFault fault) { motor(id).firmware.injectFault(fault); }

void MotorEmulator::setPosition(int id, double position) {
  Motor& m = motor(id);
  m.shaft.position = position;
  m.shaft.velocity = 0.0;
}

EmulatedMotorState MotorEmulator::state(int id) const {
  const Motor& m = motor(id);
  EmulatedMotorState s;
  s.motor_mode = m.firmware.motorMode();
  s.position = m.shaft.position;
  s.velocity = m.shaft.velocity;
  s.torque = m.shaft.torque;
  s.fault = m.firmware.fault();
  s.command = m.firmware.command();
  s.commands = m.firmware.commands();
  return s;
}

int MotorEmulator::motorsInMotorMode() const {
  return static_cast<int>(
      std::count_if(motors_.begin(), motors_.end(), [](const auto& kv) { return kv.second.firmware.motorMode(); }));
}

std::vector<EmulatedMotorSpec> emulatedMotors(const JointMap& map, const std::string& bus) {
  std::vector<EmulatedMotorSpec> out;
  for (const JointConfig& c : map.joints) {
    if (c.bus != bus) continue;
    EmulatedMotorSpec spec;
    spec.id = c.motor_id;
    spec.ranges = c.model.ranges;
    const double a = c.motorPosition(c.limits.lo), b = c.motorPosition(c.limits.hi);
    spec.position_limits = {std::min(a, b), std::max(a, b)};
    spec.reply_torque_scale = c.model.reply_torque_scale;
    out.push_back(spec);
  }
  return out;
}
}  // namespace walknet
