#pragma once
// One leg's Walknet controller (Cruse et al. 1998, Fig. 4): SelectorNet chooses between
// SwingNet and StanceNet; CoordinationRules shift the PEP from the neighbours' signals;
// TargetNet (rule 4) sets the swing target from the rostral neighbour's angles. It knows only
// its own leg's (nominal) geometry, never the body's trajectory.

#include <optional>

#include "walknet/kinematics/leg_kinematics.hpp"
#include "walknet/leg_agent/coordination_rules.hpp"
#include "walknet/leg_agent/parameters.hpp"
#include "walknet/leg_agent/selector_net.hpp"
#include "walknet/leg_agent/speed_control.hpp"
#include "walknet/leg_agent/stance_net.hpp"
#include "walknet/leg_agent/swing_net.hpp"
#include "walknet/leg_agent/target_net.hpp"
#include "walknet/leg_agent/types.hpp"

namespace walknet {

class LegController {
 public:
  LegController(const LegGeometry& nominal_geometry, const ControllerParameters& parameters,
                std::optional<TargetNet> target_net);

  LegOutputs step(const LegInputs& inputs);

  LegId leg() const { return kinematics_.geometry().leg; }
  const PepShift& lastPepShift() const { return last_shift_; }
  // How far this leg's own height reading (nominal geometry) reads its foot below the
  // plane of the other feet on the ground, at its first tick on the ground beside three
  // or more of them (calibrated()); before that, on the ground, its reading minus
  // step.body_height; 0 before its first ground contact [m].
  double heightCalibration() const { return height_calibration_; }
  bool calibrated() const { return calibrated_; }
  // The swing target: the AEP (front legs) or the target net's answer for the rostral
  // neighbour's angles, never below the ground this leg expects, and lowered by a positive
  // height calibration (a leg that reads itself too high reaches the ground lower).
  JointAngles swingTarget(const Neighbours& neighbours) const;

 private:
  // True if a neighbour announced a lift-off at the same tick as this leg and is nearer
  // the end of its stance.
  bool yieldsToNeighbour(const Neighbours& neighbours) const;
  // This leg's CoordinationSignal::hold_distance: 0 if it holds the body itself, else one
  // more than its nearest holding neighbour's, within coordination.hold_reach.
  int holdDistance(bool holding_here, const Neighbours& neighbours) const;
  // The beta and gamma velocities that move the foot straight down in the body frame (least
  // squares on the leg's Jacobian), the faster of the two at 1: how a stance foot that has
  // lost the ground searches for it. Beta alone would lift a foot whose tibia is folded
  // back under the femur (as a fall leaves it) instead of lowering it.
  JointAngles footLowering(const JointAngles& angles) const;
  // seconds_in_state after an abandoned lift-off: long enough in stance for no rule to act.
  static constexpr double kLongInState = 1.0;
  // A joint this close to its limit is at it (alpha's retraction limit: the posterior
  // limit; beta's lower limit: the end of a ground search) [rad].
  static constexpr double kJointLimitMargin = 0.01;
  // A target moved by less than this is left as the net gave it [m].
  static constexpr double kTargetResolution = 1e-6;

  LegKinematics kinematics_;
  ControllerParameters p_;
  SelectorNet selector_;
  SwingNet swing_net_;
  StanceNet stance_net_;
  SpeedControl speed_control_;
  CoordinationRules rules_;
  std::optional<TargetNet> target_net_;

  double aep_x_ = 0, pep_x_ = 0;  // along the body, relative to the insertion [m]
  JointAngles aep_angles_ = JointAngles::Zero();
  bool started_ = false;
  bool calibrated_ = false;
  double height_calibration_ = 0.0;
  bool was_swinging_ = false;
  double seconds_in_state_ = 0.0;
  bool searching_ = false;  // this swing has arrived and searches down (until touch-down)
  int ticks_in_swing_ = 0;
  double lift_off_step_position_ = 0.0;
  double stance_scale_ = 1.0;  // this stance's length in a curve, set at its touch-down (curveStanceScale)
  std::array<double, 4> avoidance_{};  // the obstacle inputs r1..r4 with their decaying trace
  PepShift last_shift_;
};

}  // namespace walknet
