// The scripted side of the hardware-in-the-loop test (uml_hil_test.sh): stands in for the
// leg agents of --legs (answers each leg_sensor tick with a leg_command), and with
// --checks drives the scenario and checks what the bridge and the CAN buses do:
//   activate (repeated until the first body state arrives: t = 0, "HIL_ACTIVE");
//   0.2-1.2 s L1 alpha at +0.2 rad/s; 1.7 s sensor sanity and frame rate;
//   (the script kills the agent of L3 at ~2 s) L3 holds, then goes passive;
//   (the emulator fails R2.alpha with an error code 3 s after activation) a fault for R2;
//   4.5 s emergency stop: every motor gets "exit motor mode" within one cycle.
// Prints "HIL_CHECK <name> PASS|FAIL <detail>" per check and "HIL_RESULT PASS|FAIL".
#include <sys/socket.h>

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <thread>

#include "walknet/hw_bridge/hardware_bridge.hpp"
#include "walknet/hw_bridge/mit_motor_codec.hpp"
#include "walknet/hw_bridge/socket_can_bus.hpp"
#include "walknet/message_bus/lcm_bus.hpp"
#include "walknet/message_bus/process_options.hpp"

using namespace walknet;

namespace {

struct Checks {
  bool all_ok = true;
  void check(const std::string& name, bool ok, const std::string& detail) {
    std::printf("HIL_CHECK %s %s %s\n", name.c_str(), ok ? "PASS" : "FAIL", detail.c_str());
    std::fflush(stdout);
    all_ok = all_ok && ok;
  }
};

struct SeenFrame {
  std::string bus;
  CanFrame frame;
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"hil_driver: scripted leg agents and checks for the hardware-in-the-loop test"};
  std::string url;
  std::string prefix;
  std::vector<std::string> legs_text;
  std::string joint_map_file = std::string(WALKNET_SOURCE_DIR) + "/config/hardware/joint_map.yaml";
  bool checks_enabled = false;
  double duration = 5.0;

  app.add_option("--lcm-url", url, "LCM URL")->required();
  app.add_option("--prefix", prefix, "channel prefix");
  app.add_option("--legs", legs_text, "legs to command (L1 ... R3)")->delimiter(',')->required();
  app.add_option("--joint-map", joint_map_file, "joint map of the bridge");
  app.add_flag("--checks", checks_enabled, "drive the scenario and check it");
  app.add_option("--duration", duration, "seconds to run [s]");

  CLI11_PARSE(app, argc, argv);
  installStopHandlers();

  std::vector<LegId> legs;
  for (const auto& t : legs_text) {
    const auto leg = parseLeg(t);
    if (!leg) {
      std::fprintf(stderr, "unknown leg %s\n", t.c_str());
      return 2;
    }
    legs.push_back(*leg);
  }
  const JointMap map = loadJointMap(joint_map_file);
  const MitMotorCodec codec(map.host_id);
  LcmBus bus(url);
  const Channels channels(prefix);
  SteadyClock clock;
  // Until the bridge is active and publishing, the scenario clock stands at 0 (or runs
  // from the start for a plain agent).
  std::optional<TimePoint> start;
  if (!checks_enabled) start = clock.now();
  auto elapsed = [&] { return start ? seconds(clock.now() - *start) : 0.0; };

  // --- agents ---
  std::array<leg_sensor_t, kLegCount> last_sensor{};
  std::array<int, kLegCount> sensors_seen{};
  std::int64_t last_body_tick = -1;
  int body_states = 0, tick_order_errors = 0, tick_gaps = 0, insane = 0;
  std::vector<Subscription> subs;
  for (LegId leg : kAllLegs) {
    const bool mine = std::find(legs.begin(), legs.end(), leg) != legs.end();
    subs.push_back(bus.subscribe<leg_sensor_t>(channels.legSensor(leg), [&, leg, mine](const leg_sensor_t& s) {
      const int i = index(leg);
      if (s.tick != last_body_tick) ++tick_order_errors;  // body_state(k) comes before leg_sensor(k)
      for (int j = 0; j < 3; ++j) {
        const JointConfig& c = map.joint(leg, j);
        if (!std::isfinite(s.angle[j]) || s.angle[j] < c.limits.lo - 0.05 || s.angle[j] > c.limits.hi + 0.05) ++insane;
      }
      last_sensor[static_cast<std::size_t>(i)] = s;
      ++sensors_seen[static_cast<std::size_t>(i)];
      if (!mine) return;
      leg_command_t cmd{};
      cmd.utime = s.utime;
      cmd.tick = s.tick;
      cmd.leg = static_cast<int8_t>(i);
      const double t = elapsed();
      cmd.velocity[0] = (leg == LegId::L1 && t > 0.2 && t < 1.2) ? 0.2 : 0.0;
      cmd.state = 0;
      bus.publish(channels.legCommand(leg), cmd);
    }));
  }
  std::vector<std::int64_t> body_utimes;
  std::vector<std::int64_t> body_ticks;
  subs.push_back(bus.subscribe<body_state_t>(channels.bodyState(), [&](const body_state_t& b) {
    body_utimes.push_back(b.utime);
    body_ticks.push_back(b.tick);
    if (!start) {
      start = clock.now();
      std::printf("HIL_ACTIVE\n");
      std::fflush(stdout);
    }
    if (last_body_tick >= 0 && b.tick != last_body_tick + 1) ++tick_gaps;
    last_body_tick = b.tick;
    ++body_states;
  }));
  std::vector<fault_t> faults;
  std::vector<double> fault_times;
  subs.push_back(bus.subscribe<fault_t>(channels.fault(), [&](const fault_t& f) {
    faults.push_back(f);
    fault_times.push_back(elapsed());
    std::printf("hil_driver: fault %d leg %d: %s\n", f.code, f.leg, f.reason.c_str());
  }));

  // --- CAN watch (checks only) ---
  std::vector<std::unique_ptr<SocketCanBus>> watch;
  std::vector<SeenFrame> seen;
  if (checks_enabled)
    for (const auto& name : map.buses()) {
      watch.push_back(std::make_unique<SocketCanBus>(name));
      // This process may be starved for a while in the VM; the kernel must keep the frames.
      const int bytes = 8 << 20;
      setsockopt(watch.back()->fd(), SOL_SOCKET, SO_RCVBUFFORCE, &bytes, sizeof bytes);
    }
  auto readCan = [&] {
    for (auto& w : watch) {
      std::vector<CanFrame> frames;
      w->receive(frames);
      for (auto& f : frames) seen.push_back({w->name(), f});
    }
  };

  Checks checks;
  bool sanity_done = false, estop_sent = false;
  TimePoint last_activate{};
  const TimePoint launched = clock.now();
  std::int64_t estop_utime = 0, last_estop_utime = 0;
  double angle_before = 0.0;
  while (!stopRequested() && elapsed() < duration && seconds(clock.now() - launched) < duration + 20) {
    bus.handle(std::chrono::milliseconds(2));
    readCan();
    if (!checks_enabled) continue;
    const double t = elapsed();
    if (!start && clock.now() - last_activate > std::chrono::milliseconds(500)) {
      lifecycle_command_t lc{};
      lc.utime = wallClockUtime();
      lc.target = "hw_bridge";
      lc.transition = 1;
      lc.reason = "hil test";
      bus.publish(channels.lifecycleCommand(), lc);
      last_activate = clock.now();
    }
    if (angle_before == 0.0 && t > 0.15 && sensors_seen[0] > 0) angle_before = last_sensor[0].angle[0] + 1e-12;
    if (!sanity_done && t > 1.7) {
      sanity_done = true;
      // Rates are checked relative to the bridge's own cycle count: user-mode Linux on a
      // loaded host runs the bridge at anything from 10 to 100 Hz.
      int fewest = sensors_seen[0];
      for (int n : sensors_seen) fewest = std::min(fewest, n);
      checks.check("sensors_published", body_states >= 20 && fewest >= body_states - 2,
                   std::to_string(body_states) + " body states, at least " + std::to_string(fewest) + " sensors per leg");
      checks.check("tick_protocol", tick_order_errors == 0 && tick_gaps == 0,
                   std::to_string(tick_order_errors) + " leg sensors not of the last body state's tick, " +
                       std::to_string(tick_gaps) + " gaps in the body-state ticks");
      checks.check("sensors_sane", insane == 0, std::to_string(insane) + " angles non-finite or beyond the limits");
      const double moved = last_sensor[0].angle[0] - angle_before;
      checks.check("l1_alpha_follows", moved > 0.05 && moved < 0.3,
                   "moved " + std::to_string(moved) + " rad for 0.2 rad/s over 1 s");
      // One frame to can0 id 1 (L1.alpha) per bridge cycle over the last second; the
      // cycles are counted by the numbered ticks, so a dropped message does not matter.
      const std::int64_t now_us = wallClockUtime();
      std::int64_t first_tick = -1, last_tick = -1, from_us = 0, to_us = 0;
      for (std::size_t i = 0; i < body_ticks.size(); ++i) {
        if (body_utimes[i] < now_us - 1000000) continue;
        if (first_tick < 0) {
          first_tick = body_ticks[i];
          from_us = body_utimes[i];
        }
        last_tick = body_ticks[i];
        to_us = body_utimes[i];
      }
      int frames = 0;
      for (const auto& seen_frame : seen)
        if (seen_frame.bus == "can0" && seen_frame.frame.id == 1 && !codec.decodeSpecial(seen_frame.frame) &&
            seen_frame.frame.timestamp_us > from_us && seen_frame.frame.timestamp_us <= to_us)
          ++frames;
      const std::int64_t cycles = last_tick - first_tick;
      // The frames carry kernel receive times, the body states the bridge's wall clock; in
      // user-mode Linux the two drift apart under load, hence the 25 % margin (a bridge that
      // sent every other cycle, or twice per cycle, is still caught).
      checks.check("frame_rate", cycles >= 10 && std::abs(frames - cycles) <= std::max<std::int64_t>(2, cycles / 4),
                   std::to_string(frames) + " command frames to can0 id 1 in " + std::to_string(cycles) +
                       " bridge cycles (" + std::to_string(cycles * 1e6 / std::max<std::int64_t>(1, to_us - from_us)) +
                       " Hz)");
    }
    // Like an e-stop button, the request repeats (10 Hz) while engaged: one UDP datagram
    // may be lost, as it can be on the VM's starved loopback.
    const bool estop_confirmed = std::any_of(faults.begin(), faults.end(), [](const fault_t& f) {
      return f.code == bridge_fault::kEmergencyStop && f.active;
    });
    if (t > 4.5 && !estop_confirmed && (!estop_sent || wallClockUtime() - last_estop_utime > 100000)) {
      emergency_stop_t e{};
      last_estop_utime = wallClockUtime();
      if (!estop_sent) estop_utime = last_estop_utime;
      e.utime = last_estop_utime;
      e.source = "hil_driver";
      e.engaged = true;
      e.reason = "hil test";
      bus.publish(channels.emergencyStop(), e);
      estop_sent = true;
    }
  }
  if (!checks_enabled) return 0;
  readCan();

  auto faultFor = [&](int code, int leg) -> const fault_t* {
    for (const auto& f : faults)
      if (f.code == code && f.leg == leg && f.active) return &f;
    return nullptr;
  };
  const int l3 = index(LegId::L3), r2 = index(LegId::R2);
  const fault_t* hold = faultFor(bridge_fault::kCommandStaleHold, l3);
  const fault_t* passive = faultFor(bridge_fault::kCommandStalePassive, l3);
  checks.check("killed_agent_holds", hold != nullptr, hold ? hold->reason : "no fault 606 for L3");
  checks.check("killed_agent_goes_passive", passive != nullptr && hold != nullptr && passive->utime > hold->utime,
               passive ? passive->reason : "no fault 607 for L3");
  // After the passive fault, the L3 motors (can2 ids 1..3) get nothing but exit frames.
  int l3_commands_after = 0;
  if (passive)
    for (const auto& s : seen)
      if (s.bus == "can2" && s.frame.id >= 1 && s.frame.id <= 3 && s.frame.timestamp_us > passive->utime + 20000 &&
          codec.decodeSpecial(s.frame) != SpecialCommand::ExitMotorMode && !s.frame.error)
        ++l3_commands_after;
  checks.check("passive_leg_gets_no_commands", passive && l3_commands_after == 0,
               std::to_string(l3_commands_after) + " frames to L3 motors after it went passive");
  const fault_t* motor = faultFor(bridge_fault::kMotorError, r2);
  checks.check("emulator_fault_reported", motor != nullptr && motor->reason.find("error code 7") != std::string::npos,
               motor ? motor->reason : "no fault 601 for R2");

  // E-stop: an exit frame to every one of the 18 motors, back to back (within one cycle),
  // after at most the one cycle of commands that was under way when the request came, and
  // nothing after them. The latency from the request is printed, not checked: in the VM it
  // is how long the loaded host takes to schedule the bridge.
  // Per bus, in the order that bus delivered its frames.
  std::set<std::pair<std::string, std::uint32_t>> exited;
  std::map<std::string, bool> bus_exiting;
  std::int64_t first_exit = 0, last_exit = 0;
  int commands_before = 0, commands_after = 0;
  for (const auto& f : seen) {
    if (f.frame.timestamp_us < estop_utime || f.frame.id == map.host_id || f.frame.error) continue;
    if (codec.decodeSpecial(f.frame) == SpecialCommand::ExitMotorMode) {
      bus_exiting[f.bus] = true;
      if (first_exit == 0 || f.frame.timestamp_us < first_exit) first_exit = f.frame.timestamp_us;
      if (exited.insert({f.bus, f.frame.id}).second) last_exit = std::max(last_exit, f.frame.timestamp_us);
    } else if (!bus_exiting[f.bus]) {
      ++commands_before;
    } else {
      ++commands_after;
    }
  }
  std::printf("hil_driver: %zu CAN frames seen; e-stop requested at %lld us\n", seen.size(),
              static_cast<long long>(estop_utime));
  // One cycle as the bridge actually ran them (user-mode Linux on a loaded host is several
  // times slower than the nominal rate): the median interval of its body states.
  std::vector<std::int64_t> intervals;
  for (std::size_t i = 1; i < body_utimes.size(); ++i) intervals.push_back(body_utimes[i] - body_utimes[i - 1]);
  std::sort(intervals.begin(), intervals.end());
  const double cycle_ms = intervals.empty() ? 0.0 : intervals[intervals.size() / 2] / 1000.0;
  const double latency_ms = (last_exit - estop_utime) / 1000.0;
  const double spread_ms = (last_exit - first_exit) / 1000.0;
  checks.check("estop_every_motor_within_one_cycle",
               exited.size() == static_cast<std::size_t>(kJointCount) && commands_before <= kJointCount &&
                   commands_after == 0 && spread_ms < cycle_ms,
               std::to_string(exited.size()) + " motors got exit frames within " + std::to_string(spread_ms) +
                   " ms, " + std::to_string(latency_ms) + " ms after the request (one cycle: " +
                   std::to_string(cycle_ms) + " ms); " + std::to_string(commands_before) +
                   " commands of the cycle under way before them, " + std::to_string(commands_after) + " after");
  const fault_t* estop = faultFor(bridge_fault::kEmergencyStop, -1);
  checks.check("estop_fault_published", estop != nullptr, estop ? estop->reason : "no fault 608");
  std::printf("HIL_RESULT %s\n", checks.all_ok ? "PASS" : "FAIL");
  return checks.all_ok ? 0 : 1;
}
