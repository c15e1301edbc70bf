// hw_bridge: the leg agents' channels on real motors. Reads the joint map, opens one
// SocketCAN socket per bus, and runs the HardwareBridge core at --rate, with the same tick
// protocol as the simulator's realtime mode: each cycle k asks the motors for their state,
// publishes body_state(k), then the six leg_sensor(k), waits (briefly) for the six
// leg_command(k) and sends them to the motors (docs/hardware.md, "The cycle"). With
// --lockstep (a simulated robot only) the robot's time advances one period per cycle and
// the cycle waits for the agents.
#include <spdlog/spdlog.h>

#include <poll.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <array>
#include <memory>
#include <thread>

#include "walknet/config_dir.hpp"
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
  std::string joint_map_file = configFile("hardware/joint_map.yaml");
  std::string robot_file = configFile("robots/stick_insect.yaml");
  double rate = 100.0;
  bool auto_activate = false;
  bool insecure = false;
  bool lockstep = false;
  double answer_timeout = 0.5;
  app.add_option("--joint-map", joint_map_file, "joint map YAML (buses, motor ids, ranges, limits, gains)")
      ->capture_default_str();
  app.add_option("--robot", robot_file, "robot geometry YAML, for the foot loads and the leg odometry")
      ->capture_default_str();
  app.add_option("--rate", rate, "control cycles per second [Hz]")->check(CLI::Range(1.0, 2000.0))->capture_default_str();
  app.add_flag("--auto-activate", auto_activate,
               "enter motor mode at start; otherwise activation needs a LIFECYCLE_COMMAND (target hw_bridge, transition 1)");
  app.add_flag("--insecure", insecure,
               "allow motor mode without a message key (--key-file): then anyone who can reach the multicast "
               "group can move the motors");
  app.add_flag("--lockstep", lockstep,
               "for a simulated robot only (sim_kinematic --io can --mode lockstep, which steps one period per state "
               "request): the robot's time is the cycle count times the period, the cycle waits for every live "
               "agent's answer (at most --answer-timeout) and for the replies, BODY_STATE.lockstep is true");
  app.add_option("--answer-timeout", answer_timeout,
                 "--lockstep: longest wait for the agents' answers and the motors' replies in a cycle [s of the wall clock]")
      ->check(CLI::Range(0.001, 10.0))
      ->capture_default_str();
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
    SteadyClock clock;  // the wall clock: the cycle's pace and its waits
    // The bridge's time (its dt, timeouts, odometry and utime): the wall clock, or with
    // --lockstep the robot's time, one period per cycle.
    FakeClock robot_clock;
    robot_clock.set(clock.now());
    const TimePoint robot_start = robot_clock.now();
    const std::int64_t utime_start = wallClockUtime();
    const Clock& bridge_clock = lockstep ? static_cast<const Clock&>(robot_clock) : clock;
    auto cycleUtime = [&] {
      return lockstep ? utime_start + std::chrono::duration_cast<std::chrono::microseconds>(robot_clock.now() - robot_start).count()
                      : wallClockUtime();
    };
    LcmBus bus(bus_options.lcm_url);
    applyKey(bus, bus_options);
    const Channels channels(bus_options.prefix);

    // Opening the buses is the configuration; the lifecycle messages can still clean up
    // and configure again.
    spdlog::info("{}", bridge.transition(LifecycleTransition::Configure, bridge_clock.now()).message);
    // Motor mode obeys the network: without a key, only when the user said so.
    const auto motorModeAllowed = [&] {
      if (bus.authenticator() || insecure) return true;
      spdlog::error("not entering motor mode: no message key, so anyone on the network could command the motors; "
                    "give --key-file (walknet_keygen makes one) or, on a closed bench, --insecure");
      return false;
    };
    std::uint64_t received = 0;
    std::vector<Subscription> subscriptions;
    std::array<std::int64_t, kLegCount> answered_tick;  // the tick of each leg's latest command
    answered_tick.fill(-1);
    // Per cycle, for the trace (--log-level debug): when each leg's answers came, relative to
    // the cycle's publication, and which tick they answered.
    TimePoint published_at{};
    std::array<std::string, kLegCount> answers_seen;
    std::array<std::uint64_t, kLegCount> late_by_leg{};
    for (LegId leg : kAllLegs) {
      const auto topic = channels.legCommand(leg);
      subscriptions.push_back(bus.subscribe<leg_command_t>(topic, [&, leg, topic](const leg_command_t& msg) {
        ++received;
        std::string why;
        if (const auto cmd = legCommandFrom(msg, leg, why)) {
          bridge.setLegCommand(leg, *cmd, bridge_clock.now());
          const auto i = static_cast<std::size_t>(index(leg));
          answered_tick[i] = std::max(answered_tick[i], msg.tick);
          if (spdlog::should_log(spdlog::level::debug))
            answers_seen[i] += " " + std::to_string(msg.tick) + "@" +
                               std::to_string(std::chrono::duration_cast<std::chrono::milliseconds>(clock.now() - published_at).count());
        } else {
          bus.drops().drop(topic.channel, why);
        }
      }));
    }
    subscriptions.push_back(bus.subscribe<emergency_stop_t>(channels.emergencyStop(), [&](const emergency_stop_t& msg) {
      ++received;
      // Acted on here, in the handler, not at the next cycle: the exit frames go out now.
      bridge.emergencyStop(msg.engaged, msg.source + ": " + msg.reason, bridge_clock.now());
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
      if (*t == LifecycleTransition::Activate && !motorModeAllowed()) return;
      const TransitionResult r = bridge.transition(*t, bridge_clock.now());
      if (r.ok)
        spdlog::info("{} ({})", r.message, msg.reason);
      else
        spdlog::warn("{}", r.message);
    }));
    if (auto_activate && motorModeAllowed()) {
      const TransitionResult r = bridge.transition(LifecycleTransition::Activate, bridge_clock.now());
      spdlog::info("{}", r.message);
    } else {
      spdlog::info("inactive: waiting for LIFECYCLE_COMMAND target hw_bridge transition 1 (activate)");
    }

    const Duration period = fromSeconds(1.0 / rate);
    // The cycle's deadlines: replies to the state request, then the agents' answers.
    // With --lockstep the robot waits for both, up to --answer-timeout each.
    const Duration reply_wait =
        lockstep ? fromSeconds(answer_timeout) : std::min<Duration>(period / 5, std::chrono::milliseconds(20));
    const Duration command_wait = lockstep ? fromSeconds(answer_timeout) : period * 4 / 10;
    if (lockstep)
      spdlog::info("lockstep: the robot's time advances {} s per cycle; answers and replies waited for up to {} s",
                   seconds(period), answer_timeout);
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
      // After a stall, no burst of catch-up cycles; in lockstep none at all: the world steps
      // on state requests at least 3/4 of a period apart.
      if (lockstep ? now > next : now - next > period) next = now;
      if (lockstep) robot_clock.advance(period);
      // 1. Ask every motor for its state now and wait for the replies (on a real bus they
      //    are back within a millisecond; at most reply_wait).
      bridge.sample(bridge_clock.now());
      const TimePoint replies_due = now + reply_wait;
      while (bridge.repliesOutstanding() > 0 && clock.now() < replies_due) {
        ::poll(fds.data(), fds.size(), 1);
        bridge.readReplies(bridge_clock.now());
      }
      // 2. Sensors and body state of now, published as tick k.
      const int replies_missing = bridge.repliesOutstanding();
      const CycleOutput out = bridge.sense(bridge_clock.now());
      ++cycles_since_status;
      const std::int64_t utime = cycleUtime();
      bool all_measured = true;
      for (const auto& leg : out.legs) all_measured = all_measured && leg.measured;
      if (all_measured) {
        published_at = clock.now();
        body_state_t body = toMessage(out.body, tick, utime, geometry.body.rest_height);
        body.lockstep = lockstep;
        bus.publish(channels.bodyState(), body);
        for (LegId leg : kAllLegs)
          bus.publish(channels.legSensor(leg), toMessage(leg, out.legs[static_cast<std::size_t>(index(leg))], tick, utime));
      }
      for (const auto& f : out.faults) {
        bus.publish(channels.fault(), toMessage(f, wallClockUtime(), kName));  // operator events: wall time
        if (f.active)
          spdlog::warn("fault {}: {}", f.code, f.reason);
        else
          spdlog::info("cleared {}: {}", f.code, f.reason);
      }
      // 3. The agents' answers to tick k, for at most command_wait: the commands go out as
      //    soon as they are all here, so a command acts on the state it answers, not one
      //    cycle later. A leg whose answer is late keeps its previous command.
      if (all_measured) {
        const TimePoint commands_due = clock.now() + command_wait;
        // In lockstep an agent that missed the previous tick altogether (dead, or not
        // started) is not waited for, or a killed agent would stretch every cycle to the
        // timeout; one that answers again is waited for again.
        std::array<bool, kLegCount> waited;
        for (std::size_t i = 0; i < kLegCount; ++i) waited[i] = !lockstep || answered_tick[i] >= tick - 1;
        auto all_answered = [&] {
          for (std::size_t i = 0; i < kLegCount; ++i)
            if (waited[i] && answered_tick[i] < tick) return false;
          return true;
        };
        for (TimePoint t = clock.now(); !all_answered() && t < commands_due; t = clock.now())
          bus.handle(std::max(std::chrono::milliseconds(1),
                              std::chrono::duration_cast<std::chrono::milliseconds>(commands_due - t)));
        if (!all_answered()) ++late_cycles;
        for (std::size_t i = 0; i < kLegCount; ++i)
          if (answered_tick[i] < tick) ++late_by_leg[i];
        if (spdlog::should_log(spdlog::level::debug)) {
          std::string line;
          for (LegId leg : kAllLegs) {
            const auto i = static_cast<std::size_t>(index(leg));
            line += std::string(" ") + std::string(name(leg)) + "[" + answers_seen[i] + " ]";
            answers_seen[i].clear();
          }
          spdlog::debug("tick {} answers (tick@ms after publishing):{}; replies missing {}; L1 {:.4f} {:.4f} {:.4f} body x {:.4f}",
                        tick, line, replies_missing, out.legs[0].angle[0], out.legs[0].angle[1], out.legs[0].angle[2],
                        out.body.pose.translation.x());
        }
        ++tick;
      }
      bus.handle(std::chrono::milliseconds(0));  // an e-stop that came meanwhile goes before the commands
      // 4. The commands.
      bridge.actuate(bridge_clock.now());
      if (now >= next_status) {
        process_status_t status{};
        status.utime = wallClockUtime();
        status.source = kName;
        status.state = statusState(bridge);
        status.tick = tick - 1;
        status.rate_hz = static_cast<double>(cycles_since_status) / seconds(now - (next_status - std::chrono::seconds(1)));
        status.messages_received = static_cast<int64_t>(received);
        status.messages_dropped = static_cast<int64_t>(bus.drops().total() + bridge.counters().rejected_commands);
        status.controller_state = -1;
        std::string by_leg;
        for (LegId leg : kAllLegs)
          by_leg += std::string(by_leg.empty() ? "" : " ") + std::string(name(leg)) + " " +
                    std::to_string(late_by_leg[static_cast<std::size_t>(index(leg))]);
        status.detail = bridge.summary() + ", cycles without every answer " + std::to_string(late_cycles) + " of " +
                        std::to_string(tick) + " (" + by_leg + ")";
        bus.publish(channels.status(kName), status);
        spdlog::info("{:.0f} Hz, tick {}, {}", status.rate_hz, status.tick, status.detail);
        next_status += std::chrono::seconds(1);
        cycles_since_status = 0;
      }
    }
    if (bridge.state() == LifecycleState::Active)
      spdlog::info("stopping: {}", bridge.transition(LifecycleTransition::Deactivate, bridge_clock.now()).message);
    return 0;
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
}
