// Cross-language: what the C++ programs publish is decoded by Java with the built types
// jar, through lcm-spy's own type lookup (lcm.spy.LCMTypeDatabase: the fingerprint in the
// first 8 bytes picks the class), as LCM's own tests check their bindings. So lcm-spy shows
// every channel by name and with the values the C++ side sent.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

#include "ops_harness.hpp"

namespace walknet::ops_test {
namespace {

struct Decoded {
  std::string type;
  std::map<std::string, std::string> fields;
};

std::map<std::string, Decoded> parseJavaOutput(const std::string& out, std::vector<std::string>& undecoded) {
  std::map<std::string, Decoded> result;
  std::istringstream lines(out);
  std::string line;
  while (std::getline(lines, line)) {
    const auto tab1 = line.find('\t');
    if (tab1 == std::string::npos) continue;
    const std::string channel = line.substr(0, tab1);
    if (channel == "UNDECODED") {
      undecoded.push_back(line.substr(tab1 + 1));
      continue;
    }
    const auto tab2 = line.find('\t', tab1 + 1);
    Decoded d;
    d.type = line.substr(tab1 + 1, tab2 - tab1 - 1);
    std::istringstream fields(tab2 == std::string::npos ? "" : line.substr(tab2 + 1));
    std::string kv;
    while (std::getline(fields, kv, ';')) {
      const auto eq = kv.find('=');
      if (eq != std::string::npos) d.fields[kv.substr(0, eq)] = kv.substr(eq + 1);
    }
    result[channel] = d;
  }
  return result;
}

std::vector<double> numbers(std::string text) {  // "[1.0, 2.5]" -> {1, 2.5}
  for (char& c : text)
    if (c == '[' || c == ']' || c == ',') c = ' ';
  std::istringstream in(text);
  std::vector<double> out;
  double v;
  while (in >> v) out.push_back(v);
  return out;
}

TEST(JavaDecode, EveryChannelOfARunDecodesInJavaWithTheCppValues) {
  const std::string url = "udpm://239.255.76.67:7725?ttl=0", prefix = "OPSJAVA_";
  const fs::path java_errors = fs::temp_directory_path() / ("walknet_ops_java_" + std::to_string(getpid()) + ".stderr");
  const std::string java = std::string(WALKNET_JAVA) + " -cp '" LCM_JAVA_CLASSPATH ":/usr/share/java/jchart2d.jar:" WALKNET_TYPES_JAR ":" +
                           std::string(WALKNET_JAVA_DECODER_DIR) + "' DecodeChannels '" + url + "' 9 2>'" + java_errors.string() + "'";
  FILE* decoder = popen(java.c_str(), "r");
  ASSERT_NE(decoder, nullptr);
  char buf[4096];
  // lcm-spy's class scan reports what it cannot load (it scans lcm.jar too) before it listens.
  std::string preamble;
  while (fgets(buf, sizeof buf, decoder) && std::string(buf) != "LISTENING\n") preamble += buf;
  ASSERT_EQ(std::string(buf), "LISTENING\n") << "the Java decoder did not start: " << preamble << slurp(java_errors);

  // The C++ side: the real programs, plus the operator's messages from this (C++) test.
  Observer obs(url, prefix);
  std::map<int64_t, body_state_t> bodies;
  LcmBus bus(url);
  Channels channels(prefix);
  Subscription s = bus.subscribe<body_state_t>(channels.bodyState(), [&](const body_state_t& m) { bodies[m.tick] = m; });
  std::string deployment = oneMachineDeployment(url, prefix, "never", "never", "[--mode, realtime, --duration, \"3\"]");
  const std::string needle = "args: [--v-ref, \"0.2\"]";
  deployment.replace(deployment.find(needle), needle.size(), "args: [--v-ref, \"0.37\", --yaw-rate, \"-0.11\"]");
  Launch launch(fs::temp_directory_path() / ("walknet_ops_java_" + std::to_string(getpid())), deployment);
  obs.runUntil(2.0);
  fault_t f{};
  f.utime = 123456789;
  f.source = "java_decode_test";
  f.leg = 3;
  f.joint = 2;
  f.code = 606;
  f.severity = 2;
  f.active = true;
  f.reason = "a test fault, no robot harmed";
  bus.publish(channels.fault(), f);
  lifecycle_command_t l{};
  l.utime = 42;
  l.target = "hw_bridge";
  l.transition = 2;
  l.reason = "deactivate for the test";
  bus.publish(channels.lifecycleCommand(), l);
  while (launch.process("sim_kinematic")["state"] != "exited" && obs.now() < 8.0) {
    obs.runUntil(obs.now() + 0.2);
    bus.handle(std::chrono::milliseconds(0));
  }
  emergency_stop_t e{};  // after the world is done: a release, which changes nothing
  e.utime = 77;
  e.source = "java_decode_test";
  e.engaged = false;
  e.reason = "release";
  bus.publish(channels.emergencyStop(), e);
  for (int i = 0; i < 50; ++i) bus.handle(std::chrono::milliseconds(10));
  EXPECT_EQ(launch.stop(), 0) << launch.transcript();

  std::string out;
  while (fgets(buf, sizeof buf, decoder)) out += buf;
  EXPECT_EQ(pclose(decoder), 0) << out << slurp(java_errors);
  std::vector<std::string> undecoded;
  const auto seen = parseJavaOutput(out, undecoded);
  undecoded.erase(std::remove(undecoded.begin(), undecoded.end(), "LCM_SELF_TEST"), undecoded.end());  // LCM's own
  EXPECT_TRUE(undecoded.empty()) << "channels lcm-spy could not decode: " << ::testing::PrintToString(undecoded);

  // Every channel of the table (docs/channels.md) that this run has, under its type's name.
  int checked = 0;
  for (const auto& row : channels.table()) {
    // No bridge in a simulated run, and the ground truth exists only in the simulator's CAN mode.
    if (row.channel == prefix + "STATUS_hw_bridge" || row.channel == prefix + "SIM_GROUND_TRUTH") continue;
    const auto it = seen.find(row.channel);
    if (it == seen.end()) {
      ADD_FAILURE() << row.channel << " (" << row.type_name << ") was not seen by Java";
      continue;
    }
    EXPECT_EQ(it->second.type, row.type_name) << row.channel;
    ++checked;
  }
  EXPECT_GE(checked, 30);

  const auto& cmd = seen.at(prefix + "SUPERVISOR_COMMAND").fields;
  EXPECT_DOUBLE_EQ(std::stod(cmd.at("v_ref")), 0.37);
  EXPECT_DOUBLE_EQ(std::stod(cmd.at("yaw_rate_ref")), -0.11);
  // The body state Java saw first is the one C++ decoded for the same tick, to the bit.
  const auto& body = seen.at(prefix + "BODY_STATE").fields;
  const int64_t tick = std::stoll(body.at("tick"));
  ASSERT_TRUE(bodies.count(tick)) << "tick " << tick;
  const auto position = numbers(body.at("position"));
  ASSERT_EQ(position.size(), 3u);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(position[i], bodies[tick].position[i]) << i;
  EXPECT_EQ(std::stod(body.at("height")), bodies[tick].height);
  EXPECT_EQ(std::stoll(body.at("utime")), bodies[tick].utime);
  for (LegId leg : kAllLegs) {
    const std::string n(name(leg));
    EXPECT_EQ(seen.at(prefix + "LEG_SENSOR_" + n).fields.at("leg"), std::to_string(index(leg))) << n;
    EXPECT_EQ(seen.at(prefix + "LEG_COMMAND_" + n).fields.at("leg"), std::to_string(index(leg))) << n;
    EXPECT_EQ(seen.at(prefix + "LEG_COORD_" + n).fields.at("leg"), std::to_string(index(leg))) << n;
    EXPECT_EQ(seen.at(prefix + "STATUS_leg_agent_" + n).fields.at("source"), "leg_agent_" + n);
    EXPECT_EQ(numbers(seen.at(prefix + "LEG_COORD_" + n).fields.at("angle")).size(), 3u) << n;
  }
  const auto& fault = seen.at(prefix + "FAULT").fields;
  EXPECT_EQ(fault.at("code"), "606");
  EXPECT_EQ(fault.at("leg"), "3");
  EXPECT_EQ(fault.at("active"), "true");
  EXPECT_EQ(fault.at("reason"), f.reason);
  EXPECT_EQ(fault.at("utime"), "123456789");
  const auto& life = seen.at(prefix + "LIFECYCLE_COMMAND").fields;
  EXPECT_EQ(life.at("transition"), "2");
  EXPECT_EQ(life.at("target"), "hw_bridge");
  const auto& stop = seen.at(prefix + "EMERGENCY_STOP").fields;
  EXPECT_EQ(stop.at("engaged"), "false");
  EXPECT_EQ(stop.at("source"), "java_decode_test");
  fs::remove(java_errors);
}

}  // namespace
}  // namespace walknet::ops_test
