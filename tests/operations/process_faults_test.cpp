// Faults of real processes, started by walknet_launch on one machine over udpm:// (ttl=0,
// a private port and prefix per test) and watched live as an operator would:
//  - kill -9 of one leg agent in mid-swing: the robot does not fall, nothing else dies, the supervisor reports it
//    (faults 701 and 702) and stops the walk; restarted by the launcher, the agent rejoins
//    and the walk resumes within about two step cycles;
//  - the supervisor killed: the agents stand still after their supervisor timeout;
//  - the simulator restarted: the agents start over with the new world and walk again.
#include <gtest/gtest.h>

#include <cmath>

#include "ops_harness.hpp"

namespace walknet::ops_test {
namespace {

const char* kAgents[] = {"leg_agent_L1", "leg_agent_L2", "leg_agent_L3",
                         "leg_agent_R1", "leg_agent_R2", "leg_agent_R3"};

void expectAllRunning(const Launch& launch, const std::string& when) {
  for (const char* name : {"body_supervisor", "sim_kinematic", "leg_agent_L1", "leg_agent_L2", "leg_agent_L3",
                           "leg_agent_R1", "leg_agent_R2", "leg_agent_R3"}) {
    const auto p = launch.process(name);
    ASSERT_FALSE(p.is_null()) << name;
    EXPECT_EQ(p["state"], "running") << name << " " << when << "; log:\n" << launch.log(name);
  }
}

TEST(ProcessFaults, KilledLegAgentIsReportedRestartedAndTheWalkResumes) {
  const std::string url = "udpm://239.255.76.67:7720?ttl=0", prefix = "OPSKILL_";
  Observer obs(url, prefix);
  Launch launch(fs::temp_directory_path() / ("walknet_ops_kill_" + std::to_string(getpid())),
                oneMachineDeployment(url, prefix, "on-failure", "never"), {"--restart-delay", "3"});
  obs.runUntil(8.0);
  const double walked_before = obs.advance(4.0, 8.0);
  // Speeds are compared with this run's own speed before the fault: on a loaded two-core
  // machine a realtime run walks slower than v_ref, and that is not what is tested here.
  EXPECT_GT(walked_before, 0.2) << "walking before the fault";
  const double speed_before = walked_before / 4.0;
  expectAllRunning(launch, "before the kill");

  const int victim = launch.pidOf("leg_agent_L2");
  ASSERT_GT(victim, 0);
  // Killed in mid-swing, the hard case: its foot stays in the air, frozen, and its
  // neighbours must not lift beside it (a silent neighbour inhibits as a swinging one).
  ASSERT_TRUE(obs.runUntilInTheAir(LegId::L2, 5, obs.now() + 5.0)) << "L2 never swung";
  const double killed_at = obs.now();
  ASSERT_EQ(kill(victim, SIGKILL), 0);
  obs.runUntil(killed_at + 2.9);  // the launcher restarts it after 3 s
  const auto leg_fault = obs.firstFault(701, true, killed_at, 1);
  ASSERT_TRUE(leg_fault) << "no fault 701 for L2 after the kill";
  EXPECT_LT(leg_fault->t - killed_at, 1.5) << "reported within the tick lag (0.5 s) plus slack";
  const auto stop_fault = obs.firstFault(702, true, killed_at);
  ASSERT_TRUE(stop_fault) << "the policy (min 6 legs) did not trip";
  EXPECT_EQ(stop_fault->fault.severity, 3);
  EXPECT_LT(std::abs(obs.advance(killed_at + 1.5, killed_at + 2.9)), 0.03) << "the robot stands while a leg is missing";
  EXPECT_FALSE(obs.commands.back().walking_on);

  // Restarted by the launcher: it rejoins and the walk resumes.
  obs.runUntil(killed_at + 3.0 + 8.0);
  const auto p = launch.process("leg_agent_L2");
  EXPECT_EQ(p["restarts"], 1);
  EXPECT_NE(p["pid"].get<int>(), victim);
  const auto cleared = obs.firstFault(702, false, killed_at);
  ASSERT_TRUE(cleared) << "walking was never allowed again; supervisor log:\n" << launch.log("body_supervisor");
  const double rejoined_after = cleared->t - (killed_at + 3.0);
  EXPECT_LT(rejoined_after, 2.0) << "the restarted agent answers within 2 s of its start";
  // About two step cycles (a step takes about 1 s at 0.2 m/s): by then it walks again.
  const double resumed = obs.advance(cleared->t + 2.5, cleared->t + 5.0);
  EXPECT_GT(resumed, 0.4 * speed_before * 2.5)
      << "walking again, at 40 % or more of the speed before the fault, two step cycles after rejoining";
  EXPECT_FALSE(obs.fell());
  expectAllRunning(launch, "after the restart");
  std::printf("[ measured ] L2 reported %.2f s after kill -9; walking allowed %.2f s after its restart; "
              "speed %.3f m/s before, %.3f m/s from 2.5 to 5 s after that\n",
              leg_fault->t - killed_at, rejoined_after, speed_before, resumed / 2.5);
  EXPECT_EQ(launch.stop(), 0) << launch.transcript();
}

// The same kill with the supervisor's health policy off (--min-legs 0): nothing stops the
// walk, so what keeps the robot up is the agents alone. L2's foot is frozen in the air; its
// three neighbours take its silence as a swing (rule 1) and stay on the ground, and the
// other legs may step but not take the support away.
TEST(ProcessFaults, ALegAgentKilledInMidSwingDoesNotBringTheRobotDownWithoutTheSupervisorsStop) {
  const std::string url = "udpm://239.255.76.67:7735?ttl=0", prefix = "OPSSWING_";
  std::string deployment = oneMachineDeployment(url, prefix, "never", "never");
  const std::string supervisor_args = "[--v-ref, \"0.2\"]";
  ASSERT_NE(deployment.find(supervisor_args), std::string::npos);
  deployment.replace(deployment.find(supervisor_args), supervisor_args.size(), "[--v-ref, \"0.2\", --min-legs, \"0\"]");
  Observer obs(url, prefix);
  Launch launch(fs::temp_directory_path() / ("walknet_ops_swing_" + std::to_string(getpid())), deployment);
  obs.runUntil(6.0);
  EXPECT_GT(obs.advance(3.0, 6.0), 0.15) << "walking before the fault";
  ASSERT_TRUE(obs.runUntilInTheAir(LegId::L2, 5, obs.now() + 5.0)) << "L2 never swung";
  const int victim = launch.pidOf("leg_agent_L2");
  ASSERT_GT(victim, 0);
  const double killed_at = obs.now();
  ASSERT_EQ(kill(victim, SIGKILL), 0);
  obs.runUntil(killed_at + 5.0);
  EXPECT_TRUE(obs.commands.back().walking_on) << "the policy is off: the supervisor still asks to walk";
  EXPECT_FALSE(obs.fell()) << "the neighbours of the frozen leg lifted and the robot fell";
  EXPECT_LT(std::abs(obs.advance(killed_at + 3.0, killed_at + 5.0)), 0.03)
      << "the legs beside the frozen one hold the body: it stands";
  EXPECT_EQ(launch.stop(), 1) << "the launcher's exit code reports the agent that died and was not restarted\n"
                              << launch.transcript();
}

TEST(ProcessFaults, AgentsStandStillWhenTheSupervisorIsKilled) {
  const std::string url = "udpm://239.255.76.67:7721?ttl=0", prefix = "OPSSUP_";
  Observer obs(url, prefix);
  Launch launch(fs::temp_directory_path() / ("walknet_ops_sup_" + std::to_string(getpid())),
                oneMachineDeployment(url, prefix, "never", "never"));
  obs.runUntil(7.0);
  EXPECT_GT(obs.advance(4.0, 7.0), 0.15);
  const int supervisor = launch.pidOf("body_supervisor");
  ASSERT_GT(supervisor, 0);
  const double killed_at = obs.now();
  ASSERT_EQ(kill(supervisor, SIGKILL), 0);
  obs.runUntil(killed_at + 5.0);
  // The agents' supervisor timeout is 1 s (config/controller.yaml); a swing in flight ends.
  const double drift = obs.advance(killed_at + 2.5, killed_at + 5.0);
  EXPECT_LT(std::abs(drift), 0.02) << "the body still moves without a supervisor";
  for (const char* agent : kAgents) {
    const auto it = obs.last_status.find(agent);
    ASSERT_NE(it, obs.last_status.end()) << agent;
    EXPECT_NE(it->second.detail.find("no supervisor"), std::string::npos) << agent << ": " << it->second.detail;
    EXPECT_EQ(launch.process(agent)["state"], "running") << agent;
  }
  EXPECT_EQ(launch.process("sim_kinematic")["state"], "running");
  EXPECT_EQ(launch.process("body_supervisor")["state"], "FAILED");
  EXPECT_FALSE(obs.fell());
  EXPECT_EQ(launch.stop(), 1) << "the launcher reports the killed supervisor as a failure";
  EXPECT_NE(launch.transcript().find("failed: body_supervisor (signal 9)"), std::string::npos) << launch.transcript();
}

TEST(ProcessFaults, AgentsStartOverWhenTheSimulatorRestarts) {
  const std::string url = "udpm://239.255.76.67:7722?ttl=0", prefix = "OPSSIM_";
  Observer obs(url, prefix);
  Launch launch(fs::temp_directory_path() / ("walknet_ops_sim_" + std::to_string(getpid())),
                oneMachineDeployment(url, prefix, "never", "on-failure"), {"--restart-delay", "1"});
  obs.runUntil(7.0);
  const double speed_before = obs.advance(4.0, 7.0) / 3.0;
  EXPECT_GT(speed_before, 0.05);
  const int sim = launch.pidOf("sim_kinematic");
  ASSERT_GT(sim, 0);
  const double killed_at = obs.now();
  ASSERT_EQ(kill(sim, SIGKILL), 0);
  obs.runUntil(killed_at + 9.0);
  EXPECT_EQ(launch.process("sim_kinematic")["restarts"], 1);
  // The new world counts from tick 0 again and starts at x = 0.
  std::size_t restart = 0;
  for (std::size_t i = 1; i < obs.body.size(); ++i)
    if (obs.body[i].tick < obs.body[i - 1].tick) restart = i;
  ASSERT_GT(restart, 0u) << "no second world run seen";
  EXPECT_LT(obs.body[restart].tick, 50);
  const double t0 = obs.body[restart].t;
  const double walked = obs.advance(t0 + 3.0, t0 + 7.0);
  EXPECT_GT(walked, 0.4 * speed_before * 4.0) << "the agents did not walk in the restarted world";
  for (const char* agent : kAgents) EXPECT_EQ(launch.process(agent)["state"], "running") << agent;
  EXPECT_EQ(launch.process("body_supervisor")["state"], "running");
  EXPECT_FALSE(obs.fell());
  std::printf("[ measured ] speed %.3f m/s before the simulator's restart, %.3f m/s from 3 to 7 s after its first tick\n",
              speed_before, walked / 4.0);
  EXPECT_EQ(launch.stop(), 0) << launch.transcript();
}

}  // namespace
}  // namespace walknet::ops_test
