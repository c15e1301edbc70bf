// hw_bridge: the leg agents' channels on real motors. Reads the joint map, opens one
// SocketCAN socket per bus, and runs the HardwareBridge core at --rate, with the same tick
// protocol as the simulator's realtime mode: each cycle k asks the motors for their state,
// publishes body_state(k), then the six leg_sensor(k), waits (briefly) for the six
// leg_command(k) and sends them to the motors (docs/hardware.md, "The cycle").
#include <spdlog/spdlog.h>

#include <poll.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <array>
#include <memory>
#include <thread>

#include "walknet/hw_bridge/bridge_messages.hpp"
#include "walknet/hw_bridge/mit_motor_codec.hpp"
#include "walknet/hw_bridge/socket_can_bus.hpp"
#include "walknet/message_bus/lcm_bus.hpp"
#include "walknet/message_bus/process_options.hpp"

using namespace walknet;

namespace {

constexpr const char* kName = "hw_bridge";

int8_t statusState(const HardwareBridge& bridge) {
  if (bridge.emergencyStopEngaged()) return 4;
  if (bridge.state() != LifecycleState::Active) return 1;
  for (LegId leg : kAllLegs)
    if (bridge.legMode(leg) != LegMode::Commanded) return 3;
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"hw_bridge: six leg agents on real MIT-protocol motors over SocketCAN (docs/hardware.md)"};
  BusOptions bus_options;
  addBusOptions(app, bus_options);
  std::string joint_map_file = std::string(WALKNET_SOURCE_DIR) + "/config/hardware/joint_map.yaml";
  std::string robot_file = std::string(WALKNET_SOURCE_DIR) + "/config/robots/stick_insect.yaml";
  double rate = 100.0;
  bool auto_activate = false;
  app.add_option("--joint-map", joint_map_file, "joint map YAML (buses, motor ids, ranges, limits, gains)")
      ->capture_default_str();
  app.add_option("--robot", robot_file, "robot geometry YAML, for the foot loads and the leg odometry")
      ->capture_default_str();
  app.add_option("--rate", rate, "control cycles per second [Hz]")->check(CLI::Range(1.0, 2000.0))->capture_default_str();
  app.add_flag("--auto-activate", auto_activate,
               "enter motor mode at start; otherwise activation needs a LIFECYCLE_COMMAND (target hw_bridge, transition 1)");
  CLI11_PARSE(app, argc, argv);
  setUpLogging(kName, bus_options.log_level);
  installStopHandlers();

  try {
    const JointMap map = loadJointMap(joint_map_file);
    const RobotGeometry geometry = loadRobotGeometry(robot_file);
    std::vector<std::unique_ptr<SocketCanBus>> sockets;
    std::map<std::string, CanBus*> buses;
    for (const auto& name : map.buses()) {
      sockets.push_back(std::make_unique<SocketCanBus>(name));
      buses[name] = sockets.back().get();
    }
    const MitMotorCodec codec(map.host_id);
    HardwareBridge bridge(map, geometry, codec, buses);
    SteadyClock clock;
    LcmBus bus(bus_options.lcm_url);
    const Channels channels(bus_options.prefix);

    // Opening the buses is the configuration; the lifecycle messages can still clean up
    // and configure again.
    spdlog::info("{}", bridge.transition(LifecycleTransition::Configure, clock.now()).message);
    std::uint64_t received = 0;
    std::vector<Subscription> subscriptions;
    std::array<std::int64_t, kLegCount> answered_tick;  // the tick of each leg's latest command
    answered_tick.fill(-1);
    for (LegId leg : kAllLegs) {
      const auto topic = channels.legCommand(leg);
      subscriptions.push_back(bus.subscribe<leg_command_t>(topic, [&, leg, topic](const leg_command_t& msg) {
        ++received;
        std::string why;
        if (const auto cmd = legCommandFrom(msg, leg, why)) {
          bridge.setLegCommand(leg, *cmd, clock.now());
          answered_tick[static_cast<std::size_t>(index(leg))] = msg.tick;
        } else {
          bus.drops().drop(topic.channel, why);
        }
      }));
    }
    subscriptions.push_back(bus.subscribe<emergency_stop_t>(channels.emergencyStop(), [&](const emergency_stop_t& msg) {
      ++received;
      // Acted on here, in the handler, not at the next cycle: the exit frames go out now.
      bridge.emergencyStop(msg.engaged, msg.source + ": " + msg.reason, clock.now());
      spdlog::warn("emergency stop {} by {}: {}", msg.engaged ? "engaged" : "released", msg.source, msg.reason);
    }));
    subscriptions.push_back(bus.subscribe<lifecycle_command_t>(channels.lifecycleCommand(), [&](const lifecycle_command_t& msg) {
      ++received;
      if (msg.target != kName) return;
      std::string why;
      const auto t = transitionFrom(msg, why);
      if (!t) {
        bus.drops().drop(channels.lifecycleCommand().channel, why);
        return;
      }
      const TransitionResult r = bridge.transition(*t, clock.now());
      if (r.ok)
        spdlog::info("{} ({})", r.message, msg.reason);
      else
        spdlog::warn("{}", r.message);
    }));
    if (auto_activate) {
      const TransitionResult r = bridge.transition(LifecycleTransition::Activate, clock.now());
      spdlog::info("{}", r.message);
    } else {
      spdlog::info("inactive: waiting for LIFECYCLE_COMMAND target hw_bridge transition 1 (activate)");
    }

    const Duration period = fromSeconds(1.0 / rate);
    // The cycle's deadlines: replies to the state request, then the agents' answers.
    const Duration reply_wait = std::min<Duration>(period / 5, std::chrono::milliseconds(20));
    const Duration command_wait = period * 4 / 10;
    std::vector<pollfd> fds;
    for (const auto& socket : sockets) fds.push_back({socket->fd(), POLLIN, 0});
    TimePoint next = clock.now();
    TimePoint next_status = next + std::chrono::seconds(1);
    std::int64_t tick = 0;
    std::uint64_t cycles_since_status = 0;
    std::uint64_t late_cycles = 0;  // cycles whose commands went out without every leg's answer
    while (!stopRequested()) {
      next += period;
      for (TimePoint now = clock.now(); now < next; now = clock.now()) {
        const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(next - now);
        if (left.count() > 0)
          bus.handle(left);
        else {
          bus.handle(std::chrono::milliseconds(0));
          std::this_thread::sleep_until(next);
        }
      }
      // Whatever arrived while waiting or while the process was descheduled, the e-stop
      // above all, is handled before the cycle: a late bridge must not send a cycle of
      // commands on top of a stop request that is already here.
      bus.handle(std::chrono::milliseconds(0));
      const TimePoint now = clock.now();
      if (now - next > period) next = now;  // after a stall, no burst of catch-up cycles
      // 1. Ask every motor for its state now and wait for the replies (on a real bus they
      //    are back within a millisecond; at most reply_wait).
      bridge.sample(now);
      const TimePoint replies_due = now + reply_wait;
      while (bridge.repliesOutstanding() > 0 && clock.now() < replies_due) {
        ::poll(fds.data(), fds.size(), 1);
        bridge.readReplies(clock.now());
      }
      // 2. Sensors and body state of now, published as tick k.
      const CycleOutput out = bridge.sense(clock.now());
      ++cycles_since_status;
      const std::int64_t utime = wallClockUtime();
      bool all_measured = true;
      for (const auto& leg : out.legs) all_measured = all_measured && leg.measured;
      if (all_measured) {
        bus.publish(channels.bodyState(), toMessage(out.body, tick, utime, geometry.body.rest_height));
        for (LegId leg : kAllLegs)
          bus.publish(channels.legSensor(leg), toMessage(leg, out.legs[static_cast<std::size_t>(index(leg))], tick, utime));
      }
      for (const auto& f : out.faults) {
        bus.publish(channels.fault(), toMessage(f, utime, kName));
        if (f.active)
          spdlog::warn("fault {}: {}", f.code, f.reason);
        else
          spdlog::info("cleared {}: {}", f.code, f.reason);
      }
      // 3. The agents' answers to tick k, for at most command_wait: the commands go out as
      //    soon as they are all here, so a command acts on the state it answers, not one
      //    cycle later. A leg whose answer is late keeps its previous command.
      if (all_measured) {
        const TimePoint commands_due = now + command_wait;
        auto all_answered = [&] {
          return std::all_of(answered_tick.begin(), answered_tick.end(), [&](std::int64_t t) { return t >= tick; });
        };
        for (TimePoint t = clock.now(); !all_answered() && t < commands_due; t = clock.now())
          bus.handle(std::max(std::chrono::milliseconds(1),
                              std::chrono::duration_cast<std::chrono::milliseconds>(commands_due - t)));
        if (!all_answered()) ++late_cycles;
        ++tick;
      }
      bus.handle(std::chrono::milliseconds(0));  // an e-stop that came meanwhile goes before the commands
      // 4. The commands.
      bridge.actuate(clock.now());
      if (now >= next_status) {
        process_status_t status{};
        status.utime = utime;
        status.source = kName;
        status.state = statusState(bridge);
        status.tick = tick - 1;
        status.rate_hz = static_cast<double>(cycles_since_status) / seconds(now - (next_status - std::chrono::seconds(1)));
        status.messages_received = static_cast<int64_t>(received);
        status.messages_dropped = static_cast<int64_t>(bus.drops().total() + bridge.counters().rejected_commands);
        status.controller_state = -1;
        status.detail = bridge.summary() + ", cycles without every answer " + std::to_string(late_cycles);
        bus.publish(channels.status(kName), status);
        spdlog::info("{:.0f} Hz, tick {}, {}", status.rate_hz, status.tick, status.detail);
        next_status += std::chrono::seconds(1);
        cycles_since_status = 0;
      }
    }
    if (bridge.state() == LifecycleState::Active)
      spdlog::info("stopping: {}", bridge.transition(LifecycleTransition::Deactivate, clock.now()).message);
    return 0;
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
}
