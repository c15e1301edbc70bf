// The motor emulator (motor_emulator's core, the motors of a hardware-in-the-loop test) on
// arbitrary frames from the bus, with the motors of can0 of config/hardware/joint_map.yaml:
//   - a frame that is not a standard 8-byte data frame to one of its motors changes
//     nothing and is not answered;
//   - replies are standard frames on the host id; the motors' state stays finite and
//     within the hard stops.
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "fuzz_check.hpp"
#include "walknet/actuator/joint_map.hpp"
#include "walknet/actuator/mit_motor_codec.hpp"
#include "walknet/actuator/motor_emulator.hpp"

namespace {

using namespace walknet;

struct Fixture {
  JointMap map = loadJointMap(std::string(WALKNET_SOURCE_DIR) + "/config/hardware/joint_map.yaml");
  MitMotorCodec codec{map.host_id};
  std::vector<EmulatedMotorSpec> specs = emulatedMotors(map, map.buses().front());
};

bool same(const EmulatedMotorState& a, const EmulatedMotorState& b) {
  return a.motor_mode == b.motor_mode && a.position == b.position && a.velocity == b.velocity &&
         a.commands == b.commands && a.command.position == b.command.position && a.command.kp == b.command.kp &&
         a.command.kd == b.command.kd && a.command.velocity == b.command.velocity && a.command.torque == b.command.torque;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const Fixture fixture;
  MotorEmulator motors(fixture.codec, fixture.specs);
  std::size_t pos = 0;
  auto byte = [&]() -> std::uint8_t { return pos < size ? data[pos++] : 0; };
  for (int ops = 0; pos < size && ops < 2000; ++ops) {
    const std::uint8_t flags = byte();
    if ((flags & 0xC0) == 0xC0) {  // time passes
      motors.step(byte() * 1e-4);
    } else if ((flags & 0xC0) == 0x80) {  // a fault is injected
      const auto& spec = fixture.specs[byte() % fixture.specs.size()];
      motors.injectFault(spec.id, static_cast<EmulatedFault>(byte() % 4));
      continue;
    }
    CanFrame f;
    f.extended = flags & 1;
    f.rtr = flags & 2;
    f.error = flags & 4;
    std::uint32_t id = 0;
    for (int i = 0; i < 4; ++i) id = (id << 8) | byte();
    f.id = (flags & 8) ? id : (flags & 16) ? static_cast<std::uint32_t>(fixture.specs[id % fixture.specs.size()].id)
                                           : (id & 0x7FF) % 24;
    f.length = (flags & 32) ? byte() : static_cast<std::uint8_t>(byte() % 9);
    for (auto& b : f.data) b = byte();
    if (byte() & 1) f.data = {0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, static_cast<std::uint8_t>(0xFC + byte() % 3)};

    const bool addressed = !f.error && !f.extended && !f.rtr && f.length == 8 && f.id <= 0x7FF && motors.has(static_cast<int>(f.id));
    std::vector<EmulatedMotorState> before;
    for (const auto& s : fixture.specs) before.push_back(motors.state(s.id));
    const auto reply = motors.handle(f);
    if (!addressed) {
      fuzz::check(!reply, "a reply to a frame that addresses no motor: " + toString(f));
      for (std::size_t i = 0; i < fixture.specs.size(); ++i)
        fuzz::check(same(before[i], motors.state(fixture.specs[i].id)), "a frame to no motor changed one: " + toString(f));
    }
    if (reply) {
      fuzz::check(!reply->error && !reply->extended && !reply->rtr && reply->id == fixture.codec.hostId(),
                  "a reply on the host id");
      fuzz::check(fixture.codec.decodeReply(*reply, fixture.specs.front().ranges).has_value(), "a reply decodes");
    }
    for (const auto& s : fixture.specs) {
      const EmulatedMotorState& m = motors.state(s.id);
      fuzz::checkFinite(m.position + m.velocity + m.torque, "a motor's state");
      fuzz::check((m.position >= s.position_limits.min - 1e-9 && m.position <= s.position_limits.max + 1e-9) ||
                      m.position == 0.0,  // set zero moves the shaft's zero, wherever it is
                  "a motor beyond its hard stops");
    }
  }
  return 0;
}
