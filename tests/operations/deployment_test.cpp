// Deployment files (launcher/deployment.hpp): what is accepted, the errors that name the
// field, the command lines for local, netns and ssh hosts, and — run for real through sh —
// the script an ssh host runs, which must stop its program when the connection closes.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "walknet/config_file.hpp"
#include "walknet/launcher/deployment.hpp"

namespace walknet {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

const char* kThreeHosts = R"(
lcm_url: "udpm://239.255.76.67:7667?ttl=1"
prefix: HEX1_
hosts:
  brain: {local: true}
  ns: {netns: wn_test_a}
  far: {ssh: walknet@legs.local, bin_dir: /opt/walknet/bin, ssh_options: [-p, "2222"]}
processes:
  - {name: body_supervisor, host: brain, program: body_supervisor, args: [--v-ref, "0.2"]}
  - {name: leg_agent_L1, host: ns, program: leg_agent, args: [--leg, L1], restart: on-failure}
  - {name: leg_agent_R1, host: far, program: leg_agent, args: [--leg, R1], restart: always}
  - {name: recorder, host: brain, program: walknet_record, args: [run.lcmlog], bus: url}
  - {name: sim, host: brain, program: /usr/local/bin/sim_kinematic, ends_run: true, start_delay: 1.5}
)";

std::string errorOf(const std::string& yaml) {
  try {
    parseDeployment(yaml, "d.yaml", "/bin");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(Deployment, ReadsHostsProcessesAndPolicies) {
  const Deployment d = parseDeployment(kThreeHosts, "d.yaml", "/work/build/bin");
  EXPECT_EQ(d.prefix, "HEX1_");
  ASSERT_EQ(d.hosts.size(), 3u);
  EXPECT_EQ(d.hosts.at("brain").kind, HostKind::Local);
  EXPECT_EQ(d.hosts.at("brain").bin_dir, "/work/build/bin");
  EXPECT_EQ(d.hosts.at("ns").kind, HostKind::Netns);
  EXPECT_EQ(d.hosts.at("far").bin_dir, "/opt/walknet/bin");
  ASSERT_EQ(d.processes.size(), 5u);
  EXPECT_EQ(d.processes[1].restart, RestartPolicy::OnFailure);
  EXPECT_EQ(d.processes[2].restart, RestartPolicy::Always);
  EXPECT_EQ(d.processes[0].restart, RestartPolicy::Never);
  EXPECT_TRUE(d.processes[4].ends_run);
  EXPECT_DOUBLE_EQ(d.processes[4].start_delay, 1.5);
  EXPECT_TRUE(d.spansHosts());
}

TEST(Deployment, TheKeyIsFreshByDefaultNoneOrAFileBesideTheDeployment) {
  EXPECT_EQ(parseDeployment(kThreeHosts, "/etc/walknet/d.yaml", "/bin").key, Deployment::kFreshKey);
  const std::string one = "lcm_url: \"udpm://239.255.76.67:7667?ttl=0\"\nhosts: {here: {local: true}}\n"
                          "processes: [{name: a, host: here, program: leg_agent}]\n";
  EXPECT_EQ(parseDeployment("key: none\n" + one, "/etc/walknet/d.yaml", "/bin").key, Deployment::kNoKey);
  EXPECT_EQ(parseDeployment("key: keys/hex1.key\n" + one, "/etc/walknet/d.yaml", "/bin").key, "/etc/walknet/keys/hex1.key");
  EXPECT_EQ(parseDeployment("key: /srv/k\n" + one, "/etc/walknet/d.yaml", "/bin").key, "/srv/k");
}

TEST(Deployment, CommandLinesForEachKindOfHost) {
  const Deployment d = parseDeployment(kThreeHosts, "d.yaml", "/work/build/bin");
  EXPECT_THAT(launchCommand(d, d.processes[0]),
              ElementsAre("/work/build/bin/body_supervisor", "--v-ref", "0.2", "--lcm-url",
                          "udpm://239.255.76.67:7667?ttl=1", "--prefix", "HEX1_"));
  EXPECT_THAT(launchCommand(d, d.processes[1]),
              ElementsAre("ip", "netns", "exec", "wn_test_a", "/work/build/bin/leg_agent", "--leg", "L1", "--lcm-url",
                          "udpm://239.255.76.67:7667?ttl=1", "--prefix", "HEX1_"));
  EXPECT_THAT(launchCommand(d, d.processes[3]),
              ElementsAre("/work/build/bin/walknet_record", "run.lcmlog", "--lcm-url", "udpm://239.255.76.67:7667?ttl=1"));
  EXPECT_EQ(launchCommand(d, d.processes[4])[0], "/usr/local/bin/sim_kinematic") << "absolute programs stay";

  const auto ssh = launchCommand(d, d.processes[2]);
  ASSERT_GE(ssh.size(), 4u);
  EXPECT_EQ(ssh[0], "ssh");
  EXPECT_THAT(ssh, ::testing::Contains("BatchMode=yes"));
  EXPECT_THAT(ssh, ::testing::Contains("-T"));
  EXPECT_EQ(ssh[ssh.size() - 2], "walknet@legs.local");
  EXPECT_EQ(ssh[ssh.size() - 4], "-p") << "ssh_options come before the destination";
  EXPECT_EQ(ssh.back(), "sh -c " + shellQuote(stopOnHangupScript(programCommand(d, d.processes[2]))));
  EXPECT_THAT(ssh.back(), HasSubstr("/opt/walknet/bin/leg_agent"));
}

TEST(Deployment, ShellQuotingSurvivesAShell) {
  const std::string nasty = "it's $HOME; `x` \"q\" \\ *";
  const std::string cmd = "printf '%s' " + shellQuote(nasty);
  FILE* p = popen(cmd.c_str(), "r");
  ASSERT_NE(p, nullptr);
  char buf[256] = {};
  const std::size_t n = fread(buf, 1, sizeof buf - 1, p);
  pclose(p);
  EXPECT_EQ(std::string(buf, n), nasty);
}

TEST(Deployment, ErrorsNameTheFieldAndTheFix) {
  const std::string base = "lcm_url: \"udpm://239.255.76.67:7667?ttl=1\"\nhosts: {a: {local: true}, n: {netns: x}}\n";
  EXPECT_THAT(errorOf(base + "processes: [{host: b, program: leg_agent}]"), HasSubstr("processes[0].host: no host 'b'"));
  EXPECT_THAT(errorOf(base + "processes: [{host: a, program: p}, {host: a, program: p}]"),
              HasSubstr("a second process named 'p'"));
  EXPECT_THAT(errorOf(base + "processes: [{host: a, program: p, restart: sometimes}]"),
              HasSubstr("processes[0].restart: expected never, on-failure or always"));
  EXPECT_THAT(errorOf(base + "processes: [{host: a, program: p, colour: red}]"), HasSubstr("colour: unknown field"));
  EXPECT_THAT(errorOf(base + "processes: []"), HasSubstr("no processes"));
  EXPECT_THAT(errorOf("lcm_url: x\nhosts: {a: {local: true, ssh: u@h}}\nprocesses: [{host: a, program: p}]"),
              HasSubstr("hosts.a: say how the host is reached"));
  EXPECT_THAT(errorOf("lcm_url: x\nhosts: {a: {ssh: u@h, bin_dir: rel/bin}}\nprocesses: [{host: a, program: p}]"),
              HasSubstr("bin_dir must be an absolute path"));
  EXPECT_THAT(errorOf("lcm_url: x\nprefix: 'HEX 1'\nhosts: {a: {local: true}}\nprocesses: [{host: a, program: p}]"),
              HasSubstr("prefix"));
  // Several hosts with ttl=0: multicast would never leave a host.
  const std::string ttl0 = errorOf(
      "lcm_url: \"udpm://239.255.76.67:7667?ttl=0\"\nhosts: {a: {local: true}, n: {netns: x}}\n"
      "processes: [{host: a, program: p}, {host: n, program: q}]");
  EXPECT_THAT(ttl0, HasSubstr("d.yaml: lcm_url:"));
  EXPECT_THAT(ttl0, HasSubstr("use ttl=1"));
  EXPECT_THAT(errorOf("lcm_url: \"udpm://239.255.76.67:7667\"\nhosts: {n: {netns: x}}\nprocesses: [{host: n, program: q}]"),
              HasSubstr("ttl is 0")) << "no ttl in the URL is LCM's default 0";
  EXPECT_THAT(errorOf("lcm_url: \"udpm://239.255.76.67:7667?ttl=0\"\nhosts: {a: {local: true}}\nprocesses: [{host: a, program: p}]"),
              HasSubstr("(no error)")) << "one machine: ttl=0 is right";
}

TEST(Deployment, UdpmTtl) {
  EXPECT_EQ(udpmTtl("udpm://239.255.76.67:7667?ttl=1"), 1);
  EXPECT_EQ(udpmTtl("udpm://239.255.76.67:7667?recv_buf_size=100&ttl=3"), 3);
  EXPECT_EQ(udpmTtl("udpm://239.255.76.67:7667"), 0);
  EXPECT_EQ(udpmTtl("memq://"), std::nullopt);
}

TEST(Deployment, TheShippedDeploymentFilesLoad) {
  for (const char* f : {"one_machine.yaml", "four_machines.yaml"}) {
    const Deployment d = loadDeployment(std::string(WALKNET_SOURCE_DIR) + "/config/deployments/" + f, "/x/bin");
    EXPECT_GE(d.processes.size(), 8u) << f;
  }
}

// The remote half of an ssh host, run locally through sh: closing its stdin (what the
// launcher does, and what a dropped connection does) must SIGTERM the program.
// `sh -c script` with its standard input from a pipe, as ssh gives the remote script;
// `stdin_fd` is the pipe's end to write to (closing it is the hang-up).
pid_t startScript(const std::string& script, int& stdin_fd) {
  int in[2];
  if (pipe(in) != 0) return -1;
  const pid_t pid = fork();
  if (pid == 0) {
    dup2(in[0], 0);
    close(in[1]);
    execlp("sh", "sh", "-c", script.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  close(in[0]);
  stdin_fd = in[1];
  return pid;
}

TEST(Deployment, RemoteScriptStopsItsProgramWhenStdinCloses) {
  namespace fs = std::filesystem;
  const fs::path marker = fs::temp_directory_path() / ("walknet_hangup_" + std::to_string(getpid()));
  fs::remove(marker);
  const std::vector<std::string> program{
      "sh", "-c", "trap 'echo terminated > " + marker.string() + "; exit 7' TERM; while :; do sleep 0.05; done"};
  int stdin_fd = -1;
  const pid_t pid = startScript(stopOnHangupScript(program), stdin_fd);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  int status = 0;
  EXPECT_EQ(waitpid(pid, &status, WNOHANG), 0) << "the program runs while the connection is open";
  close(stdin_fd);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  pid_t r = 0;
  while ((r = waitpid(pid, &status, WNOHANG)) == 0 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ASSERT_EQ(r, pid) << "the script did not end after its stdin closed";
  if (r != pid) kill(pid, SIGKILL);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 7) << "the script passes on the program's exit status";
  std::ifstream m(marker);
  std::string word;
  m >> word;
  EXPECT_EQ(word, "terminated");
  fs::remove(marker);
}

// With the key on stdin the remote script gives its program the key as a file only its
// owner reads, and removes the file when the program ends; the key is on no command line.
TEST(Deployment, RemoteScriptHandsTheKeyFromStdinToItsProgram) {
  namespace fs = std::filesystem;
  const fs::path out = fs::temp_directory_path() / ("walknet_keyline_" + std::to_string(getpid()));
  const std::vector<std::string> program{
      "sh", "-c", "{ cat \"$WALKNET_KEY_FILE\"; stat -c %a \"$WALKNET_KEY_FILE\"; echo \"$WALKNET_KEY_FILE\"; } > " + out.string()};
  const std::string script = stopOnHangupScript(program, true);
  const std::string key = std::string(64, 'a');
  EXPECT_EQ(script.find(key), std::string::npos);
  int stdin_fd = -1;
  const pid_t pid = startScript(script, stdin_fd);
  const std::string line = key + "\n";
  ASSERT_EQ(write(stdin_fd, line.data(), line.size()), static_cast<ssize_t>(line.size()));
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  close(stdin_fd);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  std::ifstream result(out);
  std::string got_key, mode, file;
  result >> got_key >> mode >> file;
  EXPECT_EQ(got_key, key);
  EXPECT_EQ(mode, "600");
  EXPECT_FALSE(file.empty());
  EXPECT_FALSE(fs::exists(file)) << "the key file outlived the program";
  fs::remove(out);
}

// Hostile files (docs/fuzzing.md): std::stoi threw std::out_of_range past every handler on
// a long ttl, and std::regex overflowed the stack on a long name (a 100 000-character
// name segfaulted).
TEST(Deployment, HostileValuesAreHandled) {
  EXPECT_EQ(udpmTtl("udpm://239.255.76.67:7667?ttl=99999999999999999999"), 256);
  EXPECT_EQ(udpmTtl("udpm://239.255.76.67:7667?xttl=5&ttl=2"), 2);
  EXPECT_EQ(udpmTtl("udpm://239.255.76.67:7667?ttl=&ttl=4"), 4);
  const std::string long_name(300000, 'a');
  EXPECT_EQ(errorOf("lcm_url: \"udpm://239.255.76.67:7667?ttl=0\"\nhosts: {a: {local: true}}\nprocesses: [{name: " +
                    long_name + ", host: a, program: p}]"),
            "(no error)");
  EXPECT_THAT(errorOf("lcm_url: \"memq://\"\nprefix: " + long_name + "-\nhosts: {a: {local: true}}\nprocesses: [{host: a, program: p}]"),
              HasSubstr("d.yaml: prefix: a channel prefix uses"));
  EXPECT_THAT(errorOf("lcm_url: \"memq://\"\nhosts: {a: {local: true}}\nprocesses: [{name: x, host: a, program: \"\"}]"),
              HasSubstr("d.yaml: processes[0].program: expected the name or absolute path of a program"));
}

}  // namespace
}  // namespace walknet
