// Several machines on one: hosts built from network namespaces (veth pairs on a bridge
// that lives in its own namespace, so no traffic touches this machine's own network), the
// agents spread over three hosts, the simulator and the supervisor on a fourth, a recorder
// on a fifth as the observer. walknet_launch starts every process in its host with
// `ip netns exec`; the robot must walk across them — also with packet loss injected by
// nftables inside every robot host.
//
// DISABLED_LossSweep is a measurement, not a check: run it with
//   build/tests/netns_walk_test --gtest_also_run_disabled_tests --gtest_filter='*LossSweep*'
// for the table in docs/operations.md.
#include <gtest/gtest.h>

#include <cstdio>
#include <nlohmann/json.hpp>
#include <regex>

#include "ops_harness.hpp"

namespace walknet::ops_test {
namespace {

int sh(const std::string& cmd) {
  const int rc = std::system((cmd + " >/dev/null 2>&1").c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

// Hosts wn<pid>h1..hN and a switch namespace wn<pid>sw; removed again when destroyed.
class NamespaceHosts {
 public:
  NamespaceHosts(int hosts, int udp_port) : tag_("wn" + std::to_string(getpid())), port_(udp_port) {
    removeStaleNamespaces();
    cleanUp(hosts);
    ok_ = sh("ip netns add " + sw()) == 0 && sh("ip -n " + sw() + " link add br0 type bridge mcast_snooping 0") == 0 &&
          sh("ip -n " + sw() + " link set br0 up") == 0;
    for (int i = 1; ok_ && i <= hosts; ++i) {
      const std::string h = host(i), a = std::to_string(i);
      ok_ = sh("ip netns add " + h) == 0 && sh("ip -n " + h + " link set lo up") == 0 &&
            sh("ip -n " + h + " link add eth0 type veth peer name p" + a + " netns " + sw()) == 0 &&
            sh("ip -n " + sw() + " link set p" + a + " master br0 up") == 0 &&
            sh("ip -n " + h + " addr add 10.213.0." + a + "/24 dev eth0") == 0 &&
            sh("ip -n " + h + " link set eth0 up") == 0 &&
            // LCM multicast leaves through eth0: a namespace has no default route to send it by
            // (docs/operations.md, "Multicast and TTL").
            sh("ip -n " + h + " route add 224.0.0.0/4 dev eth0") == 0;
    }
    hosts_ = hosts;
  }
  ~NamespaceHosts() { cleanUp(hosts_); }
  bool ok() const { return ok_; }
  std::string host(int i) const { return tag_ + "h" + std::to_string(i); }
  std::string sw() const { return tag_ + "sw"; }

  // Drops `percent` % of the LCM packets arriving at host i, at random (nftables numgen).
  bool dropIncoming(int i, int percent) {
    const std::string n = "ip netns exec " + host(i) + " nft ";
    return sh(n + "add table inet walknet_loss") == 0 &&
           sh(n + "'add chain inet walknet_loss input { type filter hook input priority 0; }'") == 0 &&
           sh(n + "add rule inet walknet_loss input udp dport " + std::to_string(port_) + " numgen random mod 100 \\< " +
              std::to_string(percent) + " drop") == 0;
  }

 private:
  // Namespaces of an earlier run of this test that was killed before its destructor ran:
  // wn<pid>h<N> or wn<pid>sw whose process is gone.
  static void removeStaleNamespaces() {
    FILE* list = popen("ip netns list 2>/dev/null", "r");
    if (!list) return;
    char line[256];
    std::vector<std::string> stale;
    const std::regex ours("^wn([0-9]+)(h[0-9]+|sw)\\b.*");
    while (fgets(line, sizeof line, list)) {
      std::cmatch m;
      if (std::regex_search(line, m, ours) && !fs::exists("/proc/" + m[1].str()))
        stale.push_back("wn" + m[1].str() + m[2].str());
    }
    pclose(list);
    for (const auto& ns : stale) sh("ip netns del " + ns);
  }
  void cleanUp(int hosts) {
    for (int i = 1; i <= hosts; ++i) sh("ip netns del " + host(i));
    sh("ip netns del " + sw());
  }
  std::string tag_;
  int port_;
  int hosts_ = 0;
  bool ok_ = false;
};

struct WalkResult {
  nlohmann::json summary;
  std::string sim_log;
};

// Agents L1 R1 on host 1, L2 R2 on host 2, L3 R3 on host 3; simulator and supervisor on
// host 4; the recorder alone on host 5 (no loss there, so the log is complete).
WalkResult walkAcross(const std::string& name, int loss_percent, int port, double seconds) {
  if (geteuid() != 0) {
    ADD_FAILURE() << "network namespaces need root: run this test as root (CI does)";
    return {};
  }
  NamespaceHosts net(5, port);
  if (!net.ok()) {
    ADD_FAILURE() << "could not build the namespace hosts (ip netns, veth, bridge)";
    return {};
  }
  for (int i = 1; i <= 4 && loss_percent > 0; ++i)
    if (!net.dropIncoming(i, loss_percent)) {
      ADD_FAILURE() << "nft could not add the loss rule in " << net.host(i) << " (is nftables installed?)";
      return {};
    }
  const std::string url = "udpm://239.255.76.67:" + std::to_string(port) + "?ttl=1";
  const std::string prefix = "NETNS" + std::to_string(port) + "_";
  const fs::path dir = fs::temp_directory_path() / ("walknet_netns_" + name + "_" + std::to_string(getpid()));
  const fs::path log = dir / "run.lcmlog";
  std::string y = "lcm_url: \"" + url + "\"\nprefix: " + prefix + "\nhosts:\n";
  for (int i = 1; i <= 5; ++i) y += "  h" + std::to_string(i) + ": {netns: " + net.host(i) + "}\n";
  y += "processes:\n"
       "  - {name: recorder, host: h5, program: walknet_record, args: [" + log.string() + "], bus: url}\n"
       "  - {name: body_supervisor, host: h4, program: body_supervisor, args: [--v-ref, \"0.2\"]}\n";
  const char* legs[3][2] = {{"L1", "R1"}, {"L2", "R2"}, {"L3", "R3"}};
  for (int h = 0; h < 3; ++h)
    for (const char* leg : legs[h])
      y += std::string("  - {name: leg_agent_") + leg + ", host: h" + std::to_string(h + 1) +
           ", program: leg_agent, args: [--leg, " + leg + "]}\n";
  char duration[32];
  std::snprintf(duration, sizeof duration, "%.1f", seconds);
  y += std::string("  - {name: sim_kinematic, host: h4, program: sim_kinematic, args: [--mode, realtime, --hold-stance-ticks, \"3\", --duration, \"") +
       duration + "\"], ends_run: true, start_delay: 1.5}\n";
  Launch launch(dir, y);
  const int rc = launch.waitForExit(std::chrono::seconds(static_cast<int>(seconds) + 30));
  EXPECT_EQ(rc, 0) << launch.transcript();
  WalkResult run;
  run.sim_log = launch.log("sim_kinematic");
  const std::string analyse = binDir() + "/walknet_analyse '" + log.string() + "' --out '" + (dir / "analysis").string() +
                              "' --prefix " + prefix + " > '" + (dir / "analyse.txt").string() + "' 2>&1";
  EXPECT_EQ(std::system(analyse.c_str()), 0) << slurp(dir / "analyse.txt");
  const std::string s = slurp(dir / "analysis" / "summary.json");
  if (s.empty()) {
    ADD_FAILURE() << "no summary.json; the launcher said:\n" << launch.transcript() << "\nsim:\n" << run.sim_log;
    return run;
  }
  run.summary = nlohmann::json::parse(s);
  // Every agent ran in its own host and handled ticks.
  for (int h = 0; h < 3; ++h)
    for (const char* leg : legs[h])
      EXPECT_NE(launch.log(std::string("leg_agent_") + leg).find("ready on"), std::string::npos) << leg;
  fs::remove(log);  // keep the analysis, drop the big log
  return run;
}

void expectWalked(const WalkResult& run, double min_speed_fraction, int min_steps) {
  const auto& s = run.summary;
  ASSERT_FALSE(s.is_null());
  EXPECT_EQ(s["fell"], false) << run.sim_log;
  ASSERT_TRUE(s["mean_speed_mps"].is_number()) << s.dump(2);
  // Realtime on a loaded two-core machine walks slower than v_ref = 0.2 m/s; the bound says
  // "walks", not "walks at v_ref".
  EXPECT_GT(s["mean_speed_mps"].get<double>(), min_speed_fraction * 0.2) << s.dump(2);
  for (const char* leg : {"L1", "L2", "L3", "R1", "R2", "R3"}) EXPECT_GE(s["legs"][leg]["steps"].get<int>(), min_steps) << leg;
}

TEST(NetnsWalk, WalksWithItsProcessesOnFourHosts) {
  const WalkResult run = walkAcross("clean", 0, 7723, 15.0);
  expectWalked(run, 0.25, 4);
  if (!run.summary.is_null()) {
    // The recorder's host has no loss; on a loaded machine its socket may still overflow
    // now and then, which is the observer's problem, not the robot's.
    EXPECT_LT(run.summary["missing_ticks"].get<int>(), 15) << "the observer host lost many packets";
  }
}

TEST(NetnsWalk, KeepsWalkingWithTenPercentPacketLoss) {
  // 10 % loss on every robot host. The agents do not wait for a lost body state in a
  // real-time world, and the world keeps a stance leg whose command was lost moving with
  // its last command for up to 3 ticks (--hold-stance-ticks 3), so the walk barely slows
  // (docs/operations.md has the sweep: 0.183 m/s against 0.188 without loss).
  const WalkResult run = walkAcross("loss10", 10, 7724, 15.0);
  ASSERT_FALSE(run.summary.is_null());
  EXPECT_EQ(run.summary["fell"], false) << run.sim_log;
  EXPECT_GT(run.summary["mean_speed_mps"].get<double>(), 0.1) << run.summary.dump(2);  // v_ref 0.2 in walkAcross
  for (const char* leg : {"L1", "L2", "L3", "R1", "R2", "R3"})
    EXPECT_GE(run.summary["legs"][leg]["steps"].get<int>(), 5) << leg << " keeps stepping";
}

// A real ssh host: sshd in host 1 (its own keys and config in a scratch folder, port 2222,
// reachable only inside the namespaces), the launcher in host 2. The six agents are started
// over ssh; when the run ends, none may be left behind on host 1. One agent's ssh client
// is killed mid-run: the connection drops, the remote agent must stop with it (the stop
// script), and the launcher restarts it.
TEST(NetnsWalk, AgentsStartedOverSshWalkAndLeaveNothingBehind) {
  ASSERT_EQ(geteuid(), 0u) << "network namespaces need root: run this test as root (CI does)";
  ASSERT_EQ(sh("command -v /usr/sbin/sshd && command -v ssh && command -v ssh-keygen"), 0)
      << "openssh-server and openssh-client are needed (scripts/lib/setup.sh installs them)";
  const int port = 7729;
  NamespaceHosts net(2, port);
  ASSERT_TRUE(net.ok());
  const fs::path dir = fs::temp_directory_path() / ("walknet_netns_ssh_" + std::to_string(getpid()));
  const fs::path keys = dir / "keys";
  fs::remove_all(dir);
  fs::create_directories(keys);
  fs::create_directories("/run/sshd");  // sshd's privilege separation folder
  ASSERT_EQ(sh("ssh-keygen -q -t ed25519 -N '' -f " + (keys / "host").string()), 0);
  ASSERT_EQ(sh("ssh-keygen -q -t ed25519 -N '' -f " + (keys / "client").string()), 0);
  fs::copy_file(keys / "client.pub", keys / "authorized_keys");
  std::ofstream(keys / "sshd_config") << "ListenAddress 10.213.0.1\nPort 2222\nHostKey " << (keys / "host").string()
                                      << "\nAuthorizedKeysFile " << (keys / "authorized_keys").string()
                                      << "\nPermitRootLogin prohibit-password\nPasswordAuthentication no\nUsePAM no\n"
                                         "StrictModes no\nPidFile "
                                      << (keys / "sshd.pid").string() << "\n";
  ASSERT_EQ(sh("ip netns exec " + net.host(1) + " /usr/sbin/sshd -f " + (keys / "sshd_config").string() + " -E " +
               (keys / "sshd.log").string()),
            0);
  // sshd daemonises; its pid file says which process to stop when the test ends, however it ends.
  int sshd_pid = 0;
  for (int i = 0; i < 50 && !(std::ifstream(keys / "sshd.pid") >> sshd_pid); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ASSERT_GT(sshd_pid, 0) << slurp(keys / "sshd.log");
  struct StopSshd {
    int pid;
    ~StopSshd() { kill(pid, SIGTERM); }
  } stop_sshd{sshd_pid};

  const std::string url = "udpm://239.255.76.67:" + std::to_string(port) + "?ttl=1";
  const std::string prefix = "NETSSH_";
  const fs::path log = dir / "run.lcmlog";
  std::string y = "lcm_url: \"" + url + "\"\nprefix: " + prefix +
                  "\nhosts:\n  brain: {local: true}\n"
                  "  legs: {ssh: root@10.213.0.1, bin_dir: " + binDir() + ", ssh_options: [-p, \"2222\", -i, " +
                  (keys / "client").string() +
                  ", -o, StrictHostKeyChecking=no, -o, UserKnownHostsFile=/dev/null, -o, LogLevel=ERROR]}\n"
                  "processes:\n"
                  "  - {name: recorder, host: brain, program: walknet_record, args: [" + log.string() + "], bus: url}\n"
                  "  - {name: body_supervisor, host: brain, program: body_supervisor, args: [--v-ref, \"0.2\"]}\n";
  for (const char* leg : {"L1", "L2", "L3", "R1", "R2", "R3"})
    y += std::string("  - {name: leg_agent_") + leg + ", host: legs, program: leg_agent, args: [--leg, " + leg +
         "], restart: on-failure}\n";
  y += "  - {name: sim_kinematic, host: brain, program: sim_kinematic, args: [--mode, realtime, --duration, \"14\"], "
       "ends_run: true, start_delay: 2.0}\n";
  auto agentsOnHost1 = [&] {
    return sh("ip netns pids " + net.host(1) + " | xargs -r -I{} ps -o cmd= -p {} | grep -q '[l]eg_agent'") == 0;
  };
  {
    Launch launch(dir / "launch", y, {"--restart-delay", "1"}, {"ip", "netns", "exec", net.host(2)});
    std::this_thread::sleep_for(std::chrono::seconds(6));
    EXPECT_TRUE(agentsOnHost1()) << "the agents run on the ssh host\n" << launch.transcript();
    // Drop one agent's connection: kill its ssh client on the launcher's side.
    const int ssh_client = launch.pidOf("leg_agent_R2");
    ASSERT_GT(ssh_client, 0);
    ASSERT_EQ(kill(ssh_client, SIGKILL), 0);
    std::this_thread::sleep_for(std::chrono::seconds(3));
    EXPECT_EQ(sh("ip netns pids " + net.host(1) + " | xargs -r -I{} ps -o cmd= -p {} | grep -c '[l]eg_agent --leg R2' | grep -qx 1"), 0)
        << "exactly one R2 agent after the reconnect: the old one stopped with its connection";
    EXPECT_EQ(launch.process("leg_agent_R2")["restarts"], 1);
    EXPECT_EQ(launch.waitForExit(std::chrono::seconds(40)), 0) << launch.transcript();
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  EXPECT_FALSE(agentsOnHost1()) << "an agent was left behind on the ssh host";
  const std::string analyse = binDir() + "/walknet_analyse '" + log.string() + "' --out '" + (dir / "analysis").string() +
                              "' --prefix " + prefix + " > '" + (dir / "analyse.txt").string() + "' 2>&1";
  ASSERT_EQ(std::system(analyse.c_str()), 0) << slurp(dir / "analyse.txt");
  const auto s = nlohmann::json::parse(slurp(dir / "analysis" / "summary.json"));
  EXPECT_EQ(s["fell"], false);
  EXPECT_GT(s["distance_m"].get<double>(), 0.5) << s.dump(2);
  for (const char* leg : {"L1", "L2", "L3", "R1", "R2", "R3"}) EXPECT_GE(s["legs"][leg]["steps"].get<int>(), 3) << leg;
  if (!::testing::Test::HasFailure()) fs::remove_all(dir);
}

TEST(NetnsWalk, DISABLED_LossSweep) {
  std::printf("loss%%  fell  distance_m  mean_speed_mps  steps(min leg)  min_legs_in_stance  sim: commands missing\n");
  int port = 7730;  // 7730..7734
  for (int loss : {0, 10, 20, 30, 40}) {
    const WalkResult run = walkAcross("sweep" + std::to_string(loss), loss, port++, 20.0);
    if (run.summary.is_null()) continue;
    const auto& s = run.summary;
    int min_steps = 1 << 30;
    for (const auto& [leg, l] : s["legs"].items()) min_steps = std::min(min_steps, l["steps"].get<int>());
    const auto at = run.sim_log.find("missing ");
    const std::string missing = at == std::string::npos ? "?" : run.sim_log.substr(at + 8, run.sim_log.find(',', at) - at - 8);
    std::printf("%4d  %5s  %10.2f  %14.3f  %14d  %18s  %s of %d\n", loss, s["fell"].get<bool>() ? "yes" : "no",
                s["distance_m"].get<double>(), s["mean_speed_mps"].is_number() ? s["mean_speed_mps"].get<double>() : 0.0,
                min_steps, s["min_legs_in_stance"].dump().c_str(), missing.c_str(), 6 * 2000);
  }
}

}  // namespace
}  // namespace walknet::ops_test
