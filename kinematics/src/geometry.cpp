#include <cmath>

#include "walknet/config_file.hpp"
#include "walknet/kinematics/angles.hpp"
#include "walknet/kinematics/geometry.hpp"

namespace walknet {
namespace {

Eigen::Vector3d vector3(const ConfigNode& node) {
  const auto v = node.numbers<3>();
  return {v[0], v[1], v[2]};
}

JointLimits limits(const ConfigNode& node) {
  const auto v = node.numbers<2>();
  if (!(v[0] < v[1])) node.fail("expected [low, high] with low < high");
  return {v[0], v[1]};
}

// A per-leg field, or the same field of `defaults` when the leg does not give it.
ConfigNode pick(const ConfigNode& leg, const ConfigNode& defaults, const std::string& key) {
  if (leg.has(key)) return leg[key];
  if (defaults.has(key)) return defaults[key];
  return leg[key];  // reports the field as missing on the leg
}

}  // namespace

RobotGeometry robotGeometryFrom(const ConfigNode& root) {
  const std::string& origin = root.file();
  root.allowOnly({"name", "body", "leg_defaults", "legs"});
  RobotGeometry robot;
  robot.name = root.textOr("name", "unnamed");

  const ConfigNode body = root["body"];
  body.allowOnly({"centre_of_mass", "mass", "length", "width", "rest_height"});
  robot.body.centre_of_mass = vector3(body["centre_of_mass"]);
  robot.body.mass = body["mass"].positive();
  robot.body.length = body["length"].positive();
  robot.body.width = body["width"].positive();
  robot.body.rest_height = body["rest_height"].positive();

  static constexpr std::initializer_list<const char*> kLegFields = {
      "insertion", "azimuth_deg", "coxa", "femur", "tibia", "alpha_limits", "beta_limits", "gamma_limits",
      "axis_error_deg"};
  const auto defaults_node = root.optional("leg_defaults");
  const ConfigNode defaults = defaults_node ? *defaults_node : ConfigNode::parse("{}", origin);
  if (defaults_node) defaults.allowOnly(kLegFields);

  const ConfigNode legs = root["legs"];
  legs.allowOnly({"L1", "L2", "L3", "R1", "R2", "R3"});
  for (LegId id : kAllLegs) {
    const ConfigNode leg = legs[std::string(name(id))];
    leg.allowOnly(kLegFields);
    LegGeometry& g = robot.leg(id);
    g.leg = id;
    g.insertion = vector3(pick(leg, defaults, "insertion"));
    g.azimuth = pick(leg, defaults, "azimuth_deg").numberIn(-180, 180) * kDegToRad;
    if (sideSign(id) * g.azimuth <= 0)
      pick(leg, defaults, "azimuth_deg").fail(std::string("a ") + (sideSign(id) > 0 ? "left" : "right") + " leg must point to its own side (" +
                              (sideSign(id) > 0 ? "0 < azimuth < 180" : "-180 < azimuth < 0") + ")");
    g.coxa = pick(leg, defaults, "coxa").number();
    if (g.coxa < 0) pick(leg, defaults, "coxa").fail("expected a length >= 0");
    g.femur = pick(leg, defaults, "femur").positive();
    g.tibia = pick(leg, defaults, "tibia").positive();
    g.limits[0] = limits(pick(leg, defaults, "alpha_limits"));
    g.limits[1] = limits(pick(leg, defaults, "beta_limits"));
    g.limits[2] = limits(pick(leg, defaults, "gamma_limits"));
    if (leg.has("axis_error_deg") || defaults.has("axis_error_deg")) {
      const auto rows = pick(leg, defaults, "axis_error_deg").elements();
      if (rows.size() != 3) pick(leg, defaults, "axis_error_deg").fail("expected three [roll, pitch, yaw] rows, one per joint");
      for (int j = 0; j < 3; ++j) g.axis_error[j] = vector3(rows[j]) * kDegToRad;
    }
  }
  return robot;
}

RobotGeometry loadRobotGeometry(const std::string& file) { return robotGeometryFrom(ConfigNode::loadFile(file)); }

RobotGeometry parseRobotGeometry(const std::string& yaml_text, const std::string& origin) {
  return robotGeometryFrom(ConfigNode::parse(yaml_text, origin));
}

}  // namespace walknet
