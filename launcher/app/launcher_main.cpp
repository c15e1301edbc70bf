// walknet_launch: starts every process of a deployment on its host, shows one status view,
// restarts what its policy says, and stops everything everywhere on Ctrl-C.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <thread>

#include "walknet/config_file.hpp"
#include "walknet/launcher/deployment.hpp"
#include "walknet/launcher/process_group.hpp"
#include "walknet/message_bus/message_auth.hpp"
#include "walknet/program/process_options.hpp"

namespace fs = std::filesystem;

namespace {
std::string ownBinDir() {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::current_path().string() : self.parent_path().string();
}

std::string join(const std::vector<std::string>& words) {
  std::string s;
  for (const auto& w : words) {
    const bool plain = w.find_first_of(" \t'\"$&;|<>()*?[]{}\\`!#~") == std::string::npos && !w.empty();
    s += (s.empty() ? "" : " ") + (plain ? w : walknet::shellQuote(w));
  }
  return s;
}

void writeAtomically(const std::string& file, const std::string& text) {
  const std::string tmp = file + ".tmp";
  {
    std::ofstream out(tmp);
    out << text << "\n";
  }
  fs::rename(tmp, file);
}
}  // namespace

int main(int argc, char** argv) {
  std::string deployment_file, log_dir = "launch-logs", status_file, bin_dir = ownBinDir();
  double duration = 0, status_period = 1.0, restart_delay = 1.0, grace = 3.0;
  bool dry_run = false, quiet = false;
  CLI::App app{
      "Starts every walknet process of a deployment file on its host (local, 'ip netns exec', or ssh),\n"
      "prints one status view about once a second, restarts processes as their 'restart' policy says,\n"
      "and on Ctrl-C / SIGTERM (or --duration, or an 'ends_run' process exiting) stops them all.\n"
      "See config/deployments/ and docs/operations.md."};
  app.add_option("deployment", deployment_file, "deployment YAML (config/deployments/*.yaml)")->required();
  app.add_option("--log-dir", log_dir, "one <process>.log per process here")->capture_default_str();
  app.add_option("--duration", duration, "stop everything after this many wall seconds; 0 = until Ctrl-C")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  app.add_option("--bin-dir", bin_dir, "where the programs are, for hosts without their own bin_dir")
      ->capture_default_str();
  app.add_option("--status-file", status_file, "rewrite this JSON file (state, pid, restarts per process) every status period");
  app.add_option("--status-period", status_period, "seconds between status views")->capture_default_str()->check(CLI::Range(0.1, 60.0));
  app.add_option("--restart-delay", restart_delay, "seconds before a process is restarted")->capture_default_str()->check(CLI::Range(0.0, 60.0));
  app.add_option("--stop-grace", grace, "seconds a process has to stop after SIGTERM before SIGKILL")->capture_default_str()->check(CLI::Range(0.1, 60.0));
  app.add_flag("--dry-run", dry_run, "print the command line of every process and exit");
  app.add_flag("--quiet", quiet, "no status view (starts, exits and restarts are still reported)");
  CLI11_PARSE(app, argc, argv);

  walknet::Deployment deployment;
  try {
    deployment = walknet::loadDeployment(deployment_file, bin_dir);
  } catch (const walknet::ConfigError& e) {
    std::fprintf(stderr, "walknet_launch: %s\n", e.what());
    return 2;
  }
  if (dry_run) {
    for (const auto& p : deployment.processes)
      std::printf("%s@%s: %s\n", p.name.c_str(), p.host.c_str(),
                  join(walknet::launchCommand(deployment, p, deployment.key != walknet::Deployment::kNoKey)).c_str());
    return 0;
  }
  std::error_code ec;
  fs::create_directories(log_dir, ec);
  if (ec) {
    std::fprintf(stderr, "walknet_launch: cannot create the log folder %s: %s\n", log_dir.c_str(), ec.message().c_str());
    return 2;
  }
  // The message key of the run (docs/security.md): made fresh in a folder only this user
  // reads, and removed when the run ends; or the deployment's key file, checked here.
  std::string key_file;
  fs::path fresh_key_dir;
  try {
    if (deployment.key == walknet::Deployment::kFreshKey) {
      char pattern[] = "/tmp/walknet-launch-XXXXXX";
      if (!mkdtemp(pattern)) throw std::runtime_error(std::string("cannot make a folder for the key: ") + std::strerror(errno));
      fresh_key_dir = pattern;
      key_file = (fresh_key_dir / "key").string();
      std::ofstream(key_file) << walknet::newAuthKeyHex() << "\n";
      fs::permissions(key_file, fs::perms::owner_read | fs::perms::owner_write);
    } else if (deployment.key != walknet::Deployment::kNoKey) {
      key_file = deployment.key;
    }
    if (!key_file.empty())
      std::fprintf(stderr, "[launch] messages are signed with key %s%s\n", walknet::keyId(walknet::loadAuthKey(key_file)).c_str(),
                   fresh_key_dir.empty() ? "" : " (made for this run)");
    else
      std::fprintf(stderr, "[launch] key: none — messages are neither signed nor checked (docs/security.md)\n");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "walknet_launch: %s: key: %s\n", deployment_file.c_str(), e.what());
    return 2;
  }
  struct RemoveOnExit {
    fs::path dir;
    ~RemoveOnExit() {
      std::error_code ec;
      if (!dir.empty()) fs::remove_all(dir, ec);
    }
  } remove_fresh_key{fresh_key_dir};
  walknet::installStopHandlers();
  std::fprintf(stderr, "[launch] %s: %zu processes on %zu hosts, LCM %s, prefix '%s', logs in %s\n",
               deployment_file.c_str(), deployment.processes.size(), deployment.hosts.size(), deployment.lcm_url.c_str(),
               deployment.prefix.c_str(), log_dir.c_str());
  int rc = 0;
  try {
    walknet::ProcessGroup group(deployment, log_dir, restart_delay, key_file);
    const auto started = std::chrono::steady_clock::now();
    auto last_status = started - std::chrono::hours(1);
    std::string why = "interrupted";
    while (true) {
      if (walknet::stopRequested()) break;
      if (!group.poll()) {
        why = "a process that ends the run exited";
        break;
      }
      const auto now = std::chrono::steady_clock::now();
      if (duration > 0 && now - started >= std::chrono::duration<double>(duration)) {
        why = "--duration reached";
        break;
      }
      if (now - last_status >= std::chrono::duration<double>(status_period)) {
        if (!quiet) std::fprintf(stderr, "[launch] status after %.0f s:\n%s", std::chrono::duration<double>(now - started).count(), group.statusTable().c_str());
        if (!status_file.empty()) writeAtomically(status_file, group.statusJson());
        last_status = now;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    std::fprintf(stderr, "[launch] %s: stopping every process\n", why.c_str());
    group.stopAll(std::chrono::milliseconds(static_cast<int>(grace * 1000)));
    if (!status_file.empty()) writeAtomically(status_file, group.statusJson());
    std::fprintf(stderr, "%s", group.statusTable().c_str());
    for (const auto& f : group.failures()) {
      std::fprintf(stderr, "[launch] failed: %s; see its log in %s\n", f.c_str(), log_dir.c_str());
      rc = 1;
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "walknet_launch: %s\n", e.what());
    return 1;
  }
  return rc;
}
