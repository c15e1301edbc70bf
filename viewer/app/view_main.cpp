// walknet_view: a live 3-D view of one or more robots in the browser, and the same
// channels for Foxglove or Lichtblick (the Foxglove WebSocket protocol, JSON). It only
// reads the robot's channels; docs/viewer.md.
#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <optional>

#include "walknet/clock.hpp"
#include "walknet/kinematics/geometry.hpp"
#include "walknet/message_bus/lcm_bus.hpp"
#include "walknet/program/process_options.hpp"
#include "walknet/scenario/scenario.hpp"
#include "walknet/viewer/log_replay.hpp"
#include "walknet/viewer/view_node.hpp"
#include "walknet/viewer/web_server.hpp"

namespace {

// The page's directory as the build and an installed tree lay it out: <bin>/../share/walknet/viewer.
std::string defaultWebRoot() {
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("share/walknet/viewer") : (exe.parent_path() / ".." / "share" / "walknet" / "viewer").string();
}

}  // namespace

int main(int argc, char** argv) {
  using namespace walknet;
  CLI::App app{
      "walknet_view: serves on localhost a live 3-D view of the robots of the given prefixes (body, legs from the "
      "joint angles, stance and swing, support polygon and stability margin, trail, gait diagram, references "
      "against the measured motion, the scenario's terrain) and the same channels in the Foxglove WebSocket "
      "protocol (JSON), which Foxglove and Lichtblick open. It only reads the robot's channels. Stop it with "
      "Ctrl-C."};
  BusOptions bus;
  std::vector<std::string> prefixes;
  std::string host = "127.0.0.1", scenario, robot, log_file, web_root = defaultWebRoot();
  int port = 8765;
  double max_rate = 60.0, speed = 1.0;
  bool loop = false;
  app.add_option("--lcm-url", bus.lcm_url, "LCM URL; default: $LCM_DEFAULT_URL, else LCM's udpm://239.255.76.67:7667?ttl=0");
  app.add_option("--prefix", prefixes, "channel prefix of a robot (repeat for several robots); default: none");
  app.add_option("--log-level", bus.log_level, "trace, debug, info, warn, error or off")
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error", "off"}));
  addKeyOption(app, bus);
  app.add_option("--port", port, "TCP port of the page and the WebSocket (0: any free one, printed)")
      ->check(CLI::Range(0, 65535));
  app.add_option("--host", host, "address to listen on; the default serves this machine only");
  app.add_option("--scenario", scenario, "scenario file (config/scenarios/) whose terrain to draw; default: flat");
  app.add_option("--robot", robot, "robot geometry YAML; default: the scenario's, else config/robots/stick_insect.yaml");
  auto* log_option = app.add_option("--log", log_file,
                 "play this LCM log (e.g. out/run.lcmlog of scripts/walk) at its recorded pace instead of listening "
                 "to --lcm-url; its signatures are not checked (a recorded message is never fresh)");
  app.add_option("--speed", speed, "with --log: play this many times faster")
      ->check(CLI::PositiveNumber)
      ->needs(log_option);
  app.add_flag("--loop", loop, "with --log: from the start again at the end")->needs(log_option);
  app.add_option("--max-rate", max_rate, "at most this many messages a second on each channel (0: no limit)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--web-root", web_root, "the page's directory (index.html, view.js, node_modules/three)");
  CLI11_PARSE(app, argc, argv);
  setUpLogging("walknet_view", bus.log_level);

  try {
    if (prefixes.empty()) prefixes.push_back("");
    const WorldConfig world = scenario.empty() ? WorldConfig{} : loadScenario(scenario);
    if (robot.empty()) robot = world.robot_file.empty() ? defaultRobotFile() : world.robot_file;
    const RobotGeometry geometry = loadRobotGeometry(robot);

    // A log goes through an in-process bus, so that its messages take the same checked
    // path as the network's.
    LcmBus lcm(log_file.empty() ? bus.lcm_url : "memq://");
    if (log_file.empty()) applyKey(lcm, bus);
    SteadyClock clock;
    viewer::FoxgloveHub hub(clock, max_rate, "walknet_view");
    viewer::ViewNode node(lcm, hub, geometry, prefixes, viewer::terrainView(world), wallClockNs);
    viewer::WebServer server(hub, web_root, host, static_cast<std::uint16_t>(port));
    std::optional<viewer::LogReplay> replay;
    if (!log_file.empty()) replay.emplace(log_file, speed, loop, clock);
    std::printf("walknet_view: http://%s:%u/\n", host.c_str(), static_cast<unsigned>(server.port()));
    std::fflush(stdout);

    installStopHandlers();
    const auto start = clock.now();
    std::size_t clients = 0;
    while (!stopRequested()) {
      // Between two looks at the sockets: short enough for 60 frames a second and a page
      // that loads at once, long enough that an idle view costs no CPU to speak of.
      auto wait = std::chrono::microseconds(4000);
      if (replay) {
        const bool more = replay->play([&](const analysis::LcmLogEvent& e) {
          lcm.publishRaw(e.channel, e.data.data(), e.data.size());
        });
        if (more) {
          wait = std::min(wait, std::chrono::duration_cast<std::chrono::microseconds>(replay->untilNext()));
        } else {
          spdlog::info("the log has ended; the view stays up until Ctrl-C");
          replay.reset();
        }
      }
      lcm.handle(wait);
      node.flush();
      server.poll();
      if (hub.clientCount() != clients) {
        // scripts/walk --view-wait starts the walk on this line.
        clients = hub.clientCount();
        spdlog::info("clients connected: {}", clients);
      }
    }
    const double s = std::max(1e-9, seconds(clock.now() - start));
    const auto& counts = hub.counts();
    spdlog::info("{} robot messages ({:.0f}/s), {} messages sent to clients ({:.0f}/s), {} dropped by the bus, "
                 "{} client messages rejected, {} skipped for slow clients",
                 node.messagesSeen(), node.messagesSeen() / s, counts.messages_sent, counts.messages_sent / s,
                 lcm.drops().total(), counts.rejected_client_messages, counts.skipped_for_slow_clients);
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
  return 0;
}
