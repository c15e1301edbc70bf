#pragma once
// The decoded time series of one run in plain structs (no message types): what every
// metric and picture of the analyser is computed from. The log reader
// (analysis/app/run_log_reader.hpp) fills it from an LCM log; tests build it by hand.
//
// Time is the world's simulated time (utime of the world's messages), never the time a
// logger received a message, so that two identical runs give identical summaries.

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <vector>

#include "walknet/kinematics/geometry.hpp"
#include "walknet/legs.hpp"

namespace walknet::analysis {

// The body at one world tick (BODY_STATE).
struct BodySample {
  std::int64_t tick = 0;
  std::int64_t utime = 0;                                     // simulated time [us]
  Eigen::Vector3d position = Eigen::Vector3d::Zero();         // body origin in the world [m]
  Eigen::Vector3d roll_pitch_yaw = Eigen::Vector3d::Zero();   // [rad]
  double forward_speed = 0.0;                                 // [m/s]
  double yaw_rate = 0.0;                                      // [rad/s]
  double height = 0.0;                                        // [m]
  int legs_in_stance = 0;
  bool supported = true;
  bool fallen = false;
  double stability_margin = 0.0;  // [m]; -infinity when fewer than three feet are down
  double slip = 0.0;              // [m]
};

// One leg's sensors at one world tick (LEG_SENSOR_<leg>).
struct LegSensorSample {
  std::int64_t tick = 0;
  std::int64_t utime = 0;  // [us]
  JointAngles angles = JointAngles::Zero();
  bool ground_contact = false;
};

// The leg controller's state (leg_command_t.state), the fallback source of swing/stance
// when a log holds no sensor messages.
enum class ControllerState { Stance, Swing, Standing };

struct LegCommandSample {
  std::int64_t tick = 0;
  ControllerState state = ControllerState::Stance;
};

// One supervisor command and the first world tick it applies to (the tick it answers, or,
// for a free-running supervisor, the tick of the body state logged just before it).
struct SupervisorSample {
  std::int64_t from_tick = 0;
  bool walking_on = false;
  double v_ref = 0.0;         // [m/s]
  double yaw_rate_ref = 0.0;  // [rad/s]
};

struct RunRecord {
  std::vector<BodySample> body;                                  // ascending tick, one per tick
  std::array<std::vector<LegSensorSample>, kLegCount> sensors;   // per leg, ascending tick
  std::array<std::vector<LegCommandSample>, kLegCount> commands; // per leg, ascending tick
  std::vector<SupervisorSample> supervisor;                      // ascending from_tick
  int active_fault_count = 0;       // fault_t messages with active = true
  std::uint64_t duplicate_ticks = 0;    // republished ticks dropped (lockstep resend)
  std::uint64_t rejected_samples = 0;   // samples with non-finite numbers, dropped

  const std::vector<LegSensorSample>& sensor(LegId leg) const { return sensors[index(leg)]; }
  const std::vector<LegCommandSample>& command(LegId leg) const { return commands[index(leg)]; }
  // Seconds since the first body sample; the time axis of every metric.
  double secondsSinceStart(std::int64_t utime) const {
    return body.empty() ? 0.0 : 1e-6 * double(utime - body.front().utime);
  }
};

// The supervisor command in force at each body tick (index as record.body): the last one
// applying from that tick or earlier; nullptr before the first.
std::vector<const SupervisorSample*> commandsInForce(const RunRecord& record);

// Collects samples in any order, then sorts each series by tick and keeps the first copy
// of a republished tick (the world resends a tick in lockstep mode until every agent has
// answered; the copies are identical). Samples with NaN or infinite values where a
// number is needed are dropped and counted, so that NaN never reaches an output.
class RunRecordBuilder {
 public:
  void addBody(const BodySample& sample);
  void addSensor(LegId leg, const LegSensorSample& sample);
  void addCommand(LegId leg, const LegCommandSample& sample);
  void addSupervisor(const SupervisorSample& sample);
  void addFault(bool active);
  RunRecord build() &&;

 private:
  RunRecord record_;
};

}  // namespace walknet::analysis
