// The scripted side of the hardware-in-the-loop test (uml_hil_test.sh): stands in for the
// leg agents of --legs (answers each leg_sensor tick with a leg_command), and with
// --checks drives the scenario and checks what the bridge and the CAN buses do:
//   activate (repeated until the first body state arrives: t = 0, "HIL_ACTIVE");
//   0.2-1.2 s L1 alpha at +0.2 rad/s; 1.7 s sensor sanity and frame rate;
//   2 s: SIGTERM to the process of --kill (the agent of L3): L3 holds, then goes passive;
//   (the emulator fails R2.alpha with an error code 3 s after activation) a fault for R2;
//   4.5 s emergency stop: every motor gets "exit motor mode" within one cycle.
// Prints "HIL_CHECK <name> PASS|FAIL <detail>" per check and "HIL_RESULT PASS|FAIL".
#include <CLI/CLI.hpp>
#include <csignal>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <thread>

#include "walknet/actuator/mit_motor_codec.hpp"
#include "walknet/actuator/socket_can_bus.hpp"
#include "walknet/hw_bridge/hardware_bridge.hpp"
#include "walknet/message_bus/lcm_bus.hpp"
#include "walknet/program/process_options.hpp"
#include "hil_checks.hpp"

using namespace walknet;
using walknet::hil::Checks;


int main(int argc, char** argv) {
  CLI::App app{"hil_driver: scripted leg agents and checks for the hardware-in-the-loop test"};
  std::string url;
  std::string prefix;
  std::vector<std::string> legs_text;
  std::string joint_map_file = std::string(WALKNET_SOURCE_DIR) + "/config/hardware/joint_map.yaml";
  bool checks_enabled = false;
  double duration = 5.0;
  int kill_pid = 0;

  app.add_option("--lcm-url", url, "LCM URL")->required();
  BusOptions key;
  addKeyOption(app, key);
  app.add_option("--prefix", prefix, "channel prefix");
  app.add_option("--legs", legs_text, "legs to command (L1 ... R3)")->delimiter(',')->required();
  app.add_option("--joint-map", joint_map_file, "joint map of the bridge");
  app.add_flag("--checks", checks_enabled, "drive the scenario and check it");
  app.add_option("--duration", duration, "seconds to run [s]");
  // Killed from here, on the scenario's clock: a shell's sleep in the VM can come a second
  // or more late, and the checks of the stale commands need the time after the kill.
  app.add_option("--kill", kill_pid, "with --checks: process (another leg's agent) to stop with SIGTERM at 2 s");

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
  applyKey(bus, key);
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
    // A plain agent hears only its own legs: in the VM every process woken costs the
    // bridge's cycle time (the kernel filter passes only subscribed channels).
    if (!mine && !checks_enabled) continue;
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
  if (checks_enabled) subs.push_back(bus.subscribe<body_state_t>(channels.bodyState(), [&](const body_state_t& b) {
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
  std::unique_ptr<hil::CanWatch> watch;
  if (checks_enabled) watch = std::make_unique<hil::CanWatch>(map);
  const std::vector<hil::SeenFrame> nothing_seen;
  const std::vector<hil::SeenFrame>& seen = watch ? watch->seen : nothing_seen;
  auto readCan = [&] {
    if (watch) watch->read();
  };

  Checks checks;
  bool sanity_done = false, estop_sent = false;
  double killed_at = 1e9;  // scenario time of the kill: none yet
  TimePoint last_activate{};
  const TimePoint launched = clock.now();
  // Publication times of the numbered e-stop requests; the bridge's fault 608 names the one it acted on.
  std::vector<std::int64_t> estop_requests;
  std::int64_t last_estop_utime = 0;
  double angle_before = 0.0;
  while (!stopRequested() && elapsed() < duration && seconds(clock.now() - launched) < duration + 20) {
    // Woken by every message; the CAN watch's 8 MiB socket buffers keep the frames
    // between two reads, which carry the kernel's receive times.
    bus.handle(std::chrono::milliseconds(checks_enabled ? 10 : 100));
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
    if (kill_pid > 0 && t > 2.0) {
      ::kill(kill_pid, SIGTERM);
      killed_at = t;
      std::printf("hil: killed the agent (process %d) at %.2f s\n", kill_pid, t);
      kill_pid = 0;
    }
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
      // Two frames to can0 id 1 (L1.alpha) per bridge cycle since the first body state (the
      // state request and the command); the cycles are counted by the numbered ticks, so a
      // dropped message does not matter. Not over the last second alone: a starved VM may
      // make fewer than ten cycles in one.
      const std::int64_t first_tick = body_ticks.front(), last_tick = body_ticks.back();
      const std::int64_t from_us = body_utimes.front(), to_us = body_utimes.back();
      int frames = 0;
      for (const auto& seen_frame : seen)
        if (seen_frame.bus == "can0" && seen_frame.frame.id == 1 && !codec.decodeSpecial(seen_frame.frame) &&
            seen_frame.frame.timestamp_us > from_us && seen_frame.frame.timestamp_us <= to_us)
          ++frames;
      const std::int64_t cycles = last_tick - first_tick;
      // The frames carry kernel receive times, the body states the bridge's wall clock; in
      // user-mode Linux the two drift apart under load, hence the 25 % margin (a bridge that
      // sent one frame per cycle, or four, is still caught).
      checks.check("frame_rate", cycles >= 10 && std::abs(frames - 2 * cycles) <= std::max<std::int64_t>(4, cycles / 2),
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
      estop_requests.push_back(last_estop_utime);
      e.utime = last_estop_utime;
      e.source = "hil_driver";
      e.engaged = true;
      e.reason = hil::estopReason(estop_requests.size());
      bus.publish(channels.emergencyStop(), e);
      estop_sent = true;
    }
  }
  if (!checks_enabled) return 0;
  readCan();

  // The first active fault `code` of `leg` raised at or after `after` s of the scenario.
  auto faultFor = [&](int code, int leg, double after = 0.0) -> const fault_t* {
    for (std::size_t i = 0; i < faults.size(); ++i)
      if (faults[i].code == code && faults[i].leg == leg && faults[i].active && fault_times[i] >= after) return &faults[i];
    return nullptr;
  };
  const int l3 = index(LegId::L3), r2 = index(LegId::R2);
  // Those of the kill: a starved VM can make an agent late for 0.3 s before it.
  const fault_t* hold = faultFor(bridge_fault::kCommandStaleHold, l3, killed_at);
  const fault_t* passive = faultFor(bridge_fault::kCommandStalePassive, l3, killed_at);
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

  const fault_t* estop = faultFor(bridge_fault::kEmergencyStop, -1);
  const std::int64_t acted_on = estop ? hil::estopRequestActedOn(estop->reason, estop_requests) : 0;
  std::printf("hil_driver: %zu CAN frames seen; %zu e-stop requests, the bridge acted on the one at %lld us\n", seen.size(),
              estop_requests.size(), static_cast<long long>(acted_on));
  hil::checkEmergencyStopOnWire(checks, seen, map, codec, acted_on);
  checks.check("estop_fault_published", estop != nullptr, estop ? estop->reason : "no fault 608");
  std::printf("HIL_RESULT %s\n", checks.all_ok ? "PASS" : "FAIL");
  return checks.all_ok ? 0 : 1;
}
