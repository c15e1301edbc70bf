#pragma once
// Which motor drives which joint, and how: the joint map (config/hardware/joint_map.yaml).
// For each of the 18 joints its CAN interface, motor id, motor model (whose ranges scale
// the protocol's integers), direction, zero offset, gear ratio, joint and velocity limits,
// and gains. Plus the bridge's timeouts, fault thresholds and fault policy.

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "walknet/actuator/motor_codec.hpp"
#include "walknet/kinematics/geometry.hpp"
#include "walknet/legs.hpp"

namespace walknet {

inline constexpr int kJointsPerLeg = 3;
inline constexpr int kJointCount = kLegCount * kJointsPerLeg;
// Joint names in the order alpha, beta, gamma of JointAngles.
const char* jointName(int joint);

struct MotorModel {
  std::string name;
  MotorRanges ranges;
  // Multiplies the reply's 12-bit torque field: 1 where it is torque [N m] (AK, DM), the
  // torque constant [N m/A] where the firmware reports current (Mini Cheetah) [-].
  double reply_torque_scale = 1.0;
};

// joint = zero_offset + direction * motor / gear_ratio, for angles and velocities;
// joint torque = direction * gear_ratio * motor torque.
struct JointConfig {
  LegId leg = LegId::L1;
  int joint = 0;                 // 0 alpha, 1 beta, 2 gamma
  std::string bus;               // CAN interface, e.g. can0
  int motor_id = 1;              // CAN id of the motor, 1..0x7FF, not the host id
  MotorModel model;
  double direction = 1.0;        // +1 or -1
  double zero_offset = 0.0;      // joint angle at motor position 0 [rad]
  double gear_ratio = 1.0;       // motor turns per joint turn, outside the motor's own gearbox [-]
  JointLimits limits;            // [rad]
  double max_velocity = 6.2;     // [rad/s]
  double kp = 0.0;               // joint stiffness [N m/rad]
  double kd = 0.0;               // joint damping [N m s/rad]

  std::string label() const;     // "L1.alpha (can0 id 1)"
  double motorPosition(double joint_angle) const { return direction * gear_ratio * (joint_angle - zero_offset); }
  double motorVelocity(double joint_velocity) const { return direction * gear_ratio * joint_velocity; }
  double jointAngle(double motor_position) const { return zero_offset + direction * motor_position / gear_ratio; }
  double jointVelocity(double motor_velocity) const { return direction * motor_velocity / gear_ratio; }
  double jointTorque(double motor_torque) const { return direction * gear_ratio * motor_torque; }
  // A joint stiffness seen through the gear: tau_m = kp_m dp_m with dp_m = G dq, tau_j = G tau_m.
  double motorGain(double joint_gain) const { return joint_gain / (gear_ratio * gear_ratio); }
  double motorTorque(double joint_torque) const { return direction * joint_torque / gear_ratio; }
};

enum class FaultPolicy { Leg, Robot };

struct BridgeSettings {
  double command_timeout = 0.05;   // a leg without a fresh command this long holds with damping [s]
  double passive_timeout = 0.5;    // ... and this long after its last command leaves motor mode [s]
  double hold_kd = 1.0;            // joint damping while holding [N m s/rad]
  double reply_timeout = 0.05;     // a motor in motor mode silent this long is faulted [s]
  double max_temperature = 80.0;   // over-temperature fault above this [deg C]
  double contact_load = 20.0;      // ground contact when the foot load estimate exceeds this [N]
  double max_tracking_error = 0.3; // the position target stays this close to the measured angle [rad]
  // A leg whose agent is in stance gets its target from the measured angle each cycle
  // (angle + v dt) instead of the integrated target: stance legs follow the body's motion
  // instead of fighting each other through it (docs/hardware.md, "The cycle").
  bool compliant_stance = true;
  // Stance legs carry their static share of the body's weight by feed-forward torque
  // (the least-squares balance of the centre of mass over the stance feet), so that a
  // loaded joint need not lag its target (docs/hardware.md, "The cycle"). Off by default:
  // with compliant_stance the physical world's robot fell with it; with integrated stance
  // targets it walks (docs/simulator.md, "The CAN mode in physics").
  bool gravity_feed_forward = false;
  FaultPolicy fault_policy = FaultPolicy::Leg;
  // Every bus's bitrate [bit/s]: the bridge reports its load against it and warns at start
  // when its cycle would not fit (docs/hardware.md, "Bus load").
  double bus_bitrate = 1e6;
};

struct JointMap {
  std::uint32_t host_id = 0;  // CAN id the motors reply on
  BridgeSettings settings;
  std::array<JointConfig, kJointCount> joints{};

  const JointConfig& joint(LegId leg, int j) const { return joints[static_cast<std::size_t>(index(leg) * kJointsPerLeg + j)]; }
  // The distinct CAN interfaces, in order of first use.
  std::vector<std::string> buses() const;
};

class CanBus;
// The opened bus a joint is wired to; throws std::invalid_argument naming the joint and
// the interface if it was not opened.
CanBus* busOf(const JointConfig& joint, const std::map<std::string, CanBus*>& buses);

class ConfigNode;
JointMap jointMapFrom(const ConfigNode& root);
// Throws ConfigError naming the file, the joint and the field ("joints.L2.beta.motor_id: ...").
JointMap loadJointMap(const std::string& file);
JointMap parseJointMap(const std::string& yaml_text, const std::string& origin);

}  // namespace walknet
