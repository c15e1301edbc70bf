#pragma once
// Starts, watches, restarts and stops the processes of a deployment on this machine (each
// one a local program, an `ip netns exec` or an ssh client). Each child gets its own
// process group, so stopping one stops what it started, and its output goes to
// <log_dir>/<name>.log. Only the launcher's main uses this; it reads the real clock.

#include <sys/types.h>

#include <chrono>
#include <string>
#include <vector>

#include "walknet/launcher/deployment.hpp"

namespace walknet {

enum class ProcessState { Waiting, Running, Restarting, Exited, Failed, Stopped };
const char* stateName(ProcessState s);

struct ManagedProcess {
  ProcessSpec spec;
  std::vector<std::string> command;  // what is executed here
  bool via_ssh = false;
  ProcessState state = ProcessState::Waiting;
  pid_t pid = -1;
  int stdin_fd = -1;                 // ssh: closing it stops the remote program
  int restarts = 0;
  std::string last_exit;             // "exit 1", "signal 9"
  std::chrono::steady_clock::time_point started{}, restart_at{};
  std::string log_file;
};

class ProcessGroup {
 public:
  using Clock = std::chrono::steady_clock;
  // `key_file`: the deployment's message key, handed to every process (empty: none).
  ProcessGroup(const Deployment& deployment, std::string log_dir, double restart_delay_s = 1.0,
               std::string key_file = "");
  ~ProcessGroup();

  // Starts what is due (start_delay, restarts) and reaps what exited. Returns true while
  // the run goes on: false once a process marked ends_run has exited by itself.
  bool poll();
  // SIGTERM (ssh: stdin closed) to every process, SIGKILL after `grace`.
  void stopAll(std::chrono::milliseconds grace);
  // The status view: one line per process.
  std::string statusTable() const;
  // The same as JSON, for scripts and tests (pids, states, restarts).
  std::string statusJson() const;
  // Processes that failed (non-zero exit or a signal that was not our stop).
  std::vector<std::string> failures() const;
  const std::vector<ManagedProcess>& processes() const { return processes_; }

 private:
  void start(ManagedProcess& p);
  void reaped(ManagedProcess& p, int wait_status);

  std::vector<ManagedProcess> processes_;
  std::string log_dir_;
  std::string key_file_;
  std::string key_line_;  // the key file's contents, for ssh hosts
  std::chrono::duration<double> restart_delay_;
  Clock::time_point launched_;
  bool stopping_ = false;
  bool run_ended_ = false;
};

}  // namespace walknet
