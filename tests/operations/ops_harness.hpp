#pragma once
// What the operations tests share: a deployment run through the real walknet_launch (its
// status file tells pids and restarts), and an observer on the same LCM URL that records
// what an operator would watch (body motion, supervisor commands, faults, status).
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <optional>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "../common/child_process.hpp"
#include "walknet/message_bus/lcm_bus.hpp"
#include "walknet/message_bus/message_auth.hpp"

namespace walknet::ops_test {

namespace fs = std::filesystem;
using WallClock = std::chrono::steady_clock;

inline std::string binDir() { return std::string(WALKNET_BINARY_DIR) + "/bin"; }

using test::slurp;

// walknet_launch on a deployment written to `dir`/deployment.yaml.
class Launch {
 public:
  // `run_in` goes in front of the launcher's command, e.g. {"ip", "netns", "exec", NS}.
  Launch(const fs::path& dir, const std::string& deployment_yaml, std::vector<std::string> extra = {},
         std::vector<std::string> run_in = {})
      : dir_(dir) {
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    std::ofstream(dir_ / "deployment.yaml") << deployment_yaml;
    std::vector<std::string> args = run_in;
    args.insert(args.end(), {binDir() + "/walknet_launch", (dir_ / "deployment.yaml").string(),
                                  "--log-dir", (dir_ / "logs").string(), "--status-file", (dir_ / "status.json").string(),
                                  "--status-period", "0.2", "--quiet"});
    args.insert(args.end(), extra.begin(), extra.end());
    pid_ = fork();
    if (pid_ == 0) {
      const std::string out = (dir_ / "launch.txt").string();
      freopen(out.c_str(), "w", stderr);
      std::vector<char*> argv;
      for (auto& a : args) argv.push_back(a.data());
      argv.push_back(nullptr);
      execvp(argv[0], argv.data());
      _exit(127);
    }
  }
  // Keeps its folder (logs, status, deployment) only when the test failed, to look into.
  ~Launch() {
    stop();
    if (!::testing::Test::HasFailure()) {
      std::error_code ec;
      fs::remove_all(dir_, ec);
    }
  }

  // SIGTERM, as Ctrl-C would; returns the launcher's exit code (-1 if it had to be killed).
  int stop(std::chrono::seconds patience = std::chrono::seconds(15)) {
    if (pid_ <= 0) return rc_;
    kill(pid_, SIGTERM);
    return waitForExit(patience);
  }
  int waitForExit(std::chrono::seconds patience) {
    if (pid_ <= 0) return rc_;
    const auto deadline = WallClock::now() + patience;
    int st = 0;
    while (waitpid(pid_, &st, WNOHANG) == 0) {
      if (WallClock::now() > deadline) {
        ADD_FAILURE() << "walknet_launch did not stop in time; its output:\n" << transcript();
        kill(pid_, SIGKILL);
        waitpid(pid_, &st, 0);
        pid_ = -1;
        return rc_ = -1;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    pid_ = -1;
    return rc_ = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  }
  bool running() const { return pid_ > 0 && waitpid(pid_, nullptr, WNOHANG) == 0; }

  nlohmann::json status() const {
    const std::string s = slurp(dir_ / "status.json");
    if (s.empty()) return {};
    try {
      return nlohmann::json::parse(s);
    } catch (const nlohmann::json::exception&) {
      return {};
    }
  }
  nlohmann::json process(const std::string& name) const {
    const auto s = status();
    if (s.is_null()) return {};
    for (const auto& p : s["processes"])
      if (p["name"] == name) return p;
    return {};
  }
  int pidOf(const std::string& name) const {
    const auto p = process(name);
    return p.is_null() ? -1 : p["pid"].get<int>();
  }
  std::string transcript() const { return slurp(dir_ / "launch.txt"); }
  std::string log(const std::string& name) const { return slurp(dir_ / "logs" / (name + ".log")); }
  const fs::path& dir() const { return dir_; }

 private:
  fs::path dir_;
  pid_t pid_ = -1;
  int rc_ = -1;
};

struct BodyObservation {
  double t;  // wall seconds since the observer started
  int64_t tick;
  double x;
  double yaw;
  bool fallen;
};
struct FaultObservation {
  double t;
  fault_t fault;
};
struct CommandObservation {
  double t;
  bool walking_on;
};

// Listens on the run's URL like an operator's lcm-spy would.
class Observer {
 public:
  // With `key_file`, it sees only messages signed with that key, as the robot's processes do.
  Observer(const std::string& url, const std::string& prefix, const std::string& key_file = "")
      : bus_(url), channels_(prefix), start_(WallClock::now()) {
    if (!key_file.empty()) bus_.setAuthenticator(std::make_unique<MessageAuthenticator>(loadAuthKey(key_file)));
    subs_.push_back(bus_.subscribe<body_state_t>(channels_.bodyState(), [this](const body_state_t& m) {
      body.push_back({now(), m.tick, m.position[0], m.orientation[2], m.fallen != 0});
    }));
    subs_.push_back(bus_.subscribe<fault_t>(channels_.fault(), [this](const fault_t& m) { faults.push_back({now(), m}); }));
    subs_.push_back(bus_.subscribe<supervisor_command_t>(channels_.supervisorCommand(), [this](const supervisor_command_t& m) {
      commands.push_back({now(), m.walking_on != 0});
    }));
    subs_.push_back(bus_.subscribe<process_status_t>(channels_.anyStatus(), [this](const process_status_t& m) {
      last_status[m.source] = m;
    }));
    for (LegId leg : kAllLegs)
      subs_.push_back(bus_.subscribe<leg_sensor_t>(channels_.legSensor(leg), [this, leg](const leg_sensor_t& m) {
        ticks_off_ground_[index(leg)] = m.ground_contact ? 0 : ticks_off_ground_[index(leg)] + 1;
      }));
  }
  double now() const { return std::chrono::duration<double>(WallClock::now() - start_).count(); }
  // Handles messages until wall time `until` (seconds since start).
  void runUntil(double until) {
    while (now() < until) bus_.handle(std::chrono::milliseconds(20));
  }
  // Handles messages until `leg`'s foot has been off the ground for `ticks` world ticks (it
  // swings), or until wall time `deadline`; true if it swings.
  bool runUntilInTheAir(LegId leg, int ticks, double deadline) {
    while (now() < deadline && ticks_off_ground_[index(leg)] < ticks) bus_.handle(std::chrono::milliseconds(5));
    return ticks_off_ground_[index(leg)] >= ticks;
  }
  // Body displacement along x between two wall times (nearest samples), NaN if none.
  double advance(double from, double to) const {
    const BodyObservation* a = nullptr;
    const BodyObservation* b = nullptr;
    for (const auto& s : body) {
      if (!a && s.t >= from) a = &s;
      if (s.t <= to) b = &s;
    }
    if (!a || !b || b->t < a->t) return std::nan("");
    return b->x - a->x;
  }
  bool fell() const {
    for (const auto& s : body)
      if (s.fallen) return true;
    return false;
  }
  // A copy: `faults` grows while the run goes on.
  std::optional<FaultObservation> firstFault(int code, bool active, double after, int leg = -2) const {
    for (const auto& f : faults)
      if (f.t >= after && f.fault.code == code && f.fault.active == active && (leg == -2 || f.fault.leg == leg)) return f;
    return std::nullopt;
  }

  std::vector<BodyObservation> body;
  std::vector<FaultObservation> faults;
  std::vector<CommandObservation> commands;
  std::map<std::string, process_status_t> last_status;

 private:
  LcmBus bus_;
  Channels channels_;
  WallClock::time_point start_;
  std::vector<Subscription> subs_;
  std::array<int, kLegCount> ticks_off_ground_{};
};

// The system on one machine: supervisor, six agents, the simulator in realtime mode.
// `key`: the deployment's key field (fresh, none or a key file).
inline std::string oneMachineDeployment(const std::string& url, const std::string& prefix, const std::string& agent_restart,
                                        const std::string& sim_restart, const std::string& sim_args = "[--mode, realtime]",
                                        const std::string& sim_extra = "", const std::string& key = "fresh") {
  std::string y = "lcm_url: \"" + url + "\"\nprefix: " + prefix + "\nkey: " + key +
                  "\nhosts:\n  here: {local: true}\nprocesses:\n";
  y += "  - {name: body_supervisor, host: here, program: body_supervisor, args: [--v-ref, \"0.2\"]}\n";
  for (const char* leg : {"L1", "L2", "L3", "R1", "R2", "R3"})
    y += std::string("  - {name: leg_agent_") + leg + ", host: here, program: leg_agent, args: [--leg, " + leg +
         "], restart: " + agent_restart + "}\n";
  y += "  - {name: sim_kinematic, host: here, program: sim_kinematic, args: " + sim_args + ", restart: " + sim_restart +
       ", start_delay: 1.0" + sim_extra + "}\n";
  return y;
}

}  // namespace walknet::ops_test
