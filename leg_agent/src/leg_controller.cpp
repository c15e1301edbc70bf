#include "walknet/leg_agent/leg_controller.hpp"

#include <algorithm>
#include <stdexcept>

namespace walknet {

LegController::LegController(const LegGeometry& g, const ControllerParameters& p, std::optional<TargetNet> target_net)
    : kinematics_(g),
      p_(p),
      selector_(p.selector.swing_starter),
      swing_net_(p.swing),
      stance_net_(g.leg, p.stance, p.step.body_height),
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

LegOutputs LegController::step(const LegInputs& in) {
  const LegGeometry& g = kinematics_.geometry();
  const LegSensors& s = in.sensors;
  const Eigen::Vector3d foot = kinematics_.footPosition(s.angles);
  const double foot_x = foot.x() - g.insertion.x();
  const double height = g.insertion.z() - foot.z();
  const bool walking = in.supervisor && in.supervisor->walking_on;

  last_shift_ = walking ? rules_.pepShift(in.neighbours) : PepShift{};
  const double shifted_pep = std::clamp(pep_x_ + last_shift_.total(), pep_x_ - p_.step.posterior_limit,
                                        aep_x_ - p_.step.min_stance_travel);
  const bool behind_pep = walking && s.ground_contact && foot_x <= shifted_pep;

  if (!started_) {
    selector_.reset(s.ground_contact);
    was_swinging_ = selector_.swinging();
    started_ = true;
  }
  selector_.update(behind_pep, s.ground_contact, in.dt);
  const bool swinging = selector_.swinging();
  const bool lift_off = swinging && !was_swinging_;
  const bool touch_down = !swinging && was_swinging_;
  seconds_in_state_ = (lift_off || touch_down) ? 0.0 : seconds_in_state_ + in.dt;
  was_swinging_ = swinging;

  LegOutputs out;
  if (swinging) {
    JointAngles target = aep_angles_;
    if (target_net_ && in.neighbours.rostral) target = g.clampToLimits(target_net_->target(in.neighbours.rostral->angles));
    out.velocity = swing_net_.velocity(s.angles, target, s.obstacle, seconds_in_state_);
    out.state = LegState::Swing;
  } else {
    const SupervisorReference stand{};
    out.velocity = stance_net_.velocity(s, height, in.body, walking ? *in.supervisor : stand, touch_down);
    out.state = walking ? LegState::Stance : LegState::Standing;
  }
  if (!out.velocity.allFinite()) out.velocity.setZero();  // NaN never reaches an actuator

  CoordinationSignal& c = out.coordination;
  c.leg = g.leg;
  c.state = out.state;
  c.seconds_in_state = seconds_in_state_;
  c.step_position = (foot_x - pep_x_) / p_.step.step_length;
  c.foot_x = foot_x;
  c.pep_shift = last_shift_.total();
  c.touch_down = touch_down;
  c.lift_off = lift_off;
  c.angles = s.angles;
  return out;
}

}  // namespace walknet
