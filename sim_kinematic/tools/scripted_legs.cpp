#include "scripted_legs.hpp"

#include <cmath>

#include "walknet/kinematics/angles.hpp"
#include "walknet/message_bus/process_status.hpp"

namespace walknet {
namespace {
bool firstTripod(LegId leg) { return leg == LegId::L1 || leg == LegId::R2 || leg == LegId::L3; }
}  // namespace

ScriptedTripodGait::ScriptedTripodGait(const RobotGeometry& robot, Params params) : params_(params) {
  for (const LegGeometry& g : robot.legs) kinematics_.emplace_back(g);
}

Eigen::Vector3d ScriptedTripodGait::footTarget(LegId leg, double t) const {
  const Eigen::Vector3d& base = *base_[index(leg)];
  double phase = t / params_.period + (firstTripod(leg) ? 0.5 : 0.0);
  phase -= std::floor(phase);
  const double half_stroke = 0.5 * params_.stroke;
  Eigen::Vector3d foot = base;
  if (phase < 0.5) {  // stance: straight back
    foot.x() += half_stroke * (1.0 - 4.0 * phase);
  } else {  // swing: forward on an arc, ending below the ground
    const double s = (phase - 0.5) / 0.5;
    foot.x() += -half_stroke + params_.stroke * s;
    foot.z() += params_.lift * std::sin(kPi * s) - params_.search * s;
  }
  return foot;
}

JointAngles ScriptedTripodGait::velocity(LegId leg, double t, double dt, const JointAngles& measured,
                                         bool ground_contact) {
  const LegKinematics& kin = kinematics_[index(leg)];
  const Eigen::Vector3d foot = kin.footPosition(measured);
  auto& base = base_[index(leg)];
  if (!base) {
    // Enter the path where the foot is: footTarget() is base + f(t).
    base = foot;
    base = foot - (footTarget(leg, t) - foot);
  }
  // In stance only the path's own motion is commanded, from where the foot is: no fight
  // about heights with the other stance legs. In swing the foot is free and follows the path.
  const double phase = t / params_.period + (firstTripod(leg) ? 0.5 : 0.0);
  const bool stance = phase - std::floor(phase) < 0.5;
  bool& left_ground = left_ground_[index(leg)];
  if (stance) left_ground = false;
  if (!stance && !ground_contact) left_ground = true;
  if (!stance && left_ground && ground_contact) return JointAngles::Zero();
  const Eigen::Vector3d next = stance ? Eigen::Vector3d(foot + footTarget(leg, t + dt) - footTarget(leg, t))
                                      : footTarget(leg, t + dt);
  const IkSolution ik = kin.inverse(next);
  if (!ik.reachable) return JointAngles::Zero();
  return (ik.angles - measured) / dt;
}

ScriptedLegs::ScriptedLegs(MessageBus& bus, const Channels& channels, const RobotGeometry& robot, double dt,
                           ScriptedTripodGait::Params params)
    : bus_(bus), channels_(channels), dt_(dt), gait_(robot, params) {
  for (LegId leg : kAllLegs)
    subscriptions_.push_back(bus_.subscribe<leg_sensor_t>(
        channels_.legSensor(leg), [this, leg](const leg_sensor_t& msg) { onSensor(leg, msg); }));
}

void ScriptedLegs::announce(std::int64_t wall_utime) {
  for (LegId leg : kAllLegs) {
    ProcessStatus status;
    status.state = last_tick_ < 0 ? StatusState::Ready : StatusState::Running;
    status.tick = last_tick_;
    status.detail = "scripted tripod gait (test utility)";
    publishProcessStatus(bus_, channels_, "leg_agent_" + std::string(name(leg)), status, wall_utime);
  }
}

void ScriptedLegs::onSensor(LegId leg, const leg_sensor_t& msg) {
  const int i = index(leg);
  if (msg.tick < answered_tick_[i]) return;
  if (msg.tick == answered_tick_[i]) {  // a re-sent tick: our answer may have been lost
    bus_.publish(channels_.legCommand(leg), last_command_[i]);
    return;
  }
  answered_tick_[i] = msg.tick;
  last_tick_ = std::max(last_tick_, msg.tick);
  const double t = static_cast<double>(msg.utime) * 1e-6;
  const JointAngles w = gait_.velocity(leg, t, dt_, JointAngles(msg.angle[0], msg.angle[1], msg.angle[2]), msg.ground_contact);
  leg_command_t command{};
  command.utime = msg.utime;
  command.tick = msg.tick;
  command.leg = static_cast<int8_t>(i);
  for (int k = 0; k < 3; ++k) command.velocity[k] = w[k];
  command.state = msg.ground_contact ? 0 : 1;
  bus_.publish(channels_.legCommand(leg), command);
  last_command_[i] = command;
  ++commands_sent_;
}

}  // namespace walknet
