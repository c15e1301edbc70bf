// The supervisor's setpoints: step-wise profiles, validation with clear messages, and the
// profile section of a scenario file.
#include <gtest/gtest.h>

#include <cmath>

#include "walknet/body_supervisor/setpoint_profile.hpp"
#include "walknet/config_file.hpp"

namespace walknet {
namespace {

std::string errorOf(const std::vector<Setpoint>& setpoints) {
  try {
    SetpointProfile p(setpoints);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(SetpointProfile, HoldsEachSetpointUntilTheNext) {
  const SetpointProfile p({{0.0, false, 0.0, 0.0}, {2.0, true, 0.15, 0.0}, {5.0, true, 0.3, 0.1}});
  EXPECT_FALSE(p.at(-1.0).walking_on) << "before the first: the first";
  EXPECT_FALSE(p.at(1.99).walking_on);
  EXPECT_TRUE(p.at(2.0).walking_on);
  EXPECT_DOUBLE_EQ(p.at(4.0).v_ref, 0.15);
  EXPECT_DOUBLE_EQ(p.at(100.0).yaw_rate_ref, 0.1);
}

TEST(SetpointProfile, RejectsNonFiniteAndOutOfRangeValuesWithAClearMessage) {
  EXPECT_EQ(errorOf({{0.0, true, 2.0, 0.0}}),
            "setpoint 1 (t = 0 s): v_ref 2 m/s is outside [0, 0.6] (Walknet walks forward)");
  EXPECT_EQ(errorOf({{0.0, true, -0.1, 0.0}}),
            "setpoint 1 (t = 0 s): v_ref -0.1 m/s is outside [0, 0.6] (Walknet walks forward)");
  EXPECT_EQ(errorOf({{0.0, true, 0.1, 0.0}, {1.0, true, 0.1, 3.0}}),
            "setpoint 2 (t = 1 s): yaw_rate_ref 3 rad/s is outside [-1, 1]");
  EXPECT_EQ(errorOf({{0.0, true, std::nan(""), 0.0}}), "setpoint 1 (t = 0 s): values must be finite numbers");
  EXPECT_EQ(errorOf({{1.0, true, 0.1, 0.0}, {1.0, true, 0.2, 0.0}}),
            "setpoint 2 (t = 1 s): times must increase from one setpoint to the next");
  EXPECT_EQ(errorOf({}), "a setpoint profile needs at least one setpoint");
}

TEST(SetpointProfile, ReadsTheSupervisorSectionOfAScenario) {
  const ConfigNode root = ConfigNode::parse(R"(
supervisor:
  profile:
    - {t: 0, walking_on: false}
    - {t: 3, walking_on: true, v_ref: 0.2}
    - {t: 6, yaw_rate_ref: -0.1}
world: {}
)",
                                            "scenario.yaml");
  const SetpointProfile p = setpointProfileFrom(root);
  ASSERT_EQ(p.setpoints().size(), 3u);
  EXPECT_FALSE(p.at(1).walking_on);
  EXPECT_TRUE(p.at(7).walking_on) << "unspecified fields are inherited";
  EXPECT_DOUBLE_EQ(p.at(7).v_ref, 0.2);
  EXPECT_DOUBLE_EQ(p.at(7).yaw_rate_ref, -0.1);
}

TEST(SetpointProfile, BadProfileFilesNameTheField) {
  auto error = [](const std::string& text) {
    try {
      setpointProfileFrom(ConfigNode::parse(text, "s.yaml"));
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(error("supervisor: {profile: [{t: 0, v_ref: 0.9}]}"),
            "s.yaml: supervisor.profile[0].v_ref: expected a number in [0, 0.6], found 0.9");
  EXPECT_EQ(error("supervisor: {profile: [{t: 0, vref: 0.1}]}"),
            "s.yaml: supervisor.profile[0].vref: unknown field (known here: t, walking_on, v_ref, yaw_rate_ref)");
  EXPECT_EQ(error("supervisor: {profile: [{t: 2}, {t: 1}]}"),
            "s.yaml: supervisor.profile[1].t: times must increase from entry to entry");
  EXPECT_EQ(error("world: {}"), "s.yaml: supervisor: missing (required)");
}

}  // namespace
}  // namespace walknet
