// The robot geometry file: the shipped robots load, and a bad file names field and problem.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "walknet/config_file.hpp"
#include "walknet/kinematics/angles.hpp"
#include "walknet/kinematics/geometry.hpp"

namespace walknet {
namespace {

const std::string kRobots = std::string(WALKNET_SOURCE_DIR) + "/config/robots/";

std::string validText() {
  return R"(
name: test
body: {centre_of_mass: [0, 0, 0], mass: 10, length: 0.9, width: 0.14, rest_height: 0.05}
leg_defaults: {coxa: 0.03, femur: 0.26, tibia: 0.30, beta_limits: [-1.6, 0.8], gamma_limits: [-1.2, 1.2]}
legs:
  L1: {insertion: [0.3, 0.07, 0], azimuth_deg: 80, alpha_limits: [-0.6, 1.4]}
  L2: {insertion: [0.0, 0.07, 0], azimuth_deg: 90, alpha_limits: [-1, 1]}
  L3: {insertion: [-0.3, 0.07, 0], azimuth_deg: 115, alpha_limits: [-1.6, 0.5]}
  R1: {insertion: [0.3, -0.07, 0], azimuth_deg: -80, alpha_limits: [-0.6, 1.4]}
  R2: {insertion: [0.0, -0.07, 0], azimuth_deg: -90, alpha_limits: [-1, 1]}
  R3: {insertion: [-0.3, -0.07, 0], azimuth_deg: -115, alpha_limits: [-1.6, 0.5]}
)";
}

std::string errorOf(const std::string& text) {
  try {
    parseRobotGeometry(text, "robot.yaml");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

TEST(RobotGeometry, ShippedRobotsLoad) {
  const RobotGeometry r = loadRobotGeometry(kRobots + "stick_insect.yaml");
  EXPECT_EQ(r.name, "stick_insect");
  EXPECT_DOUBLE_EQ(r.leg(LegId::L1).femur, 0.26);
  EXPECT_NEAR(r.leg(LegId::R3).azimuth, -115 * kDegToRad, 1e-12);
  EXPECT_DOUBLE_EQ(r.leg(LegId::L2).limits[0].lo, -1.0);
  const RobotGeometry injured = loadRobotGeometry(kRobots + "stick_insect_short_tibia.yaml");
  EXPECT_DOUBLE_EQ(injured.leg(LegId::L2).tibia, 0.15);
  EXPECT_DOUBLE_EQ(injured.leg(LegId::R2).tibia, 0.30);
}

TEST(RobotGeometry, PerLegValuesOverrideDefaults) {
  const RobotGeometry r = parseRobotGeometry(
      replaced(validText(), "R2: {insertion: [0.0, -0.07, 0],", "R2: {tibia: 0.2, insertion: [0.0, -0.07, 0],"), "x");
  EXPECT_DOUBLE_EQ(r.leg(LegId::R2).tibia, 0.2);
  EXPECT_DOUBLE_EQ(r.leg(LegId::L2).tibia, 0.3);
}

TEST(RobotGeometry, ErrorsNameTheFileTheFieldAndTheProblem) {
  EXPECT_EQ(errorOf(replaced(validText(), "femur: 0.26", "femur: -0.26")),
            "robot.yaml: leg_defaults.femur: expected a positive number, found '-0.26'");
  EXPECT_EQ(errorOf(replaced(validText(), "  R3: {insertion: [-0.3, -0.07, 0], azimuth_deg: -115, alpha_limits: [-1.6, 0.5]}\n", "")),
            "robot.yaml: legs.R3: missing (required)");
  EXPECT_EQ(errorOf(replaced(validText(), "alpha_limits: [-1, 1]}\n  L3", "alpha_limits: [1, -1]}\n  L3")),
            "robot.yaml: legs.L2.alpha_limits: expected [low, high] with low < high");
  EXPECT_EQ(errorOf(replaced(validText(), "mass: 10", "mass: heavy")),
            "robot.yaml: body.mass: expected a finite number, found 'heavy'");
  EXPECT_EQ(errorOf(replaced(validText(), "L1: {insertion: [0.3, 0.07, 0]", "L1: {insertoin: [0.3, 0.07, 0]")),
            "robot.yaml: legs.L1.insertoin: unknown field (known here: insertion, azimuth_deg, coxa, femur, tibia, "
            "alpha_limits, beta_limits, gamma_limits, axis_error_deg)");
  EXPECT_NE(errorOf(replaced(validText(), "azimuth_deg: -90", "azimuth_deg: 90")).find("legs.R2.azimuth_deg: a right leg"),
            std::string::npos);
  EXPECT_NE(errorOf("legs: [unclosed").find("robot.yaml: line 1: not valid YAML"), std::string::npos);
}

TEST(RobotGeometry, MissingFileIsAClearError) {
  try {
    loadRobotGeometry("/nonexistent/robot.yaml");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/robot.yaml: cannot open the file (does it exist and is it readable?)");
  }
}

// Hostile files (docs/fuzzing.md): a key that is a list or a map is a ConfigError (yaml-cpp
// threw YAML::BadConversion past every handler), and a NUL or escape sequence in a key
// appears as \xNN instead of cutting the message short or reaching the terminal.
TEST(RobotGeometry, HostileKeysAreErrorsNamingTheFile) {
  const std::string list_key = errorOf(replaced(validText(), "name: test", "? [a, b]\n: 1\nname: test"));
  EXPECT_NE(list_key.find("robot.yaml: (top level): expected a map with plain keys"), std::string::npos) << list_key;
  const std::string nul_key = errorOf(replaced(validText(), "name: test", "\"bad\\0key\\e[2J\": 1\nname: test"));
  EXPECT_NE(nul_key.find("robot.yaml: bad\\x00key\\x1B[2J: unknown field"), std::string::npos) << nul_key;
}

}  // namespace
}  // namespace walknet
