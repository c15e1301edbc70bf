#include "walknet/sim_kinematic/can_motors.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "walknet/kinematics/leg_statics.hpp"

namespace walknet {

double jointVelocity(const JointImpedance& c, double angle, double dt) {
  if (!(dt > 0.0)) throw std::invalid_argument("jointVelocity: dt must be > 0");
  const double error = c.position - angle;
  if (c.kp <= 0.0) return c.kd > 0.0 ? c.velocity : 0.0;
  if (c.kd <= 0.0) return error / dt;
  const double rate = c.kp / c.kd;  // [1/s]
  return (error + c.velocity / rate) * -std::expm1(-rate * dt) / dt;
}

LegCommands KinematicMotorWorld::jointVelocities(const JointImpedances& commands, double dt) const {
  LegCommands velocities;
  for (LegId leg : kAllLegs) {
    LegCommandInput& in = velocities[static_cast<std::size_t>(index(leg))];
    for (int j = 0; j < kJointsPerLeg; ++j) {
      const auto& c = commands[static_cast<std::size_t>(index(leg))][static_cast<std::size_t>(j)];
      if (!c) continue;  // a motor out of motor mode gives no torque: its joint stays
      in.velocity[j] = jointVelocity(*c, world_.leg(leg).angles[j], dt);
      in.valid = true;
    }
  }
  return velocities;
}

void KinematicMotorWorld::step(const JointImpedances& commands, double dt) { world_.step(jointVelocities(commands, dt), dt); }

JointState KinematicMotorWorld::joint(LegId id, int joint) const {
  const LegOutput& leg = world_.leg(id);
  return {leg.angles[joint], leg.velocity[joint], jointTorques(id)[joint]};
}

Eigen::Vector3d KinematicMotorWorld::jointTorques(LegId id) const {
  const LegOutput& leg = world_.leg(id);
  if (!leg.ground_contact) return Eigen::Vector3d::Zero();
  const Eigen::Vector3d force_body = world_.body().pose.rotation.transpose() * Eigen::Vector3d(0.0, 0.0, leg.load);
  // Static balance, the relation hw_bridge inverts for its load estimate.
  return staticJointTorques(world_.kinematics(id).jacobian(leg.angles), force_body);
}

WorldMotors::WorldMotors(KinematicWorld& world, JointMap map, const MotorCodec& codec,
                         std::map<std::string, CanBus*> buses)
    : WorldMotors(std::make_unique<KinematicMotorWorld>(world), std::move(map), codec, std::move(buses)) {}

WorldMotors::WorldMotors(std::unique_ptr<MotorWorld> owned, JointMap map, const MotorCodec& codec,
                         std::map<std::string, CanBus*> buses)
    : WorldMotors(*owned, std::move(map), codec, std::move(buses)) {
  owned_world_ = std::move(owned);
}

WorldMotors::WorldMotors(MotorWorld& world, JointMap map, const MotorCodec& codec,
                         std::map<std::string, CanBus*> buses)
    : world_(world), map_(std::move(map)), codec_(codec), buses_(std::move(buses)) {
  std::map<std::string, std::vector<CanFilter>> filters;
  for (std::size_t i = 0; i < motors_.size(); ++i) {
    Motor& m = motors_[i];
    m.config = &map_.joints[i];
    m.bus = busOf(*m.config, buses_);
    m.firmware.emplace(m.config->motor_id, m.config->model.ranges, true, m.config->model.reply_torque_scale);
    filters[m.config->bus].push_back({static_cast<std::uint32_t>(m.config->motor_id), 0x7FF});
  }
  for (auto& [name, bus] : buses_) bus->setFilters(filters[name]);
}

std::size_t WorldMotors::serviceBuses(const std::function<void()>& before_answering,
                                      const std::function<void()>& before_request) {
  rx_.clear();
  for (auto& [name, bus] : buses_) {
    bus_rx_.clear();
    bus->receive(bus_rx_);
    for (const CanFrame& f : bus_rx_) rx_.emplace_back(bus, f);
  }
  // In the order they were sent across the buses (the kernel's receive stamps): frames of
  // several buses read at once would otherwise come bus by bus, the state request on one
  // bus before the command on the next.
  std::stable_sort(rx_.begin(), rx_.end(),
                   [](const auto& a, const auto& b) { return a.second.timestamp_us < b.second.timestamp_us; });
  if (!rx_.empty() && before_answering) before_answering();
  for (const auto& [bus, f] : rx_) {
    if (f.error) continue;
    if (before_request)
      if (const Motor* m = motorFor(*bus, f); m && m->armed && m->last_frame && *m->last_frame == f) before_request();
    handle(*bus, f);
  }
  return rx_.size();
}

void WorldMotors::disarm() {
  for (Motor& m : motors_) m.armed = false;
}

WorldMotors::Motor* WorldMotors::motorFor(const CanBus& bus, const CanFrame& frame) {
  const auto id = codec_.commandMotorId(frame);
  if (id)
    for (Motor& candidate : motors_)
      if (candidate.bus == &bus && candidate.config->motor_id == *id) return &candidate;
  return nullptr;
}

void WorldMotors::handle(CanBus& bus, const CanFrame& frame) {
  Motor* m = motorFor(bus, frame);
  if (!m) {
    ++counters_.unknown_frames;
    return;
  }
  ++counters_.frames_received;
  if (m->last_frame && *m->last_frame == frame)
    ++counters_.repeated_frames;
  else
    m->armed = true;
  m->last_frame = frame;
  switch (m->firmware->receive(codec_, frame)) {
    case FirmwareFrame::EnterMotorMode:
    case FirmwareFrame::ExitMotorMode:
    case FirmwareFrame::SetZero: ++counters_.special_frames; break;
    case FirmwareFrame::Command: ++counters_.commands; break;
    case FirmwareFrame::IgnoredCommand: ++counters_.ignored_commands; break;
    case FirmwareFrame::Unknown: ++counters_.unknown_frames; return;
  }
  const auto reply = m->firmware->reply(codec_, shaft(*m));
  if (!reply) return;  // a silent motor
  if (bus.send(*reply))
    ++counters_.replies_sent;
  else
    ++counters_.send_failures;
}

ShaftState WorldMotors::shaft(const Motor& m) const {
  const JointConfig& c = *m.config;
  const JointState joint = world_.joint(c.leg, c.joint);
  return {c.motorPosition(joint.angle), c.motorVelocity(joint.velocity), c.motorTorque(joint.torque)};
}

JointImpedance WorldMotors::jointCommand(const Motor& m) const {
  const JointConfig& c = *m.config;
  const MotorCommand& command = m.firmware->command();
  // Motor side -> joint side: the gains back through the gear (JointConfig::motorGain),
  // the torques forward through it (a reversed motor swaps the ends of its range).
  const double g2 = c.gear_ratio * c.gear_ratio;
  const MotorRanges& ranges = m.firmware->ranges();
  const double a = c.jointTorque(ranges.torque.min), b = c.jointTorque(ranges.torque.max);
  return {c.jointAngle(command.position), c.jointVelocity(command.velocity), command.kp * g2, command.kd * g2,
          c.jointTorque(command.torque), std::min(a, b), std::max(a, b)};
}

JointImpedances WorldMotors::commands() const {
  JointImpedances commands;
  for (const Motor& m : motors_)
    if (m.firmware->motorMode())
      commands[static_cast<std::size_t>(index(m.config->leg))][static_cast<std::size_t>(m.config->joint)] = jointCommand(m);
  return commands;
}

Eigen::Vector3d WorldMotors::jointTorques(LegId leg) const {
  return {world_.joint(leg, 0).torque, world_.joint(leg, 1).torque, world_.joint(leg, 2).torque};
}

void WorldMotors::step(double dt) {
  world_.step(commands(), dt);
  ++counters_.steps;
}

int WorldMotors::motorsInMotorMode() const {
  return static_cast<int>(
      std::count_if(motors_.begin(), motors_.end(), [](const Motor& m) { return m.firmware->motorMode(); }));
}

}  // namespace walknet
