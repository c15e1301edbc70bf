// The joint map: the shipped example loads, and a bad map names the joint and the field.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "walknet/actuator/joint_map.hpp"
#include "walknet/config_file.hpp"
#include "walknet/hw_bridge/bus_load.hpp"

namespace walknet {
namespace {

const std::string kShipped = std::string(WALKNET_SOURCE_DIR) + "/config/hardware/joint_map.yaml";

std::string shippedText() {
  std::ifstream in(kShipped);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string replaced(const std::string& from, const std::string& to) {
  std::string text = shippedText();
  const auto at = text.find(from);
  if (at == std::string::npos) {
    ADD_FAILURE() << "not in the shipped map: " << from;
    return text;
  }
  return text.replace(at, from.size(), to);
}

std::string errorOf(const std::string& text) {
  try {
    parseJointMap(text, "map.yaml");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

TEST(JointMap, TheShippedMapHas18JointsOnThreeBuses) {
  const JointMap map = loadJointMap(kShipped);
  EXPECT_EQ(map.buses(), (std::vector<std::string>{"can0", "can1", "can2"}));
  const JointConfig& beta = map.joint(LegId::R2, 1);
  EXPECT_EQ(beta.bus, "can1");
  EXPECT_EQ(beta.motor_id, 5);
  EXPECT_EQ(beta.model.name, "ak70_10");
  EXPECT_EQ(beta.direction, -1.0);
  EXPECT_DOUBLE_EQ(beta.model.ranges.torque.max, 25.0);
  EXPECT_DOUBLE_EQ(map.joint(LegId::L3, 0).limits.lo, -1.6);
  EXPECT_EQ(map.settings.fault_policy, FaultPolicy::Leg);
}

TEST(JointMap, JointToMotorConversionsInvertEachOther) {
  JointConfig c;
  c.direction = -1;
  c.zero_offset = 0.3;
  c.gear_ratio = 2.0;
  EXPECT_DOUBLE_EQ(c.motorPosition(0.5), -0.4);
  EXPECT_DOUBLE_EQ(c.jointAngle(c.motorPosition(0.5)), 0.5);
  EXPECT_DOUBLE_EQ(c.jointVelocity(c.motorVelocity(1.5)), 1.5);
  EXPECT_DOUBLE_EQ(c.jointTorque(c.motorTorque(4.0)), 4.0);
  EXPECT_DOUBLE_EQ(c.motorGain(40.0), 10.0);
}

TEST(JointMap, ErrorsNameTheJointAndTheField) {
  EXPECT_NE(errorOf(replaced("  R3:\n", "  R4:\n")).find("joints.R4: unknown field"), std::string::npos);
  const std::string dup = errorOf(replaced("gamma: {bus: can1, motor_id: 3", "gamma: {bus: can1, motor_id: 2"));
  EXPECT_NE(dup.find("joints.L2.gamma.motor_id: motor id 2 on can1 is already used by joints.L2.beta"), std::string::npos) << dup;
  const std::string dir = errorOf(replaced("can0, motor_id: 5, limits: [-1.6, 0.8], model: ak70_10, kp: 60.0, direction: -1}",
                                           "can0, motor_id: 5, limits: [-1.6, 0.8], model: ak70_10, kp: 60.0, direction: 2}"));
  EXPECT_NE(dir.find("joints.R1.beta.direction: expected 1 or -1"), std::string::npos) << dir;
  const std::string model = errorOf(replaced("model: ak70_10, kp: 60.0}\n    gamma: {bus: can0",
                                             "model: ak99, kp: 60.0}\n    gamma: {bus: can0"));
  EXPECT_NE(model.find("joints.L1.beta.model: unknown motor model 'ak99'"), std::string::npos) << model;
  const std::string limits = errorOf(replaced("alpha: {bus: can2, motor_id: 1, limits: [-1.6, 0.5]}",
                                              "alpha: {bus: can2, motor_id: 1, limits: [-1.6, 0.5], gear_ratio: 10}"));
  EXPECT_NE(limits.find("joints.L3.alpha.limits: joint angle -1.6 rad is motor position -16 rad"), std::string::npos)
      << limits;
  const std::string missing = errorOf(replaced("    gamma: {bus: can2, motor_id: 6, limits: [-1.2, 1.2], direction: -1}\n", ""));
  EXPECT_NE(missing.find("joints.R3.gamma: missing"), std::string::npos) << missing;
  const std::string kp = errorOf(replaced("  kp: 40.0", "  kp: 900.0"));
  EXPECT_NE(kp.find("joint_defaults.kp: expected 0..500"), std::string::npos) << kp;
  const std::string timeouts = errorOf(replaced("passive_timeout_s: 0.5", "passive_timeout_s: 0.01"));
  EXPECT_NE(timeouts.find("bridge.passive_timeout_s: must be longer than command_timeout_s"), std::string::npos)
      << timeouts;
  const std::string policy = errorOf(replaced("fault_policy: leg", "fault_policy: body"));
  EXPECT_NE(policy.find("bridge.fault_policy: expected 'leg'"), std::string::npos) << policy;
  const std::string host = errorOf(replaced("host_id: 0 ", "host_id: 4 "));
  EXPECT_NE(host.find("motor id 4 is the host id"), std::string::npos) << host;
}

// The shipped map without its stance settings (they are optional).
std::string withoutStanceSettings() {
  std::string text = shippedText();
  for (const std::string line : {"  compliant_stance: false\n", "  gravity_feed_forward: true\n"}) {
    const auto at = text.find(line);
    if (at == std::string::npos) {
      ADD_FAILURE() << "not in the shipped map: " << line;
      continue;
    }
    text.erase(at, line.size());
  }
  return text;
}

std::string withStanceSetting(const std::string& setting) {
  std::string text = withoutStanceSettings();
  text.insert(text.find("  fault_policy: leg"), "  " + setting + "\n");
  return text;
}

// The shipped map is for a robot with weight: integrated stance targets and the gravity
// feed-forward (docs/hardware.md, "Not done yet").
TEST(JointMap, TheShippedMapIntegratesStanceTargetsAndCarriesTheWeightByFeedForward) {
  const BridgeSettings s = parseJointMap(shippedText(), "map.yaml").settings;
  EXPECT_FALSE(s.compliant_stance);
  EXPECT_TRUE(s.gravity_feed_forward);
}

// compliant_stance (docs/hardware.md, "Lifecycle and the cycle"): optional, default true.
TEST(JointMap, CompliantStanceIsOptionalAndABadValueNamesTheField) {
  EXPECT_TRUE(parseJointMap(withoutStanceSettings(), "map.yaml").settings.compliant_stance) << "the default";
  EXPECT_FALSE(parseJointMap(withStanceSetting("compliant_stance: false"), "map.yaml").settings.compliant_stance);
  EXPECT_TRUE(parseJointMap(withStanceSetting("compliant_stance: true"), "map.yaml").settings.compliant_stance);
  const std::string bad = errorOf(withStanceSetting("compliant_stance: sometimes"));
  EXPECT_NE(bad.find("map.yaml"), std::string::npos) << bad;
  EXPECT_NE(bad.find("bridge.compliant_stance: expected true or false"), std::string::npos) << bad;
  const std::string typo = errorOf(withStanceSetting("compliant_stances: true"));
  EXPECT_NE(typo.find("compliant_stances"), std::string::npos) << typo;
}

// gravity_feed_forward (docs/hardware.md, "Lifecycle and the cycle"): optional, default false.
TEST(JointMap, GravityFeedForwardIsOptionalAndABadValueNamesTheField) {
  EXPECT_FALSE(parseJointMap(withoutStanceSettings(), "map.yaml").settings.gravity_feed_forward) << "the default";
  EXPECT_TRUE(parseJointMap(withStanceSetting("gravity_feed_forward: true"), "map.yaml").settings.gravity_feed_forward);
  const std::string bad = errorOf(withStanceSetting("gravity_feed_forward: 1.5"));
  EXPECT_NE(bad.find("bridge.gravity_feed_forward: expected true or false"), std::string::npos) << bad;
}

TEST(JointMap, TheBusBitrateIsOptionalAndMustBePositive) {
  EXPECT_EQ(parseJointMap(shippedText(), "map.yaml").settings.bus_bitrate, 1e6) << "the shipped map's";
  EXPECT_EQ(parseJointMap(replaced("  bus_bitrate_bps: 1000000", "  bus_bitrate_bps: 500000"), "map.yaml")
                .settings.bus_bitrate,
            5e5);
  EXPECT_EQ(parseJointMap(replaced("  bus_bitrate_bps: 1000000", ""), "map.yaml").settings.bus_bitrate, 1e6)
      << "the default";
  const std::string bad = errorOf(replaced("  bus_bitrate_bps: 1000000", "  bus_bitrate_bps: -1"));
  EXPECT_NE(bad.find("bridge.bus_bitrate_bps"), std::string::npos) << bad;
}

TEST(BusLoad, FrameBitsAndTheShippedMapAt100Hz) {
  EXPECT_EQ(canFrameBits(8, false), 111);  // 44 + 64 + 3
  EXPECT_EQ(canFrameBits(8, true), 135);   // + floor(97 / 4) stuff bits
  EXPECT_EQ(canFrameBits(6, false), 95);
  const auto loads = busLoad(loadJointMap(kShipped), 100.0, 1e6);
  ASSERT_EQ(loads.size(), 3u);
  EXPECT_EQ(loads[0].motors, 6);
  EXPECT_DOUBLE_EQ(loads[0].bits_per_second, 6 * 222 * 100.0);
  EXPECT_NEAR(loads[0].load, 0.1332, 1e-9);
  EXPECT_NEAR(loads[0].worst_case_load, 6 * 270 * 100.0 / 1e6, 1e-9);
}

// Hostile maps (docs/fuzzing.md): ranges a float cannot scale and gear ratios whose
// gains through the gear overflow or are 0 / 0 are errors naming the field.
TEST(JointMap, RangesAndGearRatiosThatBreakTheArithmeticAreErrors) {
  const std::string huge = errorOf(replaced("position: [-12.5, 12.5]", "position: [-1e300, 1e300]"));
  EXPECT_NE(huge.find("map.yaml: motor_models.ak80_9.position: expected [min, max] within +-1e+06"), std::string::npos)
      << huge;
  const std::string tiny = errorOf(replaced("kd: [0.0, 5.0]", "kd: [1e-300, 1e-299]"));
  EXPECT_NE(tiny.find("map.yaml: motor_models.ak80_9.kd: expected [min, max] within"), std::string::npos) << tiny;
  const std::string gear = errorOf(replaced("gear_ratio: 1.0", "gear_ratio: 1e-200"));
  EXPECT_NE(gear.find("map.yaml: joint_defaults.gear_ratio: expected a number in [0.01, 1000]"), std::string::npos) << gear;
}

}  // namespace
}  // namespace walknet
