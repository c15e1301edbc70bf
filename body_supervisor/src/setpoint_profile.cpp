#include "walknet/body_supervisor/setpoint_profile.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "walknet/config_file.hpp"

namespace walknet {

SetpointProfile::SetpointProfile(std::vector<Setpoint> setpoints) : setpoints_(std::move(setpoints)) {
  if (setpoints_.empty()) throw std::invalid_argument("a setpoint profile needs at least one setpoint");
  for (std::size_t i = 0; i < setpoints_.size(); ++i) {
    const Setpoint& s = setpoints_[i];
    std::ostringstream where;
    where << "setpoint " << i + 1 << " (t = " << s.time << " s): ";
    if (!std::isfinite(s.time) || !std::isfinite(s.v_ref) || !std::isfinite(s.yaw_rate_ref))
      throw std::invalid_argument(where.str() + "values must be finite numbers");
    if (s.v_ref < 0 || s.v_ref > kMaxSpeed) {
      std::ostringstream m;
      m << where.str() << "v_ref " << s.v_ref << " m/s is outside [0, " << kMaxSpeed << "] (Walknet walks forward)";
      throw std::invalid_argument(m.str());
    }
    if (std::abs(s.yaw_rate_ref) > kMaxYawRate) {
      std::ostringstream m;
      m << where.str() << "yaw_rate_ref " << s.yaw_rate_ref << " rad/s is outside [-" << kMaxYawRate << ", "
        << kMaxYawRate << "]";
      throw std::invalid_argument(m.str());
    }
    if (i > 0 && !(s.time > setpoints_[i - 1].time))
      throw std::invalid_argument(where.str() + "times must increase from one setpoint to the next");
  }
}

SetpointProfile SetpointProfile::constant(bool walking_on, double v_ref, double yaw_rate_ref) {
  return SetpointProfile({Setpoint{0.0, walking_on, v_ref, yaw_rate_ref}});
}

const Setpoint& SetpointProfile::at(double t) const {
  const Setpoint* current = &setpoints_.front();
  for (const Setpoint& s : setpoints_)
    if (s.time <= t) current = &s;
  return *current;
}

SetpointProfile setpointProfileFrom(const ConfigNode& root) {
  const ConfigNode section = root["supervisor"];
  section.allowOnly({"profile"});
  std::vector<Setpoint> setpoints;
  Setpoint previous{0.0, true, 0.0, 0.0};
  for (const ConfigNode& entry : section["profile"].elements()) {
    entry.allowOnly({"t", "walking_on", "v_ref", "yaw_rate_ref"});
    Setpoint s = previous;
    s.time = entry["t"].number();
    s.walking_on = entry.booleanOr("walking_on", previous.walking_on);
    if (entry.has("v_ref")) s.v_ref = entry["v_ref"].numberIn(0, kMaxSpeed);
    if (entry.has("yaw_rate_ref")) s.yaw_rate_ref = entry["yaw_rate_ref"].numberIn(-kMaxYawRate, kMaxYawRate);
    if (!setpoints.empty() && !(s.time > previous.time)) entry["t"].fail("times must increase from entry to entry");
    setpoints.push_back(s);
    previous = s;
  }
  if (setpoints.empty()) section["profile"].fail("expected at least one setpoint");
  return SetpointProfile(setpoints);
}

SetpointProfile loadSetpointProfile(const std::string& file) { return setpointProfileFrom(ConfigNode::loadFile(file)); }

}  // namespace walknet
