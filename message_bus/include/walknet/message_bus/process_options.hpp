#pragma once
// The options every walknet program takes, so that they read the same everywhere.

#include <CLI/CLI.hpp>
#include <string>

namespace walknet {

struct BusOptions {
  std::string lcm_url;   // empty: LCM's default, i.e. LCM_DEFAULT_URL or udpm://239.255.76.67:7667?ttl=0
  std::string prefix;    // channel prefix, a robot name such as HEX1_
  std::string log_level = "info";
};

inline void addBusOptions(CLI::App& app, BusOptions& options) {
  app.add_option("--lcm-url", options.lcm_url,
                 "LCM URL; default: $LCM_DEFAULT_URL, else LCM's udpm://239.255.76.67:7667?ttl=0");
  app.add_option("--prefix", options.prefix,
                 "channel prefix (robot name, e.g. HEX1_) so several robots share a network");
  app.add_option("--log-level", options.log_level, "trace, debug, info, warn, error or off")
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error", "off"}));
}

// Applies --log-level to spdlog and names the process in every log line.
void setUpLogging(const std::string& process_name, const std::string& level);

// True once SIGINT or SIGTERM arrived; programs poll it in their loop and stop cleanly.
bool stopRequested();
void installStopHandlers();

}  // namespace walknet
