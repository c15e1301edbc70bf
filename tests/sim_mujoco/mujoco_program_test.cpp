// The real sim_mujoco program: its help, a scenario it refuses by name, and a lockstep run
// with the scripted_legs program over udpm that publishes every tick's body state and six
// sensors, as sim_kinematic does (tests/sim_kinematic/lockstep_determinism_test.cpp).
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <set>
#include <string>
#include <vector>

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

Output run(const std::string& arguments) {
  Output out;
  FILE* pipe = popen((kProgram + " " + arguments + " 2>&1").c_str(), "r");
  if (!pipe) return out;
  std::array<char, 4096> buffer{};
  while (std::fgets(buffer.data(), buffer.size(), pipe)) out.text += buffer.data();
  const int status = pclose(pipe);
  out.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return out;
}

pid_t spawn(const std::vector<std::string>& args) {
  const pid_t pid = fork();
  if (pid == 0) {
    std::vector<char*> argv;
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(argv[0], argv.data());
    _exit(127);
  }
  return pid;
}

TEST(SimMujocoProgram, HelpSaysWhatItIs) {
  const Output out = run("--help");
  EXPECT_EQ(out.status, 0) << out.text;
  EXPECT_NE(out.text.find("physical world"), std::string::npos) << out.text;
  EXPECT_NE(out.text.find("--mode"), std::string::npos) << out.text;
}

TEST(SimMujocoProgram, AScenarioWithTerrainIsRefusedByName) {
  const Output out =
      run("--scenario " + std::string(WALKNET_SOURCE_DIR) + "/config/scenarios/behaviour/compliant.yaml --duration 1");
  EXPECT_EQ(out.status, 2) << out.text;
  EXPECT_NE(out.text.find("sim_mujoco: error:"), std::string::npos) << out.text;
  EXPECT_NE(out.text.find("compliant"), std::string::npos) << out.text;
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
  const pid_t legs = spawn({WALKNET_BINARY_DIR "/bin/scripted_legs", "--lcm-url", kUrl, "--prefix", kPrefix,
                            "--log-level", "warn"});
  const pid_t sim = spawn({kProgram, "--lcm-url", kUrl, "--prefix", kPrefix, "--mode", "lockstep", "--duration",
                           std::to_string(duration), "--log-level", "warn"});
  int status = -1;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (waitpid(sim, &status, WNOHANG) == 0 && std::chrono::steady_clock::now() < deadline)
    bus.handle(std::chrono::milliseconds(20));
  for (int k = 0; k < 10; ++k) bus.handle(std::chrono::milliseconds(20));
  kill(legs, SIGTERM);
  int legs_status = -1;
  waitpid(legs, &legs_status, 0);
  if (!WIFEXITED(status)) {
    kill(sim, SIGKILL);
    waitpid(sim, &status, 0);
    ADD_FAILURE() << "sim_mujoco did not finish within 60 s";
  } else {
    EXPECT_EQ(WEXITSTATUS(status), 0);
  }
  bus.unsubscribe(id);
  EXPECT_EQ(seen.size(), 7 * (static_cast<std::size_t>(duration / 0.01) + 1))
      << "every tick's body state and six sensors";
}

}  // namespace
}  // namespace walknet
