#include "walknet/leg_agent/leg_controller.hpp"

#include <Eigen/LU>  // the 2x2 inverse of footLowering
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "walknet/leg_agent/ground_plane.hpp"

namespace walknet {

LegController::LegController(const LegGeometry& g, const ControllerParameters& p, std::optional<TargetNet> target_net)
    : kinematics_(g),
      p_(p),
      selector_(p.selector.swing_starter),
      swing_net_(p.swing),
      stance_net_(g.leg, p.stance, p.step.body_height),
      speed_control_(p.stance),
      rules_(g.leg, p.coordination, p.step.step_length),
      target_net_(std::move(target_net)) {
  aep_x_ = p.step.aep_x[segment(g.leg)];
  pep_x_ = aep_x_ - p.step.step_length;
  const Eigen::Vector3d aep = g.insertion + Eigen::Vector3d(aep_x_, sideSign(g.leg) * p.step.stance_width,
                                                            -p.step.body_height);
  const IkSolution ik = kinematics_.inverseIdeal(aep);
  if (!ik.reachable || !ik.within_limits)
    throw std::invalid_argument("the AEP of leg " + std::string(name(g.leg)) +
                                " (step.aep_x, step.stance_width, step.body_height) is outside the leg's reach "
                                "or joint limits");
  aep_angles_ = ik.angles;
}

bool LegController::yieldsToNeighbour(const Neighbours& n) const {
  const LegId me = leg();
  for (const auto* other : {&n.rostral, &n.caudal, &n.contralateral}) {
    if (!*other || !(*other)->lift_off) continue;
    const double theirs = (*other)->step_position;
    if (theirs < lift_off_step_position_ || (theirs == lift_off_step_position_ && index((*other)->leg) < index(me)))
      return true;
  }
  return false;
}

// A stance leg at the posterior limit of its workspace that may not lift yet (a neighbour
// swings) would be dragged on by the other legs' stance movement beyond its reach. It holds
// the body instead: it and every leg within hold_reach neighbours of it stop retracting,
// and the swinging neighbour finishes its step while the body waits. The hold travels one
// neighbour per tick with its distance, so it ends within hold_reach ticks after the leg
// lifts, and no pair of legs can keep it up for each other.
int LegController::holdDistance(bool holding_here, const Neighbours& n) const {
  const int reach = p_.coordination.hold_reach;
  if (reach <= 0) return kNoHold;
  if (holding_here) return 0;
  int nearest = kNoHold;
  for (const auto* other : {&n.rostral, &n.caudal, &n.contralateral})
    if (*other) nearest = std::min(nearest, (*other)->hold_distance);
  return nearest < reach ? nearest + 1 : kNoHold;
}

JointAngles LegController::footLowering(const JointAngles& q) const {
  const Eigen::Matrix3d jacobian = kinematics_.jacobian(q);
  const Eigen::Matrix<double, 3, 2> beta_gamma = jacobian.rightCols<2>();
  const Eigen::Matrix2d normal = beta_gamma.transpose() * beta_gamma;
  // A leg stretched straight (tibia in line with the femur) cannot move its foot down by
  // both joints at once: beta lowers it, and the search ends at beta's limit.
  if (!(std::abs(normal.determinant()) > 1e-12)) return JointAngles(0.0, -1.0, 0.0);
  const Eigen::Vector2d d = normal.inverse() * (beta_gamma.transpose() * -Eigen::Vector3d::UnitZ());
  const double largest = d.cwiseAbs().maxCoeff();
  if (!d.allFinite() || largest < 1e-9) return JointAngles(0.0, -1.0, 0.0);
  return JointAngles(0.0, d[0] / largest, d[1] / largest);
}

JointAngles LegController::swingTarget(const Neighbours& n) const {
  const LegGeometry& g = kinematics_.geometry();
  JointAngles target = aep_angles_;
  if (target_net_ && n.rostral && rules_.rule4Active(*n.rostral))
    target = g.clampToLimits(target_net_->target(n.rostral->angles));
  // Rule 4 places this foot next to the rostral one; what the rostral leg's angles say
  // about the ground's height is not this leg's ground (an injured rostral leg's angles,
  // read through the nominal geometry, put its foot far below it). The leg aims at the
  // ground it expects, or above it, and its swing net searches down from there.
  const Eigen::Vector3d foot = kinematics_.footPosition(target);
  const double ground = g.insertion.z() - p_.step.body_height - height_calibration_;
  const double z = std::max(foot.z() - std::max(height_calibration_, 0.0), ground);
  if (std::abs(z - foot.z()) < kTargetResolution) return target;
  const IkSolution ik = kinematics_.inverseIdeal(Eigen::Vector3d(foot.x(), foot.y(), z));
  return ik.reachable ? g.clampToLimits(ik.angles) : target;
}

LegOutputs LegController::step(const LegInputs& in) {
  const LegGeometry& g = kinematics_.geometry();
  const LegSensors& s = in.sensors;
  const Eigen::Vector3d foot = kinematics_.footPosition(s.angles);
  const double foot_x = foot.x() - g.insertion.x();
  // Height calibration: the first time the foot is on the ground beside at least three
  // others, the plane of the others' feet is the ground; how far this foot reads below it is
  // the leg's own error. A leg whose real geometry differs from the nominal one (a
  // shortened tibia) reads a wrong height, and without this its height controller lifts a
  // foot that is on the ground, or presses one into it. A slope the robot starts on, or a
  // body standing too high, is common to all feet and not learnt: taken for each leg's
  // error (its reading against body_height), a start across a slope held the body at its
  // starting roll over any ground that came next. Until the others' feet are heard (the
  // first tick: they speak for the tick before), the reading against body_height stands
  // in: with no zero at all the short-tibia leg lifted its foot at tick 0 and never found
  // the ground again.
  const double height_reading = g.insertion.z() - foot.z();
  if (!calibrated_ && s.ground_contact) {
    const auto below = heightBelowOthersPlane(foot, in.other_feet_on_ground);
    calibrated_ = below.has_value();
    height_calibration_ = std::clamp(below.value_or(height_reading - p_.step.body_height),
                                     -p_.step.max_height_calibration, p_.step.max_height_calibration);
  }
  const double height = height_reading - height_calibration_;
  const double step_position = (foot_x - pep_x_) / p_.step.step_length;
  const bool walking = in.supervisor && in.supervisor->walking_on;

  last_shift_ = walking ? rules_.pepShift(in.neighbours) : PepShift{};
  if (!walking) speed_control_.reset();
  // Rules 2 and 3 may move the PEP forward only so far; rule 1 may move it back without
  // bound, but the foot stops at the posterior limit of the workspace and waits there,
  // holding its leg, until the inhibition ends — lifting it regardless could take away
  // the last support of a tripod.
  // This stance's PEP: an inner leg in a curve has a shorter stance (curveStanceScale), set
  // at its touch-down, since a reference that changed in mid-stance would otherwise put
  // several legs behind their PEP at once. Rule 1 keeps its full strength on it.
  if (!walking) stance_scale_ = 1.0;
  const double stance_pep = aep_x_ - stance_scale_ * p_.step.step_length;
  const double shifted_pep =
      std::min(stance_pep + last_shift_.total(), aep_x_ - stance_scale_ * p_.step.min_stance_travel);
  // A body lying or crouched low (just stood up after a fall) is raised before any leg
  // lifts: stepping from 5 cm up took away support the body needed and it fell again.
  const bool high_enough = height >= p_.step.min_height_to_step;
  // The posterior limit of the workspace: posterior_limit behind the stance's PEP (a shorter
  // stance ends sooner: else rule 1 held an inner leg in a curve beyond its PEP, where
  // rule 2 let it lift with the contralateral leg in the air), or sooner the
  // alpha joint's own limit (retraction is negative alpha), which a turn can bring a front
  // leg to with its foot still ahead of it; a leg driven on there is dragged out of reach.
  const bool at_posterior_limit = foot_x <= stance_pep - p_.step.posterior_limit ||
                                  s.angles[0] <= g.limits[0].lo + kJointLimitMargin;
  // A stance leg that has lost the ground carries nothing. At its posterior limit it cannot
  // retract, and with the joint that leads its ground search at its limit the search has
  // nowhere to go: it steps, and the swing finds the ground at its end.
  const JointAngles lowering = s.ground_contact ? JointAngles::Zero() : footLowering(s.angles);
  auto searchBlocked = [&] {
    const int lead = std::abs(lowering[1]) >= std::abs(lowering[2]) ? 1 : 2;
    const JointLimits& limits = g.limits[std::size_t(lead)];
    return lowering[lead] < 0 ? s.angles[lead] <= limits.lo + kJointLimitMargin
                              : s.angles[lead] >= limits.hi - kJointLimitMargin;
  };
  const bool lost_at_limit = walking && !s.ground_contact && (at_posterior_limit || searchBlocked());
  const bool behind_pep = walking && ((s.ground_contact && foot_x <= shifted_pep && high_enough) || lost_at_limit);

  if (!started_) {
    selector_.reset(s.ground_contact);
    was_swinging_ = selector_.swinging();
    // A leg that starts on the ground has not just touched down: with 0 here, rule 2 would
    // fire from every leg at once in the first rule2_end seconds (falls at 0.1 s).
    if (!was_swinging_) seconds_in_state_ = kLongInState;
    started_ = true;
  }
  selector_.update(behind_pep, s.ground_contact, in.dt);
  bool swinging = selector_.swinging();
  if (swinging && !was_swinging_) lift_off_step_position_ = step_position;
  // Neighbours decide from each other's previous tick, so two of them can decide to lift
  // at the same tick. The lift-off tick therefore only announces the swing (the foot does
  // not move yet); if a rule-1 neighbour announced one at the same tick, the leg further
  // from the end of its stance gives way and stays in stance (ties: the lower leg index
  // wins), so two neighbours never leave the ground together.
  if (swinging && ticks_in_swing_ == 1 && yieldsToNeighbour(in.neighbours)) {
    selector_.reset(true);
    swinging = false;
    seconds_in_state_ = kLongInState;
    was_swinging_ = false;
  }
  const bool touch_down = !swinging && was_swinging_;
  const bool lift_off = swinging && !was_swinging_;
  seconds_in_state_ = (lift_off || touch_down) ? 0.0 : seconds_in_state_ + in.dt;
  if (touch_down && walking)
    stance_scale_ = curveStanceScale(in.supervisor->v_ref, in.supervisor->yaw_rate_ref, foot.y(),
                                     p_.step.curve_stance_shortening);
  ticks_in_swing_ = swinging ? ticks_in_swing_ + 1 : 0;
  const double decay = p_.swing.avoidance_time > 0 ? std::exp(-in.dt / p_.swing.avoidance_time) : 0.0;
  for (int r = 0; r < 4; ++r) avoidance_[r] = swinging ? std::max(s.obstacle[r], avoidance_[r] * decay) : 0.0;
  was_swinging_ = swinging;

  const int hold_distance = holdDistance(walking && !swinging && s.ground_contact && at_posterior_limit, in.neighbours);

  LegOutputs out;
  if (swinging) {
    const JointAngles target = swingTarget(in.neighbours);
    // The search, once begun, lasts until the touch-down: a face the foot slides down as it
    // searches moves alpha too, and if that ended the search, every other tick the field
    // would lift the foot back (the swing hung at the face of a step down for ever). An
    // obstacle felt restarts the swing's approach (the avoidance reflex), and the search
    // with it.
    const bool felt = std::any_of(s.obstacle.begin(), s.obstacle.end(), [](double r) { return r > 0; });
    searching_ = !lift_off && !felt && (searching_ || SwingNet::arrived(s.angles, target));
    out.velocity =
        lift_off ? JointAngles::Zero() : swing_net_.velocity(s.angles, target, avoidance_, seconds_in_state_, searching_);
    out.state = LegState::Swing;
  } else {
    searching_ = false;
    const SupervisorReference reference = walking ? *in.supervisor : SupervisorReference{};
    const double speed_factor =
        speed_control_.factor(forwardSpeedAt(reference.v_ref, reference.yaw_rate_ref, foot.y()),
                              forwardSpeedAt(in.body.forward_speed, in.body.yaw_rate, foot.y()), in.dt);
    out.velocity = stance_net_.velocity(s, height, in.body, reference, touch_down, speed_factor, lowering);
    if (at_posterior_limit) out.velocity[0] = std::max(out.velocity[0], 0.0);
    if (hold_distance != kNoHold) out.velocity[0] = 0.0;
    out.state = walking ? LegState::Stance : LegState::Standing;
  }
  if (!out.velocity.allFinite()) out.velocity.setZero();  // NaN never reaches an actuator

  CoordinationSignal& c = out.coordination;
  c.leg = g.leg;
  c.state = out.state;
  c.seconds_in_state = seconds_in_state_;
  c.step_position = step_position;
  c.foot_x = foot_x;
  c.pep_shift = last_shift_.total();
  c.touch_down = touch_down;
  c.lift_off = lift_off;
  c.ground_contact = s.ground_contact;
  c.hold_distance = hold_distance;
  c.angles = s.angles;
  c.foot = foot;
  return out;
}

}  // namespace walknet
