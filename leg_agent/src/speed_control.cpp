#include "walknet/leg_agent/speed_control.hpp"

#include <algorithm>
#include <cmath>

namespace walknet {

double SpeedControl::factor(double v_foot_ref, double v_foot, double dt) {
  const double error = (v_foot_ref - v_foot) / std::max(v_foot_ref, p_.speed_reference_floor);
  if (!std::isfinite(error)) return 1.0;  // a bad reading must not stay in the integral for ever
  integral_ = std::clamp(integral_ + p_.speed_integral_gain * error * dt, p_.speed_factor_min - 1.0,
                         p_.speed_factor_max - 1.0);
  return std::clamp(1.0 + p_.speed_gain * error + integral_, p_.speed_factor_min, p_.speed_factor_max);
}

}  // namespace walknet
