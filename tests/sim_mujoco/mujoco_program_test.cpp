// The real sim_mujoco program: its help, a scenario it refuses by name, and a lockstep run
// with the scripted_legs program over udpm that publishes every tick's body state and six
// sensors, as sim_kinematic does (tests/sim_kinematic/lockstep_determinism_test.cpp).
#include <gtest/gtest.h>

#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include "../common/child_process.hpp"
#include "walknet/message_bus/lcm_bus.hpp"

namespace walknet {
namespace {

const std::string kProgram = WALKNET_BINARY_DIR "/bin/sim_mujoco";
const std::string kUrl = "udpm://239.255.76.67:7792?ttl=0";
const std::string kPrefix = "SIMMJ_";

struct Output {
  int status = -1;
  std::string text;  // stdout and stderr
};

// sim_mujoco with these arguments, to its end (at most 60 s).
Output run(const std::vector<std::string>& arguments) {
  std::vector<std::string> args{kProgram};
  args.insert(args.end(), arguments.begin(), arguments.end());
  const auto log = std::filesystem::temp_directory_path() / ("sim_mujoco_test_" + std::to_string(getpid()) + ".log");
  test::ChildProcess program(args, log);
  Output out;
  out.status = program.waitForExit(std::chrono::seconds(60));
  out.text = program.output();
  std::filesystem::remove(log);
  return out;
}

TEST(SimMujocoProgram, HelpSaysWhatItIs) {
  const Output out = run({"--help"});
  EXPECT_EQ(out.status, 0) << out.text;
  EXPECT_NE(out.text.find("physical world"), std::string::npos) << out.text;
  EXPECT_NE(out.text.find("--mode"), std::string::npos) << out.text;
}

TEST(SimMujocoProgram, AGroundItDoesNotBuildIsRefusedByName) {
  const auto file = std::filesystem::temp_directory_path() / ("sim_mujoco_test_" + std::to_string(getpid()) + ".yaml");
  {
    std::ofstream out(file);
    out << "name: soft_ramp\ndescription: compliant ground on a ramp\nworld:\n"
           "  ramps: [{x: [0.5, 1.5], rise: 0.1}]\n"
           "  compliant:\n    - {x: [-1, 5], y: [-2, 2], sink_rate: 0.03, max_sink: 0.03, drift: 0.0}\n";
  }
  const Output out = run({"--scenario", file.string(), "--duration", "1"});
  std::filesystem::remove(file);
  EXPECT_EQ(out.status, 2) << out.text;
  EXPECT_NE(out.text.find("sim_mujoco: error:"), std::string::npos) << out.text;
  EXPECT_NE(out.text.find("'soft_ramp': the physical world does not model compliant ground on a ramped floor"),
            std::string::npos)
      << out.text;
}

TEST(SimMujocoProgram, LockstepWithScriptedLegsPublishesEveryTick) {
  LcmBus bus(kUrl);
  std::set<std::pair<std::string, int64_t>> seen;
  const SubscriptionId id = bus.subscribeRaw(kPrefix + "(BODY_STATE|LEG_SENSOR_..)",
                                             [&](const std::string& channel, const void* data, std::size_t size) {
                                               // body_state_t / leg_sensor_t: hash, utime, tick.
                                               if (size < 24) return;
                                               const auto* b = static_cast<const unsigned char*>(data);
                                               int64_t tick = 0;
                                               for (int k = 16; k < 24; ++k) tick = (tick << 8) | b[k];
                                               seen.insert({channel, tick});
                                             });
  const double duration = 2.0;
  const auto dir = std::filesystem::temp_directory_path();
  const std::string tag = std::to_string(getpid());
  test::ChildProcess legs({WALKNET_BINARY_DIR "/bin/scripted_legs", "--lcm-url", kUrl, "--prefix", kPrefix, "--log-level",
                           "warn"},
                          dir / ("sim_mujoco_test_legs_" + tag + ".log"));
  test::ChildProcess sim({kProgram, "--lcm-url", kUrl, "--prefix", kPrefix, "--mode", "lockstep", "--duration",
                          std::to_string(duration), "--log-level", "warn"},
                         dir / ("sim_mujoco_test_sim_" + tag + ".log"));
  int status = -1;
  bool ended = false;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!(ended = sim.ended(status)) && std::chrono::steady_clock::now() < deadline)
    bus.handle(std::chrono::milliseconds(20));
  for (int k = 0; k < 10; ++k) bus.handle(std::chrono::milliseconds(20));
  if (!ended)
    ADD_FAILURE() << "sim_mujoco did not finish within 60 s";
  else
    EXPECT_EQ(status, 0) << sim.output();
  bus.unsubscribe(id);
  EXPECT_EQ(seen.size(), 7 * (static_cast<std::size_t>(duration / 0.01) + 1))
      << "every tick's body state and six sensors";
}

}  // namespace
}  // namespace walknet
