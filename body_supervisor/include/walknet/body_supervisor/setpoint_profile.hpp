#pragma once
// What the supervisor asks of the walking system over time (Cruse et al. 1998, Fig. 4:
// "walking on", v_ref, yaw-rate reference): a step-wise profile of setpoints, from
// command-line flags (one constant setpoint) or from a profile in a YAML file.

#include <string>
#include <vector>

namespace walknet {

class ConfigNode;

struct Setpoint {
  double time = 0.0;  // from this time on [s]
  bool walking_on = true;
  double v_ref = 0.0;         // [m/s]
  double yaw_rate_ref = 0.0;  // [rad/s]
};

// The ranges a setpoint must lie in; outside them it is refused with a message.
inline constexpr double kMaxSpeed = 0.6;     // [m/s], about twice the fastest tripod of this robot
inline constexpr double kMaxYawRate = 1.0;   // [rad/s]

class SetpointProfile {
 public:
  // Throws std::invalid_argument naming the entry and the value if a setpoint is
  // non-finite, out of range, or the times do not increase.
  explicit SetpointProfile(std::vector<Setpoint> setpoints);
  static SetpointProfile constant(bool walking_on, double v_ref, double yaw_rate_ref);

  // The setpoint in force at time t (the last one whose time <= t; the first before that).
  const Setpoint& at(double t) const;
  const std::vector<Setpoint>& setpoints() const { return setpoints_; }

 private:
  std::vector<Setpoint> setpoints_;
};

// Reads `supervisor: {profile: [{t:, walking_on:, v_ref:, yaw_rate_ref:}, ...]}` of a
// scenario file; entries inherit unspecified fields from the entry before.
// Throws ConfigError naming the file and field.
SetpointProfile loadSetpointProfile(const std::string& file);
SetpointProfile setpointProfileFrom(const ConfigNode& root);

}  // namespace walknet
