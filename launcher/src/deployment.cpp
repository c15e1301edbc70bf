#include "walknet/launcher/deployment.hpp"

#include <algorithm>
#include <filesystem>
#include <set>

#include "walknet/config_file.hpp"

namespace walknet {
namespace {

// Plain loops, not std::regex: libstdc++'s regex matcher recurses once per character, and
// a long enough name in a hostile file overflows the stack.
bool nameChar(char c) {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
}
bool validName(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return nameChar(c) || c == '.' || c == '-'; });
}
bool validPrefix(const std::string& s) { return std::all_of(s.begin(), s.end(), nameChar); }

HostSpec parseHost(const std::string& name, const ConfigNode& n, const std::string& default_bin_dir) {
  HostSpec h;
  h.name = name;
  if (!validName(name)) n.fail("host names use letters, digits, '_', '.', '-'");
  n.allowOnly({"local", "netns", "ssh", "ssh_options", "bin_dir"});
  const int kinds = int(n.has("local")) + int(n.has("netns")) + int(n.has("ssh"));
  if (kinds != 1) n.fail("say how the host is reached with exactly one of 'local: true', 'netns: NAME', 'ssh: user@host'");
  if (auto local = n.optional("local")) {
    if (!local->boolean()) local->fail("only 'local: true' makes sense; use netns or ssh for other hosts");
    h.kind = HostKind::Local;
  } else if (auto ns = n.optional("netns")) {
    h.kind = HostKind::Netns;
    h.address = ns->text();
    if (!validName(h.address)) ns->fail("a network namespace name (letters, digits, '_', '.', '-'), see 'ip netns list'");
  } else {
    auto ssh = n["ssh"];
    h.kind = HostKind::Ssh;
    h.address = ssh.text();
    if (h.address.empty() || h.address[0] == '-' || h.address.find_first_of(" \t'\"") != std::string::npos)
      ssh.fail("an ssh destination such as user@robot-legs.local, found '" + h.address + "'");
  }
  if (auto opts = n.optional("ssh_options")) {
    if (h.kind != HostKind::Ssh) opts->fail("only ssh hosts take ssh_options");
    for (const auto& o : opts->elements()) h.ssh_options.push_back(o.text());
  }
  h.bin_dir = n.textOr("bin_dir", default_bin_dir);
  if (h.bin_dir.empty() || h.bin_dir[0] != '/')
    (n.has("bin_dir") ? n["bin_dir"] : n).fail("bin_dir must be an absolute path (where the walknet programs are on that host)");
  return h;
}

RestartPolicy parseRestart(const ConfigNode& n) {
  const std::string s = n.text();
  if (s == "never") return RestartPolicy::Never;
  if (s == "on-failure") return RestartPolicy::OnFailure;
  if (s == "always") return RestartPolicy::Always;
  n.fail("expected never, on-failure or always, found '" + s + "'");
}

Deployment fromConfig(const ConfigNode& root, const std::string& default_bin_dir);

}  // namespace

bool Deployment::spansHosts() const {
  for (const auto& p : processes)
    if (hosts.at(p.host).kind != HostKind::Local) return true;
  return false;
}

std::optional<int> udpmTtl(const std::string& lcm_url) {
  if (lcm_url.rfind("udpm://", 0) != 0) return std::nullopt;
  // The first "?ttl=" or "&ttl=" followed by digits; more than 255 (a byte) reads as 256,
  // never as an integer overflow (std::stoi threw std::out_of_range).
  for (std::size_t at = lcm_url.find("ttl="); at != std::string::npos; at = lcm_url.find("ttl=", at + 1)) {
    if (at == 0 || (lcm_url[at - 1] != '?' && lcm_url[at - 1] != '&')) continue;
    std::size_t i = at + 4;
    if (i >= lcm_url.size() || lcm_url[i] < '0' || lcm_url[i] > '9') continue;
    int ttl = 0;
    for (; i < lcm_url.size() && lcm_url[i] >= '0' && lcm_url[i] <= '9'; ++i) ttl = std::min(ttl * 10 + (lcm_url[i] - '0'), 256);
    return ttl;
  }
  return 0;
}

namespace {
Deployment fromConfig(const ConfigNode& root, const std::string& default_bin_dir) {
  const std::string origin = root.file();
  root.allowOnly({"lcm_url", "prefix", "key", "hosts", "processes"});
  Deployment d;
  d.file = origin;
  d.lcm_url = root["lcm_url"].text();
  d.prefix = root.textOr("prefix", "");
  if (!validPrefix(d.prefix))
    root["prefix"].fail("a channel prefix uses letters, digits and '_' (a robot name such as HEX1_)");
  d.key = root.textOr("key", Deployment::kFreshKey);
  if (d.key.empty()) root["key"].fail("expected fresh, none or the path of a key file (walknet_keygen makes one)");
  if (d.key != Deployment::kFreshKey && d.key != Deployment::kNoKey && d.key[0] != '/')
    d.key = (std::filesystem::path(origin).parent_path() / d.key).lexically_normal().string();
  const ConfigNode hosts = root["hosts"];
  for (const auto& key : hosts.keys()) d.hosts[key] = parseHost(key, hosts[key], default_bin_dir);
  std::set<std::string> names;
  for (const auto& n : root["processes"].elements()) {
    n.allowOnly({"name", "host", "program", "args", "bus", "restart", "ends_run", "start_delay"});
    ProcessSpec p;
    p.program = n["program"].text();
    if (p.program.empty()) n["program"].fail("expected the name or absolute path of a program, found nothing");
    p.name = n.textOr("name", p.program);
    if (!validName(p.name)) n.fail("process names use letters, digits, '_', '.', '-' (found '" + p.name + "')");
    if (!names.insert(p.name).second) n.fail("a second process named '" + p.name + "': give each a unique 'name'");
    p.host = n["host"].text();
    if (!d.hosts.count(p.host)) n["host"].fail("no host '" + p.host + "' under 'hosts'");
    if (auto args = n.optional("args"))
      for (const auto& a : args->elements()) p.args.push_back(a.text());
    if (auto bus = n.optional("bus")) {
      const std::string b = bus->text();
      if (b == "true") p.bus = ProcessSpec::BusArguments::UrlAndPrefix;
      else if (b == "url") p.bus = ProcessSpec::BusArguments::UrlOnly;
      else if (b == "false") p.bus = ProcessSpec::BusArguments::None;
      else bus->fail("expected true (add --lcm-url and --prefix), url (only --lcm-url) or false, found '" + b + "'");
    }
    if (auto r = n.optional("restart")) p.restart = parseRestart(*r);
    p.ends_run = n.booleanOr("ends_run", false);
    p.start_delay = n.has("start_delay") ? n["start_delay"].numberIn(0, 3600) : 0.0;
    d.processes.push_back(std::move(p));
  }
  if (d.processes.empty()) root["processes"].fail("no processes to start");
  // Multicast leaves the machine only with ttl >= 1; ttl=0 across hosts is the classic
  // "every process runs and nobody hears anybody" mistake.
  const auto ttl = udpmTtl(d.lcm_url);
  if (d.spansHosts() && ttl && *ttl == 0)
    root["lcm_url"].fail("processes run on several hosts but the URL's ttl is 0, so multicast never leaves a host; "
                         "use ttl=1 (one subnet), e.g. udpm://239.255.76.67:7667?ttl=1");
  return d;
}
}  // namespace

Deployment parseDeployment(const std::string& yaml_text, const std::string& origin, const std::string& default_bin_dir) {
  return fromConfig(ConfigNode::parse(yaml_text, origin), default_bin_dir);
}

Deployment loadDeployment(const std::string& file, const std::string& default_bin_dir) {
  return fromConfig(ConfigNode::loadFile(file), default_bin_dir);
}

std::vector<std::string> programCommand(const Deployment& d, const ProcessSpec& p) {
  const HostSpec& h = d.hosts.at(p.host);
  std::vector<std::string> cmd{p.program[0] == '/' ? p.program : h.bin_dir + "/" + p.program};
  cmd.insert(cmd.end(), p.args.begin(), p.args.end());
  if (p.bus != ProcessSpec::BusArguments::None) cmd.insert(cmd.end(), {"--lcm-url", d.lcm_url});
  if (p.bus == ProcessSpec::BusArguments::UrlAndPrefix && !d.prefix.empty()) cmd.insert(cmd.end(), {"--prefix", d.prefix});
  return cmd;
}

std::string shellQuote(const std::string& word) {
  std::string out = "'";
  for (char c : word) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string stopOnHangupScript(const std::vector<std::string>& command, bool key_on_stdin) {
  std::string quoted;
  for (const auto& w : command) quoted += (quoted.empty() ? "" : " ") + shellQuote(w);
  // The key never appears on a command line (ps shows those to every user of the host);
  // mktemp makes a file only its owner can read.
  const std::string key = key_on_stdin ? "k=$(mktemp) || exit 1; trap 'rm -f \"$k\"' EXIT; "
                                         "IFS= read -r line; printf '%s\\n' \"$line\" > \"$k\"; "
                                         "export WALKNET_KEY_FILE=\"$k\"; "
                                       : "";
  // fd 3 keeps the connection's stdin: a background job's own stdin is /dev/null.
  return key + "exec 3<&0; " + quoted + " </dev/null & pid=$!; "
         "{ read -r _ <&3; kill -TERM $pid 2>/dev/null; } & watcher=$!; "
         "wait $pid; rc=$?; kill $watcher 2>/dev/null; exit $rc";
}

std::vector<std::string> launchCommand(const Deployment& d, const ProcessSpec& p, bool key_on_stdin) {
  const HostSpec& h = d.hosts.at(p.host);
  std::vector<std::string> cmd = programCommand(d, p);
  switch (h.kind) {
    case HostKind::Local:
      return cmd;
    case HostKind::Netns: {
      std::vector<std::string> out{"ip", "netns", "exec", h.address};
      out.insert(out.end(), cmd.begin(), cmd.end());
      return out;
    }
    case HostKind::Ssh: {
      // -T: no terminal (the stop comes through stdin, see stopOnHangupScript); BatchMode:
      // fail rather than ask for a password nobody sees; keepalives notice a dead link.
      std::vector<std::string> out{"ssh", "-T", "-o", "BatchMode=yes", "-o", "ServerAliveInterval=2",
                                   "-o", "ServerAliveCountMax=3"};
      out.insert(out.end(), h.ssh_options.begin(), h.ssh_options.end());
      out.push_back(h.address);
      out.push_back("sh -c " + shellQuote(stopOnHangupScript(cmd, key_on_stdin)));
      return out;
    }
  }
  return cmd;
}

}  // namespace walknet
