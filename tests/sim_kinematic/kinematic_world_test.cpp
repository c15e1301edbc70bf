// The kinematic world: the loop through the environment (docs/model.md, steps 1-6).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "walknet/sim_kinematic/kinematic_world.hpp"

namespace walknet {
namespace {

const std::string kRobotFile = std::string(WALKNET_SOURCE_DIR) + "/config/robots/stick_insect.yaml";

KinematicWorld makeWorld(WorldConfig config = {}) { return KinematicWorld(loadRobotGeometry(kRobotFile), config); }

LegCommands still() {
  LegCommands c;
  for (auto& leg : c) leg = {JointAngles::Zero(), true};
  return c;
}

void command(LegCommands& c, LegId leg, double alpha, double beta, double gamma) {
  c[index(leg)] = {JointAngles(alpha, beta, gamma), true};
}

// The foot is the end of the tarsus spring: where the joints put the tibia's end, moved
// along the body z axis by the spring's deflection, which stays within its travel.
void expectFeetOnGroundPoints(const KinematicWorld& world, double tolerance) {
  for (LegId leg : kAllLegs) {
    if (!world.leg(leg).ground_contact) continue;
    const double tarsus = world.leg(leg).tarsus;
    EXPECT_LE(std::abs(tarsus), world.config().leg_compliance + 1e-12) << name(leg);
    const Eigen::Vector3d foot = world.body().pose.toWorld(
        world.kinematics(leg).footPosition(world.leg(leg).angles) + tarsus * Eigen::Vector3d::UnitZ());
    EXPECT_LT((foot - world.groundPoint(leg)).norm(), tolerance) << name(leg);
  }
}

TEST(KinematicWorld, StartsStandingInTheConfiguredPosture) {
  const KinematicWorld world = makeWorld();
  const StartPosture start;
  EXPECT_EQ(world.body().legs_in_stance, 6);
  EXPECT_TRUE(world.body().supported);
  EXPECT_FALSE(world.body().fallen);
  EXPECT_NEAR(world.body().height, 0.20, 1e-12);
  EXPECT_GT(world.body().stability_margin, 0.1);
  for (LegId leg : kAllLegs) {
    const LegGeometry& g = world.robot().leg(leg);
    const Eigen::Vector3d relative = world.kinematics(leg).footPosition(world.leg(leg).angles) - g.insertion;
    EXPECT_NEAR(relative.x(), start.foot_x[index(leg)], 1e-9) << name(leg);
    EXPECT_NEAR(relative.y(), sideSign(leg) * 0.243, 1e-9) << name(leg);
    EXPECT_NEAR(relative.z(), -0.20, 1e-9) << name(leg);
    EXPECT_NEAR(world.leg(leg).foot_world.z(), 0.0, 1e-9);
    EXPECT_NEAR(world.leg(leg).load, 12.0 * 9.81 / 6, 1e-9);
  }
}

TEST(KinematicWorld, StandingStillChangesNothing) {
  KinematicWorld world = makeWorld();
  const Pose start = world.body().pose;
  for (int k = 0; k < 100; ++k) world.step(still());
  EXPECT_EQ(world.tick(), 100);
  EXPECT_NEAR(world.time(), 1.0, 1e-9);
  EXPECT_LT((world.body().pose.translation - start.translation).norm(), 1e-12);
  for (LegId leg : kAllLegs) EXPECT_LT(world.leg(leg).velocity.norm(), 1e-9);
}

// No slip: feet on the ground keep their world positions while every stance leg moves.
TEST(KinematicWorld, StanceFeetKeepTheirWorldPositions) {
  KinematicWorld world = makeWorld();
  std::array<Eigen::Vector3d, kLegCount> start_points;
  for (LegId leg : kAllLegs) start_points[index(leg)] = world.groundPoint(leg);
  for (int k = 0; k < 60; ++k) {
    LegCommands c;
    for (LegId leg : kAllLegs) {
      const double phase = 0.1 * k + index(leg);
      command(c, leg, -0.15 + 0.05 * std::sin(phase), 0.05 * std::cos(phase), 0.1 * std::sin(2 * phase));
    }
    world.step(c);
    ASSERT_EQ(world.body().legs_in_stance, 6) << "tick " << k;
    EXPECT_LT(world.body().slip, 1e-9);
    expectFeetOnGroundPoints(world, 1e-9);
    for (LegId leg : kAllLegs) EXPECT_LT((world.groundPoint(leg) - start_points[index(leg)]).norm(), 1e-12);
  }
  EXPECT_GT(world.body().pose.translation.x(), 0.01) << "retracting all stance legs moves the body forward";
}

// The paper's premise (Cruse et al. 1998, p. 631): one stance joint moved actively, the
// others commanded still, moves the body, and the other stance joints move passively.
TEST(KinematicWorld, OneActiveStanceJointMovesBodyAndOtherJointsPassively) {
  KinematicWorld world = makeWorld();
  const double x0 = world.body().pose.translation.x();
  double passive = 0.0;
  for (int k = 0; k < 20; ++k) {
    LegCommands c = still();
    command(c, LegId::L2, -0.4, 0.0, 0.0);  // retract L2's alpha joint
    world.step(c);
    const LegOutput& l2 = world.leg(LegId::L2);
    // The other legs resist: L2 moves less than commanded, but in the commanded direction.
    EXPECT_LT(l2.velocity.x(), 0.0);
    EXPECT_GT(l2.velocity.x(), -0.4);
    for (LegId leg : kAllLegs)
      if (leg != LegId::L2) passive = std::max(passive, world.leg(leg).velocity.norm());
    // Consistent with the kinematics: every foot is exactly where the fitted pose puts it.
    expectFeetOnGroundPoints(world, 1e-9);
    EXPECT_EQ(world.body().legs_in_stance, 6);
  }
  EXPECT_GT(passive, 1e-3);
  EXPECT_GT(world.body().pose.translation.x() - x0, 1e-4);
  EXPECT_GT(world.body().forward_speed, 0.0);
}

double meanFootDepth(const KinematicWorld& world) {
  double sum = 0.0;
  for (LegId leg : kAllLegs) sum += -world.kinematics(leg).footPosition(world.leg(leg).angles).z();
  return sum / kLegCount;
}

// Depressing the beta joints of all stance legs raises the body; elevating them lowers it.
TEST(KinematicWorld, BetaJointsOfStanceLegsSetTheBodyHeight) {
  KinematicWorld world = makeWorld();
  const double h0 = world.body().height;
  for (int k = 0; k < 20; ++k) {
    LegCommands c = still();
    for (LegId leg : kAllLegs) command(c, leg, 0.0, -0.3, 0.0);
    world.step(c);
  }
  const double raised = world.body().height;
  EXPECT_GT(raised, h0 + 0.01);
  // The body height is what the legs' own kinematics say (flat ground, nearly level body).
  EXPECT_NEAR(raised, meanFootDepth(world), 2e-3);
  for (int k = 0; k < 40; ++k) {
    LegCommands c = still();
    for (LegId leg : kAllLegs) command(c, leg, 0.0, 0.3, 0.0);
    world.step(c);
  }
  EXPECT_LT(world.body().height, h0 - 0.01);
  EXPECT_NEAR(world.body().height, meanFootDepth(world), 2e-3);
  EXPECT_EQ(world.body().legs_in_stance, 6);
  EXPECT_FALSE(world.body().fallen);
}

TEST(KinematicWorld, LiftingALegLiftsItsFootOffTheGroundAndLoadsTheOthers) {
  KinematicWorld world = makeWorld();
  LegCommands c = still();
  command(c, LegId::L2, 0.0, 4.0, 0.0);
  world.step(c);
  EXPECT_FALSE(world.leg(LegId::L2).ground_contact);
  EXPECT_EQ(world.body().legs_in_stance, 5);
  EXPECT_NEAR(world.leg(LegId::L2).velocity.y(), 4.0, 1e-9) << "a swing leg moves exactly as commanded";
  EXPECT_NEAR(world.leg(LegId::L1).load, 12.0 * 9.81 / 5, 1e-9);
  EXPECT_EQ(world.leg(LegId::L2).load, 0.0);
  EXPECT_TRUE(world.body().supported);
  EXPECT_NEAR(world.body().height, 0.20, 1e-9) << "the lifted leg does not drag the body down";
}

// The same lift at 100 Hz, 1 kHz and 2 kHz steps: the foot leaves the ground and the body
// stays where it was. (When "lifted" meant 1 mm above the ground in one step, a foot rising
// slower than 1 m/s at 1 kHz stayed in the body fit, the other feet's springs gave, the
// body sank with it, and no leg ever lifted: the robot stood at 1 kHz.)
TEST(KinematicWorld, ALiftingLegLeavesTheGroundAtAnyTickRate) {
  for (double dt : {0.01, 0.001, 0.0005}) {
    WorldConfig config;
    config.dt = dt;
    KinematicWorld world = makeWorld(config);
    LegCommands c = still();
    command(c, LegId::L2, 0.0, 2.0, 0.0);
    for (int k = 0; k < static_cast<int>(std::lround(0.05 / dt)); ++k) world.step(c);
    EXPECT_FALSE(world.leg(LegId::L2).ground_contact) << dt << " s steps";
    EXPECT_EQ(world.body().legs_in_stance, 5) << dt << " s steps";
    EXPECT_NEAR(world.body().height, 0.20, 1e-6) << dt << " s steps: the lifted leg does not drag the body down";
  }
}

TEST(KinematicWorld, JointSpeedIsCappedAndAnglesStayWithinLimits) {
  KinematicWorld world = makeWorld();
  LegCommands c = still();
  command(c, LegId::L2, 0.0, 100.0, 0.0);
  world.step(c);
  EXPECT_NEAR(world.leg(LegId::L2).velocity.y(), 6.2, 1e-9);
  command(c, LegId::L2, 100.0, 100.0, 0.0);
  for (int k = 0; k < 100; ++k) world.step(c);
  const LegGeometry& g = world.robot().leg(LegId::L2);
  EXPECT_NEAR(world.leg(LegId::L2).angles.x(), g.limits[0].hi, 1e-12);
  EXPECT_NEAR(world.leg(LegId::L2).angles.y(), g.limits[1].hi, 1e-12);
}

TEST(KinematicWorld, NonFiniteAndInvalidCommandsKeepJointsStill) {
  KinematicWorld world = makeWorld();
  LegCommands c = still();
  command(c, LegId::L2, 0.0, 4.0, 0.0);
  world.step(c);  // L2 in the air, so its joints move only by command
  const JointAngles before = world.leg(LegId::L2).angles;
  command(c, LegId::L2, std::nan(""), 1.0, 0.0);
  world.step(c);
  EXPECT_EQ(world.counters().non_finite_commands, 1u);
  EXPECT_EQ(world.leg(LegId::L2).angles, before);
  c[index(LegId::L2)] = {JointAngles(1.0, 1.0, 1.0), false};
  world.step(c);
  EXPECT_EQ(world.leg(LegId::L2).angles, before);
  EXPECT_TRUE(world.leg(LegId::L2).velocity.allFinite());
  EXPECT_TRUE(world.body().pose.translation.allFinite());
  EXPECT_THROW(world.step(c, 0.0), std::invalid_argument);
}

TEST(KinematicWorld, OnARampTheBodyStartsAboveItAndASwingFootTouchesDownOnTheSlope) {
  WorldConfig config;
  Ramp ramp;  // 0.3 m over 1 m, rising under the whole robot from x = -1
  ramp.from = -1.0;
  ramp.to = 1.0;
  ramp.rise = 0.3;
  config.ramps = {ramp};
  KinematicWorld world = makeWorld(config);
  EXPECT_NEAR(world.body().pose.translation.z(), 0.15 + config.start.height, 1e-9) << "origin above the slope";
  EXPECT_EQ(world.body().legs_in_stance, 6);
  for (LegId leg : kAllLegs) {
    const Eigen::Vector3d foot = world.leg(leg).foot_world;
    EXPECT_NEAR(foot.z(), 0.15 * (foot.x() + 1.0), 1e-6) << name(leg) << " stands on the slope";
  }
  LegCommands c = still();
  command(c, LegId::L1, 0.0, 4.0, 0.0);
  for (int k = 0; k < 3; ++k) world.step(c);
  ASSERT_FALSE(world.leg(LegId::L1).ground_contact);
  command(c, LegId::L1, 0.5, -2.0, 0.0);  // forward and down, onto higher ground
  int steps = 0;
  while (!world.leg(LegId::L1).ground_contact && steps < 50) {
    world.step(c);
    ++steps;
  }
  ASSERT_TRUE(world.leg(LegId::L1).ground_contact);
  const Eigen::Vector3d ground = world.groundPoint(LegId::L1);
  EXPECT_NEAR(ground.z(), 0.15 * (ground.x() + 1.0), 1e-9) << "on the slope where it landed";
}

TEST(KinematicWorld, ASwingFootReachingTheGroundTouchesDownOnTheSurface) {
  KinematicWorld world = makeWorld();
  LegCommands c = still();
  command(c, LegId::L2, 0.0, 4.0, 0.0);
  for (int k = 0; k < 3; ++k) world.step(c);
  ASSERT_FALSE(world.leg(LegId::L2).ground_contact);
  command(c, LegId::L2, 0.5, -2.0, 0.0);  // forward and down
  int steps = 0;
  while (!world.leg(LegId::L2).ground_contact && steps < 50) {
    world.step(c);
    ++steps;
  }
  ASSERT_TRUE(world.leg(LegId::L2).ground_contact);
  EXPECT_NEAR(world.groundPoint(LegId::L2).z(), 0.0, 1e-12);
  EXPECT_NEAR(world.leg(LegId::L2).foot_world.z(), 0.0, 1e-9);
  EXPECT_EQ(world.counters().touch_downs, 1u);
  EXPECT_EQ(world.body().legs_in_stance, 6);
}

// A foot that sank into soft ground and is lifted by a leg at its beta limit leaves the
// ground still below the untouched surface around it, and so meets the ground again at
// once. The leg cannot put it on that surface: it stands where its path met the ground,
// and the body stays where the other feet hold it. (Fixed at the surface point with the
// joints short of it, the foot pushed its corner of the body up by as much as it was
// below: most falls on soft ground of legs longer in the tibia than the controller knew.)
TEST(KinematicWorld, AFootTheLegCannotPutOnTheSurfaceTouchesDownWhereItsPathMetTheGround) {
  WorldConfig config;
  config.compliant.push_back({-2, 2, -2, 2, 0.02, 0.02, 0.0});
  RobotGeometry robot = loadRobotGeometry(kRobotFile);
  KinematicWorld sunk(robot, config);
  for (int k = 0; k < 150; ++k) sunk.step(still());
  const double beta = sunk.leg(LegId::L2).angles[1];
  robot.leg(LegId::L2).limits[1].hi = beta + 0.04;  // lifting by 0.04 rad raises the foot ~1 cm

  KinematicWorld world(robot, config);
  for (int k = 0; k < 150; ++k) world.step(still());
  const double height = world.body().height;
  const double sunk_foot = world.leg(LegId::L2).foot_world.z();
  ASSERT_LT(sunk_foot, -0.015) << "the feet sank by max_sink";
  LegCommands c = still();
  command(c, LegId::L2, 0.0, 10.0, 0.0);  // as far up as the limit lets it
  world.step(c);
  ASSERT_NEAR(world.leg(LegId::L2).angles[1], beta + 0.04, 1e-9) << "at its limit";
  ASSERT_EQ(world.counters().lift_offs, 1u);
  EXPECT_EQ(world.counters().touch_downs, 1u) << "it met the ground again in the same step";
  EXPECT_TRUE(world.leg(LegId::L2).ground_contact);
  EXPECT_GT(world.groundPoint(LegId::L2).z(), sunk_foot + 0.005) << "it stands where it was lifted to";
  EXPECT_LT(world.groundPoint(LegId::L2).z(), -0.005) << "below the surface around it, not on it";
  for (int k = 0; k < 5; ++k) world.step(c);
  EXPECT_NEAR(world.body().height, height, 1e-3) << "the body stays where the feet hold it";
  expectFeetOnGroundPoints(world, 1e-6);
}

TEST(KinematicWorld, FewerThanThreeFeetMakeTheBodyFallAndTheLegsLiftItAgain) {
  KinematicWorld world = makeWorld();
  LegCommands c = still();
  for (LegId leg : {LegId::L1, LegId::L2, LegId::R1, LegId::R2}) command(c, leg, 0.0, 6.0, 0.0);
  world.step(c);
  EXPECT_TRUE(world.body().fallen);
  EXPECT_FALSE(world.body().supported);
  EXPECT_NEAR(world.body().pose.translation.z(), world.robot().body.rest_height, 1e-12);
  EXPECT_NEAR(world.body().roll_pitch_yaw.x(), 0.0, 1e-12);
  EXPECT_NEAR(world.body().roll_pitch_yaw.y(), 0.0, 1e-12);
  EXPECT_EQ(world.counters().falls, 1u);
  expectFeetOnGroundPoints(world, 1e-9);

  // Standing still, it stays down; pushing all feet down stands it up again.
  for (int k = 0; k < 10; ++k) world.step(still());
  EXPECT_TRUE(world.body().fallen);
  c = still();
  for (LegId leg : kAllLegs) command(c, leg, 0.0, -1.0, 0.0);
  int steps = 0;
  while (world.body().fallen && steps < 100) {
    world.step(c);
    ++steps;
  }
  EXPECT_FALSE(world.body().fallen);
  EXPECT_TRUE(world.body().supported);
  for (int k = 0; k < 20; ++k) world.step(c);
  EXPECT_GT(world.body().height, 0.10);
  EXPECT_EQ(world.counters().lifts, 1u);
}

TEST(KinematicWorld, CentreOfMassOutsideTheSupportPolygonMakesTheBodyFall) {
  KinematicWorld world = makeWorld();
  LegCommands c = still();
  command(c, LegId::L1, 0.0, 6.0, 0.0);
  command(c, LegId::L2, 0.0, 6.0, 0.0);
  world.step(c);
  // Four feet remain (L3, R1-R3), but the centre of mass lies outside their polygon.
  EXPECT_TRUE(world.body().fallen);
  EXPECT_EQ(world.counters().falls, 1u);
}

// Terrain::stopAtFace: a block x 0.65-0.85, y 0.2-0.45, 0.2 m high, and a 1 mm margin.
constexpr double kMargin = 1e-3;
Terrain oneBlock() { return Terrain({{0.65, 0.85, 0.20, 0.45, 0.20}}); }

TEST(Terrain, APointEnteringASideFaceStopsOnItAndKeepsItsOtherCoordinates) {
  const auto stop = oneBlock().stopAtFace({0.60, 0.30, 0.10}, {0.70, 0.32, 0.12}, kMargin);
  ASSERT_TRUE(stop);
  EXPECT_EQ(stop->normal, Eigen::Vector3d(-1, 0, 0));
  EXPECT_TRUE(stop->point.isApprox(Eigen::Vector3d(0.65 - kMargin, 0.32, 0.12)));
  EXPECT_FALSE(oneBlock().stopAtFace({0.60, 0.30, 0.10}, {0.62, 0.32, 0.12}, kMargin)) << "short of it";
}

TEST(Terrain, AThinBlockCrossedWithinOneStepStillStopsThePoint) {
  const Terrain bar({{0.65, 0.68, 0.15, 0.90, 0.20}});
  const auto stop = bar.stopAtFace({0.64, 0.30, 0.05}, {0.69, 0.30, 0.05}, kMargin);
  ASSERT_TRUE(stop) << "from in front of the bar to behind it";
  EXPECT_NEAR(stop->point.x(), 0.65 - kMargin, 1e-12);
}

TEST(Terrain, AtACornerThePointStopsOnTheFaceItEntersBy) {
  // Through x = 0.65 at t = 0.5 (y still 0.175, outside), through y = 0.2 at t = 0.67.
  const auto stop = oneBlock().stopAtFace({0.60, 0.10, 0.10}, {0.70, 0.25, 0.10}, 0.0);
  ASSERT_TRUE(stop);
  EXPECT_EQ(stop->normal, Eigen::Vector3d(0, -1, 0));
  EXPECT_NEAR(stop->point.y(), 0.20, 1e-12);
}

TEST(Terrain, APointComingDownOntoTheTopLandsAndOneCarriedInLeavesByTheNearestFace) {
  EXPECT_FALSE(oneBlock().stopAtFace({0.70, 0.30, 0.25}, {0.70, 0.30, 0.15}, kMargin)) << "onto the top";
  const auto up = oneBlock().stopAtFace({0.70, 0.30, 0.195}, {0.71, 0.30, 0.19}, kMargin);
  ASSERT_TRUE(up);
  EXPECT_EQ(up->normal, Eigen::Vector3d(0, 0, 1)) << "5 mm under the top: out upwards";
  EXPECT_NEAR(up->point.z(), 0.20 + kMargin, 1e-12);
  const auto back = oneBlock().stopAtFace({0.655, 0.30, 0.05}, {0.66, 0.30, 0.05}, kMargin);
  ASSERT_TRUE(back);
  EXPECT_EQ(back->normal, Eigen::Vector3d(-1, 0, 0)) << "5 mm behind the front face: out in front";
}

TEST(Terrain, OfTwoBlocksTheFirstOneOnTheWayStops) {
  // A low block under a tall one: the point passes over the low one's top into the tall one.
  const Terrain two({{0.50, 0.90, 0.20, 0.45, 0.05}, {0.70, 0.80, 0.20, 0.45, 0.30}});
  const auto stop = two.stopAtFace({0.60, 0.30, 0.10}, {0.72, 0.30, 0.10}, kMargin);
  ASSERT_TRUE(stop);
  EXPECT_NEAR(stop->point.x(), 0.70 - kMargin, 1e-12);
}

// L1's foot stands at x = 0.404, y = 0.313; these blocks stand 2 cm ahead of it.
constexpr double kFaceX = 0.425;

// Lifts L1 a little and swings it forward, low, until its foot reaches the face.
bool swingL1IntoTheFace(KinematicWorld& world, LegCommands& c) {
  command(c, LegId::L1, 0.0, 4.0, 0.0);
  world.step(c);
  if (world.leg(LegId::L1).ground_contact) return false;
  command(c, LegId::L1, 2.0, 0.0, 0.0);
  for (int k = 0; k < 30; ++k) {
    world.step(c);
    if (world.leg(LegId::L1).obstacle[kFootBlockedForward] > 0) return true;
  }
  return false;
}

// A world with a block of this height ahead of L1.
KinematicWorld worldWithABlockAheadOfL1(double height) {
  WorldConfig config;
  config.blocks.push_back({kFaceX, 0.60, 0.20, 0.45, height});
  return makeWorld(config);
}

TEST(KinematicWorld, ASwingFootHittingABlockFaceStopsThereAndRaisesR1) {
  KinematicWorld world = worldWithABlockAheadOfL1(0.25);
  LegCommands c = still();
  ASSERT_TRUE(swingL1IntoTheFace(world, c));
  EXPECT_EQ(world.leg(LegId::L1).obstacle[kFootBlockedSideways], 0.0);
  EXPECT_GE(world.counters().obstacle_hits, 1u);
  // Pressed on (and held up a little): the foot stays on the face, the leg gives way.
  command(c, LegId::L1, 2.0, 0.5, 0.0);
  for (int k = 0; k < 10; ++k) {
    world.step(c);
    EXPECT_NEAR(world.leg(LegId::L1).foot_world.x(), kFaceX, 1e-3);
    EXPECT_LE(world.leg(LegId::L1).foot_world.x(), kFaceX);
    EXPECT_EQ(world.leg(LegId::L1).obstacle[kFootBlockedForward], 1.0) << "step " << k;
  }
  // Drawn back, the leg is free again.
  command(c, LegId::L1, -2.0, 0.0, 0.0);
  for (int k = 0; k < 5; ++k) world.step(c);
  EXPECT_EQ(world.leg(LegId::L1).obstacle, (std::array<double, 4>{}));
  EXPECT_LT(world.leg(LegId::L1).foot_world.x(), kFaceX - 0.005);
}

// A face behind the foot (the face of a ledge the foot has passed, met as it searches down
// beyond it) stops the foot as any face does, but is no obstacle ahead: no r1 (lifted by
// the avoidance reflex there, the foot came back to the face as it searched, for ever).
TEST(KinematicWorld, AFootSwungBackIntoAFaceBehindItStopsThereWithoutR1) {
  constexpr double kFaceBehindX = 0.384;  // 2 cm behind L1's foot
  WorldConfig config;
  config.blocks.push_back({0.15, kFaceBehindX, 0.20, 0.45, 0.25});
  KinematicWorld world = makeWorld(config);
  LegCommands c = still();
  command(c, LegId::L1, 0.0, 4.0, 0.0);
  world.step(c);
  ASSERT_FALSE(world.leg(LegId::L1).ground_contact);
  command(c, LegId::L1, -2.0, 0.0, 0.0);  // swung back, low
  bool at_face = false;
  for (int k = 0; k < 30; ++k) {
    world.step(c);
    const Eigen::Vector3d& foot = world.leg(LegId::L1).foot_world;
    ASSERT_FALSE(world.terrain().insideBlock(foot, 0.0)) << "step " << k;
    EXPECT_EQ(world.leg(LegId::L1).obstacle[kFootBlockedForward], 0.0) << "step " << k;
    EXPECT_EQ(world.leg(LegId::L1).obstacle[kFootBlockedSideways], 0.0) << "step " << k;
    at_face = at_face || std::abs(foot.x() - kFaceBehindX) < 1e-3;
  }
  EXPECT_TRUE(at_face) << "the face stopped it";
  EXPECT_GE(world.counters().obstacle_hits, 1u);
}

// A foot pressed against a face as it goes down and back — L1's swing searching down just
// beyond the edge of a 10 cm step down, as a terrain scenario caught it — slides down the
// face to where its command puts it along the face. Giving way by the least joint motion
// alone moved it along J Jᵀn instead of the face's normal (here 0.07 mm higher and 2 µm
// off the face, every tick).
TEST(KinematicWorld, AFootPressedAgainstAFaceAsItGoesDownSlidesDownTheFace) {
  const RobotGeometry robot = loadRobotGeometry(kRobotFile);
  const LegGeometry& l1 = robot.legs[index(LegId::L1)];
  const LegKinematics kin(l1);
  Pose pose;
  pose.translation = Eigen::Vector3d(0.316, 0.0, 0.2);
  const JointAngles before(0.329, -0.033, -0.356);  // at the face, 14 mm above the lower level
  const double face_x = pose.toWorld(kin.footPosition(before)).x();
  const JointAngles commanded = before + 0.01 * JointAngles(-0.2, -1.0, 0.6);  // back, and down
  const Eigen::Vector3d wanted = pose.toWorld(kin.footPosition(commanded));
  ASSERT_LT(wanted.x(), face_x) << "the command presses into the face";
  const Eigen::Vector3d on_face(face_x, wanted.y(), wanted.z());
  const JointAngles q = yieldToFace(kin, l1, pose, commanded, on_face, Eigen::Vector3d::UnitX());
  const Eigen::Vector3d foot = pose.toWorld(kin.footPosition(q));
  EXPECT_NEAR(foot.x(), face_x, 1e-6) << "on the face";
  EXPECT_NEAR(foot.z(), wanted.z(), 1e-6) << "as low as commanded";
  EXPECT_LT(foot.z(), pose.toWorld(kin.footPosition(before)).z() - 1e-3) << "lower than before";
}

TEST(KinematicWorld, ALiftedFootSlidesUpTheFaceAndOverTheTop) {
  KinematicWorld world = worldWithABlockAheadOfL1(0.10);
  LegCommands c = still();
  ASSERT_TRUE(swingL1IntoTheFace(world, c));
  const double z_at_hit = world.leg(LegId::L1).foot_world.z();
  command(c, LegId::L1, 2.0, 4.0, 2.0);  // on forward, and up
  bool slid_up = false, over = false;
  for (int k = 0; k < 100 && !over; ++k) {
    world.step(c);
    const Eigen::Vector3d& foot = world.leg(LegId::L1).foot_world;
    ASSERT_FALSE(world.terrain().insideBlock(foot, 0.0)) << "step " << k;
    if (std::abs(foot.x() - kFaceX) < 1e-3 && foot.z() > z_at_hit + 0.02) slid_up = true;
    over = foot.x() > kFaceX + 0.01 && foot.z() > 0.10;
  }
  EXPECT_TRUE(slid_up) << "the foot rose along the face";
  EXPECT_TRUE(over) << "and went on over the top";
}

TEST(KinematicWorld, TheBodyWalkingOnPushesAFootAtAFaceBackInsteadOfIntoTheBlock) {
  KinematicWorld world = worldWithABlockAheadOfL1(0.25);
  LegCommands c = still();
  ASSERT_TRUE(swingL1IntoTheFace(world, c));
  // L1 holds still; the five stance legs retract and carry the body forward.
  command(c, LegId::L1, 0.0, 0.0, 0.0);
  for (LegId leg : {LegId::L2, LegId::L3, LegId::R1, LegId::R2, LegId::R3})
    command(c, leg, -0.5, 0.0, 0.0);
  const double alpha_before = world.leg(LegId::L1).angles[0];
  const double x_before = world.body().pose.translation.x();
  for (int k = 0; k < 20; ++k) {
    world.step(c);
    EXPECT_LE(world.leg(LegId::L1).foot_world.x(), kFaceX) << "step " << k;
  }
  ASSERT_GT(world.body().pose.translation.x(), x_before + 0.005) << "the body moved on";
  EXPECT_LT(world.leg(LegId::L1).angles[0], alpha_before) << "the face pushed the leg back";
  EXPECT_EQ(world.leg(LegId::L1).obstacle[kFootBlockedForward], 1.0);
}

TEST(KinematicWorld, ASwingFootAtABlockFaceNeverLandsOnItsTop) {
  // Wherever the face is (0.05 mm apart over 1 cm, finer than one swing step), a low
  // swing foot that reaches it is blocked; it never touches down on a top above it.
  int blocked = 0;
  for (int offset = 0; offset < 200; ++offset) {
    WorldConfig config;
    config.blocks.push_back({0.425 + offset * 5e-5, 0.60, 0.20, 0.45, 0.25});
    KinematicWorld world = makeWorld(config);
    LegCommands c = still();
    command(c, LegId::L1, 0.0, 4.0, 0.0);
    world.step(c);
    command(c, LegId::L1, 2.0, -0.3, 0.0);  // forward and a little down
    for (int k = 0; k < 30; ++k) {
      world.step(c);
      if (world.leg(LegId::L1).obstacle[kFootBlockedForward] > 0) ++blocked;
      ASSERT_FALSE(world.leg(LegId::L1).ground_contact && world.groundPoint(LegId::L1).z() > 0.1)
          << "face at x = " << config.blocks[0].x_lo << ": the foot landed on the top from below";
    }
  }
  EXPECT_GT(blocked, 0);
}

TEST(KinematicWorld, ASwingFootLandsOnTopOfALowBlock) {
  WorldConfig config;
  config.blocks.push_back({0.35, 0.60, 0.20, 0.45, 0.03});
  KinematicWorld world = makeWorld(config);
  ASSERT_TRUE(world.leg(LegId::L1).ground_contact) << "the start posture stands on the block";
  EXPECT_NEAR(world.groundPoint(LegId::L1).z(), 0.03, 1e-12);
  LegCommands c = still();
  command(c, LegId::L1, 0.0, 4.0, 0.0);
  for (int k = 0; k < 2; ++k) world.step(c);
  ASSERT_FALSE(world.leg(LegId::L1).ground_contact);
  command(c, LegId::L1, 0.0, -2.0, 0.0);
  for (int k = 0; k < 20 && !world.leg(LegId::L1).ground_contact; ++k) world.step(c);
  ASSERT_TRUE(world.leg(LegId::L1).ground_contact);
  EXPECT_NEAR(world.groundPoint(LegId::L1).z(), 0.03, 1e-12);
  EXPECT_EQ(world.leg(LegId::L1).obstacle, (std::array<double, 4>{}));
}

TEST(KinematicWorld, TheKneeInsideABlockRaisesR3) {
  WorldConfig config;
  const KinematicWorld probe = makeWorld();
  // A block around L2's knee as it stands (the knee is the foot of a leg without tibia);
  // lifting the leg a little keeps the knee inside.
  LegGeometry femur_only = probe.robot().leg(LegId::L2);
  femur_only.tibia = 0.0;
  const Eigen::Vector3d knee =
      probe.body().pose.toWorld(LegKinematics(femur_only).footPosition(probe.leg(LegId::L2).angles));
  config.blocks.push_back({knee.x() - 0.05, knee.x() + 0.05, knee.y() - 0.015, knee.y() + 0.03, 0.5});
  KinematicWorld world = makeWorld(config);
  LegCommands c = still();
  command(c, LegId::L2, 0.0, 4.0, 0.0);
  world.step(c);  // lift-off: the leg now swings with its knee in the block
  command(c, LegId::L2, 0.0, 0.5, 0.0);
  const JointAngles before = world.leg(LegId::L2).angles;
  world.step(c);
  EXPECT_EQ(world.leg(LegId::L2).obstacle[kKneeInBlock], 1.0);
  EXPECT_EQ(world.leg(LegId::L2).obstacle[kTibiaInBlock], 1.0);
  // Felt, not stopped: a knee resting in a block must not hold the leg there.
  EXPECT_NEAR(world.leg(LegId::L2).angles[1], before[1] + 0.5 * world.config().dt, 1e-12);
}

TEST(KinematicWorld, CompliantGroundLowersTheBodyDeterministically) {
  WorldConfig config;
  config.compliant.push_back({-2, 2, -2, 2, 0.02, 0.02, 0.05});
  KinematicWorld a = makeWorld(config), b = makeWorld(config);
  config.seed = 2;
  KinematicWorld other_seed = makeWorld(config);
  for (int k = 0; k < 150; ++k) {
    a.step(still());
    b.step(still());
    other_seed.step(still());
  }
  EXPECT_NEAR(a.body().height, 0.20 - 0.02, 2e-3) << "feet sank by max_sink";
  EXPECT_EQ(a.body().pose.translation, b.body().pose.translation);
  for (LegId leg : kAllLegs) EXPECT_EQ(a.leg(leg).angles, b.leg(leg).angles);
  EXPECT_NE(a.body().pose.translation, other_seed.body().pose.translation);
  EXPECT_GT(a.leg(LegId::L1).velocity.norm(), 0.0) << "the soft ground moves the legs passively";
}

// The soft ground's wander is a property of the ground, not of the world's tick: the body,
// fitted to six wandering feet, moves at the same RMS speed at 100 and at 500 Hz (a random
// walk of drift * sqrt(dt) per tick shook it sqrt(5) times harder at 500 Hz), and that
// speed is what the model gives: each foot at drift / sqrt(2 tau) per axis, the body at
// about the mean of six feet.
TEST(KinematicWorld, CompliantGroundMovesTheFeetAtTheSameSpeedAtAnyTickRate) {
  auto bodySpeedRms = [](double dt) {
    WorldConfig config;
    config.dt = dt;
    config.compliant.push_back({-2, 2, -2, 2, 0.02, 0.02, 0.01});
    KinematicWorld world = makeWorld(config);
    const int ticks = int(std::lround(40.0 / dt));
    double sum = 0;
    Eigen::Vector3d last = world.body().pose.translation;
    for (int k = 0; k < ticks; ++k) {
      world.step(still());
      const Eigen::Vector3d now = world.body().pose.translation;
      sum += ((now - last).head<2>() / dt).squaredNorm() / 2.0;  // per axis
      last = now;
    }
    return std::sqrt(sum / ticks);
  };
  const double at_100_hz = bodySpeedRms(0.01), at_500_hz = bodySpeedRms(0.002);
  const double model = 0.01 / std::sqrt(2.0 * kDriftCorrelationTime) / std::sqrt(6.0);
  EXPECT_NEAR(at_500_hz / at_100_hz, 1.0, 0.2) << at_100_hz << " m/s at 100 Hz, " << at_500_hz << " at 500 Hz";
  EXPECT_NEAR(at_100_hz, model, 0.35 * model);
}

TEST(KinematicWorld, AClampedFootCannotLeaveTheGround) {
  WorldConfig config;
  config.clamp_foot.push_back({LegId::L2, {0.0, 0.1}});
  KinematicWorld world = makeWorld(config);
  LegCommands c = still();
  command(c, LegId::L2, 0.0, 3.0, 0.0);
  for (int k = 0; k < 5; ++k) {
    world.step(c);
    EXPECT_TRUE(world.leg(LegId::L2).ground_contact);
  }
  // The tarsus spring stretches as far as it goes, then the clamp holds the joint back.
  EXPECT_NEAR(world.leg(LegId::L2).tarsus, -world.config().leg_compliance, 1e-12);
  EXPECT_LT(world.leg(LegId::L2).velocity.y(), 3.0);
  expectFeetOnGroundPoints(world, 1e-9);
  for (int k = 0; k < 10; ++k) world.step(c);  // past the window
  EXPECT_FALSE(world.leg(LegId::L2).ground_contact);
}

TEST(KinematicWorld, ABlockedStanceLegIsFrozenAndItsFootIsDragged) {
  WorldConfig config;
  config.block_stance.push_back({LegId::R2, {0.0, 0.2}});
  KinematicWorld world = makeWorld(config);
  const JointAngles frozen = world.leg(LegId::R2).angles;
  LegCommands c;
  for (LegId leg : kAllLegs) command(c, leg, -0.5, 0.0, 0.0);
  for (int k = 0; k < 10; ++k) world.step(c);
  EXPECT_EQ(world.leg(LegId::R2).angles, frozen);
  EXPECT_TRUE(world.leg(LegId::R2).ground_contact);
  EXPECT_GT(world.body().pose.translation.x(), 0.005);
  EXPECT_GT(world.body().slip, 0.0) << "the frozen foot slides with the body";
  for (int k = 0; k < 15; ++k) world.step(c);
  EXPECT_NE(world.leg(LegId::R2).angles, frozen) << "after the window the leg moves again";
}

// A held leg's joints are frozen, not its spring. On soft ground, when the other legs raise
// the body a little, a sprung held foot follows the ground it is pressed into; a rigid one
// is lifted out of its footprint (and before the springs followed, the sprung one was too:
// most falls of the robustness benchmark's blocked stances on compliant ground).
struct HeldFootOnSoftGround {
  bool contact = false;
  double tarsus = 0.0, body_rise = 0.0;
};
HeldFootOnSoftGround raiseTheBodyBesideAHeldLeg(double leg_compliance) {
  WorldConfig config;
  config.leg_compliance = leg_compliance;
  config.compliant.push_back({-2, 2, -2, 2, 0.02, 0.01, 0.0});
  config.block_stance.push_back({LegId::R2, {0.0, 10.0}});
  KinematicWorld world = makeWorld(config);
  LegCommands c = still();
  for (int k = 0; k < 60; ++k) world.step(c);  // every foot sinks 1 cm
  const double sunk = world.body().pose.translation.z();
  for (LegId leg : kAllLegs)
    if (leg != LegId::R2) command(c, leg, 0.0, -0.3, 0.0);  // push the feet down: the body rises
  for (int k = 0; k < 20; ++k) world.step(c);
  return {world.leg(LegId::R2).ground_contact, world.leg(LegId::R2).tarsus,
          world.body().pose.translation.z() - sunk};
}

TEST(KinematicWorld, AHeldLegsSpringFollowsTheGroundWhenTheBodyRises) {
  const HeldFootOnSoftGround rigid = raiseTheBodyBesideAHeldLeg(0.0);
  ASSERT_GT(rigid.body_rise, 0.006) << "the body must rise more than lift_off_height";
  EXPECT_FALSE(rigid.contact);
  const HeldFootOnSoftGround sprung = raiseTheBodyBesideAHeldLeg(0.02);
  EXPECT_NEAR(sprung.body_rise, rigid.body_rise, 0.005);
  EXPECT_TRUE(sprung.contact);
  EXPECT_LT(sprung.tarsus, -0.004) << "the spring extended to follow the ground";
  EXPECT_GE(sprung.tarsus, -0.02);
}

// A held leg still stands: with the legs in front of and behind it in the air, it holds up
// its side of the body with the three legs of the other side. (Left out of the body's fit
// it held nothing: the body rested on the other side's feet, nearly on one line, and fell
// to the held side as soon as the held foot lost the ground.)
TEST(KinematicWorld, AHeldLegCarriesItsSideWithItsNeighboursInTheAir) {
  WorldConfig config;
  config.compliant.push_back({-2, 2, -2, 2, 0.02, 0.02, 0.0});
  config.block_stance.push_back({LegId::R2, {0.0, 10.0}});
  KinematicWorld world = makeWorld(config);
  const double sixth = world.leg(LegId::R2).load;  // of the weight, on six feet
  LegCommands c = still();
  command(c, LegId::R1, 0.0, 1.0, 0.0);
  command(c, LegId::R3, 0.0, 1.0, 0.0);
  for (int k = 0; k < 15; ++k) world.step(c);
  ASSERT_FALSE(world.leg(LegId::R1).ground_contact);
  ASSERT_FALSE(world.leg(LegId::R3).ground_contact);
  for (LegId leg : kAllLegs) command(c, leg, 0.3, 0.0, 0.0);  // walk on slowly over the held leg
  command(c, LegId::R1, 0.0, 0.0, 0.0);
  command(c, LegId::R3, 0.0, 0.0, 0.0);
  for (int k = 0; k < 100; ++k) {
    world.step(c);
    ASSERT_TRUE(world.leg(LegId::R2).ground_contact) << "at " << world.time() << " s";
    ASSERT_FALSE(world.body().fallen) << "at " << world.time() << " s";
  }
  EXPECT_LT(std::abs(world.body().roll_pitch_yaw.x()), 0.01);
  EXPECT_GT(world.leg(LegId::R2).load, sixth) << "on four feet";
}

TEST(KinematicWorld, APullDisplacesTheBodyAndTheStanceLegsFollowPassively) {
  WorldConfig config;
  config.pull.push_back({{0.0, 0.5}, Eigen::Vector3d(-0.05, 0, 0)});
  KinematicWorld world = makeWorld(config);
  for (int k = 0; k < 50; ++k) {
    world.step(still());
    EXPECT_NEAR(world.body().forward_speed, -0.05, 1e-9);
    // The body moves back over the fixed feet: the feet move forward relative to the
    // body, i.e. the alpha joints protract passively.
    EXPECT_GT(world.leg(LegId::L1).velocity.x(), 0.0);
  }
  EXPECT_NEAR(world.body().pose.translation.x(), -0.025, 1e-9);
  expectFeetOnGroundPoints(world, 1e-9);
  EXPECT_LT(world.body().slip, 1e-9);
}

TEST(KinematicWorld, AWindowLateInTheRunActsOnExactlyItsTicks) {
  // [4.0, 4.3) s at dt 0.01: the steps that start at 4.00 ... 4.29 s, 30 of them. The
  // analyser puts the window at the body states of those times; a clock summed from dt
  // read 3.99999... at step 400 and started and ended the window one tick late.
  WorldConfig config;
  config.pull.push_back({{4.0, 4.3}, Eigen::Vector3d(-0.05, 0, 0)});
  KinematicWorld world = makeWorld(config);
  for (int k = 0; k < 400; ++k) world.step(still());
  EXPECT_EQ(world.time(), 4.0);
  EXPECT_NEAR(world.body().pose.translation.x(), 0.0, 1e-12) << "not pulled before 4.0 s";
  world.step(still());
  EXPECT_NEAR(world.body().forward_speed, -0.05, 1e-9) << "the step from 4.00 s is pulled";
  for (int k = 0; k < 29; ++k) world.step(still());
  EXPECT_NEAR(world.body().pose.translation.x(), -0.05 * 0.3, 1e-9) << "30 steps pulled";
  world.step(still());
  EXPECT_NEAR(world.body().forward_speed, 0.0, 1e-9) << "the step from 4.30 s is not";
}

TEST(KinematicWorld, AnUnreachableStartPostureIsReportedWithTheLeg) {
  WorldConfig config;
  config.start.foot_x[index(LegId::R3)] = 2.0;
  try {
    makeWorld(config);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("R3"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("world.start"), std::string::npos) << e.what();
  }
}


// Load sharing (docs/simulator.md, "Compliant legs"): L1 stands on a 4 cm tile and, as its
// height controller would, extends its leg (beta at -1 rad/s: the foot down at about
// 0.2 m/s) to push its corner of the body up.
struct PushResult {
  int fewest_in_stance = kLegCount;
  double l1_load = 0.0, l1_tarsus = 0.0, other_load_min = 1e9, load_sum = 0.0, roll = 0.0;
};
PushResult pushL1DownFromATile(double leg_compliance, int steps) {
  const Eigen::Vector3d foot = makeWorld().groundPoint(LegId::L1);
  WorldConfig config;
  config.leg_compliance = leg_compliance;
  config.blocks.push_back({foot.x() - 0.03, foot.x() + 0.03, foot.y() - 0.03, foot.y() + 0.03, 0.04});
  KinematicWorld world = makeWorld(config);
  EXPECT_NEAR(world.groundPoint(LegId::L1).z(), 0.04, 1e-12);
  LegCommands c = still();
  command(c, LegId::L1, 0.0, -1.0, 0.0);
  PushResult r;
  for (int k = 0; k < steps; ++k) {
    world.step(c);
    r.fewest_in_stance = std::min(r.fewest_in_stance, world.body().legs_in_stance);
    expectFeetOnGroundPoints(world, config.lift_off_height);  // a foot may hover just above
  }
  r.l1_load = world.leg(LegId::L1).load;
  r.l1_tarsus = world.leg(LegId::L1).tarsus;
  for (LegId leg : kAllLegs) {
    r.load_sum += world.leg(leg).load;
    if (leg != LegId::L1) r.other_load_min = std::min(r.other_load_min, world.leg(leg).load);
  }
  r.roll = world.body().roll_pitch_yaw.x();
  EXPECT_FALSE(world.body().fallen);
  return r;
}

TEST(KinematicWorld, RigidLegsLetALegPushingFromATileLiftTheOthersOffTheGround) {
  const PushResult rigid = pushL1DownFromATile(0.0, 10);
  EXPECT_LT(rigid.fewest_in_stance, kLegCount) << "the issue: the others lose the ground";
}

TEST(KinematicWorld, CompliantLegsKeepEveryFootOnTheGroundAndShareTheLoad) {
  const double weight = 12.0 * 9.81;
  const PushResult sprung = pushL1DownFromATile(0.02, 10);
  EXPECT_EQ(sprung.fewest_in_stance, kLegCount);
  EXPECT_NEAR(sprung.load_sum, weight, 1e-9);
  // L1's compressed spring carries more than an even share, every other foot still some.
  EXPECT_GT(sprung.l1_load, 1.3 * weight / 6);
  EXPECT_LT(sprung.l1_load, 2.0 * weight / 6 + 1e-9);
  EXPECT_GT(sprung.other_load_min, 0.3 * weight / 6);
  // The body rolls a little, L1's (left) side up.
  EXPECT_GT(sprung.roll, 0.0);
  EXPECT_LT(sprung.roll, 0.05);
}

TEST(KinematicWorld, ASpringFullyCompressedIsARigidStop) {
  // Pushed on, L1's spring reaches the end of its travel; beyond it the leg lifts its corner
  // of the body as a rigid leg does, and feet the body rises away from leave the ground.
  const PushResult pushed = pushL1DownFromATile(0.02, 40);
  EXPECT_NEAR(pushed.l1_tarsus, 0.02, 1e-12);
  EXPECT_LT(pushed.fewest_in_stance, kLegCount);
}

TEST(KinematicWorld, TheBodyStartsAboveTheGroundUnderIt) {
  WorldConfig config;
  config.steps = {{-1.0, 0.10}};  // the robot starts on a level 0.10 m up
  const KinematicWorld world = makeWorld(config);
  EXPECT_NEAR(world.body().pose.translation.z(), 0.30, 1e-12);
  EXPECT_NEAR(world.body().height, 0.20, 1e-12);
  for (LegId leg : kAllLegs) EXPECT_NEAR(world.groundPoint(leg).z(), 0.10, 1e-12) << name(leg);
}

// A foot is a point: on the edge of a column (its footprint's boundary) it stands on the
// top, and a stance foot stays where it stands while the body walks on.
TEST(KinematicWorld, AFootOnAnEdgeStandsOnTheTopAndStaysThere) {
  const Eigen::Vector3d foot = makeWorld().groundPoint(LegId::L1);
  WorldConfig config;
  config.blocks.push_back({foot.x(), foot.x() + 0.1, -1, 1, 0.03});  // its back edge under L1's foot
  KinematicWorld world = makeWorld(config);
  EXPECT_NEAR(world.groundPoint(LegId::L1).z(), 0.03, 1e-12);
  EXPECT_NEAR(world.groundPoint(LegId::L2).z(), 0.0, 1e-12);
  LegCommands c = still();
  for (LegId leg : kAllLegs) command(c, leg, -0.15, 0.0, 0.0);
  for (int k = 0; k < 30; ++k) world.step(c);
  EXPECT_GT(world.body().pose.translation.x(), 0.005) << "the body walked on";
  EXPECT_TRUE(world.leg(LegId::L1).ground_contact);
  EXPECT_LT((world.leg(LegId::L1).foot_world - Eigen::Vector3d(foot.x(), foot.y(), 0.03)).norm(), 1e-9);
  EXPECT_LT(world.body().slip, 1e-9);
}

// No link collision in stance: a stance leg whose tibia passes through a column's edge
// keeps its foot where it is and feels nothing (the obstacle inputs are the swing net's).
TEST(KinematicWorld, AStanceTibiaThroughAnEdgeNeitherStopsNorRaisesAnInput) {
  const KinematicWorld probe = makeWorld();
  LegGeometry femur_only = probe.robot().leg(LegId::R2);
  femur_only.tibia = 0.0;
  const Eigen::Vector3d knee =
      probe.body().pose.toWorld(LegKinematics(femur_only).footPosition(probe.leg(LegId::R2).angles));
  const Eigen::Vector3d foot = probe.groundPoint(LegId::R2);
  const Eigen::Vector3d on_tibia = knee + 0.3 * (foot - knee);
  WorldConfig config;
  // A thin tall column the tibia passes through, the foot beside it.
  config.blocks.push_back({on_tibia.x() - 0.002, on_tibia.x() + 0.002, on_tibia.y() - 0.002, on_tibia.y() + 0.002, 0.3});
  KinematicWorld world = makeWorld(config);
  ASSERT_FALSE(world.terrain().insideBlock(foot, 0.0));
  ASSERT_TRUE(world.terrain().segmentHitsBlock(knee, foot, 0.0));
  LegCommands c = still();
  for (LegId leg : kAllLegs) command(c, leg, -0.1, 0.0, 0.0);
  for (int k = 0; k < 20; ++k) {
    world.step(c);
    ASSERT_TRUE(world.leg(LegId::R2).ground_contact);
    EXPECT_EQ(world.leg(LegId::R2).obstacle, (std::array<double, 4>{}));
  }
  EXPECT_LT((world.groundPoint(LegId::R2) - foot).norm(), 1e-12);
  EXPECT_EQ(world.body().legs_in_stance, 6);
}

// A gap narrower than a step between two platforms: a swing foot lowered into it stops
// at the far platform's face if it moves towards it, and otherwise lands on the floor.
TEST(KinematicWorld, AFootLoweredIntoAGapLandsOnItsFloor) {
  const Eigen::Vector3d foot = makeWorld().groundPoint(LegId::L1);
  WorldConfig config;
  // Two platforms 0.05 m high with a 6 cm gap around L1's foot; the body stands on them.
  config.blocks.push_back({-1.0, foot.x() - 0.03, -1, 1, 0.05});
  config.blocks.push_back({foot.x() + 0.03, 1.0, -1, 1, 0.05});
  KinematicWorld world = makeWorld(config);
  EXPECT_NEAR(world.groundPoint(LegId::L1).z(), 0.0, 1e-12) << "L1 starts in the gap";
  EXPECT_NEAR(world.groundPoint(LegId::L2).z(), 0.05, 1e-12);
  LegCommands c = still();
  command(c, LegId::L1, 0.0, 4.0, 0.0);
  world.step(c);
  ASSERT_FALSE(world.leg(LegId::L1).ground_contact);
  command(c, LegId::L1, 0.0, -2.0, 0.0);
  for (int k = 0; k < 30 && !world.leg(LegId::L1).ground_contact; ++k) world.step(c);
  ASSERT_TRUE(world.leg(LegId::L1).ground_contact);
  EXPECT_NEAR(world.groundPoint(LegId::L1).z(), 0.0, 1e-12) << "on the gap's floor";
}

}  // namespace
}  // namespace walknet
