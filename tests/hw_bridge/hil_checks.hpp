#pragma once
// Checks shared by the hardware-in-the-loop programs (hil_driver, hil_loop_checker): what
// the CAN buses carried, read by a watching socket per bus, judged by counting frames and
// cycles on the wire, not by wall-clock milliseconds, so that a loaded host (user-mode
// Linux on 2 busy cores) cannot make them fail.
#include <sys/socket.h>

#include <algorithm>
#include <cstdio>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "walknet/actuator/joint_map.hpp"
#include "walknet/actuator/motor_codec.hpp"
#include "walknet/actuator/socket_can_bus.hpp"

namespace walknet::hil {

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

// A socket on every bus of the map that keeps everything it sees, in each bus's order.
class CanWatch {
 public:
  explicit CanWatch(const JointMap& map) {
    for (const auto& name : map.buses()) {
      sockets_.push_back(std::make_unique<SocketCanBus>(name));
      // The frames to the motors only: the checks read commands, and the motors' replies
      // would double what this process reads in the VM.
      std::vector<CanFilter> to_motors;
      for (const JointConfig& j : map.joints)
        if (j.bus == name) to_motors.push_back({static_cast<std::uint32_t>(j.motor_id), 0x7FF});
      sockets_.back()->setFilters(to_motors);
      // This process may be starved for a while in the VM; the kernel must keep the frames.
      const int bytes = 8 << 20;
      setsockopt(sockets_.back()->fd(), SOL_SOCKET, SO_RCVBUFFORCE, &bytes, sizeof bytes);
    }
  }
  void read() {
    for (auto& s : sockets_) {
      frames_.clear();
      s->receive(frames_);
      for (auto& f : frames_) seen.push_back({s->name(), f});
    }
  }
  std::vector<SeenFrame> seen;

 private:
  std::vector<std::unique_ptr<SocketCanBus>> sockets_;
  std::vector<CanFrame> frames_;
};

// E-stop requests are numbered in their reason ("hil e-stop #3"); the bridge's fault 608
// quotes the reason of the request it acted on. One UDP datagram may be lost, which is why
// the request repeats, so the stop is timed from the request that arrived.
inline std::string estopReason(std::size_t number) { return "hil e-stop #" + std::to_string(number) + ";"; }
inline std::int64_t estopRequestActedOn(const std::string& fault_reason, const std::vector<std::int64_t>& request_utimes) {
  for (std::size_t n = request_utimes.size(); n >= 1; --n)
    if (fault_reason.find(estopReason(n)) != std::string::npos) return request_utimes[n - 1];
  return request_utimes.empty() ? 0 : request_utimes.front();
}

inline bool isCommandToMotor(const SeenFrame& f, const JointMap& map, const MotorCodec& codec) {
  return !f.frame.error && f.frame.id != map.host_id && codec.commandMotorId(f.frame) && !codec.decodeSpecial(f.frame);
}

// The emergency stop on the wire, from the request the bridge acted on (`request_utime`,
// wall clock, the same clock as the kernel's receive times):
//  - on every bus an unbroken run of "exit motor mode" frames covering all its motors;
//  - before that run, at most one cycle's frames (two per motor of the bus: the state
//    request and the command): the cycle that may have been under way when the request
//    came, i.e. the stop is acted on within one bridge cycle;
//  - no command frame on any bus between the first and the last frame of those runs: no
//    bridge cycle comes between the buses' stops (all 18 motors in one go);
//  - nothing but exit frames afterwards.
inline void checkEmergencyStopOnWire(Checks& checks, const std::vector<SeenFrame>& seen, const JointMap& map,
                                     const MotorCodec& codec, std::int64_t request_utime) {
  std::map<std::string, std::set<int>> motors_of_bus;
  for (const JointConfig& c : map.joints) motors_of_bus[c.bus].insert(c.motor_id);
  std::map<std::string, std::vector<const SeenFrame*>> after;
  for (const auto& f : seen)
    if (f.frame.timestamp_us >= request_utime && !f.frame.error && f.frame.id != map.host_id)
      after[f.bus].push_back(&f);

  bool every_bus_stopped = true;
  int most_before = 0, commands_after = 0;
  std::int64_t first_stop = 0, last_stop = 0;
  std::string detail;
  for (const auto& [bus, motors] : motors_of_bus) {
    const auto& frames = after[bus];
    // The first position where |motors| exit frames in a row name every motor of the bus.
    std::size_t start = frames.size();
    for (std::size_t i = 0; i + motors.size() <= frames.size() && start == frames.size(); ++i) {
      std::set<int> exited;
      std::size_t k = i;
      while (k < frames.size() && codec.decodeSpecial(frames[k]->frame) == SpecialCommand::ExitMotorMode) {
        exited.insert(static_cast<int>(frames[k]->frame.id));
        ++k;
      }
      if (exited == motors) start = i;
    }
    if (start == frames.size()) {
      every_bus_stopped = false;
      detail += bus + ": no exit frames to all " + std::to_string(motors.size()) + " motors in a row (frames after the request:";
      for (std::size_t i = 0; i < frames.size() && i < 40; ++i) detail += " " + toString(frames[i]->frame);
      detail += "); ";
      continue;
    }
    int before = 0;
    for (std::size_t i = 0; i < start; ++i) before += isCommandToMotor(*frames[i], map, codec) ? 1 : 0;
    most_before = std::max(most_before, before);
    if (before > 2 * static_cast<int>(motors.size())) {
      every_bus_stopped = false;
      detail += bus + ": " + std::to_string(before) + " commands after the request before the stop (more than one cycle of " +
                std::to_string(2 * motors.size()) + "); ";
    }
    std::size_t end = start;
    while (end < frames.size() && codec.decodeSpecial(frames[end]->frame) == SpecialCommand::ExitMotorMode) ++end;
    const std::int64_t t0 = frames[start]->frame.timestamp_us, t1 = frames[end - 1]->frame.timestamp_us;
    first_stop = first_stop == 0 ? t0 : std::min(first_stop, t0);
    last_stop = std::max(last_stop, t1);
    for (std::size_t i = end; i < frames.size(); ++i)
      commands_after += codec.decodeSpecial(frames[i]->frame) == SpecialCommand::ExitMotorMode ? 0 : 1;
  }
  int commands_between = 0;
  for (const auto& f : seen)
    if (f.frame.timestamp_us > first_stop && f.frame.timestamp_us < last_stop && isCommandToMotor(f, map, codec))
      ++commands_between;
  checks.check("estop_every_motor_within_one_cycle",
               every_bus_stopped && commands_between == 0 && commands_after == 0,
               detail + "every bus: exit frames to all its motors in a row after at most " + std::to_string(most_before) +
                   " commands of the cycle under way; " + std::to_string(commands_between) +
                   " commands between the buses' stops, " + std::to_string(commands_after) + " frames other than exits after");
}

}  // namespace walknet::hil
