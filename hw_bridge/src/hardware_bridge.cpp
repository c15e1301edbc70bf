#include "walknet/hw_bridge/hardware_bridge.hpp"

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "walknet/hw_bridge/bus_load.hpp"
#include "walknet/kinematics/leg_statics.hpp"

namespace walknet {
namespace {

constexpr double kGravity = 9.81;  // [m/s^2]


// A late cycle integrates at most this much of a velocity command, so a stalled process
// cannot make the target jump when it resumes [s]: two periods at 10 Hz.
constexpr double kMaxCycleDt = 0.2;
// Damping of the foot-force estimate near singular leg poses [m].
constexpr double kForceDamping = 1e-3;

std::string fixed(double x, int digits = 3) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(digits);
  s << x;
  return s.str();
}

// The time since `last` (0 the first time), at most kMaxCycleDt; `last` becomes `now`.
double step(std::optional<TimePoint>& last, TimePoint now) {
  const double dt = last ? std::clamp(seconds(now - *last), 0.0, kMaxCycleDt) : 0.0;
  last = now;
  return dt;
}

bool allFinite(const std::array<double, 3>& v) {
  return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
}

}  // namespace

const char* toString(LifecycleState state) {
  switch (state) {
    case LifecycleState::Unconfigured: return "unconfigured";
    case LifecycleState::Inactive: return "inactive";
    case LifecycleState::Active: return "active";
  }
  return "?";
}

const char* toString(LifecycleTransition t) {
  switch (t) {
    case LifecycleTransition::Configure: return "configure";
    case LifecycleTransition::Activate: return "activate";
    case LifecycleTransition::Deactivate: return "deactivate";
    case LifecycleTransition::Cleanup: return "cleanup";
  }
  return "?";
}

const char* toString(LegMode mode) {
  switch (mode) {
    case LegMode::Off: return "off";
    case LegMode::Commanded: return "commanded";
    case LegMode::Holding: return "holding";
    case LegMode::Passive: return "passive";
    case LegMode::Faulted: return "faulted";
  }
  return "?";
}

HardwareBridge::HardwareBridge(JointMap map, const RobotGeometry& geometry, const MotorCodec& codec,
                               std::map<std::string, CanBus*> buses)
    : map_(std::move(map)), codec_(codec), buses_(std::move(buses)), odometry_(geometry) {
  for (LegId leg : kAllLegs) kinematics_.emplace_back(geometry.leg(leg));
  weight_ = geometry.body.mass * kGravity;
  centre_of_mass_ = geometry.body.centre_of_mass.head<2>();
  for (Eigen::Vector3d& t : feed_forward_) t.setZero();
  for (std::size_t i = 0; i < motors_.size(); ++i) {
    Motor& m = motors_[i];
    m.config = &map_.joints[i];
    m.bus = busOf(*m.config, buses_);
  }
  for (const auto& [name, bus] : buses_) traffic_[name] = {};
  for (Motor& m : motors_) m.traffic = &traffic_.at(m.config->bus);  // map nodes do not move
}

double HardwareBridge::target(LegId leg, int joint) const {
  return motors_[static_cast<std::size_t>(index(leg) * kJointsPerLeg + joint)].target;
}

TransitionResult HardwareBridge::transition(LifecycleTransition t, TimePoint now) {
  auto refuse = [&](const std::string& why) {
    return TransitionResult{false, std::string(toString(t)) + " refused in state " + toString(state_) + ": " + why};
  };
  switch (t) {
    case LifecycleTransition::Configure:
      if (state_ != LifecycleState::Unconfigured) return refuse("already configured");
      for (auto& [name, bus] : buses_) bus->setFilters(codec_.replyFilters());
      for (Motor& m : motors_) {
        Motor fresh;
        fresh.config = m.config;
        fresh.bus = m.bus;
        fresh.traffic = m.traffic;
        m = fresh;
      }
      for (Leg& leg : legs_) leg = Leg{};
      bus_faulted_.clear();
      odometry_.reset();
      last_actuate_.reset();
      last_sense_.reset();
      state_ = LifecycleState::Inactive;
      return {true, "configured: " + std::to_string(motors_.size()) + " motors on " +
                        std::to_string(buses_.size()) + " buses"};
    case LifecycleTransition::Activate:
      if (state_ != LifecycleState::Inactive) return refuse("activate needs state inactive");
      if (estop_) return refuse("the emergency stop is engaged; release it first");
      bus_faulted_.clear();
      for (Motor& m : motors_) {
        m.error_code = 0;
        m.temperature.reset();
        m.last_reply = now;  // the first reply is due reply_timeout after activation
        sendSpecial(m, SpecialCommand::EnterMotorMode);
        m.in_motor_mode = true;
      }
      for (Leg& leg : legs_) {
        leg.mode = LegMode::Commanded;
        leg.command.reset();
        leg.last_command = now;  // agents get command_timeout to speak up
        leg.target_valid = false;
      }
      state_ = LifecycleState::Active;
      return {true, "active: motor mode entered on all motors"};
    case LifecycleTransition::Deactivate:
      if (state_ != LifecycleState::Active) return refuse("deactivate needs state active");
      for (Motor& m : motors_) sendSpecial(m, SpecialCommand::ExitMotorMode);
      for (Leg& leg : legs_) leg.mode = LegMode::Off;
      state_ = LifecycleState::Inactive;
      return {true, "inactive: motor mode left on all motors"};
    case LifecycleTransition::Cleanup:
      if (state_ != LifecycleState::Inactive) return refuse("cleanup needs state inactive");
      state_ = LifecycleState::Unconfigured;
      return {true, "unconfigured"};
  }
  return refuse("unknown transition");
}

void HardwareBridge::emergencyStop(bool engaged, const std::string& reason, TimePoint) {
  if (!engaged) {
    if (estop_) raise({-1, -1, bridge_fault::kEmergencyStop, fault_severity::kInfo, false,
                       "emergency stop released (" + reason + "); activate explicitly to resume"});
    estop_ = false;
    return;
  }
  // Every motor, whatever the bridge believes its mode to be: the stop must not depend on
  // that belief being right.
  for (Motor& m : motors_) sendSpecial(m, SpecialCommand::ExitMotorMode);
  for (Leg& leg : legs_) leg.mode = LegMode::Off;
  if (state_ == LifecycleState::Active) state_ = LifecycleState::Inactive;
  if (!estop_)
    raise({-1, -1, bridge_fault::kEmergencyStop, fault_severity::kRobotSafe, true,
           "emergency stop: motor mode left on all " + std::to_string(motors_.size()) + " motors (" + reason + ")"});
  estop_ = true;
}

bool HardwareBridge::setLegCommand(LegId leg, const LegVelocityCommand& command, TimePoint now) {
  if (!allFinite(command.velocity)) {
    ++counters_.rejected_commands;
    return false;
  }
  Leg& l = legs_[static_cast<std::size_t>(index(leg))];
  l.command = command;
  l.last_command = now;
  return true;
}

void HardwareBridge::send(Motor& m, const CanFrame& frame) {
  m.last_frame = frame;
  if (m.bus->send(frame)) {
    ++counters_.frames_sent;
    ++m.traffic->frames_sent;
    m.traffic->bits += static_cast<std::uint64_t>(canFrameBits(frame.length, false));
    ++m.in_flight;
  } else
    ++counters_.send_failures;  // a motor that hears nothing stops replying: caught as a missing reply
}

void HardwareBridge::sendSpecial(Motor& m, SpecialCommand command) {
  send(m, codec_.encodeSpecial(m.config->motor_id, command));
  if (command == SpecialCommand::ExitMotorMode) m.in_motor_mode = false;
}

void HardwareBridge::readBuses(TimePoint now) {
  for (auto& [name, bus] : buses_) {
    rx_.clear();
    bus->receive(rx_);
    BusTraffic& t = traffic_.at(name);
    for (const CanFrame& f : rx_) {
      if (!f.error) {
        ++t.frames_received;
        t.bits += static_cast<std::uint64_t>(canFrameBits(std::min<int>(f.length, 8), false));
        handleReply(bus, f, now);
        continue;
      }
      ++counters_.error_frames;
      if (bus_faulted_[name]) continue;  // one fault per bus until the next activation
      bus_faulted_[name] = true;
      const bool bus_off = (f.error_class & can_error::kBusOff) != 0;
      const int code = bus_off ? bridge_fault::kBusOff : bridge_fault::kCanErrorFrame;
      const std::string reason = name + ": CAN error frame: " + can_error::describe(f.error_class);
      if (state_ != LifecycleState::Active) {
        raise({-1, -1, code, fault_severity::kWarning, true, reason + " (bridge not active)"});
        continue;
      }
      for (LegId leg : kAllLegs)
        for (int j = 0; j < kJointsPerLeg; ++j)
          if (motor(leg, j).bus == bus) {
            faultLeg(index(leg), j, code, reason);
            break;
          }
    }
  }
}

void HardwareBridge::handleReply(const CanBus* bus, const CanFrame& frame, TimePoint now) {
  const auto id = codec_.replyMotorId(frame);
  Motor* m = nullptr;
  if (id)
    for (Motor& candidate : motors_)
      if (candidate.bus == bus && candidate.config->motor_id == *id) m = &candidate;
  if (!m) {
    ++counters_.unknown_frames;
    return;
  }
  const JointConfig& c = *m->config;
  const auto reply = codec_.decodeReply(frame, c.model.ranges);
  if (!reply) {
    ++counters_.unknown_frames;
    return;
  }
  ++counters_.replies;
  m->replied = true;
  // A motor answers its frames in order: the request of sample() is answered by the reply
  // that leaves none in flight (a late reply to the last command comes first and carries
  // the state from before the motors moved).
  if (m->in_flight > 0) --m->in_flight;
  if (m->in_flight == 0) m->awaiting_reply = false;
  m->last_reply = now;
  m->angle = c.jointAngle(reply->position);
  m->velocity = c.jointVelocity(reply->velocity);
  m->torque = c.jointTorque(reply->torque * c.model.reply_torque_scale);
  m->temperature = reply->temperature;
  m->error_code = reply->error_code.value_or(0);
}

void HardwareBridge::checkMotorFaults(TimePoint now) {
  for (LegId leg : kAllLegs) {
    for (int j = 0; j < kJointsPerLeg; ++j) {
      if (legs_[static_cast<std::size_t>(index(leg))].mode == LegMode::Faulted) break;
      Motor& m = motor(leg, j);
      if (!m.in_motor_mode) continue;
      const std::string who = m.config->label() + ": ";
      const double silent = seconds(now - m.last_reply);
      if (m.error_code != 0)
        faultLeg(index(leg), j, bridge_fault::kMotorError,
                 who + "motor reports error code " + std::to_string(m.error_code));
      else if (m.temperature && *m.temperature > map_.settings.max_temperature)
        faultLeg(index(leg), j, bridge_fault::kOverTemperature,
                 who + "temperature " + fixed(*m.temperature, 1) + " C above max_temperature_c " +
                     fixed(map_.settings.max_temperature, 1));
      else if (silent > map_.settings.reply_timeout)
        faultLeg(index(leg), j, bridge_fault::kMissingReply,
                 who + "no reply for " + fixed(silent) + " s (reply_timeout_s " + fixed(map_.settings.reply_timeout) +
                     ")");
    }
  }
}

void HardwareBridge::faultLeg(int leg, int joint, int code, const std::string& reason) {
  if (map_.settings.fault_policy == FaultPolicy::Robot) {
    const bool any_left = std::any_of(legs_.begin(), legs_.end(), [](const Leg& l) { return l.mode != LegMode::Faulted; });
    if (!any_left) return;
    for (int l = 0; l < kLegCount; ++l) makeLegSafe(l);
    raise({leg, joint, code, fault_severity::kRobotSafe, true, reason + "; every leg made safe (fault_policy robot)"});
    return;
  }
  if (legs_[static_cast<std::size_t>(leg)].mode == LegMode::Faulted) return;
  makeLegSafe(leg);
  raise({leg, joint, code, fault_severity::kLegSafe, true,
         reason + "; leg " + std::string(name(legFromIndex(leg))) + " made safe (motor mode left)"});
}

void HardwareBridge::makeLegSafe(int leg) {
  legs_[static_cast<std::size_t>(leg)].mode = LegMode::Faulted;
  for (int j = 0; j < kJointsPerLeg; ++j) {
    Motor& m = motor(legFromIndex(leg), j);
    if (m.in_motor_mode) sendSpecial(m, SpecialCommand::ExitMotorMode);
  }
}

void HardwareBridge::commandLeg(LegId id, double dt, TimePoint now) {
  Leg& leg = legs_[static_cast<std::size_t>(index(id))];
  if (leg.mode != LegMode::Commanded && leg.mode != LegMode::Holding) return;
  const BridgeSettings& s = map_.settings;
  const double stale = seconds(now - leg.last_command);
  const std::string leg_name(name(id));

  if (stale > s.passive_timeout) {
    leg.mode = LegMode::Passive;
    for (int j = 0; j < kJointsPerLeg; ++j) sendSpecial(motor(id, j), SpecialCommand::ExitMotorMode);
    raise({index(id), -1, bridge_fault::kCommandStalePassive, fault_severity::kLegSafe, true,
           leg_name + ": no leg command for " + fixed(stale) + " s (passive_timeout_s " + fixed(s.passive_timeout) +
               "): motor mode left, the leg is passive"});
    return;
  }
  const bool all_replied = motor(id, 0).replied && motor(id, 1).replied && motor(id, 2).replied;
  const bool hold = stale > s.command_timeout || !all_replied;
  if (stale > s.command_timeout && leg.mode != LegMode::Holding) {
    leg.mode = LegMode::Holding;
    raise({index(id), -1, bridge_fault::kCommandStaleHold, fault_severity::kWarning, true,
           leg_name + ": no leg command for " + fixed(stale) + " s (command_timeout_s " + fixed(s.command_timeout) +
               "): holding with damping"});
  } else if (!hold && leg.mode == LegMode::Holding) {
    leg.mode = LegMode::Commanded;
    leg.target_valid = false;
    raise({index(id), -1, bridge_fault::kCommandStaleHold, fault_severity::kInfo, false,
           leg_name + ": leg commands are back"});
  }

  if (hold) {
    // Damping only (kp = 0) at the measured angle: the leg yields to load but does not
    // fall freely, and no stale target is chased.
    leg.target_valid = false;
    for (int j = 0; j < kJointsPerLeg; ++j) {
      Motor& m = motor(id, j);
      const JointConfig& c = *m.config;
      m.target = m.angle;
      const MotorCommand cmd{c.motorPosition(m.angle), 0.0, 0.0, c.motorGain(s.hold_kd), 0.0};
      if (const auto frame = codec_.encodeCommand(c.motor_id, cmd, c.model.ranges)) send(m, *frame);
    }
    return;
  }

  // A swing starts its targets from the measured angles: integrated through a stance, they
  // lag the angles by the load's deflection (tau / kp: 0.12 rad at beta with the shipped
  // gains in the physical world), which the lift would otherwise spend unloading the leg
  // with its foot still on the ground. (With compliant_stance they already start there.)
  const bool stance = leg.command && leg.command->stance;
  if (!leg.target_valid || (leg.commanded_stance && !stance)) {
    for (int j = 0; j < kJointsPerLeg; ++j) motor(id, j).target = motor(id, j).angle;
    leg.target_valid = true;
  }
  leg.commanded_stance = stance;
  for (int j = 0; j < kJointsPerLeg; ++j) {
    Motor& m = motor(id, j);
    const JointConfig& c = *m.config;
    double v = leg.command ? leg.command->velocity[static_cast<std::size_t>(j)] : 0.0;
    if (std::abs(v) > c.max_velocity) {
      ++counters_.clamped_velocities;
      v = std::clamp(v, -c.max_velocity, c.max_velocity);
    }
    // In stance the body's motion moves the joints (the other stance legs, the ground): a
    // target integrated over many cycles would make this leg fight them. It starts from
    // the measured angle instead; in swing the target integrates, so that the foot keeps
    // to its path under load.
    const bool follow = s.compliant_stance && stance;
    double target = (follow ? m.angle : m.target) + v * dt;
    // The target never runs away from a joint that cannot follow (blocked, overloaded).
    target = std::clamp(target, m.angle - s.max_tracking_error, m.angle + s.max_tracking_error);
    if (!c.limits.contains(target)) {
      ++counters_.clamped_positions;
      target = c.limits.clamp(target);
      v = 0.0;
    }
    m.target = target;
    const MotorCommand cmd{c.motorPosition(target), c.motorVelocity(v), c.motorGain(c.kp), c.motorGain(c.kd),
                           c.motorTorque(feed_forward_[static_cast<std::size_t>(index(id))][j])};
    if (const auto frame = codec_.encodeCommand(c.motor_id, cmd, c.model.ranges)) send(m, *frame);
  }
}

void HardwareBridge::sample(TimePoint now) {
  if (state_ != LifecycleState::Active) return;
  // The replies still waiting are the motors' answers to the last commands, a state from
  // before they moved: read them now, or the first of them would count as the answer to
  // this request and sense() would report the state of one cycle ago (on a real bus, and
  // in the VM, they wait in the socket from the last actuate() to here).
  readBuses(now);
  for (Motor& m : motors_) {
    if (!m.in_motor_mode || !m.last_frame) continue;
    m.awaiting_reply = true;
    send(m, *m.last_frame);
  }
}

int HardwareBridge::repliesOutstanding() const {
  return static_cast<int>(std::count_if(motors_.begin(), motors_.end(), [](const Motor& m) { return m.awaiting_reply; }));
}

CycleOutput HardwareBridge::sense(TimePoint now) {
  const double dt = step(last_sense_, now);
  ++counters_.cycles;
  if (state_ == LifecycleState::Unconfigured) return estimate(dt, false);
  readBuses(now);
  for (Motor& m : motors_) {
    m.awaiting_reply = false;  // late replies count as the next ones
    m.in_flight = 0;           // and a lost one is forgotten
  }
  if (state_ == LifecycleState::Active) checkMotorFaults(now);
  return estimate(dt);
}

void HardwareBridge::actuate(TimePoint now) {
  const double dt = step(last_actuate_, now);
  if (state_ != LifecycleState::Active) return;
  checkMotorFaults(now);
  gravityFeedForward();
  for (LegId leg : kAllLegs) commandLeg(leg, dt, now);
}

// The legs whose agents are in stance carry the body's weight: each one's share by the
// static balance of the centre of mass over their feet (measured angles, the body taken
// level), held by tau = -J^T f (kinematics/leg_statics.hpp), sent as the motors'
// feed-forward torque.
void HardwareBridge::gravityFeedForward() {
  for (Eigen::Vector3d& t : feed_forward_) t.setZero();
  if (!map_.settings.gravity_feed_forward) return;
  const auto angles = [&](LegId id) { return JointAngles(motor(id, 0).angle, motor(id, 1).angle, motor(id, 2).angle); };
  std::vector<LegId> stance;
  std::vector<Eigen::Vector2d> feet;
  for (LegId id : kAllLegs) {
    const Leg& leg = legs_[static_cast<std::size_t>(index(id))];
    // A leg whose motors have not all replied holds with damping (commandLeg): no share.
    const bool replied = motor(id, 0).replied && motor(id, 1).replied && motor(id, 2).replied;
    if (leg.mode != LegMode::Commanded || !leg.command || !leg.command->stance || !replied) continue;
    stance.push_back(id);
    feet.push_back(kinematics_[static_cast<std::size_t>(index(id))].footPosition(angles(id)).head<2>());
  }
  const std::vector<double> force = staticSupportForces(feet, centre_of_mass_, weight_);
  for (std::size_t k = 0; k < stance.size(); ++k) {
    const std::size_t i = static_cast<std::size_t>(index(stance[k]));
    const Eigen::Vector3d tau = staticJointTorques(kinematics_[i].jacobian(angles(stance[k])), Eigen::Vector3d(0, 0, force[k]));
    if (tau.allFinite()) feed_forward_[i] = tau;  // angles are the codec's finite numbers; a stretched leg's J too
  }
}

CycleOutput HardwareBridge::estimate(double dt, bool sensors) {
  CycleOutput out;
  if (!sensors) {
    out.faults = std::move(pending_faults_);
    pending_faults_.clear();
    return out;
  }
  std::array<JointAngles, kLegCount> angles;
  std::array<bool, kLegCount> contact{};
  bool all_measured = true;
  for (LegId leg : kAllLegs) {
    LegSensorState& sensor = out.legs[static_cast<std::size_t>(index(leg))];
    sensor.measured = true;
    for (int j = 0; j < kJointsPerLeg; ++j) {
      const Motor& m = motor(leg, j);
      sensor.angle[j] = m.angle;
      sensor.velocity[j] = m.velocity;
      sensor.torque[j] = m.torque;
      sensor.measured = sensor.measured && m.replied;
    }
    if (sensor.measured) {
      // Static balance tau = -J^T f: the ground's force on the foot from the joint torques,
      // by damped least squares so that a stretched leg gives a bounded estimate.
      const Eigen::Matrix3d jac = kinematics_[static_cast<std::size_t>(index(leg))].jacobian(sensor.angle);
      const Eigen::Matrix3d jjt = jac * jac.transpose() + kForceDamping * kForceDamping * Eigen::Matrix3d::Identity();
      const Eigen::Vector3d force = -jjt.partialPivLu().solve(jac * sensor.torque);
      sensor.load = std::isfinite(force.z()) ? force.z() : 0.0;
      sensor.ground_contact = sensor.load > map_.settings.contact_load;
    }
    all_measured = all_measured && sensor.measured;
    angles[static_cast<std::size_t>(index(leg))] = sensor.angle;
    contact[static_cast<std::size_t>(index(leg))] = sensor.ground_contact;
  }
  if (all_measured) out.body = odometry_.update(angles, contact, dt);
  out.faults = std::move(pending_faults_);
  pending_faults_.clear();
  return out;
}

std::string HardwareBridge::summary() const {
  std::string legs;
  for (const Leg& l : legs_) legs += (legs.empty() ? "" : " ") + std::string(1, toString(l.mode)[0]);
  return std::string(toString(state_)) + (estop_ ? " (e-stop)" : "") + ", legs [" + legs + "], tx " +
         std::to_string(counters_.frames_sent) + " (" + std::to_string(counters_.send_failures) + " failed), rx " +
         std::to_string(counters_.replies) + ", unknown " + std::to_string(counters_.unknown_frames) + ", error frames " +
         std::to_string(counters_.error_frames);
}

}  // namespace walknet
