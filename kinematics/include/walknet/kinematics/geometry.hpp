#pragma once
// The robot's geometry: where the legs are inserted, how long their segments are and how
// far their joints may turn. Everything that makes one hexapod differ from another lives
// here and in its YAML file (config/robots/*.yaml), never in code.

#include <Eigen/Core>

#include <array>
#include <string>

#include "walknet/legs.hpp"

namespace walknet {

struct JointLimits {
  double lo = 0.0;
  double hi = 0.0;
  bool contains(double angle) const { return angle >= lo && angle <= hi; }
  double clamp(double angle) const { return angle < lo ? lo : (angle > hi ? hi : angle); }
};

// Joints in order alpha (protraction +, about the near-vertical axis), beta (elevation +
// of the femur), gamma (extension + of the tibia; 0 = tibia at right angles to the femur).
using JointAngles = Eigen::Vector3d;

struct LegGeometry {
  LegId leg = LegId::L1;
  Eigen::Vector3d insertion = Eigen::Vector3d::Zero();  // alpha-joint position in the body frame [m]
  double azimuth = 0.0;  // direction of the coxa at alpha = 0, from body +x about +z [rad]
  double coxa = 0.0, femur = 0.0, tibia = 0.0;  // segment lengths [m]
  std::array<JointLimits, 3> limits{};
  // Small rotations of each joint's axis away from the ideal (roll, pitch, yaw of the
  // joint frame) [rad]: a real leg's axes are never exactly where the drawing puts them,
  // and the controller must not depend on them being so (Cruse et al. 1998, p. 633).
  std::array<Eigen::Vector3d, 3> axis_error{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
                                            Eigen::Vector3d::Zero()};
  bool hasAxisError() const;
  JointAngles clampToLimits(const JointAngles& q) const;
  bool withinLimits(const JointAngles& q, double tolerance = 1e-9) const;
};

struct BodyGeometry {
  Eigen::Vector3d centre_of_mass = Eigen::Vector3d::Zero();  // body frame [m]
  double mass = 1.0;                 // [kg], for the load a foot carries
  double length = 0.9;               // for drawings and the belly on the ground [m]
  double width = 0.14;               // [m]
  double rest_height = 0.05;         // height of the body origin when it lies on the ground [m]
};

struct RobotGeometry {
  std::string name;
  BodyGeometry body;
  std::array<LegGeometry, kLegCount> legs{};
  const LegGeometry& leg(LegId id) const { return legs[index(id)]; }
  LegGeometry& leg(LegId id) { return legs[index(id)]; }
};

class ConfigNode;
// Reads a robot geometry from a parsed YAML file (format: config/robots/stick_insect.yaml).
RobotGeometry robotGeometryFrom(const ConfigNode& root);
// Loads a robot geometry YAML file; throws ConfigError naming the file, field and problem.
RobotGeometry loadRobotGeometry(const std::string& file);
// The same from text, for tests; `origin` names it in errors.
RobotGeometry parseRobotGeometry(const std::string& yaml_text, const std::string& origin);

}  // namespace walknet
