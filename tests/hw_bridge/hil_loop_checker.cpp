// The checks of the full-loop hardware-in-the-loop test (uml_loop_init.sh): the six real
// leg agents and the body supervisor walk the kinematic world through hw_bridge and CAN
// (sim_kinematic --io can). This program only watches, activates, kills and stops:
//   activate the bridge (repeated until its first BODY_STATE: t = 0);
//   walk --walk seconds: distance and no fall from the simulator's SIM_GROUND_TRUTH;
//     one command frame per motor per bridge cycle on the wire;
//   kill the agent --kill-pid (leg --kill-leg): its leg holds (606), then goes passive
//     (607), then its motors get nothing but exit frames;
//   emergency stop: every motor leaves motor mode within one bridge cycle (frames on the
//     wire), and the world's body stops moving.
// Prints "HIL_CHECK <name> PASS|FAIL <detail>" per check and "HIL_RESULT PASS|FAIL".
#include <signal.h>

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <optional>
#include <set>

#include "hil_checks.hpp"
#include "walknet/actuator/mit_motor_codec.hpp"
#include "walknet/hw_bridge/hardware_bridge.hpp"
#include "walknet/message_bus/lcm_bus.hpp"
#include "walknet/message_bus/status_state.hpp"
#include "walknet/program/process_options.hpp"

using namespace walknet;
using walknet::hil::Checks;

namespace {

struct TruthSample {
  double t;  // scenario seconds
  double x, y;
  bool fallen;
};

std::string num(double x, int digits = 3) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", digits, x);
  return b;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"hil_loop_checker: checks of the full hardware-in-the-loop walk (agents -> hw_bridge -> CAN -> world)"};
  std::string url, prefix;
  std::string joint_map_file = std::string(WALKNET_SOURCE_DIR) + "/config/hardware/joint_map.yaml";
  double walk = 12.0, min_distance = 1.0;
  int kill_pid = 0;
  std::string kill_leg_name = "R3";
  app.add_option("--lcm-url", url, "LCM URL")->required();
  BusOptions key;
  addKeyOption(app, key);
  app.add_option("--prefix", prefix, "channel prefix");
  app.add_option("--joint-map", joint_map_file, "joint map of the bridge and the simulator");
  app.add_option("--walk", walk, "seconds to walk before the checks [s]")->capture_default_str();
  app.add_option("--min-distance", min_distance, "ground-truth distance the walk must cover [m]")->capture_default_str();
  app.add_option("--kill-pid", kill_pid, "pid of the leg agent to kill after the walk")->required();
  app.add_option("--kill-leg", kill_leg_name, "its leg")->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  installStopHandlers();
  const auto kill_leg = parseLeg(kill_leg_name);
  if (!kill_leg) {
    std::fprintf(stderr, "unknown leg %s\n", kill_leg_name.c_str());
    return 2;
  }

  const JointMap map = loadJointMap(joint_map_file);
  const MitMotorCodec codec(map.host_id);
  LcmBus bus(url);
  applyKey(bus, key);
  const Channels channels(prefix);
  SteadyClock clock;
  hil::CanWatch watch(map);
  std::optional<TimePoint> start;
  auto elapsed = [&] { return start ? seconds(clock.now() - *start) : 0.0; };

  // The robot's time: the bridge's BODY_STATE utime since its first (the wall clock, or
  // with hw_bridge --lockstep one period per cycle).
  double robot_time = 0.0;
  std::optional<std::int64_t> first_body_utime;
  std::vector<TruthSample> truth;
  std::vector<Subscription> subs;
  subs.push_back(bus.subscribe<body_state_t>(channels.simGroundTruth(), [&](const body_state_t& b) {
    truth.push_back({start ? robot_time : 0.0, b.position[0], b.position[1], b.fallen != 0});
  }));
  std::vector<std::int64_t> body_ticks, body_utimes;  // body_utimes: when they came (wall us)
  double odometry_x0 = 0.0, odometry_x = 0.0;
  subs.push_back(bus.subscribe<body_state_t>(channels.bodyState(), [&](const body_state_t& b) {
    if (!start) {
      start = clock.now();
      odometry_x0 = b.position[0];
      first_body_utime = b.utime;
      std::printf("HIL_ACTIVE\n");
      std::fflush(stdout);
    }
    odometry_x = b.position[0];
    robot_time = (b.utime - *first_body_utime) * 1e-6;
    body_ticks.push_back(b.tick);
    body_utimes.push_back(wallClockUtime());
  }));
  // Activation waits until the six agents say they are ready (state 1: they heard the
  // supervisor), so that they answer the bridge's first sensor states within its
  // command timeout, as an operator would enable the motors.
  std::set<std::string> ready_agents;
  subs.push_back(bus.subscribe<process_status_t>(channels.anyStatus(), [&](const process_status_t& st) {
    const auto state = statusStateFrom(st.state);
    if (st.source.rfind("leg_agent_", 0) == 0 && state && readyOrRunning(*state)) ready_agents.insert(st.source);
  }));
  std::vector<fault_t> faults;
  subs.push_back(bus.subscribe<fault_t>(channels.fault(), [&](const fault_t& f) {
    faults.push_back(f);
    std::printf("hil_loop_checker: %.2f s fault %d leg %d active %d: %s\n", elapsed(), f.code, f.leg, f.active,
                f.reason.c_str());
    std::fflush(stdout);
  }));
  // The first active fault `code` for `leg` raised after `since` (wall us).
  auto faultFor = [&](int code, int leg, std::int64_t since = 0) -> const fault_t* {
    for (const auto& f : faults)
      if (f.code == code && f.leg == leg && f.active && f.utime >= since) return &f;
    return nullptr;
  };

  Checks checks;
  const int killed = index(*kill_leg);
  TimePoint last_activate{};
  const TimePoint launched = clock.now();
  bool walk_checked = false, agent_killed = false;
  double killed_at = 0.0;
  std::int64_t killed_utime = 0;
  std::vector<std::int64_t> estop_requests;
  double estop_confirmed_at = -1.0;
  std::size_t truth_at_estop = 0;
  enum class Phase { Activating, Walking, Killed, Stopping, Done } phase = Phase::Activating;
  while (!stopRequested() && phase != Phase::Done) {
    // Coarse on purpose: in the VM every wake-up of every process costs the agents time,
    // and nothing here is timed by this loop (the e-stop is judged on the wire).
    bus.handle(std::chrono::milliseconds(20));
    watch.read();
    const double t = elapsed();
    if (!start && seconds(clock.now() - launched) > 30.0) {
      checks.check("bridge_active", false,
                   "no BODY_STATE from hw_bridge 30 s after start; " + std::to_string(ready_agents.size()) +
                       " leg agents ready");
      break;
    }
    if (phase == Phase::Activating) {
      if (start) {
        phase = Phase::Walking;
      } else if (ready_agents.size() == static_cast<std::size_t>(kLegCount) &&
                 clock.now() - last_activate > std::chrono::milliseconds(500)) {
        lifecycle_command_t lc{};
        lc.utime = wallClockUtime();
        lc.target = "hw_bridge";
        lc.transition = 1;
        lc.reason = "hil loop test";
        bus.publish(channels.lifecycleCommand(), lc);
        last_activate = clock.now();
      }
      continue;
    }
    // --walk seconds of the robot's time (a stuck bridge: four times that of the wall clock).
    if (phase == Phase::Walking && (robot_time >= walk || t >= 4 * walk) && !walk_checked) {
      walk_checked = true;
      // Ground truth from the world: how far the body went, whether it ever fell.
      const TruthSample* first = nullptr;
      bool fell = false;
      for (const auto& s : truth) {
        if (s.t <= 0.0) continue;
        if (!first) first = &s;
        fell = fell || s.fallen;
      }
      const double distance = first ? std::hypot(truth.back().x - first->x, truth.back().y - first->y) : 0.0;
      const double span = first ? truth.back().t - first->t : 0.0;
      checks.check("walks_through_the_bridge", distance >= min_distance,
                   "ground truth: " + num(distance) + " m in " + num(span, 1) + " s (" +
                       num(span > 0 ? distance / span : 0.0) + " m/s; at least " + num(min_distance) +
                       " m); bridge odometry: " + num(odometry_x - odometry_x0) + " m along x; " + num(t, 1) +
                       " s of the wall clock");
      checks.check("no_fall", first != nullptr && !fell, fell ? "the world reports a fall" : std::to_string(truth.size()) +
                                                                                         " ground-truth states, none fallen");
      // Two command frames per motor and bridge cycle (the state request, then the
      // agents' command) over the last 3 s of the walk, counted against the bridge's
      // numbered ticks.
      const std::int64_t now_us = wallClockUtime();
      std::int64_t first_tick = -1, last_tick = -1, from_us = 0, to_us = 0;
      for (std::size_t i = 0; i < body_ticks.size(); ++i) {
        if (body_utimes[i] < now_us - 3000000) continue;
        if (first_tick < 0) {
          first_tick = body_ticks[i];
          from_us = body_utimes[i];
        }
        last_tick = body_ticks[i];
        to_us = body_utimes[i];
      }
      std::map<std::string, int> frames_per_bus;
      for (const auto& f : watch.seen)
        if (hil::isCommandToMotor(f, map, codec) && f.frame.timestamp_us > from_us && f.frame.timestamp_us <= to_us)
          ++frames_per_bus[f.bus];
      const std::int64_t cycles = last_tick - first_tick;
      bool rate_ok = cycles >= 10;
      std::string detail;
      for (const auto& name : map.buses()) {
        const int frames = frames_per_bus[name];
        const std::int64_t expected = 2 * 6 * cycles;
        // Kernel receive times against the bridge's stamps: a margin of a quarter, which
        // still catches a bridge that sends only one of the two frames or four per cycle.
        rate_ok = rate_ok && std::abs(frames - expected) <= std::max<std::int64_t>(12, expected / 4);
        detail += name + " " + std::to_string(frames) + " ";
      }
      checks.check("two_frames_per_motor_per_cycle", rate_ok,
                   detail + "command frames in " + std::to_string(cycles) + " bridge cycles (" +
                       num(cycles * 1e6 / std::max<std::int64_t>(1, to_us - from_us), 1) + " Hz)");
      killed_utime = wallClockUtime();
      ::kill(kill_pid, SIGKILL);
      agent_killed = true;
      killed_at = t;
      std::printf("hil_loop_checker: killed the %s agent (pid %d) at %.2f s\n", kill_leg_name.c_str(), kill_pid, t);
      std::fflush(stdout);
      phase = Phase::Killed;
    }
    if (phase == Phase::Killed) {
      const fault_t* passive = faultFor(bridge_fault::kCommandStalePassive, killed, killed_utime);
      // After the passive fault, give the wire 0.5 s to show that nothing but exits follow.
      if ((passive && t > killed_at + 0.5 && wallClockUtime() > passive->utime + 500000) || t > killed_at + 20.0)
        phase = Phase::Stopping;
    }
    if (phase == Phase::Stopping) {
      const bool confirmed = faultFor(bridge_fault::kEmergencyStop, -1) != nullptr;
      if (confirmed && estop_confirmed_at < 0) {
        estop_confirmed_at = t;
        truth_at_estop = truth.size();
      }
      // Like an e-stop button, the request repeats (10 Hz) while not confirmed.
      if (!confirmed && (estop_requests.empty() || wallClockUtime() - estop_requests.back() > 100000)) {
        emergency_stop_t e{};
        e.utime = wallClockUtime();
        estop_requests.push_back(e.utime);
        e.source = "hil_loop_checker";
        e.engaged = true;
        e.reason = hil::estopReason(estop_requests.size());
        bus.publish(channels.emergencyStop(), e);
      }
      // 2.5 s of the world stepping on its clock (a lockstep world does so only out of
      // motor mode).
      if (estop_confirmed_at >= 0 && t > estop_confirmed_at + 2.5) phase = Phase::Done;
      if (!estop_requests.empty() && t > killed_at + 30.0) phase = Phase::Done;
    }
  }
  watch.read();
  if (!agent_killed) {
    std::printf("HIL_RESULT FAIL\n");
    return 1;
  }

  // Every leg was commanded until the kill: no stale-command fault before it.
  int stale_before = 0;
  for (const auto& f : faults)
    stale_before += f.code == bridge_fault::kCommandStaleHold && f.active && f.utime < killed_utime ? 1 : 0;
  checks.check("legs_commanded_while_walking", stale_before == 0,
               std::to_string(stale_before) + " stale-command faults (606) before the kill");
  const fault_t* hold = faultFor(bridge_fault::kCommandStaleHold, killed, killed_utime);
  const fault_t* passive = faultFor(bridge_fault::kCommandStalePassive, killed, killed_utime);
  checks.check("killed_agent_holds", hold != nullptr, hold ? hold->reason : "no fault 606 for " + kill_leg_name);
  checks.check("killed_agent_goes_passive", passive != nullptr && hold != nullptr && passive->utime > hold->utime,
               passive ? passive->reason : "no fault 607 for " + kill_leg_name);
  int commands_after = 0;
  if (passive)
    for (const auto& f : watch.seen) {
      if (!hil::isCommandToMotor(f, map, codec) || f.frame.timestamp_us <= passive->utime) continue;
      for (int j = 0; j < kJointsPerLeg; ++j) {
        const JointConfig& c = map.joint(*kill_leg, j);
        commands_after += (f.bus == c.bus && static_cast<int>(f.frame.id) == c.motor_id) ? 1 : 0;
      }
    }
  checks.check("passive_leg_gets_no_commands", passive != nullptr && commands_after == 0,
               std::to_string(commands_after) + " commands to the " + kill_leg_name + " motors after it went passive");

  const fault_t* estop = faultFor(bridge_fault::kEmergencyStop, -1);
  checks.check("estop_fault_published", estop != nullptr, estop ? estop->reason : "no fault 608");
  const std::int64_t acted_on = estop ? hil::estopRequestActedOn(estop->reason, estop_requests) : 0;
  std::printf("hil_loop_checker: %zu CAN frames seen; %zu e-stop requests, the bridge acted on the one at %lld us\n",
              watch.seen.size(), estop_requests.size(), static_cast<long long>(acted_on));
  hil::checkEmergencyStopOnWire(checks, watch.seen, map, codec, acted_on);
  // On the motor side: with every motor out of motor mode the world does not move.
  double drift = -1.0;
  if (estop_confirmed_at >= 0 && truth.size() > truth_at_estop + 5) {
    const TruthSample& a = truth[truth_at_estop];
    const TruthSample& b = truth.back();
    drift = std::hypot(b.x - a.x, b.y - a.y);
  }
  checks.check("world_stops_after_estop", drift >= 0.0 && drift < 1e-6,
               drift < 0 ? "too few ground-truth states after the e-stop"
                         : "body moved " + num(drift * 1e3, 4) + " mm over the last " +
                               std::to_string(truth.size() - truth_at_estop) + " world steps");
  std::printf("HIL_RESULT %s\n", checks.all_ok ? "PASS" : "FAIL");
  return checks.all_ok ? 0 : 1;
}
