#pragma once
// The options every walknet program takes, so that they read the same everywhere.

#include <CLI/CLI.hpp>
#include <string>

namespace walknet {

struct BusOptions {
  std::string lcm_url;   // empty: LCM's default, i.e. LCM_DEFAULT_URL or udpm://239.255.76.67:7667?ttl=0
  std::string prefix;    // channel prefix, a robot name such as HEX1_
  std::string log_level = "info";
  std::string key_file;  // the deployment's message key (message_auth.hpp); empty: none
};

class MessageBus;

inline void addKeyOption(CLI::App& app, BusOptions& options) {
  app.add_option("--key-file", options.key_file,
                 "the deployment's message key (64 hex digits, chmod 600; walknet_keygen makes one): every "
                 "message sent is signed, every one received must be; default: $WALKNET_KEY_FILE")
      ->envname("WALKNET_KEY_FILE");
}

// Where the robot's channels are: --lcm-url and --prefix (also for programs that sign nothing).
inline void addNetworkOptions(CLI::App& app, BusOptions& options) {
  app.add_option("--lcm-url", options.lcm_url,
                 "LCM URL; default: $LCM_DEFAULT_URL, else LCM's udpm://239.255.76.67:7667?ttl=0");
  app.add_option("--prefix", options.prefix,
                 "channel prefix (robot name, e.g. HEX1_) so several robots share a network");
}

inline void addBusOptions(CLI::App& app, BusOptions& options) {
  addNetworkOptions(app, options);
  app.add_option("--log-level", options.log_level, "trace, debug, info, warn, error or off")
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error", "off"}));
  addKeyOption(app, options);
}

// Gives `bus` the key of --key-file and logs the key's id (never the key); without a key,
// warns that messages are neither signed nor checked. Throws std::runtime_error naming
// the file and what is wrong with it.
void applyKey(MessageBus& bus, const BusOptions& options);

// Applies --log-level to spdlog and names the process in every log line.
void setUpLogging(const std::string& process_name, const std::string& level);

// True once SIGINT or SIGTERM arrived; programs poll it in their loop and stop cleanly.
bool stopRequested();
void installStopHandlers();

}  // namespace walknet
