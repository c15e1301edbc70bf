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
#include "walknet/kinematics/leg_statics.hpp"

namespace walknet {
namespace {

constexpr double kHalfPi = 1.5707963267948966;
constexpr double kGravity = 9.81;  // the model's gravity [m/s^2]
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
// on other ground than its file says.
void requireModelled(const WorldConfig& c) {
  if (!c.compliant.empty() && !c.ramps.empty())
    throw std::invalid_argument("scenario '" + c.name + "': the physical world does not model compliant ground on " +
                                "a ramped floor (run it in sim_kinematic)");
  bool along_x = false, along_y = false;
  for (const Ramp& r : c.ramps) (r.along_y ? along_y : along_x) = true;
  if (along_x && along_y)
    throw std::invalid_argument("scenario '" + c.name + "': the physical world builds a sloped floor from ramps along " +
                                "one axis only; this one has ramps along x and along y");
}

// Each column is a MuJoCo box: more than this many (a tile field of fine tiles) would
// make a model of megabytes and a slow start for nothing a walk of minutes meets.
constexpr std::size_t kMaxColumns = 20000;
// The ground's geoms reach this far below its lowest point [m].
constexpr double kGroundDepth = 1.0;

// A static box of the ground: half sizes, centre, orientation, and further attributes
// (a soft patch's contact).
void groundBox(std::ostream& x, int& count, const Eigen::Vector3d& half, const Eigen::Vector3d& centre,
               const Eigen::Matrix3d& rotation = Eigen::Matrix3d::Identity(), const std::string& attributes = "") {
  x << "    <geom name=\"ground_" << count++ << "\" type=\"box\" size=\"" << vec(half) << "\" pos=\"" << vec(centre)
    << "\" quat=\"" << quat(rotation) << "\" contype=\"1\" conaffinity=\"1\"" << (attributes.empty() ? "" : " ")
    << attributes << "/>\n";
}

// A soft patch's contact (MuJoCo's soft constraint, solref = (time constant, damping
// ratio), a constant impedance d): under an unconstrained acceleration a0 (about g for a
// standing robot) a foot sinks at first at (1 - d) a0 tau / 2 and comes to rest
// (1 - d) a0 tau^2 zeta^2 deep. Solved for the patch's sink_rate and max_sink.
constexpr double kSoftImpedance = 0.9;
std::string softContact(const CompliantPatch& patch) {
  const double a = (1.0 - kSoftImpedance) * kGravity;
  const double tau = std::max(2.0 * patch.sink_rate / a, 0.002);
  const double zeta = std::sqrt(patch.max_sink / (a * tau * tau));
  std::ostringstream s;
  s.precision(17);
  s << "solref=\"" << tau << ' ' << zeta << "\" solimp=\"" << kSoftImpedance << ' ' << kSoftImpedance << " 0.001\"";
  return s.str();
}

// The floor: a plane at the terrain's floor, or with ramps (all along one axis, see
// requireModelled) its piecewise-linear profile as one box per straight piece, each
// turned about the other axis so that its top face is the piece; the pieces meet at
// their top edges, and the outer two run level to the world's extent. With compliant
// patches (on a level floor) it is boxes on the grid of the patches' edges, each cell
// inside a patch soft as its patch.
void floorXml(std::ostream& x, int& count, const Terrain& terrain, const std::vector<CompliantPatch>& patches,
              double bottom) {
  const std::vector<Ramp>& ramps = terrain.ramps();
  if (!patches.empty()) {
    std::vector<double> xs{-kWorldExtent, kWorldExtent}, ys{-kWorldExtent, kWorldExtent};
    for (const CompliantPatch& p : patches) {
      xs.insert(xs.end(), {std::clamp(p.x_lo, -kWorldExtent, kWorldExtent), std::clamp(p.x_hi, -kWorldExtent, kWorldExtent)});
      ys.insert(ys.end(), {std::clamp(p.y_lo, -kWorldExtent, kWorldExtent), std::clamp(p.y_hi, -kWorldExtent, kWorldExtent)});
    }
    for (std::vector<double>* v : {&xs, &ys}) {
      std::sort(v->begin(), v->end());
      v->erase(std::unique(v->begin(), v->end()), v->end());
    }
    const double top = terrain.floor();
    for (std::size_t i = 0; i + 1 < xs.size(); ++i)
      for (std::size_t j = 0; j + 1 < ys.size(); ++j) {
        const double cx = 0.5 * (xs[i] + xs[i + 1]), cy = 0.5 * (ys[j] + ys[j + 1]);
        const Eigen::Vector3d half(0.5 * (xs[i + 1] - xs[i]), 0.5 * (ys[j + 1] - ys[j]), 0.5 * (top - bottom));
        const Eigen::Vector3d centre(cx, cy, 0.5 * (top + bottom));
        const auto soft = std::find_if(patches.begin(), patches.end(), [&](const CompliantPatch& p) { return p.coversXY(cx, cy); });
        groundBox(x, count, half, centre, Eigen::Matrix3d::Identity(),
                  soft != patches.end() ? softContact(*soft) : std::string());
      }
    return;
  }
  if (ramps.empty()) {
    x << "    <geom name=\"floor\" type=\"plane\" size=\"0 0 1\" pos=\"0 0 " << terrain.floor()
      << "\" contype=\"1\" conaffinity=\"1\"/>\n";
    return;
  }
  const bool along_y = ramps.front().along_y;
  std::vector<double> breaks{-kWorldExtent, kWorldExtent};
  for (const Ramp& r : ramps) breaks.insert(breaks.end(), {r.from, r.to});
  std::sort(breaks.begin(), breaks.end());
  breaks.erase(std::unique(breaks.begin(), breaks.end()), breaks.end());
  const auto level = [&](double s) { return along_y ? terrain.floorHeight(0, s) : terrain.floorHeight(s, 0); };
  for (std::size_t k = 0; k + 1 < breaks.size(); ++k) {
    const double s0 = breaks[k], s1 = breaks[k + 1], h0 = level(s0), h1 = level(s1);
    const double length = std::hypot(s1 - s0, h1 - h0), slope = std::atan2(h1 - h0, s1 - s0);
    // In the (s, z) plane: the top edge's middle, and the box's centre a half depth below it
    // along the piece's normal.
    const double depth = std::max(kGroundDepth, 0.5 * (std::max(h0, h1) - bottom));
    const double sm = 0.5 * (s0 + s1) + 0.5 * depth * std::sin(slope), zm = 0.5 * (h0 + h1) - 0.5 * depth * std::cos(slope);
    if (along_y)
      groundBox(x, count, {kWorldExtent, 0.5 * length, 0.5 * depth}, {0, sm, zm},
                Eigen::AngleAxisd(slope, Eigen::Vector3d::UnitX()).toRotationMatrix());
    else
      groundBox(x, count, {0.5 * length, kWorldExtent, 0.5 * depth}, {sm, 0, zm},
                Eigen::AngleAxisd(-slope, Eigen::Vector3d::UnitY()).toRotationMatrix());
  }
}

}  // namespace

std::string mujocoModelXml(const RobotGeometry& robot, const PhysicalModelOptions& o, const Terrain& terrain,
                           const std::vector<CompliantPatch>& compliant) {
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
  const std::vector<Block> columns = terrain.columns();
  if (columns.size() > kMaxColumns)
    throw std::invalid_argument("physical model: the terrain has " + std::to_string(columns.size()) +
                                " columns (blocks, levels, tiles); the physical world builds each as a box, at most " +
                                std::to_string(kMaxColumns) + ": use larger tiles or a smaller field");

  std::ostringstream x;
  x.precision(17);
  x << "<mujoco model=\"walknet\">\n"
    << "  <compiler angle=\"radian\" autolimits=\"true\"/>\n"
    // Euler: the MIT law's damping is explicit in the torque; at 1 kHz and these inertias
    // it is far inside the step's stability bound (docs/simulator.md).
    << "  <option timestep=\"" << o.physics_dt << "\" integrator=\"Euler\" gravity=\"0 0 " << -kGravity << "\" cone=\"" << o.friction_cone << "\" impratio=\"" << o.impratio << "\" noslip_iterations=\"" << o.noslip_iterations << "\"/>\n"
    << "  <default>\n"
    << "    <joint type=\"hinge\" armature=\"" << o.armature << "\" limited=\"true\"/>\n"
    // Only the ground collides with the robot (body box, feet, femurs and tibias): a leg
    // crossing its neighbour or the body is not a collision.
    << "    <geom contype=\"0\" conaffinity=\"0\" condim=\"3\" friction=\"" << o.friction << " 0.005 0.0001\"/>\n"
    << "  </default>\n"
    << "  <worldbody>\n";
  // The ground: the floor, and every column as a box from below the floor to its top.
  double lowest = terrain.floor();
  for (const Ramp& r : terrain.ramps()) lowest += std::min(0.0, r.rise);
  const double bottom = lowest - kGroundDepth;
  int ground_geoms = 0;
  floorXml(x, ground_geoms, terrain, compliant, bottom);
  for (const Block& b : columns) {
    const Eigen::Vector3d lo(b.x_lo, b.y_lo, bottom), hi(b.x_hi, b.y_hi, b.height);
    if (!(hi.array() > lo.array()).all()) continue;  // a column below the floor's bottom is no ground
    groundBox(x, ground_geoms, 0.5 * (hi - lo), 0.5 * (hi + lo));
  }
  x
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
      << "          <geom name=\"" << n << "_femur\" type=\"capsule\" fromto=\"0 0 0 " << g.femur << " 0 0\" size=\""
      << o.segment_radius << "\" mass=\"" << o.leg_linear_density * g.femur << "\" contype=\"1\"/>\n"
      << "          <body name=\"" << n << "_tibia\" pos=\"" << g.femur << " 0 0\" quat=\"" << quat(tibia_frame) << "\">\n"
      << "            <joint name=\"" << n << "_gamma\" axis=\"0 -1 0\" range=\"" << range(2) << "\"/>\n"
      << "            <geom name=\"" << n << "_tibia\" type=\"capsule\" fromto=\"0 0 0 " << g.tibia << " 0 0\" size=\""
      << o.segment_radius << "\" mass=\"" << o.leg_linear_density * g.tibia << "\" contype=\"1\"/>\n"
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
    // A clamped foot (scenario clamp_foot): its centre held at a point of the world,
    // switched on and placed while the clamp holds (MujocoWorld::clampFeet).
    << "  <equality>\n";
  for (const LegGeometry& g : robot.legs)
    x << "    <connect name=\"" << name(g.leg) << "_clamp\" body1=\"" << name(g.leg) << "_tibia\" anchor=\"" << g.tibia
      << " 0 0\" active=\"false\"/>\n";
  x << "  </equality>\n"
    << "</mujoco>\n";
  return x.str();
}

struct MujocoWorld::Mujoco {
  mjModel* model = nullptr;
  mjData* data = nullptr;
  int torso_body = -1;
  int torso_geom = -1;
  std::array<int, kLegCount> foot_geom{}, tibia_geom{}, femur_geom{};
  std::array<int, kLegCount> clamp{};  // the foot's connect constraint
  std::array<std::array<int, 3>, kLegCount> qpos{};  // address of each joint's angle in qpos
  std::array<std::array<int, 3>, kLegCount> dof{};   // ... of its velocity in qvel
  std::array<std::array<int, 3>, kLegCount> actuator{};
  // The world body's geoms are the ground.
  bool ground(int geom) const { return model->geom_bodyid[geom] == 0; }
  ~Mujoco() {
    if (data) mj_deleteData(data);
    if (model) mj_deleteModel(model);
  }
};

MujocoWorld::MujocoWorld(RobotGeometry robot, WorldConfig config, PhysicalModelOptions options)
    : robot_(std::move(robot)),
      config_(std::move(config)),
      options_(options),
      mj_(std::make_unique<Mujoco>()),
      terrain_(config_.blocks, config_.steps, config_.tiles, config_.ramps),
      pull_start_(config_.pull.size()) {
  if (!(config_.dt > 0) || !std::isfinite(config_.dt))
    throw std::invalid_argument("world dt must be a positive number of seconds");
  requireModelled(config_);
  const std::string xml = mujocoModelXml(robot_, options_, terrain_, config_.compliant);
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
  for (LegId leg : kAllLegs) {
    const int i = index(leg);
    const std::string n(name(leg));
    mj_->foot_geom[std::size_t(i)] = mj_name2id(m, mjOBJ_GEOM, (n + "_foot").c_str());
    mj_->tibia_geom[std::size_t(i)] = mj_name2id(m, mjOBJ_GEOM, (n + "_tibia").c_str());
    mj_->femur_geom[std::size_t(i)] = mj_name2id(m, mjOBJ_GEOM, (n + "_femur").c_str());
    mj_->clamp[std::size_t(i)] = mj_name2id(m, mjOBJ_EQUALITY, (n + "_clamp").c_str());
    for (int j = 0; j < 3; ++j) {
      const int joint = mj_name2id(m, mjOBJ_JOINT, jointName(leg, j).c_str());
      mj_->qpos[std::size_t(i)][std::size_t(j)] = m->jnt_qposadr[joint];
      mj_->dof[std::size_t(i)][std::size_t(j)] = m->jnt_dofadr[joint];
      mj_->actuator[std::size_t(i)][std::size_t(j)] = mj_name2id(m, mjOBJ_ACTUATOR, jointName(leg, j).c_str());
    }
  }

  // The start posture as the kinematic world puts it: the body origin start.height above
  // the ground under it (plus the foot's radius, on which the foot's centre stands), each
  // foot at its offset from its insertion, on the ground under it. Then left to settle.
  mjData* d = mj_->data;
  const StartPosture& start = config_.start;
  for (JointAngles& t : feed_forward_) t.setZero();  // Eigen's vectors start uninitialised
  for (const LegGeometry& g : robot_.legs) kinematics_.emplace_back(g);
  const double body_z = terrain_.surfaceHeight(0, 0) + start.height + options_.foot_radius;
  d->qpos[0] = 0;
  d->qpos[1] = 0;
  d->qpos[2] = body_z;
  d->qpos[3] = 1;
  d->qpos[4] = d->qpos[5] = d->qpos[6] = 0;
  for (LegId leg : kAllLegs) {
    const int i = index(leg);
    const LegGeometry& g = robot_.legs[std::size_t(i)];
    Eigen::Vector3d foot = g.insertion + Eigen::Vector3d(start.foot_x[std::size_t(i)], sideSign(leg) * start.stance_width, 0);
    foot.z() = terrain_.surfaceHeight(foot.x(), foot.y()) + options_.foot_radius - body_z;
    target_[std::size_t(i)] = startPostureAngles(robot_, leg, foot);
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
  body_load_sum_ = 0.0;
  for (Eigen::Vector3d& n : face_normal_) n.setZero();
  tibia_touched_.fill(false);
  femur_touched_.fill(false);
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
      drive[std::size_t(i)][std::size_t(j)] = JointImpedance{
          t, velocity[std::size_t(i)][j], motor.kp, motor.kd, feed_forward_[std::size_t(i)][j], -motor.max_torque, motor.max_torque};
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
  applyPull();
  mj_step(m, d);
  ++physics_steps_;
  // Slip: the speed over the ground of the foot's material point at its contact, while it
  // carries load (a foot that rolls on its sphere as the tibia turns does not slip).
  const GroundContacts contacts = groundContacts();
  body_load_sum_ += contacts.body_load;
  for (int i = 0; i < kLegCount; ++i) {
    const std::size_t l = std::size_t(i);
    force_sum_[l] += contacts.load[l];
    if (!contacts.face_normal[l].isZero()) face_normal_[l] = contacts.face_normal[l];
    tibia_touched_[l] = tibia_touched_[l] || contacts.tibia_touches[l];
    femur_touched_[l] = femur_touched_[l] || contacts.femur_touches[l];
    if (contacts.load[l] <= options_.contact_force) continue;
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

bool MujocoWorld::active(const std::vector<LegWindow>& windows, int leg) const {
  return std::any_of(windows.begin(), windows.end(),
                     [&](const LegWindow& w) { return index(w.leg) == leg && w.window.contains(time()); });
}

// Scenario clamp_foot: a foot on the ground while its window is open is held where it
// stands (a connect constraint to the world at its centre) until the window closes.
void MujocoWorld::clampFeet() {
  mjModel* m = mj_->model;
  for (int i = 0; i < kLegCount; ++i) {
    const std::size_t l = std::size_t(i);
    const bool hold = active(config_.clamp_foot, i) && (clamped_[l] || legs_[l].ground_contact);
    if (hold == clamped_[l]) continue;
    const int eq = mj_->clamp[l];
    if (hold) {
      const double* centre = mj_->data->geom_xpos + 3 * mj_->foot_geom[l];
      for (int k = 0; k < 3; ++k) m->eq_data[mjNEQDATA * eq + 3 + k] = centre[k];  // the anchor on the world
    }
    m->eq_active[eq] = hold ? 1 : 0;
    clamped_[l] = hold;
  }
}

// Scenario pull: the body's origin is pulled along the pull's line to a point that moves
// at the pull's velocity from where the body was when the pull began (the kinematic world
// moves the body at it): a critically damped spring of the robot's mass and natural
// period 2 pi pull_time_constant, its force capped, as a hand that tugs.
void MujocoWorld::applyPull() {
  mjData* d = mj_->data;
  mjtNum* force = d->xfrc_applied + 6 * mj_->torso_body;
  std::fill(force, force + 6, 0.0);
  if (config_.pull.empty()) return;
  const Eigen::Vector3d at = bodyPose().translation;
  for (std::size_t p = 0; p < config_.pull.size(); ++p) {
    const BodyPull& pull = config_.pull[p];
    if (!pull.window.contains(time()) || pull.velocity.norm() == 0) {
      pull_start_[p].reset();
      continue;
    }
    if (!pull_start_[p]) pull_start_[p] = std::make_pair(at, d->time);
    const Eigen::Vector3d along = pull.velocity.normalized();
    mjtNum velocity6[6];
    mj_objectVelocity(mj_->model, d, mjOBJ_BODY, mj_->torso_body, velocity6, 0);
    const double speed = Eigen::Vector3d(velocity6[3], velocity6[4], velocity6[5]).dot(along);
    const double behind = (pull_start_[p]->first + pull.velocity * (d->time - pull_start_[p]->second) - at).dot(along);
    const double omega = 1.0 / options_.pull_time_constant, mass = totalMass();
    const double cap = options_.max_pull_weights * mass * kGravity;
    const double f =
        std::clamp(mass * (omega * omega * behind + 2 * omega * (pull.velocity.norm() - speed)), -cap, cap);
    for (int k = 0; k < 3; ++k) force[k] += f * along[k];
  }
}

void MujocoWorld::step(const LegCommands& commands) {
  std::array<JointAngles, kLegCount> velocity{};
  for (int i = 0; i < kLegCount; ++i) {
    const LegCommandInput& c = commands[std::size_t(i)];
    velocity[std::size_t(i)].setZero();
    if (!c.valid) continue;
    // Scenario block_stance: a leg standing in its window is held where it is (its motors
    // keep their targets), whatever it is commanded.
    if (legs_[std::size_t(i)].ground_contact && active(config_.block_stance, i)) continue;
    // A swing starts its targets from where the joints are, as hw_bridge's do: in stance
    // they lag the angles by what the feed-forward leaves of the load (without it tau / kp,
    // 0.12 rad at beta), which the lift would otherwise spend unloading the leg with the
    // foot still on the ground (measured at 0.15 m/s without the feed-forward: 44 % of the
    // swing ticks loaded, 2.23 m in 20 s; from the angles: 32 %, 2.67 m).
    if (commanded_stance_[std::size_t(i)] && !c.stance) target_[std::size_t(i)] = measuredAngles(i);
    commanded_stance_[std::size_t(i)] = c.stance;
    // NaN never reaches a motor: a non-finite command keeps the leg's targets where they are.
    if (!c.velocity.allFinite()) {
      ++counters_.non_finite_commands;
      continue;
    }
    velocity[std::size_t(i)] = c.velocity.cwiseMax(-config_.max_joint_speed).cwiseMin(config_.max_joint_speed);
  }
  gravityFeedForward(commands);
  advance([&] { return velocityDrive(velocity); });
}

// The stance legs' share of the weight as their motors' feed-forward torque, so that the
// position targets need not lag under load (docs/simulator.md, "Motors"): each stance
// foot's vertical force by the static balance of the whole robot's centre of mass over the
// stance feet, and the joint torques that hold it, from the state at the tick's start.
void MujocoWorld::gravityFeedForward(const LegCommands& commands) {
  for (JointAngles& t : feed_forward_) t.setZero();
  if (!options_.gravity_feed_forward) return;
  std::vector<int> stance;
  std::vector<Eigen::Vector2d> feet;
  for (int i = 0; i < kLegCount; ++i)
    if (commands[std::size_t(i)].valid && commanded_stance_[std::size_t(i)]) {
      stance.push_back(i);
      feet.push_back(legs_[std::size_t(i)].foot_world.head<2>());
    }
  const int b = mj_->torso_body;
  const Eigen::Vector2d com(mj_->data->subtree_com[3 * b], mj_->data->subtree_com[3 * b + 1]);
  const std::vector<double> force = staticSupportForces(feet, com, totalMass() * kGravity);
  const Eigen::Matrix3d to_body = bodyPose().rotation.transpose();
  for (std::size_t k = 0; k < stance.size(); ++k) {
    const std::size_t i = std::size_t(stance[k]);
    feed_forward_[i] =
        staticJointTorques(kinematics_[i].jacobian(measuredAngles(int(i))), to_body * Eigen::Vector3d(0, 0, force[k]));
  }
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
  clampFeet();
  runTick(drive);
  ++tick_;
  ++counters_.steps;
  updateOutputs(previous_angles, previous_pose, true);
}

MujocoWorld::GroundContacts MujocoWorld::groundContacts() const {
  const mjModel* m = mj_->model;
  const mjData* d = mj_->data;
  GroundContacts g;
  for (Eigen::Vector3d& n : g.face_normal) n.setZero();  // Eigen's vectors start uninitialised
  for (int c = 0; c < d->ncon; ++c) {
    const mjContact& contact = d->contact[c];
    const bool ground_first = mj_->ground(contact.geom1);
    if (!ground_first && !mj_->ground(contact.geom2)) continue;
    const int other = ground_first ? contact.geom2 : contact.geom1;
    // The contact frame's rows: the normal (from geom1 to geom2), two tangents; the force
    // in it pushes geom2 along the normal. The ground's force on `other`, world frame:
    mjtNum f[6];
    mj_contactForce(m, d, c, f);
    const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> frame(contact.frame);
    const double sign = ground_first ? 1.0 : -1.0;
    const Eigen::Vector3d on_other = sign * frame.transpose() * Eigen::Vector3d(f[0], f[1], f[2]);
    const Eigen::Vector3d outward = sign * frame.row(0).transpose();
    if (other == mj_->torso_geom) g.body_load += std::max(0.0, on_other.z());
    for (int i = 0; i < kLegCount; ++i) {
      const std::size_t l = std::size_t(i);
      if (other == mj_->tibia_geom[l]) g.tibia_touches[l] = true;
      if (other == mj_->femur_geom[l]) g.femur_touches[l] = true;
      if (other != mj_->foot_geom[l]) continue;
      g.load[l] += std::max(0.0, on_other.z());
      g.point[l] = Eigen::Vector3d(contact.pos[0], contact.pos[1], contact.pos[2]);
      if (std::abs(outward.z()) < options_.face_normal_z) g.face_normal[l] = outward;
    }
  }
  return g;
}

void MujocoWorld::updateOutputs(const std::array<JointAngles, kLegCount>& previous_angles, const Pose& previous_pose,
                                bool count_events) {
  const mjData* d = mj_->data;
  const double dt = config_.dt;
  // The load is the mean vertical force of the ground over the tick's physics steps, as a force sensor
  // filtered at the tick's rate reports it: the force at one instant drops to 0 for a
  // single 1 ms step now and then in a loaded stance (the contact's chatter), and a
  // contact sensor read at that instant reported a lift-off in mid-stance.
  std::array<double, kLegCount> load{};
  for (int i = 0; i < kLegCount; ++i) load[std::size_t(i)] = force_sum_[std::size_t(i)] / substeps_;
  // Lying on the ground: the body box carries a good part of the weight (a belly that only
  // brushes a step's edge while the legs carry it has not fallen).
  const bool body_on_ground = body_load_sum_ / substeps_ > options_.fallen_weight_share * totalMass() * kGravity;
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
    out.load = load[std::size_t(i)];
    out.tarsus = 0.0;  // no tarsus spring: the compliance is the motors'
    // A Schmitt trigger, as a foot switch or a thresholded force sensor has: a foot that
    // lands softly carries a few newtons for a tick or two before the body's weight comes
    // onto it, and one threshold made it touch down, lift off and touch down again.
    out.ground_contact = out.load > (out.ground_contact ? options_.release_force : options_.contact_force);
    out.obstacle = {};
    if (!out.ground_contact) {
      // What the avoidance reflex is told of a leg off the ground (as the kinematic world
      // tells it of a swinging one): r1 / r4 a side face the foot touched, in front of it
      // or across (not one behind it: a ledge it has passed); r2 the tibia, r3 the femur
      // (the knee's segment) on the ground.
      const Eigen::Vector3d normal = pose.rotation.transpose() * face_normal_[std::size_t(i)];
      if (!normal.isZero() && !(normal.x() > std::abs(normal.y())))
        out.obstacle[std::abs(normal.x()) >= std::abs(normal.y()) ? kFootBlockedForward : kFootBlockedSideways] = 1.0;
      if (tibia_touched_[std::size_t(i)]) out.obstacle[kTibiaInBlock] = 1.0;
      if (femur_touched_[std::size_t(i)]) out.obstacle[kKneeInBlock] = 1.0;
      if (count_events && std::any_of(out.obstacle.begin(), out.obstacle.end(), [](double r) { return r > 0; }))
        ++counters_.obstacle_hits;
    }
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
  body_.height = pose.translation.z() - terrain_.surfaceHeight(pose.translation.x(), pose.translation.y());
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
