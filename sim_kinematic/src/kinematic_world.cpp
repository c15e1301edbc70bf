#include "walknet/sim_kinematic/kinematic_world.hpp"

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "walknet/kinematics/angles.hpp"

namespace walknet {
namespace {

constexpr double kGravity = 9.81;  // [m/s^2]
// A foot or knee this close to a block face or top touches it without being inside [m].
constexpr double kBlockMargin = 1e-4;
// A fit whose feet are this far from one line (BodyFit::conditioning) decides lift-offs.
constexpr double kWellConditionedFit = 0.01;
// Slips smaller than this are rounding, not slip [m].
constexpr double kSlipCounted = 1e-6;
// A stance foot commanded this far above its ground point (under the pose the other feet
// give) carries no load and leaves the body fit [m]; it loses ground contact only at
// lift_off_height, which acts as the contact sensor's hysteresis.
constexpr double kUnloadTolerance = 1e-3;
// A stance foot its leg lifts faster than this (its commanded position above its ground
// point under the present pose, the spring as it is) leaves the fit at once: 1 mm in a
// 10 ms step. A rate, not a distance: per step a foot rises by speed × dt, so a distance
// would keep a lifting foot in the fit at short steps (at 1 kHz below 1 m/s), where it
// drags the body down as the other feet's springs give, and the robot never lifts a leg.
constexpr double kUnloadSpeed = 0.1;  // [m/s]

}  // namespace

JointAngles yieldToFace(const LegKinematics& kin, const LegGeometry& geometry, const Pose& pose, JointAngles q,
                        const Eigen::Vector3d& on_face, const Eigen::Vector3d& normal) {
  const Eigen::Vector3d slide_to = pose.toBody(on_face);
  for (int iteration = 0; iteration < 8; ++iteration) {
    const Eigen::Vector3d error = slide_to - kin.footPosition(q);
    if (error.norm() < 1e-9) break;
    const Eigen::Matrix3d jacobian = kin.jacobian(q);
    // Damped: a stretched leg (a singular Jacobian) moves little, not wildly.
    const Eigen::Matrix3d damped = jacobian * jacobian.transpose() + 1e-6 * Eigen::Matrix3d::Identity();
    const JointAngles step = jacobian.transpose() * damped.ldlt().solve(error);
    if (!step.allFinite()) break;
    q = geometry.clampToLimits(q + step);
  }
  const Eigen::Vector3d normal_body = pose.rotation.transpose() * normal;
  for (int iteration = 0; iteration < 8; ++iteration) {
    const double depth = normal.dot(on_face - pose.toWorld(kin.footPosition(q)));
    if (depth <= 0) break;
    Eigen::Vector3d gradient = kin.jacobian(q).transpose() * normal_body;
    for (int j = 0; j < 3; ++j)
      if ((gradient[j] > 0 && q[j] >= geometry.limits[j].hi) || (gradient[j] < 0 && q[j] <= geometry.limits[j].lo))
        gradient[j] = 0;
    if (gradient.squaredNorm() < 1e-12) break;
    q = geometry.clampToLimits(q + (depth + 1e-9) * gradient / gradient.squaredNorm());
  }
  return q;
}

struct KinematicWorld::LiftOffFit {
  Pose pose;
  bool determined = false;
  double strain = 0.0;
  std::array<bool, kLegCount> in_fit{};
  std::array<bool, kLegCount> unloaded{};  // commanded above the ground: not in the fit
  std::array<bool, kLegCount> lifted{};    // ... by its own leg (the others: the body rose away from them)
};

KinematicWorld::KinematicWorld(RobotGeometry robot, WorldConfig config)
    : robot_(std::move(robot)),
      config_(std::move(config)),
      terrain_(config_.blocks, config_.steps, config_.tiles, config_.ramps),
      rng_(config_.seed) {
  if (!(config_.dt > 0) || !std::isfinite(config_.dt))
    throw std::invalid_argument("world dt must be a positive number of seconds");
  for (Eigen::Vector2d& u : drift_velocity_) u.setZero();
  for (const LegGeometry& g : robot_.legs) {
    kinematics_.emplace_back(g);
    LegGeometry femur_only = g;
    femur_only.tibia = 0.0;
    femur_kinematics_.emplace_back(femur_only);
  }
  const StartPosture& start = config_.start;
  pose_.translation = Eigen::Vector3d(0, 0, terrain_.surfaceHeight(0, 0) + start.height);
  for (LegId leg : kAllLegs) {
    const int i = index(leg);
    const LegGeometry& g = robot_.legs[i];
    const Eigen::Vector3d offset(start.foot_x[i], sideSign(leg) * start.stance_width, -start.height);
    Eigen::Vector3d foot = pose_.toWorld(g.insertion + offset);
    foot.z() = terrain_.surfaceHeight(foot.x(), foot.y());
    angles_[i] = startPostureAngles(robot_, leg, pose_.toBody(foot));
    contact_[i] = true;
    ground_point_[i] = foot;
  }
  updateOutputs(angles_, pose_, config_.dt);
}

bool KinematicWorld::active(const std::vector<LegWindow>& windows, int leg) const {
  return std::any_of(windows.begin(), windows.end(),
                     [&](const LegWindow& w) { return index(w.leg) == leg && w.window.contains(time()); });
}

// Step 1: q_cmd = clamp(q + w dt) with |w| capped at max_joint_speed.
JointAngles KinematicWorld::commandedAngles(int leg, const LegCommandInput& command, double dt) {
  JointAngles w = JointAngles::Zero();
  if (command.valid) {
    if (command.velocity.allFinite())
      w = command.velocity.cwiseMax(-config_.max_joint_speed).cwiseMin(config_.max_joint_speed);
    else
      ++counters_.non_finite_commands;
  }
  return robot_.legs[leg].clampToLimits(angles_[leg] + w * dt);
}

// Soft ground moves under the feet that stand on it: sinking, and a seeded wander whose
// velocity is an Ornstein-Uhlenbeck process (world_config.hpp, CompliantPatch).
void KinematicWorld::moveCompliantGround(double dt) {
  const double keep = std::exp(-dt / kDriftCorrelationTime);
  for (int i = 0; i < kLegCount; ++i) {
    if (!contact_[i]) continue;
    Eigen::Vector3d& p = ground_point_[i];
    for (const CompliantPatch& patch : config_.compliant) {
      if (!patch.coversXY(p.x(), p.y())) continue;
      const double sink = std::min(sink_[i] + patch.sink_rate * dt, patch.max_sink);
      p.z() -= std::max(0.0, sink - sink_[i]);
      sink_[i] = std::max(sink_[i], sink);
      if (patch.drift > 0) {
        // Exact update over dt; the stationary RMS per axis is drift / sqrt(2 tau), so that
        // over times much longer than tau the foot spreads as drift * sqrt(t).
        const double rms = patch.drift / std::sqrt(2.0 * kDriftCorrelationTime);
        const double kick = rms * std::sqrt(1.0 - keep * keep);
        Eigen::Vector2d& u = drift_velocity_[i];
        u = keep * u + kick * Eigen::Vector2d(unit_normal_(rng_), unit_normal_(rng_));
        p.head<2>() += u * dt;
      }
      break;
    }
  }
}

// The angles on the straight joint-space path from `from` to `to` at which the foot first
// meets the ground (bisection; both ends are within the joint limits, so every point between
// them is). A foot below the surface already at `from` — lifted off soft ground it had sunk
// into, not yet out of it — is in the ground wherever the command takes it: `to`.
JointAngles KinematicWorld::whereThePathMeetsTheGround(int leg, const Pose& pose, const JointAngles& from,
                                                       const JointAngles& to) const {
  auto below = [&](const JointAngles& q) {
    const Eigen::Vector3d foot = pose.toWorld(kinematics_[leg].footPosition(q));
    return foot.z() <= terrain_.surfaceHeight(foot.x(), foot.y());
  };
  if (below(from)) return to;
  double above = 0.0, under = 1.0;
  for (int iteration = 0; iteration < 20; ++iteration) {
    const double mid = 0.5 * (above + under);
    (below(from + mid * (to - from)) ? under : above) = mid;
  }
  return from + under * (to - from);
}

// A held leg (block_stance) cannot step or push, so the other feet move the body and drag
// its foot along the ground; but it still stands on the ground and carries its share of
// the weight. Its foot joins the fit at the ground point under where the other feet carry
// it. (Left out of the fit, it held nothing up: with the legs beside it in the air the
// body rolled about the line of the other side's feet, lifting it off the ground its
// neighbours were counting on.) Dragged against higher ground (a tile's side face) it is
// not pushed up onto it: it stays out of the fit.
void KinematicWorld::holdFrozenFeetUnderTheBody(const std::array<Eigen::Vector3d, kLegCount>& body_feet,
                                                const std::array<bool, kLegCount>& frozen,
                                                std::array<bool, kLegCount>& in_fit) {
  if (std::none_of(frozen.begin(), frozen.end(), [](bool f) { return f; })) return;
  std::vector<Eigen::Vector3d> body, world;
  for (int i = 0; i < kLegCount; ++i) {
    if (!in_fit[i]) continue;
    body.push_back(body_feet[i]);
    world.push_back(ground_point_[i]);
  }
  const BodyFit others = fitBodyPose(body, world, pose_);
  // Other feet nearly on one line (a side's legs, the legs beside the held one in the air)
  // do not say how the body rolls about it: then the foot stays where it was.
  const Pose& carried = others.determined && others.conditioning >= kWellConditionedFit ? others.pose : pose_;
  for (int i = 0; i < kLegCount; ++i) {
    if (!frozen[i]) continue;
    const Eigen::Vector3d foot = carried.toWorld(body_feet[i]);
    const double ground = terrain_.surfaceHeight(foot.x(), foot.y()) - sink_[i];
    if (ground > ground_point_[i].z() + config_.lift_off_height) continue;
    ground_point_[i] = Eigen::Vector3d(foot.x(), foot.y(), ground);
    in_fit[i] = true;
  }
}

// Step 3: Kabsch fit of the commanded body-frame feet (at their tarsus springs' present
// deflection) to their world points. Contact is unilateral: a foot cannot pull the body
// down. First the feet the legs lift (above their ground points under the present pose,
// the springs as they are, faster than kUnloadSpeed; a held leg lifts nothing) leave the fit; then, iteratively, the
// foot highest above its ground point under the pose the other feet give — with its spring
// fully extended (`reach`): a spring lets a foot follow the ground the body rises away from by
// leg_compliance — if by more than kUnloadTolerance, is unloaded and the rest are fitted
// again. A foot without which the others could not hold the body up (fewer than three, or
// the centre of mass outside their polygon) is unloaded only when it is above by
// lift_off_height: then the body falls.
KinematicWorld::LiftOffFit KinematicWorld::fitWithLiftOff(const std::array<Eigen::Vector3d, kLegCount>& body_feet,
                                                          const std::array<Eigen::Vector3d, kLegCount>& reach,
                                                          std::array<bool, kLegCount> in_fit,
                                                          const std::array<bool, kLegCount>& may_lift,
                                                          const std::array<bool, kLegCount>& frozen,
                                                          const Pose& fallback, double dt) const {
  std::vector<Eigen::Vector3d> body, world;
  LiftOffFit out;
  // Feet the legs actively lift (above their ground points under the present pose, by
  // more than kUnloadSpeed × dt) leave the fit first, highest first, as long as the others
  // still hold the body.
  for (;;) {
    int highest = -1;
    double highest_lift = kUnloadSpeed * dt;
    for (int i = 0; i < kLegCount; ++i) {
      if (!in_fit[i] || !may_lift[i] || frozen[i]) continue;
      const double lift = fallback.toWorld(body_feet[i]).z() - ground_point_[i].z();
      std::array<bool, kLegCount> others = in_fit;
      others[i] = false;
      if (lift > highest_lift && (supportMargin(fallback, others) > 0 || lift > config_.lift_off_height)) {
        highest_lift = lift;
        highest = i;
      }
    }
    if (highest < 0) break;
    in_fit[highest] = false;
    out.unloaded[highest] = true;
    out.lifted[highest] = true;
  }
  for (;;) {
    out.in_fit = in_fit;
    body.clear();
    world.clear();
    for (int i = 0; i < kLegCount; ++i) {
      if (!in_fit[i]) continue;
      body.push_back(body_feet[i]);
      world.push_back(ground_point_[i]);
    }
    const BodyFit fit = fitBodyPose(body, world, fallback);
    out.determined = fit.determined;
    out.pose = fit.pose;  // the fallback when not determined
    out.strain = fit.max_residual;
    if (!fit.determined) return out;
    int highest = -1;
    double highest_lift = kUnloadTolerance;
    for (int i = 0; i < kLegCount; ++i) {
      if (!in_fit[i] || !may_lift[i]) continue;
      std::array<bool, kLegCount> others = in_fit;
      others[i] = false;
      body.clear();
      world.clear();
      for (int j = 0; j < kLegCount; ++j) {
        if (!others[j]) continue;
        body.push_back(body_feet[j]);
        world.push_back(ground_point_[j]);
      }
      const BodyFit without = fitBodyPose(body, world, fit.pose);
      if (!without.determined) continue;
      const double lift = without.pose.toWorld(reach[i]).z() - ground_point_[i].z();
      // Without a foot the others cannot hold up, the body would tip onto it: it stays
      // loaded unless it is pulled clear of the ground, and then the body falls. Feet
      // nearly on one line say nothing about the roll about that line (millimetres of
      // noise decide it): a foot is never judged from such a fit.
      if (without.conditioning < kWellConditionedFit) continue;
      const double needed = supportMargin(without.pose, others) > 0 ? kUnloadTolerance : config_.lift_off_height;
      if (lift > needed && lift > highest_lift) {
        highest_lift = lift;
        highest = i;
      }
    }
    if (highest < 0) return out;
    in_fit[highest] = false;
    out.unloaded[highest] = true;
  }
}

double KinematicWorld::supportMargin(const Pose& pose, const std::array<bool, kLegCount>& feet) const {
  std::vector<Eigen::Vector2d> polygon;
  for (int i = 0; i < kLegCount; ++i)
    if (feet[i]) polygon.push_back(ground_point_[i].head<2>());
  const double margin = stabilityMargin(polygon, pose.toWorld(robot_.body.centre_of_mass).head<2>());
  return std::isfinite(margin) ? margin : kNoSupportPolygon;
}

double KinematicWorld::heightAboveSurface(const Pose& pose) const {
  const Eigen::Vector3d& t = pose.translation;
  return t.z() - terrain_.surfaceHeight(t.x(), t.y());
}

// Step 5: the body lies on the ground, level, where it was (x, y, yaw kept).
Pose KinematicWorld::fallenPose(const Pose& from) const {
  const Eigen::Vector3d rpy = from.rollPitchYaw();
  Eigen::Vector3d t = from.translation;
  t.z() = terrain_.surfaceHeight(t.x(), t.y()) + robot_.body.rest_height;
  return Pose::fromRollPitchYaw(Eigen::Vector3d(0, 0, rpy.z()), t);
}

// After a fall: feet at or below the surface stand on it, the others hang in the air. A
// foot the falling body pushed into the ground is put on the surface; if the leg cannot
// reach the point straight above, the foot slides out or in along the ground, to the
// nearest point the leg can reach within its limits.
void KinematicWorld::settleFeetOnGround(const Pose& pose) {
  constexpr double kSearchStep = 0.005, kSearchRange = 0.3;  // [m]
  for (int i = 0; i < kLegCount; ++i) {
    tarsus_[i] = 0.0;
    const Eigen::Vector3d foot = pose.toWorld(kinematics_[i].footPosition(angles_[i]));
    if (foot.z() > terrain_.surfaceHeight(foot.x(), foot.y()) + config_.lift_off_height) {
      contact_[i] = false;
      continue;
    }
    contact_[i] = true;
    sink_[i] = 0.0;
    drift_velocity_[i].setZero();
    const Eigen::Vector3d insertion = pose.toWorld(robot_.legs[i].insertion);
    Eigen::Vector2d outward = (foot - insertion).head<2>();
    outward = outward.norm() > 1e-9 ? Eigen::Vector2d(outward.normalized()) : Eigen::Vector2d(1, 0);
    ground_point_[i] = Eigen::Vector3d(foot.x(), foot.y(), terrain_.surfaceHeight(foot.x(), foot.y()));
    for (double offset = 0.0; offset <= kSearchRange; offset = offset > 0 ? -offset : -offset + kSearchStep) {
      const Eigen::Vector2d xy = foot.head<2>() + offset * outward;
      const Eigen::Vector3d candidate(xy.x(), xy.y(), terrain_.surfaceHeight(xy.x(), xy.y()));
      const IkSolution ik = kinematics_[i].inverse(pose.toBody(candidate));
      if (ik.reachable && ik.within_limits) {
        angles_[i] = ik.angles;
        ground_point_[i] = candidate;
        break;
      }
    }
  }
}

void KinematicWorld::step(const LegCommands& commands, double dt) {
  if (!(dt > 0) || !std::isfinite(dt)) throw std::invalid_argument("KinematicWorld::step: dt must be > 0 s and finite");
  const std::array<JointAngles, kLegCount> previous = angles_;
  const Pose previous_pose = pose_;

  // Step 1: commanded angles; a leg held in stance (block_stance) keeps its joints.
  std::array<bool, kLegCount> frozen{}, clamped{}, in_fit{}, may_lift{};
  std::array<JointAngles, kLegCount> commanded{};
  std::array<Eigen::Vector3d, kLegCount> commanded_feet{}, sprung_feet{}, reach{};
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();  // the tarsus springs' axis, body frame
  const double travel = config_.leg_compliance;
  for (int i = 0; i < kLegCount; ++i) {
    commanded[i] = commandedAngles(i, commands[i], dt);
    frozen[i] = contact_[i] && active(config_.block_stance, i);
    clamped[i] = contact_[i] && active(config_.clamp_foot, i);
    if (frozen[i]) commanded[i] = angles_[i];
    commanded_feet[i] = kinematics_[i].footPosition(commanded[i]);
    sprung_feet[i] = commanded_feet[i] + tarsus_[i] * up;
    reach[i] = commanded_feet[i] - travel * up;
    in_fit[i] = contact_[i] && !frozen[i];
    may_lift[i] = contact_[i] && !clamped[i];
  }
  moveCompliantGround(dt);
  holdFrozenFeetUnderTheBody(sprung_feet, frozen, in_fit);

  // Step 3: the body pose from the loaded feet on the ground.
  const LiftOffFit fit = fitWithLiftOff(sprung_feet, reach, in_fit, may_lift, frozen, pose_, dt);
  Pose pose = pose_;
  std::array<bool, kLegCount> unloaded{}, lifted{};
  body_.strain = 0.0;
  if (!fallen_) {
    if (fit.determined) pose = fit.pose;
    unloaded = fit.unloaded;
    lifted = fit.lifted;
    body_.strain = fit.strain;
  } else if (fit.determined && heightAboveSurface(fit.pose) > robot_.body.rest_height + kUnloadTolerance &&
             supportMargin(fit.pose, fit.in_fit) > 0) {
    // The legs push the body up off the ground: it stands again.
    fallen_ = false;
    ++counters_.lifts;
    pose = fit.pose;
    unloaded = fit.unloaded;
    lifted = fit.lifted;
    body_.strain = fit.strain;
  } else {
    // The body keeps lying; feet commanded upwards leave the ground.
    for (int i = 0; i < kLegCount; ++i)
      unloaded[i] = lifted[i] =
          may_lift[i] && pose_.toWorld(sprung_feet[i]).z() > ground_point_[i].z() + kUnloadTolerance;
  }
  for (const BodyPull& pull : config_.pull)
    if (pull.window.contains(time())) pose.translation += pull.velocity * dt;
  // Unloaded feet lift off above lift_off_height; below it they hover, still touching.
  // Where an unloaded foot is: with its spring as it was if its leg lifted it, fully
  // extended if the body rose away from it.
  std::array<bool, kLegCount> hovering{};
  std::array<Eigen::Vector3d, kLegCount> unloaded_feet = reach;
  for (int i = 0; i < kLegCount; ++i) {
    if (!unloaded[i]) continue;
    if (lifted[i]) unloaded_feet[i] = sprung_feet[i];
    const double lift = pose.toWorld(unloaded_feet[i]).z() - ground_point_[i].z();
    if (lift > config_.lift_off_height) {
      contact_[i] = false;
      tarsus_[i] = 0.0;  // in the air the spring is back at its centre at once (massless)
      ++counters_.lift_offs;
    } else {
      hovering[i] = lift > 0;
    }
  }

  // Steps 2 and 4: swing legs move freely; feet on the ground stay put by inverse kinematics.
  body_.slip = 0.0;
  for (int i = 0; i < kLegCount; ++i) {
    LegOutput& out = legs_[i];
    const LegKinematics& kin = kinematics_[i];
    const Eigen::Vector3d previous_foot = out.foot_world;
    out.obstacle = {};
    out.slip = 0.0;
    if (contact_[i] && frozen[i]) {
      // Held joints: the foot is dragged along the ground by the body. Only the joints are
      // held: the spring follows the ground under the foot as far as it travels, as any
      // stance foot's does (a held foot on sinking ground, with the other legs raising the
      // body, would otherwise leave the ground it is still pressed into).
      angles_[i] = commanded[i];
      const Eigen::Vector3d joints_foot = kin.footPosition(angles_[i]);
      const Eigen::Vector3d above = pose.toWorld(joints_foot);
      const double ground = terrain_.surfaceHeight(above.x(), above.y()) - sink_[i];
      tarsus_[i] = std::clamp(pose.toBody(Eigen::Vector3d(above.x(), above.y(), ground)).z() - joints_foot.z(),
                              -travel, travel);
      const Eigen::Vector3d foot = pose.toWorld(joints_foot + tarsus_[i] * up);
      if (foot.z() - ground > config_.lift_off_height) {
        contact_[i] = false;
        tarsus_[i] = 0.0;
        ++counters_.lift_offs;
      } else {
        out.slip = (foot.head<2>() - ground_point_[i].head<2>()).norm();
        ground_point_[i] = Eigen::Vector3d(foot.x(), foot.y(), ground);
      }
    } else if (contact_[i] && hovering[i]) {
      // Moves as commanded, just above its ground point, which follows it.
      angles_[i] = commanded[i];
      tarsus_[i] = unloaded_feet[i].z() - commanded_feet[i].z();
      ground_point_[i].head<2>() = pose.toWorld(unloaded_feet[i]).head<2>();
    } else if (contact_[i]) {
      // The foot stays put. Along the spring's axis the joints do what they were commanded
      // and the spring takes the difference, as far as it travels; the joints take the
      // rest, and the whole difference across it (the passive movement).
      const Eigen::Vector3d target = pose.toBody(ground_point_[i]);
      tarsus_[i] = std::clamp(target.z() - commanded_feet[i].z(), -travel, travel);
      const IkSolution ik = kin.inverse(target - tarsus_[i] * up);
      if (ik.reachable && ik.within_limits) {
        angles_[i] = ik.angles;
      } else {
        // Out of reach: the nearest feasible angles; the foot slips to where they put it,
        // unless it is clamped, which leaves a strain instead.
        angles_[i] = robot_.legs[i].clampToLimits(ik.angles);
        const Eigen::Vector3d foot = pose.toWorld(kin.footPosition(angles_[i]) + tarsus_[i] * up);
        if (clamped[i]) {
          body_.strain = std::max(body_.strain, (foot - ground_point_[i]).norm());
        } else {
          const double ground = terrain_.surfaceHeight(foot.x(), foot.y()) - sink_[i];
          if (foot.z() - ground > config_.lift_off_height) {
            contact_[i] = false;
            tarsus_[i] = 0.0;
            ++counters_.lift_offs;
          } else {
            out.slip = (foot - ground_point_[i]).norm();
            ground_point_[i] = Eigen::Vector3d(foot.x(), foot.y(), ground);
          }
        }
      }
    } else {
      // Swing: free in the body frame, but a foot does not enter a block. Pressed against a
      // side face it stops there and slides along it (r1 or r4): the leg gives way with the
      // least joint motion, as when the body walks on into the face, and the avoidance
      // reflex's lift carries the foot up the face and over the top. Knee and tibia are
      // only felt (r2, r3), not stopped: a link resting on an edge would otherwise hold a
      // leg whose every command still touches, for as long as the body stands still.
      JointAngles q = commanded[i];
      Eigen::Vector3d foot = pose.toWorld(kin.footPosition(q));
      std::array<double, 4> r{};
      bool at_face = false;  // stopped on a face (a side face, or the top for a foot found inside)
      if (const auto stop = terrain_.stopAtFace(previous_foot, foot, kBlockMargin)) {
        const Eigen::Vector3d normal = pose.rotation.transpose() * stop->normal;
        // r1 is an obstacle in front of the foot. A face behind it (its normal forward along
        // the body axis: a ledge the foot has passed, met as the foot searches down beyond
        // it along an arc that bends back) stops the foot all the same, but there is nothing
        // ahead to step over: lifted there by the avoidance reflex, the foot came back to the
        // face with the search, for ever, while the body waited. (The top a foot found
        // inside a block leaves by counts as in front, as before.)
        const bool face_behind = normal.x() > std::abs(normal.y());
        if (!face_behind)
          r[std::abs(normal.x()) >= std::abs(normal.y()) ? kFootBlockedForward : kFootBlockedSideways] = 1.0;
        q = yieldToFace(kin, robot_.legs[i], pose, q, stop->point, stop->normal);
        foot = pose.toWorld(kin.footPosition(q));
        at_face = true;
      }
      const Eigen::Vector3d knee = pose.toWorld(femur_kinematics_[i].footPosition(q));
      const double surface = terrain_.surfaceHeight(foot.x(), foot.y());
      const Eigen::Vector3d foot_on_surface(foot.x(), foot.y(), std::max(foot.z(), surface));
      if (terrain_.segmentHitsBlock(knee, foot_on_surface, kBlockMargin)) r[kTibiaInBlock] = 1.0;
      if (terrain_.insideBlock(knee, kBlockMargin)) r[kKneeInBlock] = 1.0;
      const bool felt = std::any_of(r.begin(), r.end(), [](double v) { return v > 0; });
      if (felt) out.obstacle = r;
      if (felt || at_face) ++counters_.obstacle_hits;
      angles_[i] = q;
      if (foot.z() <= surface && !(at_face && terrain_.insideBlock(foot, -kBlockMargin))) {
        // Touch-down: the foot is fixed at the surface point, exactly (IK). A leg that cannot
        // put it there (a joint at its limit) met the ground on its way: its foot stands
        // where its path from the last tick entered the ground.
        contact_[i] = true;
        sink_[i] = 0.0;
        drift_velocity_[i].setZero();
        tarsus_[i] = 0.0;
        ground_point_[i] = Eigen::Vector3d(foot.x(), foot.y(), surface);
        const IkSolution ik = kin.inverse(pose.toBody(ground_point_[i]));
        if (ik.reachable && ik.within_limits) {
          angles_[i] = ik.angles;
        } else {
          angles_[i] = whereThePathMeetsTheGround(i, pose, previous[i], q);
          ground_point_[i] = pose.toWorld(kin.footPosition(angles_[i]));
          sink_[i] = std::max(0.0, terrain_.surfaceHeight(ground_point_[i].x(), ground_point_[i].y()) - ground_point_[i].z());
        }
        ++counters_.touch_downs;
      }
    }
    if (out.slip > kSlipCounted) ++counters_.slips;
    body_.slip = std::max(body_.slip, out.slip);
  }

  // Step 5: support. Without it the body falls and lies on the ground.
  if (!fallen_) {
    const bool supported = supportMargin(pose, contact_) > 0 && heightAboveSurface(pose) >= robot_.body.rest_height;
    if (!supported) {
      fallen_ = true;
      ++counters_.falls;
      pose = fallenPose(pose);
      settleFeetOnGround(pose);
    }
  }
  pose_ = pose;
  time_ns_ += std::llround(dt * 1e9);
  ++tick_;
  ++counters_.steps;
  updateOutputs(previous, previous_pose, dt);
}

void KinematicWorld::updateOutputs(const std::array<JointAngles, kLegCount>& previous, const Pose& previous_pose,
                                   double dt) {
  const int on_ground = static_cast<int>(std::count(contact_.begin(), contact_.end(), true));
  // The weight, shared in proportion to the springs' forces: an even share at the centre
  // of the travel, none fully extended, twice that fully compressed.
  std::array<double, kLegCount> share{};
  double shares = 0.0;
  for (int i = 0; i < kLegCount; ++i) {
    if (contact_[i]) share[i] = config_.leg_compliance > 0 ? 1.0 + tarsus_[i] / config_.leg_compliance : 1.0;
    shares += share[i];
  }
  for (int i = 0; i < kLegCount; ++i) {
    LegOutput& out = legs_[i];
    out.velocity = (angles_[i] - previous[i]) / dt;
    out.angles = angles_[i];
    out.ground_contact = contact_[i];
    out.load = shares > 0 ? robot_.body.mass * kGravity * share[i] / shares : 0.0;
    out.tarsus = tarsus_[i];
    out.foot_world = pose_.toWorld(kinematics_[i].footPosition(angles_[i]) + tarsus_[i] * Eigen::Vector3d::UnitZ());
  }
  body_.pose = pose_;
  body_.roll_pitch_yaw = pose_.rollPitchYaw();
  const Eigen::Vector3d moved = pose_.translation - previous_pose.translation;
  body_.forward_speed = moved.dot(pose_.rotation.col(0)) / dt;
  body_.yaw_rate = wrapAngle(body_.roll_pitch_yaw.z() - previous_pose.rollPitchYaw().z()) / dt;
  body_.height = heightAboveSurface(pose_);
  body_.legs_in_stance = on_ground;
  body_.stability_margin = supportMargin(pose_, contact_);
  body_.fallen = fallen_;
  body_.supported = !fallen_ && body_.stability_margin > 0;
}

}  // namespace walknet
