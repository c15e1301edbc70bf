// walknet_mcap: an LCM log of a walknet run (scripts/walk's run.lcmlog, walknet_record's,
// lcm-logger's) as an MCAP file with JSON messages and schemas: every channel of the given
// prefixes as it came, and walknet_view's frames and 3-D scenes, one per world tick, with
// the terrain of the scenario. Foxglove, Lichtblick and Rerun open it. docs/viewer.md.
#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <fstream>
#include <set>

#include "walknet/analysis/lcm_log_file.hpp"
#include "walknet/kinematics/geometry.hpp"
#include "walknet/message_bus/lcm_bus.hpp"
#include "walknet/program/process_options.hpp"
#include "walknet/scenario/scenario.hpp"
#include "walknet/viewer/mcap_writer.hpp"
#include "walknet/viewer/view_node.hpp"

int main(int argc, char** argv) {
  using namespace walknet;
  CLI::App app{
      "walknet_mcap: converts an LCM log of a walknet run into an MCAP file (JSON encoding, a JSON Schema per "
      "channel): every channel of the prefixes, and the view's frame and 3-D scene (foxglove.SceneUpdate) per "
      "world tick, with the scenario's terrain. Every message passes the same checks as on the network; "
      "signatures are not checked (a recorded message is never fresh)."};
  std::string log_file, mcap_file, scenario, robot, log_level = "info";
  std::vector<std::string> prefixes;
  app.add_option("log", log_file, "the LCM log")->required()->check(CLI::ExistingFile);
  app.add_option("mcap", mcap_file, "the MCAP file to write")->required();
  app.add_option("--prefix", prefixes, "channel prefix of a robot (repeat for several robots); default: none");
  app.add_option("--scenario", scenario, "scenario file whose terrain to add; default: flat");
  app.add_option("--robot", robot, "robot geometry YAML; default: the scenario's, else config/robots/stick_insect.yaml");
  app.add_option("--log-level", log_level, "trace, debug, info, warn, error or off")
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error", "off"}));
  CLI11_PARSE(app, argc, argv);
  setUpLogging("walknet_mcap", log_level);
  try {
    if (prefixes.empty()) prefixes.push_back("");
    const WorldConfig world = scenario.empty() ? WorldConfig{} : loadScenario(scenario);
    if (robot.empty()) robot = world.robot_file.empty() ? defaultRobotFile() : world.robot_file;
    const RobotGeometry geometry = loadRobotGeometry(robot);

    std::ifstream in(log_file, std::ios::binary);
    std::ofstream out(mcap_file, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write " + mcap_file);
    viewer::McapWriter mcap(out);
    analysis::LcmLogReader reader(in);
    analysis::LcmLogEvent e;
    bool more = reader.next(e);
    // Every message at the time the log has for it; the terrain at the first one's.
    auto timeOf = [](const analysis::LcmLogEvent& event) {
      return static_cast<std::uint64_t>(std::max<std::int64_t>(0, event.timestamp_us)) * 1000u;
    };
    std::uint64_t now_ns = more ? timeOf(e) : 0;
    // The log's messages take the network's checked path, on an in-process bus.
    LcmBus bus("memq://");
    viewer::ViewNode node(bus, mcap, geometry, prefixes, viewer::terrainView(world), [&now_ns] { return now_ns; });
    std::set<std::string> body_channels;
    for (const std::string& p : prefixes) body_channels.insert(Channels(p).bodyState().channel);
    for (; more; more = reader.next(e)) {
      // A world tick's frame once all of its messages are in: when the next body state comes.
      if (body_channels.count(e.channel)) node.flush();
      now_ns = std::max(now_ns, timeOf(e));  // in order, should the logger's clock step back
      bus.publishRaw(e.channel, e.data.data(), e.data.size());
      while (bus.handle(std::chrono::microseconds(0)) > 0) {
      }
    }
    node.flush();
    mcap.finish();
    if (!out) throw std::runtime_error("writing " + mcap_file + " failed");
    if (reader.damage().any()) spdlog::warn("the log is damaged: {}", analysis::describe(reader.damage()));
    spdlog::info("{} events read, {} messages written to {}, {} dropped by the checks", reader.events(),
                 mcap.messages(), mcap_file, bus.drops().total());
  } catch (const std::exception& ex) {
    spdlog::error("{}", ex.what());
    return 1;
  }
  return 0;
}
