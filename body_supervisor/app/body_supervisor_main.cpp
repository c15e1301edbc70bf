// body_supervisor: says "walk", how fast and how much to turn (Cruse et al. 1998, Fig. 4).
#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include "walknet/body_supervisor/supervisor_node.hpp"
#include "walknet/config_file.hpp"
#include "walknet/message_bus/lcm_bus.hpp"
#include "walknet/program/process_options.hpp"
#include "walknet/program/realtime.hpp"

int main(int argc, char** argv) {
  double v_ref = 0.15, yaw_rate = 0.0, rate = 20.0;
  bool stand = false;
  std::string profile_file;
  walknet::HealthPolicy health;
  walknet::BusOptions bus_options;
  CLI::App app{
      "The body supervisor: publishes walking_on, v_ref and yaw_rate_ref for the leg agents, once per world\n"
      "tick while a world runs (so a profile lands on the same tick every run), else at --rate."};
  app.add_option("--v-ref", v_ref, "desired forward speed [m/s], 0..0.6")->capture_default_str();
  app.add_option("--yaw-rate", yaw_rate, "desired yaw rate [rad/s], + = left, -1..1")->capture_default_str();
  app.add_flag("--stand", stand, "walking_on false: stand still");
  app.add_option("--profile", profile_file,
                 "YAML file with a 'supervisor: {profile: [{t, walking_on, v_ref, yaw_rate_ref}, ...]}' section "
                 "(a scenario file); overrides --v-ref, --yaw-rate and --stand");
  app.add_option("--rate", rate, "publishing rate when no world is heard [Hz]")->capture_default_str()->check(CLI::Range(0.5, 1000.0));
  app.add_option("--min-legs", health.min_legs,
                 "stop walking (walking_on false, fault 702) while fewer leg agents than this answer; 0 disables")
      ->capture_default_str()
      ->check(CLI::Range(0, 6));
  app.add_option("--heartbeat-timeout", health.heartbeat_timeout,
                 "a leg agent silent (no status, no LEG_COORD) this long is gone [s]")
      ->capture_default_str()
      ->check(CLI::Range(0.05, 60.0));
  app.add_option("--max-tick-lag", health.max_tick_lag,
                 "while a world runs, a leg agent whose LEG_COORD is this many ticks behind BODY_STATE is not answering")
      ->capture_default_str()
      ->check(CLI::Range(1, 100000));
  walknet::addBusOptions(app, bus_options);
  walknet::RealtimeOptions realtime_options;
  walknet::addRealtimeOptions(app, realtime_options);
  CLI11_PARSE(app, argc, argv);
  walknet::setUpLogging("body_supervisor", bus_options.log_level);
  walknet::applyAndLogRealtime(realtime_options);
  try {
    walknet::SetpointProfile profile = profile_file.empty()
                                           ? walknet::SetpointProfile::constant(!stand, v_ref, yaw_rate)
                                           : walknet::loadSetpointProfile(profile_file);
    walknet::LcmBus bus(bus_options.lcm_url);
    walknet::applyKey(bus, bus_options);
    walknet::SteadyClock clock;
    walknet::SupervisorNode node(bus, clock, walknet::Channels(bus_options.prefix), profile, rate, health);
    walknet::installStopHandlers();
    const auto& first = profile.setpoints().front();
    spdlog::info("{} setpoint(s); first: walking_on {}, v_ref {} m/s, yaw_rate_ref {} rad/s", profile.setpoints().size(),
                 first.walking_on, first.v_ref, first.yaw_rate_ref);
    while (!walknet::stopRequested()) {
      // Work happens in the message handlers; the loop only has to wake for the free-running rate and the status,
      // and every idle wake-up costs (much, under user-mode Linux).
      bus.handle(std::chrono::milliseconds(20));
      node.poll();
    }
    spdlog::info("stopping after {} commands", node.published());
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
  return 0;
}
