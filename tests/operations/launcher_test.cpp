// walknet_launch itself, with small shell programs as the processes: restart policies,
// a process that ends the run, the exit code and report of a failure, SIGKILL for a
// process that ignores SIGTERM, and a bad deployment refused with the field named.
#include <gtest/gtest.h>

#include "ops_harness.hpp"

namespace walknet::ops_test {
namespace {

std::string program(const std::string& name, const std::string& script, const std::string& extra = "") {
  return "  - {name: " + name + ", host: here, program: /bin/sh, args: [-c, \"" + script + "\"], bus: false" + extra + "}\n";
}
const std::string kHead = "lcm_url: \"udpm://239.255.76.67:7726?ttl=0\"\nhosts:\n  here: {local: true}\nprocesses:\n";

TEST(Launcher, RestartsByPolicyAndEndsTheRunWhenTold) {
  Launch launch(fs::temp_directory_path() / ("walknet_launcher_a_" + std::to_string(getpid())),
                kHead + program("flaky", "echo started; exit 3", ", restart: on-failure") +
                    program("steady", "echo up; exec sleep 30") + program("once", "echo done; exit 0", ", restart: on-failure") +
                    program("ender", "sleep 2.5; exit 0", ", ends_run: true"),
                {"--restart-delay", "0.5"});
  const int rc = launch.waitForExit(std::chrono::seconds(20));
  EXPECT_EQ(rc, 0) << "a process that failed and was restarted is not a failure of the run\n" << launch.transcript();
  const auto flaky = launch.process("flaky");
  EXPECT_GE(flaky["restarts"].get<int>(), 2) << launch.transcript();
  EXPECT_LE(flaky["restarts"].get<int>(), 6);
  EXPECT_EQ(launch.process("once")["restarts"], 0) << "exit 0 is not a failure";
  EXPECT_EQ(launch.process("once")["state"], "exited");
  EXPECT_EQ(launch.process("steady")["state"], "stopped");
  EXPECT_NE(launch.transcript().find("a process that ends the run exited"), std::string::npos) << launch.transcript();
  EXPECT_NE(launch.log("flaky").find("started\nstarted"), std::string::npos) << "each start appends to the log";
}

TEST(Launcher, ReportsAFailureAndKillsWhatIgnoresSigterm) {
  Launch launch(fs::temp_directory_path() / ("walknet_launcher_b_" + std::to_string(getpid())),
                kHead + program("broken", "echo cannot open the robot file >&2; exit 4") +
                    program("stubborn", "trap '' TERM; while :; do sleep 0.1; done"),
                {"--stop-grace", "0.5"});
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  const auto start = WallClock::now();
  EXPECT_EQ(launch.stop(), 1) << launch.transcript();
  EXPECT_LT(std::chrono::duration<double>(WallClock::now() - start).count(), 5.0);
  const std::string t = launch.transcript();
  EXPECT_NE(t.find("broken on here ended (exit 4)"), std::string::npos) << t;
  EXPECT_NE(t.find("failed: broken (exit 4)"), std::string::npos) << t;
  EXPECT_NE(t.find("stubborn did not stop within 0.5 s: killing it"), std::string::npos) << t;
  EXPECT_EQ(launch.process("stubborn")["last_exit"], "signal 9");
}

TEST(Launcher, RefusesABadDeploymentNamingTheField) {
  Launch launch(fs::temp_directory_path() / ("walknet_launcher_c_" + std::to_string(getpid())),
                kHead + "  - {name: x, host: elsewhere, program: /bin/true}\n");
  EXPECT_EQ(launch.waitForExit(std::chrono::seconds(10)), 2);
  EXPECT_NE(launch.transcript().find("processes[0].host: no host 'elsewhere' under 'hosts'"), std::string::npos)
      << launch.transcript();
}

}  // namespace
}  // namespace walknet::ops_test
