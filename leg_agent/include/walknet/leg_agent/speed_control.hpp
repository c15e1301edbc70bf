#pragma once
// The speed factor that multiplies a stance leg's positive feedback (stance_net.hpp).
//
// The positive feedback carries the body's movement from tick to tick; each tick loses a
// little of it (a leg that touches down starts from rest and brakes the others, the body
// fit averages legs that do not quite agree). The speed factor makes that good. It compares
// the speed of the ground under this leg's foot with what the reference asks there:
//   v_foot = v - yaw_rate * y_foot,  v_foot_ref = v_ref - yaw_rate_ref * y_foot
// (y_foot: the foot's lateral position in the body frame), so a leg on the outside of a
// curve is driven faster than one on the inside, and it acts on the relative error
//   e = (v_foot_ref - v_foot) / max(v_foot_ref, speed_reference_floor)
// with a proportional and an integral part:
//   factor = clamp(1 + speed_gain * e + I, speed_factor_min, speed_factor_max),
//   dI/dt  = speed_integral_gain * e   in stance.
// A proportional factor alone on the absolute error (the first version here) left the
// walk 5-20 % slow and, above 0.2 m/s, made speed oscillate from tick to tick (the loop
// gain 1 - speed_gain * v_ref passes -1 there): docs/controller.md.

#include <algorithm>
#include <cmath>

#include "walknet/leg_agent/parameters.hpp"

namespace walknet {

class SpeedControl {
 public:
  explicit SpeedControl(const StanceParameters& p) : p_(p) {}

  // The factor for this tick of stance. The integral learns in every tick of stance, also
  // while the body is held: it makes good what the holds cost, too (not learning while
  // held: 69 % of the references within 10 % instead of 80 %, docs/controller.md).
  double factor(double v_foot_ref, double v_foot, double dt);
  // Walking stopped: what the integral learnt is not for the next walk.
  void reset() { integral_ = 0.0; }
  double integral() const { return integral_; }

 private:
  StanceParameters p_;
  double integral_ = 0.0;
};

// The body's forward speed over the ground at lateral position `y` of the body frame (+ = left).
inline double forwardSpeedAt(double forward_speed, double yaw_rate, double y) { return forward_speed - yaw_rate * y; }

// In a curve the reference asks for a slower ground under an inner foot than under the outer
// ones; with one step length the inner legs step at a lower rate than the outer legs, and
// the two sides cannot keep their alternation. An inner leg whose foot the reference moves
// at `ratio` of the outer feet's speed would keep the outer legs' step period with a stance
// `ratio` as long; it shortens its stance, its least stance and its posterior limit by
// `share` of that: the scale 1 - share * (1 - ratio). 1 for an outer leg and when straight.
inline double curveStanceScale(double v_ref, double yaw_rate_ref, double foot_y, double share) {
  const double outside = std::abs(v_ref) + std::abs(yaw_rate_ref * foot_y);
  if (share <= 0 || outside <= 0) return 1.0;
  const double ratio = std::clamp(forwardSpeedAt(v_ref, yaw_rate_ref, foot_y) / outside, 0.0, 1.0);
  return 1.0 - share * (1.0 - ratio);
}

}  // namespace walknet
