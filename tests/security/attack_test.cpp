// An attacker on the robot's multicast group, against the real processes walking in
// lockstep (the same summary as without it) and in real (walknet_launch, udpm:// ttl=0 on a private port): tests/security/attacker.cpp
// floods every channel with ~3000 hostile datagrams a second for 8 s. No process dies or
// restarts, the robot neither falls nor turns nor changes its speed, and every receiver
// reports what it dropped.
//  - With a key (the default of every deployment): everything, including well-formed
//    forged commands (v_ref 0.6, yaw rate 1.0, e-stop release) and replays of the robot's
//    own signed messages.
//  - Without a key: only the malformed datagrams (a keyless system obeys well-formed
//    commands by design: that is what the key is for).
#include <gtest/gtest.h>
#include <fcntl.h>
#include <spawn.h>

#include <cmath>
#include <optional>

#include "../operations/ops_harness.hpp"

extern char** environ;

namespace walknet::ops_test {
namespace {

const char* kProcesses[] = {"body_supervisor", "sim_kinematic", "leg_agent_L1", "leg_agent_L2",
                            "leg_agent_L3",    "leg_agent_R1",  "leg_agent_R2", "leg_agent_R3"};

struct Attack {
  Attack(const std::string& url, const std::string& prefix, bool malformed_only, const fs::path& out,
         int seconds = 8) {
    std::vector<std::string> args = {std::string(WALKNET_BINARY_DIR) + "/tests/attacker", "--lcm-url", url, "--prefix",
                                     prefix, "--duration", std::to_string(seconds), "--rate", "3000"};
    if (malformed_only) args.push_back("--malformed-only");
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t files;
    posix_spawn_file_actions_init(&files);
    posix_spawn_file_actions_addopen(&files, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (posix_spawn(&pid, argv[0], &files, nullptr, argv.data(), environ) != 0) pid = -1;
    posix_spawn_file_actions_destroy(&files);
  }
  int wait() {
    int st = 0;
    if (pid > 0) waitpid(pid, &st, 0);
    pid = -1;
    return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  }
  ~Attack() {
    if (pid > 0) kill(pid, SIGKILL), wait();
  }
  pid_t pid = -1;
};

double yawAt(const Observer& obs, double t) {
  for (const auto& s : obs.body)
    if (s.t >= t) return s.yaw;
  return std::nan("");
}

void attackWhileWalking(const std::string& url, const std::string& prefix, bool with_key) {
  const fs::path dir = fs::temp_directory_path() / ("walknet_attack_" + prefix + std::to_string(getpid()));
  fs::create_directories(dir);
  const fs::path key = dir / "key";
  std::string key_field = "none";
  if (with_key) {
    std::ofstream(key) << newAuthKeyHex() << "\n";
    fs::permissions(key, fs::perms::owner_read | fs::perms::owner_write);
    key_field = key.string();
  }
  Observer obs(url, prefix, with_key ? key.string() : "");
  Launch launch(dir / "launch", oneMachineDeployment(url, prefix, "on-failure", "never", "[--mode, realtime]", "", key_field));
  obs.runUntil(7.0);
  const double speed_before = obs.advance(4.0, 7.0) / 3.0;
  ASSERT_GT(speed_before, 0.05) << "not walking before the attack:\n" << launch.transcript();

  const double attack_from = obs.now();
  Attack attack(url, prefix, !with_key, dir / "attacker.txt");
  ASSERT_GT(attack.pid, 0);
  obs.runUntil(attack_from + 8.5);
  EXPECT_EQ(attack.wait(), 0);
  obs.runUntil(attack_from + 10.0);
  std::printf("[ attacker ]\n%s", slurp(dir / "attacker.txt").c_str());

  for (const char* name : kProcesses) {
    const auto p = launch.process(name);
    ASSERT_FALSE(p.is_null()) << name;
    EXPECT_EQ(p["state"], "running") << name << " after the attack; log:\n" << launch.log(name);
    EXPECT_EQ(p["restarts"], 0) << name;
  }
  EXPECT_FALSE(obs.fell());
  const double speed_during = obs.advance(attack_from + 1.0, attack_from + 8.0) / 7.0;
  EXPECT_NEAR(speed_during, speed_before, 0.25 * speed_before) << "the attack changed the robot's speed";
  const double turned = yawAt(obs, attack_from + 8.0) - yawAt(obs, attack_from);
  EXPECT_LT(std::abs(turned), 0.1) << "the attack turned the robot by " << turned << " rad";
  for (const char* name : kProcesses) {
    auto it = obs.last_status.find(name);
    ASSERT_NE(it, obs.last_status.end()) << "no status from " << name;
    EXPECT_GT(it->second.messages_dropped, 1000) << name << " reports what it dropped";
    std::printf("[ measured ] %-16s dropped %lld\n", name, static_cast<long long>(it->second.messages_dropped));
  }
  std::printf("[ measured ] speed %.3f m/s before, %.3f m/s during the attack; turned %.3f rad\n", speed_before,
              speed_during, turned);
  EXPECT_EQ(launch.stop(), 0) << launch.transcript();
  if (!::testing::Test::HasFailure()) fs::remove_all(dir);
}

// scripts/walk in lockstep (a fresh key per run): its summary.json is the same with the
// attacker flooding its URL as without. Lockstep runs are deterministic, so any forged,
// replayed or altered message that got through — to the world, an agent, the supervisor
// or the log the summary is computed from — would change the numbers.
nlohmann::json lockstepWalk(int port, const fs::path& out, bool attacked) {
  const std::string url = "udpm://239.255.76.67:" + std::to_string(port) + "?ttl=0&recv_buf_size=4194304";
  fs::remove_all(out);
  fs::create_directories(out);
  std::optional<Attack> attack;
  if (attacked) attack.emplace(url, "LOCKSTEP_", false, out.parent_path() / (out.filename().string() + "_attacker.txt"), 30);
  const std::string command = "WALKNET_BUILD='" WALKNET_BINARY_DIR "' '" WALKNET_SOURCE_DIR
                              "/scripts/walk' --no-build --duration 10 --prefix LOCKSTEP_ --port " +
                              std::to_string(port) + " --out '" + out.string() + "' > '" + out.string() + ".txt' 2>&1";
  EXPECT_EQ(std::system(command.c_str()), 0) << slurp(out.string() + ".txt");
  std::ifstream in(out / "summary.json");
  if (!in) return {};
  return nlohmann::json::parse(in);
}

TEST(Attack, ALockstepWalkUnderAttackGivesTheSameSummaryAsWithout) {
  const fs::path dir = fs::temp_directory_path() / ("walknet_attack_lockstep_" + std::to_string(getpid()));
  const nlohmann::json quiet = lockstepWalk(7733, dir / "quiet", false);
  const nlohmann::json attacked = lockstepWalk(7734, dir / "attacked", true);
  ASSERT_FALSE(quiet.is_null());
  ASSERT_FALSE(attacked.is_null());
  EXPECT_GT(quiet["distance_m"].get<double>(), 1.0);
  // The recorder logs what reaches it, replays of genuine messages included: the analyser
  // counts those as duplicate ticks. Every other number is the same.
  EXPECT_EQ(quiet["duplicate_ticks_dropped"], 0);
  EXPECT_GT(attacked["duplicate_ticks_dropped"].get<int>(), 0);
  nlohmann::json quiet_walk = quiet, attacked_walk = attacked;
  quiet_walk.erase("duplicate_ticks_dropped");
  attacked_walk.erase("duplicate_ticks_dropped");
  EXPECT_EQ(quiet_walk.dump(1), attacked_walk.dump(1));
  std::printf("[ attacker ]\n%s", slurp(dir / "attacked_attacker.txt").c_str());
  if (!::testing::Test::HasFailure()) fs::remove_all(dir);
}

TEST(Attack, WithAKeyNothingAnAttackerSendsStopsOrSteersTheRobot) {
  attackWhileWalking("udpm://239.255.76.67:7731?ttl=0", "ATTACKKEY_", true);
}

TEST(Attack, WithoutAKeyNoMalformedDatagramStopsTheRobot) {
  attackWhileWalking("udpm://239.255.76.67:7732?ttl=0", "ATTACKNOKEY_", false);
}

}  // namespace
}  // namespace walknet::ops_test
