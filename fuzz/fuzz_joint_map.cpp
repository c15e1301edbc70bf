// parseJointMap (loadJointMap's parser) on arbitrary text. An accepted map must be one the
// bridge can use without a NaN or an out-of-range value reaching a motor: valid protocol
// ranges, motor positions of the joint limits inside the position range, finite gains
// through the gear within the kp/kd ranges, distinct motor ids that are not the host id.
#include <cstddef>
#include <cstdint>
#include <set>

#include "fuzz_check.hpp"
#include "walknet/actuator/joint_map.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace walknet;
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const JointMap map = parseJointMap(text, "fuzz_joint_map.yaml");
    fuzz::check(map.host_id <= 0x7FF, "host id is 11 bits");
    std::set<std::pair<std::string, int>> ids;
    for (const JointConfig& c : map.joints) {
      const MotorRanges& r = c.model.ranges;
      for (const ValueRange* v : {&r.position, &r.velocity, &r.kp, &r.kd, &r.torque})
        fuzz::check(validRange(*v), c.label() + ": a protocol range");
      fuzz::check(c.motor_id >= 1 && c.motor_id <= 0x7FF && static_cast<std::uint32_t>(c.motor_id) != map.host_id,
                  c.label() + ": motor id");
      fuzz::check(ids.emplace(c.bus, c.motor_id).second, c.label() + ": motor id used twice on its bus");
      for (double q : {c.limits.lo, c.limits.hi}) {
        const double p = c.motorPosition(q);
        fuzz::check(p >= r.position.min && p <= r.position.max, c.label() + ": a limit outside the position range");
      }
      for (double gain : {c.motorGain(c.kp), c.motorGain(c.kd), c.motorGain(map.settings.hold_kd)})
        fuzz::checkFinite(gain, c.label() + ": a gain through the gear");
      fuzz::check(c.motorGain(c.kp) <= r.kp.max && c.motorGain(c.kd) <= r.kd.max, c.label() + ": gains in range");
      fuzz::checkFinite(c.motorVelocity(c.max_velocity), c.label() + ": max velocity at the motor");
    }
    fuzz::check(map.settings.passive_timeout > map.settings.command_timeout, "timeouts ordered");
  } catch (const ConfigError& e) {
    fuzz::checkConfigError(e, "fuzz_joint_map.yaml");
  }
  return 0;
}
