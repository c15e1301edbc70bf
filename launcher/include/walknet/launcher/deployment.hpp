#pragma once
// A deployment: which walknet process runs on which host, with which LCM URL and channel
// prefix (config/deployments/*.yaml, docs/operations.md). Pure: it reads the file and says
// which command line starts each process on its host; launcher_main starts them.

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace walknet {

// How a host is reached. Local: a child process. Netns: `ip netns exec NAME` on this
// machine (hosts built from network namespaces, as in the tests). Ssh: `ssh user@host`.
enum class HostKind { Local, Netns, Ssh };

struct HostSpec {
  std::string name;
  HostKind kind = HostKind::Local;
  std::string address;        // netns name or ssh destination (user@host)
  std::vector<std::string> ssh_options;  // extra ssh arguments, e.g. [-p, "2222"]
  std::string bin_dir;        // where the walknet programs are on that host
};

enum class RestartPolicy { Never, OnFailure, Always };

struct ProcessSpec {
  std::string name;                // unique, e.g. leg_agent_L1
  std::string host;                // a key of Deployment::hosts
  std::string program;             // a program in the host's bin_dir, or an absolute path
  std::vector<std::string> args;   // the launcher adds --lcm-url and --prefix, see BusArguments
  enum class BusArguments { UrlAndPrefix, UrlOnly, None } bus = BusArguments::UrlAndPrefix;  // bus: true | url | false
  RestartPolicy restart = RestartPolicy::Never;
  bool ends_run = false;           // when it exits by itself, the launcher stops everything
  double start_delay = 0;          // seconds after the launcher starts [s]
};

struct Deployment {
  std::string file;
  std::string lcm_url;
  std::string prefix;
  // The message key every process gets (docs/security.md): kFreshKey (the default: the
  // launcher makes one for the run and forgets it after), kNoKey, or a key file's path
  // (relative paths from the deployment file's folder).
  std::string key = kFreshKey;
  static constexpr const char* kFreshKey = "fresh";
  static constexpr const char* kNoKey = "none";
  std::map<std::string, HostSpec> hosts;
  std::vector<ProcessSpec> processes;  // in start order

  bool spansHosts() const;  // true if any process runs on a netns or ssh host
};

// Reads and checks a deployment file. `default_bin_dir` is used for hosts that name none
// (the launcher passes the folder it lives in). Throws ConfigError naming file and field.
Deployment loadDeployment(const std::string& file, const std::string& default_bin_dir);
Deployment parseDeployment(const std::string& yaml_text, const std::string& origin, const std::string& default_bin_dir);

// The time-to-live in an udpm:// URL (LCM's default 0 when absent); nullopt for other URLs.
std::optional<int> udpmTtl(const std::string& lcm_url);

// The program and its arguments as the process itself sees them.
std::vector<std::string> programCommand(const Deployment& d, const ProcessSpec& p);
// What the launcher executes on this machine to run `p` on its host. A local or netns
// process finds the key through $WALKNET_KEY_FILE (set by the launcher); an ssh one reads
// it from the first line of its standard input when `key_on_stdin` (stopOnHangupScript).
std::vector<std::string> launchCommand(const Deployment& d, const ProcessSpec& p, bool key_on_stdin = false);

// Quotes one word for a POSIX shell ('...' with ' as '\'').
std::string shellQuote(const std::string& word);
// The remote shell script run through ssh: starts the command and stops it with SIGTERM
// when its standard input closes — the launcher stopping, or the ssh connection dropping —
// so no process is left behind on a remote host. Exits with the command's exit status.
// With `key_on_stdin`, the first line of standard input is the message key: written to a
// file only its owner reads, given to the command as $WALKNET_KEY_FILE, removed at exit.
std::string stopOnHangupScript(const std::vector<std::string>& command, bool key_on_stdin = false);

}  // namespace walknet
