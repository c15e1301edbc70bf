#pragma once
// What the tests that start programs of the build share: a file's text, and a child
// process whose output goes to a file.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

namespace walknet::test {

// The whole text of `file`; empty if it cannot be read.
inline std::string slurp(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::string s;
  std::getline(in, s, '\0');
  return s;
}

// A program started with `args` (args[0] its path), stdout and stderr into `output`;
// stopped with SIGTERM when destroyed.
class ChildProcess {
 public:
  ChildProcess(std::vector<std::string> args, std::filesystem::path output) : output_(std::move(output)) {
    pid_ = fork();
    if (pid_ == 0) {
      if (!std::freopen(output_.c_str(), "w", stdout) || dup2(fileno(stdout), STDERR_FILENO) < 0) _exit(126);
      std::vector<char*> argv;
      for (auto& a : args) argv.push_back(a.data());
      argv.push_back(nullptr);
      execv(argv[0], argv.data());
      _exit(127);
    }
  }
  ~ChildProcess() {
    if (pid_ <= 0) return;
    kill(pid_, SIGTERM);
    waitpid(pid_, nullptr, 0);
  }
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  // Its exit code once it ended by itself within `patience`; -1 if it had to be killed.
  int waitForExit(std::chrono::seconds patience) {
    const auto deadline = std::chrono::steady_clock::now() + patience;
    int status = 0;
    while (std::chrono::steady_clock::now() < deadline) {
      if (waitpid(pid_, &status, WNOHANG) == pid_) {
        pid_ = -1;
        return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    kill(pid_, SIGKILL);
    waitpid(pid_, nullptr, 0);
    pid_ = -1;
    return -1;
  }
  // Whether it has ended by itself, without waiting; its exit code then in `code` (-1 if
  // a signal ended it).
  bool ended(int& code) {
    int status = 0;
    if (pid_ <= 0 || waitpid(pid_, &status, WNOHANG) != pid_) return false;
    pid_ = -1;
    code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return true;
  }
  // True once its output holds `text` (within `patience`).
  bool said(const std::string& text, std::chrono::seconds patience = std::chrono::seconds(30)) const {
    const auto deadline = std::chrono::steady_clock::now() + patience;
    while (std::chrono::steady_clock::now() < deadline) {
      if (output().find(text) != std::string::npos) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    return false;
  }
  std::string output() const { return slurp(output_); }

 private:
  pid_t pid_ = -1;
  std::filesystem::path output_;
};

}  // namespace walknet::test
