// leg_agent --leg L1: the Walknet controller of one leg, as its own process.
#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include "walknet/config_dir.hpp"
#include "walknet/config_file.hpp"
#include "walknet/kinematics/geometry.hpp"
#include "walknet/leg_agent/leg_agent_node.hpp"
#include "walknet/message_bus/lcm_bus.hpp"
#include "walknet/program/process_options.hpp"
#include "walknet/program/realtime.hpp"

int main(int argc, char** argv) {
  const std::string config_dir = walknet::configDir() + "/";
  std::string leg_name;
  std::string controller_file = config_dir + "controller.yaml";
  std::string robot_file = config_dir + "robots/stick_insect.yaml";
  std::string target_net_file = config_dir + "target_net.yaml";
  walknet::BusOptions bus_options;
  CLI::App app{
      "One leg of Walknet (Cruse et al. 1998): selector, swing and stance nets, coordination rules 1-4.\n"
      "Listens to its leg's sensors, the body state, the supervisor and its neighbours; publishes its\n"
      "joint commands and its coordination message every world tick."};
  app.add_option("--leg", leg_name, "which leg: L1 L2 L3 R1 R2 R3 (left/right, front to hind)")
      ->required()
      ->check(CLI::IsMember({"L1", "L2", "L3", "R1", "R2", "R3"}));
  app.add_option("--config", controller_file, "controller parameters (YAML)")->capture_default_str();
  app.add_option("--robot", robot_file, "the leg geometry the controller assumes (YAML)")->capture_default_str();
  app.add_option("--target-nets", target_net_file, "rule-4 target net weights (YAML, from train_target_net)")
      ->capture_default_str();
  walknet::addBusOptions(app, bus_options);
  walknet::RealtimeOptions realtime_options;
  walknet::addRealtimeOptions(app, realtime_options);
  CLI11_PARSE(app, argc, argv);

  const walknet::LegId leg = *walknet::parseLeg(leg_name);
  walknet::setUpLogging("leg_agent " + leg_name, bus_options.log_level);
  walknet::applyAndLogRealtime(realtime_options);
  try {
    const auto parameters = walknet::loadControllerParameters(controller_file);
    const auto robot = walknet::loadRobotGeometry(robot_file);
    std::optional<walknet::TargetNet> target_net;
    if (walknet::segment(leg) != walknet::kFront) target_net = walknet::loadTargetNets(target_net_file).for_leg[walknet::index(leg)];
    walknet::LcmBus bus(bus_options.lcm_url);
    walknet::applyKey(bus, bus_options);
    walknet::SteadyClock clock;
    walknet::LegAgentNode node(bus, clock, walknet::Channels(bus_options.prefix),
                               walknet::LegController(robot.leg(leg), parameters, target_net), parameters.timing);
    walknet::installStopHandlers();
    spdlog::info("ready on {} (prefix '{}')", bus_options.lcm_url.empty() ? "the LCM default URL" : bus_options.lcm_url,
                 bus_options.prefix);
    while (!walknet::stopRequested()) {
      // Work happens in the message handlers; the loop only has to wake for the input timeout and the status,
      // and every idle wake-up costs (much, under user-mode Linux).
      bus.handle(std::chrono::milliseconds(20));
      node.poll();
    }
    spdlog::info("stopping after {} ticks ({} messages dropped)", node.ticksComputed(), node.dropped());
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
  return 0;
}
