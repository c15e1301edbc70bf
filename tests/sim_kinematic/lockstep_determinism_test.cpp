// Two lockstep runs of the real sim_kinematic and scripted_legs programs over udpm give
// byte-identical body_state / leg_sensor logs (the determinism requirement).
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include "walknet/message_bus/lcm_bus.hpp"

namespace walknet {
namespace {

const std::string kUrl = "udpm://239.255.76.67:7791?ttl=0";
const std::string kPrefix = "SIMDET_";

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

// Payloads per (channel, tick), first arrival (a re-sent tick carries the same bytes).
using Log = std::map<std::pair<std::string, int64_t>, std::vector<unsigned char>>;

Log runOnce(const std::string& scenario, double duration) {
  LcmBus bus(kUrl);
  Log log;
  auto record = [&log](const std::string& channel, const void* data, std::size_t size) {
    // Every body_state_t / leg_sensor_t starts with the hash, then utime, then tick.
    if (size < 24) return;
    const auto* b = static_cast<const unsigned char*>(data);
    int64_t tick = 0;
    for (int k = 16; k < 24; ++k) tick = (tick << 8) | b[k];
    log.emplace(std::make_pair(channel, tick), std::vector<unsigned char>(b, b + size));
  };
  const SubscriptionId id = bus.subscribeRaw(kPrefix + "(BODY_STATE|LEG_SENSOR_..)", record);
  const pid_t legs = spawn({WALKNET_BINARY_DIR "/bin/scripted_legs", "--lcm-url", kUrl, "--prefix", kPrefix,
                            "--log-level", "warn"});
  const pid_t sim = spawn({WALKNET_BINARY_DIR "/bin/sim_kinematic", "--lcm-url", kUrl, "--prefix", kPrefix, "--mode",
                           "lockstep", "--scenario", scenario, "--duration", std::to_string(duration), "--log-level",
                           "warn"});
  int status = -1;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (waitpid(sim, &status, WNOHANG) == 0 && std::chrono::steady_clock::now() < deadline)
    bus.handle(std::chrono::milliseconds(20));
  for (int k = 0; k < 10; ++k) bus.handle(std::chrono::milliseconds(20));
  kill(legs, SIGTERM);
  int legs_status = -1;
  waitpid(legs, &legs_status, 0);
  if (WIFEXITED(status) == 0) {
    kill(sim, SIGKILL);
    waitpid(sim, &status, 0);
    ADD_FAILURE() << "sim_kinematic did not finish within 60 s";
  } else {
    EXPECT_EQ(WEXITSTATUS(status), 0);
  }
  EXPECT_TRUE(WIFEXITED(legs_status) && WEXITSTATUS(legs_status) == 0) << "scripted_legs stops cleanly on SIGTERM";
  bus.unsubscribe(id);
  return log;
}

TEST(LockstepDeterminism, TwoRunsOfOneScenarioGiveIdenticalLogs) {
  const std::string scenario = std::string(WALKNET_SOURCE_DIR) + "/config/scenarios/behaviour/compliant.yaml";
  const double duration = 3.0;
  const Log a = runOnce(scenario, duration);
  const Log b = runOnce(scenario, duration);
  const std::size_t expected = 7 * (static_cast<std::size_t>(duration / 0.01) + 1);
  EXPECT_EQ(a.size(), expected) << "every tick's body state and six sensors were recorded";
  ASSERT_EQ(a.size(), b.size());
  std::size_t differing = 0;
  for (const auto& [key, bytes] : a) {
    const auto it = b.find(key);
    ASSERT_NE(it, b.end()) << key.first << " tick " << key.second;
    if (it->second != bytes) ++differing;
  }
  EXPECT_EQ(differing, 0u);
  // The run did something: the body moved.
  EXPECT_NE(a.begin()->second, a.rbegin()->second);
}

}  // namespace
}  // namespace walknet
