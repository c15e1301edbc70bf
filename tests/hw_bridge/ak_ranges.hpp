#pragma once
// The protocol ranges of a CubeMars AK80-9 style motor, for the codec and frame tests.
#include "walknet/actuator/motor_codec.hpp"

namespace walknet::test {

inline MotorRanges akRanges() {
  MotorRanges r;
  r.position = {-12.5, 12.5};
  r.velocity = {-50.0, 50.0};
  r.kp = {0.0, 500.0};
  r.kd = {0.0, 5.0};
  r.torque = {-18.0, 18.0};
  return r;
}

}  // namespace walknet::test
