// parseRobotGeometry (loadRobotGeometry's parser) on arbitrary text: a bad file is a
// ConfigError naming the file and field; an accepted one has finite lengths and ordered limits.
#include <cstddef>
#include <cstdint>

#include "fuzz_check.hpp"
#include "walknet/kinematics/geometry.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace walknet;
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const RobotGeometry robot = parseRobotGeometry(text, "fuzz_robot.yaml");
    fuzz::check(robot.body.mass > 0 && robot.body.length > 0, "body mass and length positive");
    for (const LegGeometry& g : robot.legs) {
      fuzz::check(g.femur > 0 && g.tibia > 0 && g.coxa >= 0, "segment lengths");
      fuzz::checkFinite(g.femur + g.tibia + g.coxa + g.azimuth + g.insertion.sum(), "leg geometry");
      for (const JointLimits& l : g.limits) fuzz::check(l.lo < l.hi, "joint limits ordered");
      for (const auto& e : g.axis_error) fuzz::checkFinite(e.sum(), "axis error");
    }
  } catch (const ConfigError& e) {
    fuzz::checkConfigError(e, "fuzz_robot.yaml");
  }
  return 0;
}
