#include "walknet/sim_mujoco/mujoco_world.hpp"

#include <mujoco/mujoco.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "walknet/kinematics/angles.hpp"

namespace walknet {
namespace {

constexpr double kHalfPi = 1.5707963267948966;
constexpr const char* kJointNames[3] = {"alpha", "beta", "gamma"};
// Slips smaller than this are rounding, not slip [m] (as in the kinematic world).
constexpr double kSlipCounted = 1e-6;

// As leg_kinematics.cpp turns a joint frame by its axis error (roll, pitch, yaw).
Eigen::Matrix3d rotationFromError(const Eigen::Vector3d& rpy) {
  return (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

std::string quat(const Eigen::Matrix3d& r) {
  const Eigen::Quaterniond q(r);
  std::ostringstream s;
  s.precision(17);
  s << q.w() << ' ' << q.x() << ' ' << q.y() << ' ' << q.z();
  return s.str();
}

std::string vec(const Eigen::Vector3d& v) {
  std::ostringstream s;
  s.precision(17);
  s << v.x() << ' ' << v.y() << ' ' << v.z();
  return s.str();
}

std::string jointName(LegId leg, int joint) { return std::string(name(leg)) + "_" + kJointNames[joint]; }

void requirePositive(double value, const std::string& what) {
  if (!(value > 0) || !std::isfinite(value))
    throw std::invalid_argument("physical model: " + what + " must be a positive number, is " + std::to_string(value));
}

// What the physical world does not model yet: named, so that a scenario is never walked
// on flat ground while its file says otherwise.
void requireModelled(const WorldConfig& c) {
  std::vector<std::string> unmodelled;
  if (!c.blocks.empty()) unmodelled.push_back("blocks");
  if (!c.steps.empty()) unmodelled.push_back("steps");
  if (!c.ramps.empty()) unmodelled.push_back("ramps");
  if (!c.tiles.empty()) unmodelled.push_back("tiles");
  if (!c.compliant.empty()) unmodelled.push_back("compliant");
  if (!c.clamp_foot.empty()) unmodelled.push_back("clamp_foot");
  if (!c.block_stance.empty()) unmodelled.push_back("block_stance");
  if (!c.pull.empty()) unmodelled.push_back("pull");
  if (unmodelled.empty()) return;
  std::string list;
  for (const auto& u : unmodelled) list += (list.empty() ? "" : ", ") + u;
  throw std::invalid_argument("scenario '" + c.name + "': the physical world models flat ground only so far; not " +
                              "modelled: " + list + " (run it in sim_kinematic)");
}

}  // namespace

std::string mujocoModelXml(const RobotGeometry& robot, const PhysicalModelOptions& o) {
  requirePositive(o.physics_dt, "physics_dt");
  requirePositive(robot.body.mass, "body mass");
  requirePositive(robot.body.length, "body length");
  requirePositive(robot.body.width, "body width");
  requirePositive(robot.body.rest_height, "body rest_height");
  requirePositive(o.leg_linear_density, "leg_linear_density");
  requirePositive(o.segment_radius, "segment_radius");
  requirePositive(o.foot_radius, "foot_radius");
  requirePositive(o.friction, "friction");
  if (!(o.armature >= 0) || !std::isfinite(o.armature)) throw std::invalid_argument("physical model: armature must be >= 0");
  for (int j = 0; j < 3; ++j) requirePositive(o.drive[std::size_t(j)].max_torque, std::string(kJointNames[j]) + " max_torque");
  if (!robot.body.centre_of_mass.allFinite()) throw std::invalid_argument("physical model: body centre_of_mass is not finite");

  std::ostringstream x;
  x.precision(17);
  x << "<mujoco model=\"walknet\">\n"
    << "  <compiler angle=\"radian\" autolimits=\"true\"/>\n"
    // Euler: the MIT law's damping is explicit in the torque; at 1 kHz and these inertias
    // it is far inside the step's stability bound (docs/simulator.md).
    << "  <option timestep=\"" << o.physics_dt << "\" integrator=\"Euler\" gravity=\"0 0 -9.81\" cone=\"" << o.friction_cone << "\" impratio=\"" << o.impratio << "\" noslip_iterations=\"" << o.noslip_iterations << "\"/>\n"
    << "  <default>\n"
    << "    <joint type=\"hinge\" armature=\"" << o.armature << "\" limited=\"true\"/>\n"
    // Only the feet and the body box collide, with the ground alone: the segments are
    // visual, so that a leg crossing its neighbour or the body is not a collision.
    << "    <geom contype=\"0\" conaffinity=\"0\" condim=\"3\" friction=\"" << o.friction << " 0.005 0.0001\"/>\n"
    << "  </default>\n"
    << "  <worldbody>\n"
    << "    <geom name=\"floor\" type=\"plane\" size=\"0 0 1\" pos=\"0 0 0\" contype=\"1\" conaffinity=\"1\"/>\n"
    << "    <body name=\"torso\" pos=\"0 0 0\">\n"
    << "      <freejoint name=\"root\"/>\n"
    << "      <geom name=\"torso\" type=\"box\" pos=\"" << vec(robot.body.centre_of_mass) << "\" size=\""
    << robot.body.length / 2 << ' ' << robot.body.width / 2 << ' ' << robot.body.rest_height << "\" mass=\""
    << robot.body.mass << "\" contype=\"1\"/>\n";
  for (const LegGeometry& g : robot.legs) {
    const LegId leg = g.leg;
    const double s = sideSign(leg);
    requirePositive(g.coxa, std::string(name(leg)) + " coxa");
    requirePositive(g.femur, std::string(name(leg)) + " femur");
    requirePositive(g.tibia, std::string(name(leg)) + " tibia");
    if (!g.insertion.allFinite() || !std::isfinite(g.azimuth))
      throw std::invalid_argument("physical model: leg " + std::string(name(leg)) + " insertion or azimuth not finite");
    for (int j = 0; j < 3; ++j) {
      const JointLimits& l = g.limits[std::size_t(j)];
      if (!std::isfinite(l.lo) || !std::isfinite(l.hi) || !(l.lo < l.hi))
        throw std::invalid_argument("physical model: " + jointName(leg, j) + " limits must be finite with lo < hi");
      if (!g.axis_error[std::size_t(j)].allFinite())
        throw std::invalid_argument("physical model: " + jointName(leg, j) + " axis error not finite");
    }
    const auto range = [&](int j) {
      std::ostringstream r;
      r.precision(17);
      r << g.limits[std::size_t(j)].lo << ' ' << g.limits[std::size_t(j)].hi;
      return r.str();
    };
    const std::string n(name(leg));
    // The chain of LegKinematics::jointPositions: azimuth and axis error, alpha about -s z
    // (so that + protracts on both sides), coxa; beta about -y; femur; gamma about -y from
    // a tibia at right angles to the femur; tibia.
    const Eigen::Matrix3d coxa_frame =
        Eigen::AngleAxisd(g.azimuth, Eigen::Vector3d::UnitZ()).toRotationMatrix() * rotationFromError(g.axis_error[0]);
    const Eigen::Matrix3d femur_frame = rotationFromError(g.axis_error[1]);
    const Eigen::Matrix3d tibia_frame =
        rotationFromError(g.axis_error[2]) * Eigen::AngleAxisd(kHalfPi, Eigen::Vector3d::UnitY()).toRotationMatrix();
    x << "      <body name=\"" << n << "_coxa\" pos=\"" << vec(g.insertion) << "\" quat=\"" << quat(coxa_frame) << "\">\n"
      << "        <joint name=\"" << n << "_alpha\" axis=\"0 0 " << -s << "\" range=\"" << range(0) << "\"/>\n"
      << "        <geom type=\"capsule\" fromto=\"0 0 0 " << g.coxa << " 0 0\" size=\"" << o.segment_radius
      << "\" mass=\"" << o.leg_linear_density * g.coxa << "\"/>\n"
      << "        <body name=\"" << n << "_femur\" pos=\"" << g.coxa << " 0 0\" quat=\"" << quat(femur_frame) << "\">\n"
      << "          <joint name=\"" << n << "_beta\" axis=\"0 -1 0\" range=\"" << range(1) << "\"/>\n"
      << "          <geom type=\"capsule\" fromto=\"0 0 0 " << g.femur << " 0 0\" size=\"" << o.segment_radius
      << "\" mass=\"" << o.leg_linear_density * g.femur << "\"/>\n"
      << "          <body name=\"" << n << "_tibia\" pos=\"" << g.femur << " 0 0\" quat=\"" << quat(tibia_frame) << "\">\n"
      << "            <joint name=\"" << n << "_gamma\" axis=\"0 -1 0\" range=\"" << range(2) << "\"/>\n"
      << "            <geom type=\"capsule\" fromto=\"0 0 0 " << g.tibia << " 0 0\" size=\"" << o.segment_radius
      << "\" mass=\"" << o.leg_linear_density * g.tibia << "\"/>\n"
      // The foot's centre is the kinematic foot point; its sphere is massless (its mass
      // belongs to the tibia's density).
      << "            <geom name=\"" << n << "_foot\" type=\"sphere\" pos=\"" << g.tibia << " 0 0\" size=\""
      << o.foot_radius << "\" mass=\"0\" contype=\"1\"/>\n"
      << "          </body>\n"
      << "        </body>\n"
      << "      </body>\n";
  }
  x << "    </body>\n"
    << "  </worldbody>\n"
    << "  <actuator>\n";
  for (const LegGeometry& g : robot.legs)
    for (int j = 0; j < 3; ++j) {
      const double cap = o.drive[std::size_t(j)].max_torque;
      x << "    <motor name=\"" << jointName(g.leg, j) << "\" joint=\"" << jointName(g.leg, j) << "\" gear=\"1\" ctrlrange=\""
        << -cap << ' ' << cap << "\"/>\n";
    }
  x << "  </actuator>\n"
    << "</mujoco>\n";
  return x.str();
}

struct MujocoWorld::Mujoco {
  mjModel* model = nullptr;
  mjData* data = nullptr;
  int torso_body = -1;
  int torso_geom = -1;
  int floor_geom = -1;
  std::array<int, kLegCount> foot_geom{};
  std::array<std::array<int, 3>, kLegCount> qpos{};  // address of each joint's angle in qpos
  std::array<std::array<int, 3>, kLegCount> dof{};   // ... of its velocity in qvel
  std::array<std::array<int, 3>, kLegCount> actuator{};
  ~Mujoco() {
    if (data) mj_deleteData(data);
    if (model) mj_deleteModel(model);
  }
};

MujocoWorld::MujocoWorld(RobotGeometry robot, WorldConfig config, PhysicalModelOptions options)
    : robot_(std::move(robot)), config_(std::move(config)), options_(options), mj_(std::make_unique<Mujoco>()) {
  if (!(config_.dt > 0) || !std::isfinite(config_.dt))
    throw std::invalid_argument("world dt must be a positive number of seconds");
  requireModelled(config_);
  const std::string xml = mujocoModelXml(robot_, options_);
  const double ratio = config_.dt / options_.physics_dt;
  substeps_ = static_cast<int>(std::lround(ratio));
  if (substeps_ < 1 || std::abs(ratio - substeps_) > 1e-6)
    throw std::invalid_argument("world dt " + std::to_string(config_.dt) + " s is not a whole number of physics steps of " +
                                std::to_string(options_.physics_dt) + " s");

  // From memory: a virtual file system of one file (mjVFS is megabytes: on the heap).
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const char* file = "walknet.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), file, static_cast<int>(xml.size())) != 0)
    throw std::runtime_error("MuJoCo: cannot make the model's virtual file");
  const int slot = mj_findFileVFS(vfs.get(), file);
  std::memcpy(vfs->filedata[slot], xml.data(), xml.size());
  char error[1000] = "";
  mj_->model = mj_loadXML(file, vfs.get(), error, sizeof error);
  mj_deleteVFS(vfs.get());
  if (!mj_->model) throw std::invalid_argument(std::string("MuJoCo rejects the generated model: ") + error);
  mj_->data = mj_makeData(mj_->model);
  if (!mj_->data) throw std::runtime_error("MuJoCo: cannot allocate the model's data");
  const mjModel* m = mj_->model;
  mj_->torso_body = mj_name2id(m, mjOBJ_BODY, "torso");
  mj_->torso_geom = mj_name2id(m, mjOBJ_GEOM, "torso");
  mj_->floor_geom = mj_name2id(m, mjOBJ_GEOM, "floor");
  for (LegId leg : kAllLegs) {
    const int i = index(leg);
    mj_->foot_geom[std::size_t(i)] = mj_name2id(m, mjOBJ_GEOM, (std::string(name(leg)) + "_foot").c_str());
    for (int j = 0; j < 3; ++j) {
      const int joint = mj_name2id(m, mjOBJ_JOINT, jointName(leg, j).c_str());
      mj_->qpos[std::size_t(i)][std::size_t(j)] = m->jnt_qposadr[joint];
      mj_->dof[std::size_t(i)][std::size_t(j)] = m->jnt_dofadr[joint];
      mj_->actuator[std::size_t(i)][std::size_t(j)] = mj_name2id(m, mjOBJ_ACTUATOR, jointName(leg, j).c_str());
    }
  }

  // The start posture as the kinematic world puts it, on flat ground: the body origin at
  // start.height (plus the foot's radius, on which the foot's centre stands), each foot at
  // its offset from its insertion. Then dropped into physics and left to settle.
  mjData* d = mj_->data;
  const StartPosture& start = config_.start;
  d->qpos[0] = 0;
  d->qpos[1] = 0;
  d->qpos[2] = start.height + options_.foot_radius;
  d->qpos[3] = 1;
  d->qpos[4] = d->qpos[5] = d->qpos[6] = 0;
  for (LegId leg : kAllLegs) {
    const int i = index(leg);
    const LegGeometry& g = robot_.legs[std::size_t(i)];
    const Eigen::Vector3d offset(start.foot_x[std::size_t(i)], sideSign(leg) * start.stance_width, -start.height);
    target_[std::size_t(i)] = startPostureAngles(robot_, leg, g.insertion + offset);
    for (int j = 0; j < 3; ++j) d->qpos[mj_->qpos[std::size_t(i)][std::size_t(j)]] = target_[std::size_t(i)][j];
  }
  mj_forward(m, d);
  std::array<JointAngles, kLegCount> still;
  for (JointAngles& w : still) w.setZero();
  const Drive hold = [&] { return velocityDrive(still); };
  const int settle_steps = static_cast<int>(std::lround(options_.settle_time / options_.physics_dt));
  for (int k = 0; k < settle_steps; ++k) physicsStep(hold());
  // Tick 0's sensors: the last tick's length of the settling (its slip is not the walk's).
  runTick(hold);
  slip_.fill(0.0);
  physics_steps_ = 0;
  d->time = 0;
  std::array<JointAngles, kLegCount> angles;
  for (int i = 0; i < kLegCount; ++i) {
    angles[std::size_t(i)] = measuredAngles(i);
  }
  updateOutputs(angles, bodyPose(), false);
  // Tick 0 reports no motion: the settling is before the world's time begins.
  for (LegOutput& out : legs_) out.velocity.setZero();
  body_.forward_speed = body_.yaw_rate = 0;
}

MujocoWorld::~MujocoWorld() = default;

// mj_step computes the bodies' and geoms' positions before it integrates: after it, they
// are the state of 1 ms ago while qpos is the new one. The outputs read both, so the
// positions are brought up to the state (the contact forces stay the step's).
void MujocoWorld::positionsOfTheState() {
  mj_kinematics(mj_->model, mj_->data);
  mj_comPos(mj_->model, mj_->data);
}

// One tick of physics: substeps_ servo periods, what the sensors sum over them from zero,
// and the positions brought up to the state.
void MujocoWorld::runTick(const Drive& drive) {
  slip_.fill(0.0);
  force_sum_.fill(0.0);
  body_touched_ = false;
  for (int k = 0; k < substeps_; ++k) physicsStep(drive());
  positionsOfTheState();
}

double MujocoWorld::totalMass() const {
  double sum = 0;
  for (int b = 0; b < mj_->model->nbody; ++b) sum += mj_->model->body_mass[b];
  return sum;
}

JointAngles MujocoWorld::measuredAngles(int leg) const {
  JointAngles q;
  for (int j = 0; j < 3; ++j) q[j] = mj_->data->qpos[mj_->qpos[std::size_t(leg)][std::size_t(j)]];
  return q;
}

JointAngles MujocoWorld::measuredVelocity(int leg) const {
  JointAngles w;
  for (int j = 0; j < 3; ++j) w[j] = mj_->data->qvel[mj_->dof[std::size_t(leg)][std::size_t(j)]];
  return w;
}

Pose MujocoWorld::bodyPose() const {
  Pose pose;
  const mjData* d = mj_->data;
  const int b = mj_->torso_body;
  pose.translation = Eigen::Vector3d(d->xpos[3 * b], d->xpos[3 * b + 1], d->xpos[3 * b + 2]);
  // xmat is row-major.
  pose.rotation = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->xmat + 9 * b);
  return pose;
}

// The velocity commands as the MIT law's targets: q_des advanced by the commanded velocity
// qd_des over the period, within the limits and the tracking error, the joint map's gains.
JointImpedances MujocoWorld::velocityDrive(const std::array<JointAngles, kLegCount>& velocity) {
  const double h = options_.physics_dt;
  JointImpedances drive;
  for (int i = 0; i < kLegCount; ++i) {
    const LegGeometry& g = robot_.legs[std::size_t(i)];
    const JointAngles q = measuredAngles(i);
    JointAngles& target = target_[std::size_t(i)];
    for (int j = 0; j < 3; ++j) {
      const JointDrive& motor = options_.drive[std::size_t(j)];
      double t = g.limits[std::size_t(j)].clamp(target[j] + velocity[std::size_t(i)][j] * h);
      t = std::clamp(t, q[j] - options_.max_tracking_error, q[j] + options_.max_tracking_error);
      target[j] = t;
      drive[std::size_t(i)][std::size_t(j)] =
          JointImpedance{t, velocity[std::size_t(i)][j], motor.kp, motor.kd, 0.0, -motor.max_torque, motor.max_torque};
    }
  }
  return drive;
}

// One servo period: the MIT law at each joint, tau = kp (q_des - q) + kd (qd_des - qd) + tau_ff,
// within the command's torque range and the model's motor limit (so that the torque
// reported is the one applied); no command, no torque.
void MujocoWorld::physicsStep(const JointImpedances& drive) {
  const mjModel* m = mj_->model;
  mjData* d = mj_->data;
  const double h = options_.physics_dt;
  for (int i = 0; i < kLegCount; ++i) {
    const JointAngles q = measuredAngles(i);
    const JointAngles qd = measuredVelocity(i);
    for (int j = 0; j < 3; ++j) {
      const std::optional<JointImpedance>& c = drive[std::size_t(i)][std::size_t(j)];
      const double cap = options_.drive[std::size_t(j)].max_torque;
      const double tau =
          c ? std::clamp(std::clamp(c->kp * (c->position - q[j]) + c->kd * (c->velocity - qd[j]) + c->torque,
                                    c->min_torque, c->max_torque),
                         -cap, cap)
            : 0.0;
      torque_[std::size_t(i)][j] = tau;
      d->ctrl[mj_->actuator[std::size_t(i)][std::size_t(j)]] = tau;
    }
  }
  mj_step(m, d);
  ++physics_steps_;
  // Slip: the speed over the ground of the foot's material point at its contact, while it
  // carries load (a foot that rolls on its sphere as the tibia turns does not slip).
  const GroundContacts contacts = groundContacts();
  body_touched_ = body_touched_ || contacts.body_on_ground;
  for (int i = 0; i < kLegCount; ++i) {
    force_sum_[std::size_t(i)] += contacts.normal_force[std::size_t(i)];
    if (contacts.normal_force[std::size_t(i)] <= options_.contact_force) continue;
    mjtNum velocity6[6];  // angular then linear, world frame, at the geom's centre
    mj_objectVelocity(m, d, mjOBJ_GEOM, mj_->foot_geom[std::size_t(i)], velocity6, 0);
    const Eigen::Vector3d angular(velocity6[0], velocity6[1], velocity6[2]);
    const Eigen::Vector3d linear(velocity6[3], velocity6[4], velocity6[5]);
    const Eigen::Vector3d centre = Eigen::Map<const Eigen::Vector3d>(d->geom_xpos + 3 * mj_->foot_geom[std::size_t(i)]);
    const Eigen::Vector3d at_contact = linear + angular.cross(contacts.point[std::size_t(i)] - centre);
    slip_[std::size_t(i)] += at_contact.head<2>().norm() * h;
  }
  for (int k = 0; k < m->nq; ++k)
    if (!std::isfinite(d->qpos[k]))
      throw std::runtime_error("MuJoCo diverged (non-finite state) at tick " + std::to_string(tick_));
}

void MujocoWorld::step(const LegCommands& commands) {
  std::array<JointAngles, kLegCount> velocity{};
  for (int i = 0; i < kLegCount; ++i) {
    const LegCommandInput& c = commands[std::size_t(i)];
    velocity[std::size_t(i)].setZero();
    if (!c.valid) continue;
    // NaN never reaches a motor: a non-finite command keeps the leg's targets where they are.
    if (!c.velocity.allFinite()) {
      ++counters_.non_finite_commands;
      continue;
    }
    velocity[std::size_t(i)] = c.velocity.cwiseMax(-config_.max_joint_speed).cwiseMin(config_.max_joint_speed);
  }
  advance([&] { return velocityDrive(velocity); });
}

void MujocoWorld::stepMotors(const JointImpedances& commands) {
  JointImpedances drive = commands;
  for (auto& leg : drive)
    for (std::optional<JointImpedance>& c : leg) {
      if (!c) continue;
      const bool finite = std::isfinite(c->position) && std::isfinite(c->velocity) && std::isfinite(c->kp) &&
                          std::isfinite(c->kd) && std::isfinite(c->torque) && !std::isnan(c->min_torque) &&
                          !std::isnan(c->max_torque);
      if (!finite) {
        ++counters_.non_finite_commands;
        c.reset();
      }
    }
  // The firmware holds its command: the same at every physics step of the tick.
  advance([&] { return drive; });
}

// One tick: its physics, then the outputs against the tick before.
void MujocoWorld::advance(const Drive& drive) {
  std::array<JointAngles, kLegCount> previous_angles;
  for (int i = 0; i < kLegCount; ++i) {
    previous_angles[std::size_t(i)] = legs_[std::size_t(i)].angles;
  }
  const Pose previous_pose = body_.pose;
  runTick(drive);
  ++tick_;
  ++counters_.steps;
  updateOutputs(previous_angles, previous_pose, true);
}

MujocoWorld::GroundContacts MujocoWorld::groundContacts() const {
  const mjModel* m = mj_->model;
  const mjData* d = mj_->data;
  GroundContacts g;
  for (int c = 0; c < d->ncon; ++c) {
    const mjContact& contact = d->contact[c];
    const int other = contact.geom1 == mj_->floor_geom ? contact.geom2 : contact.geom2 == mj_->floor_geom ? contact.geom1 : -1;
    if (other < 0) continue;
    if (other == mj_->torso_geom) g.body_on_ground = true;
    for (int i = 0; i < kLegCount; ++i) {
      if (other != mj_->foot_geom[std::size_t(i)]) continue;
      mjtNum force[6];
      mj_contactForce(m, d, c, force);  // in the contact frame: force[0] along the normal
      g.normal_force[std::size_t(i)] += std::abs(force[0]);
      g.point[std::size_t(i)] = Eigen::Vector3d(contact.pos[0], contact.pos[1], contact.pos[2]);
    }
  }
  return g;
}

void MujocoWorld::updateOutputs(const std::array<JointAngles, kLegCount>& previous_angles, const Pose& previous_pose,
                                bool count_events) {
  const mjData* d = mj_->data;
  const double dt = config_.dt;
  // The load is the mean normal force over the tick's physics steps, as a force sensor
  // filtered at the tick's rate reports it: the force at one instant drops to 0 for a
  // single 1 ms step now and then in a loaded stance (the contact's chatter), and a
  // contact sensor read at that instant reported a lift-off in mid-stance.
  std::array<double, kLegCount> normal_force{};
  for (int i = 0; i < kLegCount; ++i) normal_force[std::size_t(i)] = force_sum_[std::size_t(i)] / substeps_;
  const bool body_on_ground = body_touched_;
  const Pose pose = bodyPose();
  int on_ground = 0;
  double largest_slip = 0;
  std::vector<Eigen::Vector2d> support;
  for (int i = 0; i < kLegCount; ++i) {
    LegOutput& out = legs_[std::size_t(i)];
    const bool was_on_ground = out.ground_contact;
    out.angles = measuredAngles(i);
    // The mean over the tick, as the kinematic world reports it (and as an encoder's
    // difference would), not the instant's velocity at the last physics step.
    out.velocity = (out.angles - previous_angles[std::size_t(i)]) / dt;
    out.load = normal_force[std::size_t(i)];
    out.tarsus = 0.0;  // no tarsus spring: the compliance is the motors'
    out.ground_contact = out.load > options_.contact_force;
    out.obstacle = {};
    out.foot_world = Eigen::Map<const Eigen::Vector3d>(d->geom_xpos + 3 * mj_->foot_geom[std::size_t(i)]);
    out.slip = slip_[std::size_t(i)];
    if (out.ground_contact) {
      ++on_ground;
      support.push_back(out.foot_world.head<2>());
    }
    largest_slip = std::max(largest_slip, out.slip);
    if (count_events) {
      if (out.ground_contact && !was_on_ground) ++counters_.touch_downs;
      if (!out.ground_contact && was_on_ground) ++counters_.lift_offs;
      if (out.slip > kSlipCounted) ++counters_.slips;
    }
  }
  const bool was_fallen = body_.fallen;
  body_.pose = pose;
  body_.roll_pitch_yaw = pose.rollPitchYaw();
  const Eigen::Vector3d moved = pose.translation - previous_pose.translation;
  body_.forward_speed = moved.dot(pose.rotation.col(0)) / dt;
  body_.yaw_rate = wrapAngle(body_.roll_pitch_yaw.z() - previous_pose.rollPitchYaw().z()) / dt;
  body_.height = pose.translation.z();  // flat ground at z = 0
  body_.legs_in_stance = on_ground;
  body_.fallen = body_on_ground || body_.height < options_.fallen_height;
  const int b = mj_->torso_body;
  const Eigen::Vector2d com(d->subtree_com[3 * b], d->subtree_com[3 * b + 1]);
  body_.stability_margin = support.size() >= 3 ? stabilityMargin(convexHull(support), com) : kNoSupportPolygon;
  body_.supported = !body_.fallen && support.size() >= 3 && body_.stability_margin > 0;
  body_.strain = 0.0;
  body_.slip = largest_slip;
  if (count_events && body_.fallen && !was_fallen) ++counters_.falls;
  if (count_events && !body_.fallen && was_fallen) ++counters_.lifts;
}

}  // namespace walknet
