// walknet_mcap: a walknet run as an MCAP file with JSON messages and schemas — an LCM log of
// it (scripts/walk's run.lcmlog, walknet_record's, lcm-logger's), or the run itself, live,
// from an LCM URL until Ctrl-C or --duration: every channel of the given prefixes as it
// came, and walknet_view's frames and 3-D scenes, one per world tick, with the terrain of
// the scenario. Foxglove, Lichtblick and Rerun open it. docs/viewer.md.
#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <fstream>
#include <set>

#include "walknet/analysis/lcm_log_file.hpp"
#include "walknet/clock.hpp"
#include "walknet/kinematics/geometry.hpp"
#include "walknet/message_bus/lcm_bus.hpp"
#include "walknet/program/process_options.hpp"
#include "walknet/scenario/scenario.hpp"
#include "walknet/viewer/mcap_writer.hpp"
#include "walknet/viewer/view_node.hpp"

namespace {

using namespace walknet;

// Every message of the log at the time the log has for it, through an in-process bus, so
// that the log's messages take the network's checked path; a tick's frame once all of its
// messages are in (when the next body state comes).
void convertLog(std::istream& in, viewer::McapWriter& mcap, const RobotGeometry& geometry,
                const std::vector<std::string>& prefixes, const WorldConfig& world) {
  analysis::LcmLogReader reader(in);
  analysis::LcmLogEvent e;
  bool more = reader.next(e);
  auto timeOf = [](const analysis::LcmLogEvent& event) {
    return static_cast<std::uint64_t>(std::max<std::int64_t>(0, event.timestamp_us)) * 1000u;
  };
  std::uint64_t now_ns = more ? timeOf(e) : 0;
  LcmBus bus("memq://");
  viewer::ViewNode node(bus, mcap, geometry, prefixes, viewer::terrainView(world), [&now_ns] { return now_ns; });
  std::set<std::string> body_channels;
  for (const std::string& p : prefixes) body_channels.insert(Channels(p).bodyState().channel);
  for (; more; more = reader.next(e)) {
    if (body_channels.count(e.channel)) node.flush();
    now_ns = std::max(now_ns, timeOf(e));  // in order, should the logger's clock step back
    bus.publishRaw(e.channel, e.data.data(), e.data.size());
    while (bus.handle(std::chrono::microseconds(0)) > 0) {
    }
  }
  node.flush();
  if (reader.damage().any()) spdlog::warn("the log is damaged: {}", analysis::describe(reader.damage()));
  spdlog::info("{} events read, {} dropped by the checks", reader.events(), bus.drops().total());
}

// The run as it goes, stamped with the wall clock: every message passes the network's checks
// (and, with a key, the signature), as in walknet_view.
void recordLive(const BusOptions& options, double duration_s, viewer::McapWriter& mcap, const RobotGeometry& geometry,
                const std::vector<std::string>& prefixes, const WorldConfig& world) {
  LcmBus bus(options.lcm_url);
  applyKey(bus, options);
  viewer::ViewNode node(bus, mcap, geometry, prefixes, viewer::terrainView(world), wallClockNs);
  installStopHandlers();
  SteadyClock clock;
  const auto start = clock.now();
  spdlog::info("recording{}; Ctrl-C ends it", duration_s > 0 ? fmt::format(" for {} s", duration_s) : "");
  while (!stopRequested() && (duration_s <= 0 || seconds(clock.now() - start) < duration_s)) {
    bus.handle(std::chrono::milliseconds(10));
    node.flush();
  }
  node.flush();
  spdlog::info("{} robot messages in {:.1f} s, {} dropped by the checks", node.messagesSeen(),
               seconds(clock.now() - start), bus.drops().total());
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "walknet_mcap: writes a walknet run as an MCAP file (JSON encoding, a JSON Schema per channel): every "
      "channel of the prefixes, and the view's frame and 3-D scene (foxglove.SceneUpdate) per world tick, with the "
      "scenario's terrain — from an LCM log (walknet_mcap LOG OUT.mcap), or live from --lcm-url until Ctrl-C or "
      "--duration (walknet_mcap --lcm-url URL OUT.mcap). Every message passes the same checks as on the network; "
      "a log's signatures are not checked (a recorded message is never fresh), a live run's are with --key-file."};
  BusOptions bus;
  std::string log_file, mcap_file, scenario, robot;
  std::vector<std::string> prefixes;
  double duration_s = 0.0;
  std::vector<std::string> files;
  app.add_option("files", files, "LOG OUT.mcap: the LCM log to convert and the MCAP file to write; with --lcm-url only OUT.mcap")
      ->required()
      ->expected(-1);
  auto* url_option =
      app.add_option("--lcm-url", bus.lcm_url, "record live from this LCM URL instead of converting a log");
  addKeyOption(app, bus);
  app.add_option("--duration", duration_s, "with --lcm-url: stop after this many seconds (default: at Ctrl-C)")
      ->check(CLI::PositiveNumber)
      ->needs(url_option);
  app.add_option("--prefix", prefixes, "channel prefix of a robot (repeat for several robots); default: none");
  app.add_option("--scenario", scenario, "scenario file whose terrain to add; default: flat");
  app.add_option("--robot", robot, "robot geometry YAML; default: the scenario's, else config/robots/stick_insect.yaml");
  app.add_option("--log-level", bus.log_level, "trace, debug, info, warn, error or off")
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error", "off"}));
  CLI11_PARSE(app, argc, argv);
  setUpLogging("walknet_mcap", bus.log_level);
  const bool live = url_option->count() > 0;
  if (files.size() != (live ? 1u : 2u)) {
    spdlog::error(live ? "with --lcm-url give only the MCAP file to write (see --help)"
                       : "give the LCM log to convert and the MCAP file to write, or --lcm-url and the MCAP file (see --help)");
    return 2;
  }
  mcap_file = files.back();
  if (!live) log_file = files.front();
  try {
    if (prefixes.empty()) prefixes.push_back("");
    const WorldConfig world = scenario.empty() ? WorldConfig{} : loadScenario(scenario);
    if (robot.empty()) robot = world.robot_file.empty() ? defaultRobotFile() : world.robot_file;
    const RobotGeometry geometry = loadRobotGeometry(robot);

    std::ifstream log;
    if (!live) {
      log.open(log_file, std::ios::binary);
      if (!log) throw std::runtime_error("cannot read the log " + log_file + " (does it exist and is it readable?)");
    }
    std::ofstream out(mcap_file, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write " + mcap_file);
    viewer::McapWriter mcap(out);
    if (live)
      recordLive(bus, duration_s, mcap, geometry, prefixes, world);
    else
      convertLog(log, mcap, geometry, prefixes, world);
    mcap.finish();
    if (!out) throw std::runtime_error("writing " + mcap_file + " failed");
    spdlog::info("{} messages written to {}", mcap.messages(), mcap_file);
  } catch (const std::exception& ex) {
    spdlog::error("{}", ex.what());
    return 1;
  }
  return 0;
}
