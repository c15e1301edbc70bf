#pragma once
// The hardware bridge's core: the same leg sensors and body state as the simulator, from
// real motors on CAN. Pure: it takes the CAN buses and the time as arguments, leg commands
// in, sensor/body/fault structs out; the hw_bridge program wires it to the message bus.
//
// Lifecycle (as ros2_control's hardware interfaces): Unconfigured -> configure ->
// Inactive (replies read, nothing commanded) -> activate (explicit; enters motor mode) ->
// Active (commands sent) -> deactivate -> Inactive -> cleanup -> Unconfigured.
//
// Per leg while Active: Commanded (fresh commands) -> Holding (stale beyond
// command_timeout: kp = 0, kd = hold_kd at the measured angle) -> Passive (stale beyond
// passive_timeout: motor mode left). Faulted: a motor fault put the leg (or, by policy,
// the robot) into the safe state, motor mode left. Passive and Faulted last until the
// bridge is deactivated and activated again.

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "walknet/actuator/can_bus.hpp"
#include "walknet/actuator/joint_map.hpp"
#include "walknet/actuator/motor_codec.hpp"
#include "walknet/clock.hpp"
#include "walknet/kinematics/leg_kinematics.hpp"
#include "walknet/kinematics/leg_odometry.hpp"

namespace walknet {

enum class LifecycleState { Unconfigured, Inactive, Active };
enum class LifecycleTransition { Configure = 0, Activate = 1, Deactivate = 2, Cleanup = 3 };
enum class LegMode { Off, Commanded, Holding, Passive, Faulted };
const char* toString(LifecycleState state);
const char* toString(LifecycleTransition transition);
const char* toString(LegMode mode);

// Fault codes of fault_t.code raised by the bridge (docs/hardware.md, "Fault codes").
namespace bridge_fault {
inline constexpr int kMotorError = 601;          // the motor's reply carries a non-zero error code
inline constexpr int kOverTemperature = 602;     // the reply's temperature exceeds max_temperature_c
inline constexpr int kMissingReply = 603;        // no reply for reply_timeout_s in motor mode
inline constexpr int kCanErrorFrame = 604;       // an error frame on the motor's bus
inline constexpr int kBusOff = 605;              // the bus's controller went bus-off
inline constexpr int kCommandStaleHold = 606;    // leg commands stale: holding with damping
inline constexpr int kCommandStalePassive = 607; // leg commands stale longer: motor mode left
inline constexpr int kEmergencyStop = 608;       // emergency stop: motor mode left on every motor
}  // namespace bridge_fault

namespace fault_severity {
inline constexpr int kInfo = 0, kWarning = 1, kLegSafe = 2, kRobotSafe = 3;
}

struct BridgeFault {
  int leg = -1;    // -1: the whole robot
  int joint = -1;  // -1: none
  int code = 0;
  int severity = 0;
  bool active = true;
  std::string reason;
};

struct LegVelocityCommand {
  std::array<double, 3> velocity{};  // joint velocities alpha, beta, gamma [rad/s]
  std::int64_t tick = -1;            // world tick it answers
  bool stance = false;               // the agent's state is stance (leg_command_t.state 0)
};

struct LegSensorState {
  JointAngles angle = JointAngles::Zero();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d torque = Eigen::Vector3d::Zero();
  double load = 0.0;          // vertical foot load estimate [N]
  bool ground_contact = false;
  bool measured = false;      // every motor of the leg has replied at least once
};

struct CycleOutput {
  std::array<LegSensorState, kLegCount> legs{};
  OdometryEstimate body;
  std::vector<BridgeFault> faults;  // raised during this cycle (or since the last cycle)
};

struct BridgeCounters {
  std::uint64_t cycles = 0;
  std::uint64_t frames_sent = 0;
  std::uint64_t send_failures = 0;
  std::uint64_t replies = 0;
  std::uint64_t unknown_frames = 0;   // frames from no motor of the map
  std::uint64_t error_frames = 0;
  std::uint64_t rejected_commands = 0;  // leg commands with non-finite values
  std::uint64_t clamped_velocities = 0;
  std::uint64_t clamped_positions = 0;
};

// The frames of one bus, both ways, and their length on the wire (bus_load.hpp's bits:
// no stuffing, interframe space included), counted since the bridge was made.
struct BusTraffic {
  std::uint64_t frames_sent = 0;
  std::uint64_t frames_received = 0;  // data frames, of the motors or not
  std::uint64_t bits = 0;
};

struct TransitionResult {
  bool ok = false;
  std::string message;
};

class HardwareBridge {
 public:
  // `buses` maps interface names of the joint map to buses; all must be present. The
  // buses and the codec must outlive the bridge.
  HardwareBridge(JointMap map, const RobotGeometry& geometry, const MotorCodec& codec,
                 std::map<std::string, CanBus*> buses);

  TransitionResult transition(LifecycleTransition t, TimePoint now);
  // engaged: every motor leaves motor mode now (before this call returns) and the bridge
  // falls back to Inactive; re-activation needs a release and an explicit activate.
  void emergencyStop(bool engaged, const std::string& reason, TimePoint now);
  // The latest command of a leg's agent; a command with non-finite values is rejected.
  bool setLegCommand(LegId leg, const LegVelocityCommand& command, TimePoint now);
  // One control cycle, in three calls, so that the agents answer the state the motors are
  // in now and their commands act on it (docs/hardware.md, "The cycle"):
  //   sample(now)  asks every motor in motor mode for its present state (its last frame
  //                again: an MIT motor answers every frame, and the same command changes
  //                nothing); then, once replies are in (repliesOutstanding() == 0 or a
  //                deadline),
  //   sense(now)   reads them and estimates the sensors and the body;
  //   the agents answer that state, and
  //   actuate(now) checks faults and staleness and sends one frame per commanded motor
  //                with the commands that arrived.
  // Two frames per motor and cycle.
  void sample(TimePoint now);
  // Motors asked by sample() that have not replied yet (replies read so far).
  int repliesOutstanding() const;
  // Reads the replies that have arrived (also done by sense()).
  void readReplies(TimePoint now) { readBuses(now); }
  CycleOutput sense(TimePoint now);
  void actuate(TimePoint now);

  LifecycleState state() const { return state_; }
  LegMode legMode(LegId leg) const { return legs_[static_cast<std::size_t>(index(leg))].mode; }
  bool emergencyStopEngaged() const { return estop_; }
  const BridgeCounters& counters() const { return counters_; }
  // Per bus of the joint map, by interface name.
  const std::map<std::string, BusTraffic>& busTraffic() const { return traffic_; }
  const JointMap& jointMap() const { return map_; }
  // The integrated position target of a joint [rad], for tests and the status line.
  double target(LegId leg, int joint) const;
  // One line for the status message.
  std::string summary() const;

 private:
  struct Motor {
    const JointConfig* config = nullptr;
    CanBus* bus = nullptr;
    BusTraffic* traffic = nullptr;  // its bus's entry in traffic_
    bool in_motor_mode = false;
    bool replied = false;
    TimePoint last_reply{};
    double angle = 0.0, velocity = 0.0, torque = 0.0;  // joint side
    std::optional<double> temperature;
    int error_code = 0;
    double target = 0.0;
    std::optional<CanFrame> last_frame;  // the last frame sent, re-sent by sample()
    bool awaiting_reply = false;         // asked by sample(), its reply not read yet
    int in_flight = 0;                   // frames sent since the last sense() whose replies are not read
  };
  struct Leg {
    LegMode mode = LegMode::Off;
    std::optional<LegVelocityCommand> command;
    TimePoint last_command{};
    bool target_valid = false;
    bool commanded_stance = false;  // the command last actuated was a stance one
  };

  Motor& motor(LegId leg, int j) { return motors_[static_cast<std::size_t>(index(leg) * kJointsPerLeg + j)]; }
  void send(Motor& m, const CanFrame& frame);
  void sendSpecial(Motor& m, SpecialCommand command);
  void readBuses(TimePoint now);
  void handleReply(const CanBus* bus, const CanFrame& frame, TimePoint now);
  void checkMotorFaults(TimePoint now);
  void faultLeg(int leg, int joint, int code, const std::string& reason);
  void makeLegSafe(int leg);
  void commandLeg(LegId leg, double dt, TimePoint now);
  // The stance legs' share of the weight as feed-forward joint torques (gravity_feed_forward).
  void gravityFeedForward();
  // Sensors and odometry from the motor states read so far (`sensors` false: only the
  // pending faults); `dt` since the last estimate.
  CycleOutput estimate(double dt, bool sensors = true);
  void raise(BridgeFault fault) { pending_faults_.push_back(std::move(fault)); }

  JointMap map_;
  const MotorCodec& codec_;
  std::map<std::string, CanBus*> buses_;
  std::vector<LegKinematics> kinematics_;
  double weight_ = 0.0;                  // of the body [N]: the legs' own masses are not in the geometry
  Eigen::Vector2d centre_of_mass_ = Eigen::Vector2d::Zero();  // body frame, xy [m]
  std::array<Eigen::Vector3d, kLegCount> feed_forward_{};      // joint torques [N m]
  LegOdometry odometry_;
  std::array<Motor, kJointCount> motors_{};
  std::array<Leg, kLegCount> legs_{};
  std::map<std::string, bool> bus_faulted_;
  LifecycleState state_ = LifecycleState::Unconfigured;
  bool estop_ = false;
  std::optional<TimePoint> last_actuate_;
  std::optional<TimePoint> last_sense_;   // the last sense()
  std::vector<BridgeFault> pending_faults_;
  std::vector<CanFrame> rx_;
  BridgeCounters counters_;
  std::map<std::string, BusTraffic> traffic_;
};

}  // namespace walknet
