// hw_bridge: the leg agents' channels on real motors (docs/hardware.md). Reads the joint
// map, opens one SocketCAN socket per bus and runs a BridgeNode (bridge_node.hpp: the
// cycle and its tick protocol) on LCM and the wall clock, its waits on the sockets and the bus.
#include <spdlog/spdlog.h>

#include <poll.h>

#include <CLI/CLI.hpp>
#include <memory>
#include <algorithm>
#include <cstdint>

#include "walknet/actuator/mit_motor_codec.hpp"
#include "walknet/actuator/socket_can_bus.hpp"
#include "walknet/config_dir.hpp"
#include "walknet/hw_bridge/bridge_node.hpp"
#include "walknet/message_bus/lcm_bus.hpp"
#include "walknet/program/process_options.hpp"
#include "walknet/program/realtime.hpp"

using namespace walknet;

int main(int argc, char** argv) {
  CLI::App app{"hw_bridge: six leg agents on real MIT-protocol motors over SocketCAN (docs/hardware.md)"};
  BusOptions bus_options;
  addBusOptions(app, bus_options);
  RealtimeOptions realtime_options;
  addRealtimeOptions(app, realtime_options);
  std::string joint_map_file = configFile("hardware/joint_map.yaml");
  std::string robot_file = configFile("robots/stick_insect.yaml");
  BridgeNodeOptions options;
  app.add_option("--joint-map", joint_map_file, "joint map YAML (buses, motor ids, ranges, limits, gains)")
      ->capture_default_str();
  app.add_option("--robot", robot_file, "robot geometry YAML, for the foot loads and the leg odometry")
      ->capture_default_str();
  app.add_option("--rate", options.rate_hz, "ticks per second: BODY_STATE and LEG_SENSOR_<leg> to the agents [Hz]")
      ->check(CLI::Range(1.0, 2000.0))
      ->capture_default_str();
  app.add_option("--can-rate", options.can_rate_hz,
                 "CAN cycles per second, a whole multiple of --rate (e.g. 1000 with --rate 100): the motors get the "
                 "agents' latest commands every CAN cycle and every n-th cycle's state is a tick; 0: one CAN cycle "
                 "per tick, which asks the motors for their state and waits for the agents' answers [Hz]")
      ->check(CLI::Range(0.0, 5000.0))
      ->capture_default_str();
  app.add_flag("--auto-activate", options.auto_activate,
               "enter motor mode at start; otherwise activation needs a LIFECYCLE_COMMAND (target hw_bridge, transition 1)");
  app.add_flag("--insecure", options.insecure,
               "allow motor mode without a message key (--key-file): then anyone who can reach the multicast "
               "group can move the motors");
  app.add_flag("--lockstep", options.lockstep,
               "for a simulated robot only (sim_kinematic --io can --mode lockstep, which steps one period per state "
               "request): the robot's time is the cycle count times the period, the cycle waits for every live "
               "agent's answer (at most --answer-timeout) and for the replies, BODY_STATE.lockstep is true");
  app.add_option("--answer-timeout", options.answer_timeout,
                 "--lockstep: longest wait for the agents' answers and the motors' replies in a cycle [s of the wall clock]")
      ->check(CLI::Range(0.001, 10.0))
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  setUpLogging(BridgeNode::kProcessName, bus_options.log_level);
  applyAndLogRealtime(realtime_options);
  installStopHandlers();

  try {
    const JointMap map = loadJointMap(joint_map_file);
    const RobotGeometry geometry = loadRobotGeometry(robot_file);
    SocketCanBuses buses = openSocketCanBuses(map.buses());
    const MitMotorCodec codec(map.host_id);
    HardwareBridge bridge(map, geometry, codec, buses.by_name);
    LcmBus bus(bus_options.lcm_url);
    applyKey(bus, bus_options);
    options.rest_height = geometry.body.rest_height;
    BridgeWaits waits;
    // Both waits to the microsecond: a cycle at hundreds of hertz must not round them up to
    // a millisecond.
    waits.can = [&](Duration timeout) {
      const timespec t = timespecOf(timeout);
      ::ppoll(buses.readable.data(), buses.readable.size(), &t, nullptr);
    };
    waits.messages = [&](Duration timeout) {
      bus.handle(std::max(std::chrono::microseconds(0), std::chrono::ceil<std::chrono::microseconds>(timeout)));
    };
    SteadyClock clock;  // the wall clock: the cycle's pace and its waits
    BridgeNode node(bus, clock, bridge, Channels(bus_options.prefix), options, waits);
    node.run([] { return stopRequested(); });
    return 0;
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
}
