#include "walknet/launcher/process_group.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

namespace walknet {
namespace {

std::string lastLine(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return "";
  in.seekg(0, std::ios::end);
  const auto size = static_cast<long>(in.tellg());
  const long from = size > 400 ? size - 400 : 0;
  in.seekg(from);
  std::string tail((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  while (!tail.empty() && (tail.back() == '\n' || tail.back() == '\r')) tail.pop_back();
  const auto nl = tail.find_last_of('\n');
  std::string line = nl == std::string::npos ? tail : tail.substr(nl + 1);
  // "[12:59:41.830] [body_supervisor] [info] text": the view already says when and who.
  for (int group = 0; group < 3 && !line.empty() && line[0] == '['; ++group) {
    const auto close = line.find("] ");
    if (close == std::string::npos) break;
    line = line.substr(close + 2);
  }
  if (line.size() > 200) line = line.substr(0, 197) + "...";
  return line;
}

std::string describe(int wait_status) {
  if (WIFEXITED(wait_status)) return "exit " + std::to_string(WEXITSTATUS(wait_status));
  if (WIFSIGNALED(wait_status)) return "signal " + std::to_string(WTERMSIG(wait_status));
  return "status " + std::to_string(wait_status);
}

}  // namespace

const char* stateName(ProcessState s) {
  switch (s) {
    case ProcessState::Waiting: return "waiting";
    case ProcessState::Running: return "running";
    case ProcessState::Restarting: return "restarting";
    case ProcessState::Exited: return "exited";
    case ProcessState::Failed: return "FAILED";
    case ProcessState::Stopped: return "stopped";
  }
  return "?";
}

ProcessGroup::ProcessGroup(const Deployment& deployment, std::string log_dir, double restart_delay_s,
                           std::string key_file)
    : log_dir_(std::move(log_dir)), key_file_(std::move(key_file)), restart_delay_(restart_delay_s), launched_(Clock::now()) {
  if (!key_file_.empty()) {
    std::ifstream in(key_file_);
    std::getline(in, key_line_);
    if (key_line_.empty()) throw std::runtime_error("cannot read the key file " + key_file_);
  }
  for (const auto& spec : deployment.processes) {
    ManagedProcess p;
    p.spec = spec;
    p.command = launchCommand(deployment, spec, !key_file_.empty());
    p.via_ssh = deployment.hosts.at(spec.host).kind == HostKind::Ssh;
    p.log_file = log_dir_ + "/" + spec.name + ".log";
    processes_.push_back(std::move(p));
  }
}

ProcessGroup::~ProcessGroup() { stopAll(std::chrono::milliseconds(2000)); }

void ProcessGroup::start(ManagedProcess& p) {
  int in_pipe[2] = {-1, -1};
  if (p.via_ssh && pipe(in_pipe) != 0) throw std::runtime_error("pipe: " + std::string(std::strerror(errno)));
  const int log_fd = ::open(p.log_file.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (log_fd < 0) throw std::runtime_error("cannot write the log " + p.log_file + ": " + std::strerror(errno));
  std::vector<char*> argv;
  for (auto& w : p.command) argv.push_back(w.data());
  argv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("fork: " + std::string(std::strerror(errno)));
  if (pid == 0) {
    // Own process group: the launcher, not the terminal's Ctrl-C, decides the stop order.
    setpgid(0, 0);
    signal(SIGINT, SIG_DFL);
    signal(SIGTERM, SIG_DFL);
    const int in_fd = p.via_ssh ? in_pipe[0] : ::open("/dev/null", O_RDONLY);
    dup2(in_fd, 0);
    dup2(log_fd, 1);
    dup2(log_fd, 2);
    if (p.via_ssh) close(in_pipe[1]);
    if (!key_file_.empty())
      setenv("WALKNET_KEY_FILE", key_file_.c_str(), 1);
    else
      unsetenv("WALKNET_KEY_FILE");
    execvp(argv[0], argv.data());
    const std::string msg = std::string("walknet_launch: cannot run ") + argv[0] + ": " + std::strerror(errno) + "\n";
    (void)!write(2, msg.data(), msg.size());
    _exit(127);
  }
  setpgid(pid, pid);
  ::close(log_fd);
  if (p.via_ssh) {
    ::close(in_pipe[0]);
    fcntl(in_pipe[1], F_SETFD, FD_CLOEXEC);
    p.stdin_fd = in_pipe[1];
    if (!key_line_.empty()) {
      const std::string line = key_line_ + "\n";  // the remote script's first line: the key
      (void)!::write(p.stdin_fd, line.data(), line.size());
    }
  }
  p.pid = pid;
  p.state = ProcessState::Running;
  p.started = Clock::now();
}

void ProcessGroup::reaped(ManagedProcess& p, int wait_status) {
  p.pid = -1;
  if (p.stdin_fd >= 0) ::close(p.stdin_fd);
  p.stdin_fd = -1;
  p.last_exit = describe(wait_status);
  if (stopping_) {
    p.state = ProcessState::Stopped;
    return;
  }
  const bool ok = WIFEXITED(wait_status) && WEXITSTATUS(wait_status) == 0;
  p.state = ok ? ProcessState::Exited : ProcessState::Failed;
  std::fprintf(stderr, "[launch] %s on %s ended (%s)\n", p.spec.name.c_str(), p.spec.host.c_str(), p.last_exit.c_str());
  if (p.spec.ends_run) {
    run_ended_ = true;
    return;
  }
  if (p.spec.restart == RestartPolicy::Always || (p.spec.restart == RestartPolicy::OnFailure && !ok)) {
    p.state = ProcessState::Restarting;
    p.restart_at = Clock::now() + std::chrono::duration_cast<Clock::duration>(restart_delay_);
  }
}

bool ProcessGroup::poll() {
  const auto now = Clock::now();
  for (auto& p : processes_) {
    if (p.state == ProcessState::Running) {
      int st = 0;
      if (waitpid(p.pid, &st, WNOHANG) == p.pid) reaped(p, st);
    }
    if (stopping_ || run_ended_) continue;
    if (p.state == ProcessState::Waiting &&
        now - launched_ >= std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(p.spec.start_delay)))
      start(p);
    if (p.state == ProcessState::Restarting && now >= p.restart_at) {
      ++p.restarts;
      std::fprintf(stderr, "[launch] restarting %s on %s (restart %d)\n", p.spec.name.c_str(), p.spec.host.c_str(),
                   p.restarts);
      start(p);
    }
  }
  return !run_ended_;
}

void ProcessGroup::stopAll(std::chrono::milliseconds grace) {
  stopping_ = true;
  for (auto& p : processes_) {
    if (p.state != ProcessState::Running) continue;
    if (p.stdin_fd >= 0) {
      ::close(p.stdin_fd);  // the remote script's signal to stop the program
      p.stdin_fd = -1;
    }
    kill(-p.pid, SIGTERM);
  }
  const auto deadline = Clock::now() + grace;
  for (auto& p : processes_) {
    while (p.state == ProcessState::Running) {
      int st = 0;
      if (waitpid(p.pid, &st, WNOHANG) == p.pid) {
        reaped(p, st);
        break;
      }
      if (Clock::now() >= deadline) {
        std::fprintf(stderr, "[launch] %s did not stop within %.1f s: killing it\n", p.spec.name.c_str(),
                     grace.count() / 1000.0);
        kill(-p.pid, SIGKILL);
        waitpid(p.pid, &st, 0);
        reaped(p, st);
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  }
  for (auto& p : processes_)
    if (p.state == ProcessState::Waiting || p.state == ProcessState::Restarting) p.state = ProcessState::Stopped;
}

std::string ProcessGroup::statusTable() const {
  std::ostringstream out;
  const auto now = Clock::now();
  char line[512];
  std::snprintf(line, sizeof line, "  %-18s %-12s %-10s %8s %6s %4s  %s\n", "process", "host", "state", "pid", "up[s]",
                "rst", "last output");
  out << line;
  for (const auto& p : processes_) {
    const double up = p.state == ProcessState::Running ? std::chrono::duration<double>(now - p.started).count() : 0.0;
    const std::string last = p.state == ProcessState::Running || p.last_exit.empty() ? lastLine(p.log_file)
                                                                                     : p.last_exit + "; " + lastLine(p.log_file);
    const std::string pid = p.pid > 0 ? std::to_string(p.pid) : "-";
    std::snprintf(line, sizeof line, "  %-18s %-12s %-10s %8s %6.0f %4d  %s\n", p.spec.name.c_str(), p.spec.host.c_str(),
                  stateName(p.state), pid.c_str(), up, p.restarts, last.c_str());
    out << line;
  }
  return out.str();
}

std::string ProcessGroup::statusJson() const {
  nlohmann::json j;
  j["processes"] = nlohmann::json::array();
  for (const auto& p : processes_)
    j["processes"].push_back({{"name", p.spec.name},
                              {"host", p.spec.host},
                              {"state", stateName(p.state)},
                              {"pid", p.pid},
                              {"restarts", p.restarts},
                              {"last_exit", p.last_exit},
                              {"log", p.log_file}});
  return j.dump(2);
}

std::vector<std::string> ProcessGroup::failures() const {
  std::vector<std::string> out;
  for (const auto& p : processes_)
    if (p.state == ProcessState::Failed) out.push_back(p.spec.name + " (" + p.last_exit + ")");
  return out;
}

}  // namespace walknet
