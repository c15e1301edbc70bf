// The physical world on the scenarios' ground and under their disturbances (sim_mujoco/,
// docs/simulator.md "The physical world"): columns, steps, ramps and tiles as MuJoCo
// geometry the feet stand on, a foot against a face told to the avoidance reflex, the
// clamps, blocked stances and pulls, and the grounds it refuses.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "walknet/sim_mujoco/mujoco_world.hpp"

namespace walknet {
namespace {

const std::string kRobotFile = std::string(WALKNET_SOURCE_DIR) + "/config/robots/stick_insect.yaml";
// The foot's centre stands this far above the surface it touches (its sphere's radius) [m].
const double kFootRadius = PhysicalModelOptions{}.foot_radius;

LegCommands still() {
  LegCommands c{};
  for (LegCommandInput& in : c) in.valid = true;
  return c;
}

void stepFor(MujocoWorld& world, double seconds, const LegCommands& commands) {
  for (int k = 0; k < int(std::lround(seconds / world.config().dt)); ++k) world.step(commands);
}

// Every foot carries load and stands on the ground under it: its centre a foot radius
// above the surface there (MuJoCo's soft contact lets it sink about a millimetre).
void expectFeetOnTheSurface(const MujocoWorld& world) {
  for (LegId leg : kAllLegs) {
    const LegOutput& out = world.leg(leg);
    const double surface = world.terrain().surfaceHeight(out.foot_world.x(), out.foot_world.y());
    EXPECT_TRUE(out.ground_contact) << name(leg);
    EXPECT_GT(out.load, 10.0) << name(leg);
    EXPECT_NEAR(out.foot_world.z() - surface, kFootRadius, 0.003) << name(leg);
  }
}

TEST(MujocoTerrain, TheRobotStandsOnAStepWithItsFrontFeetOnTheHigherLevel) {
  WorldConfig config;
  config.steps.push_back(GroundStep{0.25, 0.06});  // under the front feet only
  MujocoWorld world(loadRobotGeometry(kRobotFile), config);
  stepFor(world, 1.0, still());
  expectFeetOnTheSurface(world);
  EXPECT_NEAR(world.leg(LegId::L1).foot_world.z(), 0.06 + kFootRadius, 0.003);
  EXPECT_NEAR(world.leg(LegId::L3).foot_world.z(), kFootRadius, 0.003);
  // The body's height is over the surface under its origin (the lower level at x = 0).
  EXPECT_NEAR(world.body().height, world.body().pose.translation.z(), 1e-9);
  EXPECT_FALSE(world.body().fallen);
}

TEST(MujocoTerrain, OnARampEachFootStandsOnTheSlopeUnderIt) {
  for (const bool along_y : {false, true}) {
    WorldConfig config;
    config.ramps.push_back(Ramp{along_y, -0.3, 0.6, 0.12});  // 7.6 degrees through the stance
    MujocoWorld world(loadRobotGeometry(kRobotFile), config);
    stepFor(world, 1.0, still());
    SCOPED_TRACE(along_y ? "along y" : "along x");
    for (LegId leg : kAllLegs) {
      const LegOutput& out = world.leg(leg);
      // On a slope the sphere touches the plane off its centre's vertical: its centre is
      // radius / cos(slope) above the surface under it.
      const double slope = std::atan(0.12 / 0.9);
      const double surface = world.terrain().surfaceHeight(out.foot_world.x(), out.foot_world.y());
      EXPECT_TRUE(out.ground_contact) << name(leg);
      EXPECT_NEAR(out.foot_world.z() - surface, kFootRadius / std::cos(slope), 0.003) << name(leg);
    }
    EXPECT_FALSE(world.body().fallen);
  }
}

TEST(MujocoTerrain, TilesAreColumnsTheFeetStandOn) {
  WorldConfig config;
  // Tiles 0.3 m wide, 0-4 cm high, under the whole robot.
  config.tiles.push_back(TileField{-0.9, 0.9, -0.9, 0.9, 0.3, 0.0, 0.04, 7});
  MujocoWorld world(loadRobotGeometry(kRobotFile), config);
  stepFor(world, 1.0, still());
  for (LegId leg : kAllLegs) {
    const LegOutput& out = world.leg(leg);
    const Terrain& t = world.terrain();
    // A foot within its radius of a tile's edge may rest on the higher tile's edge.
    double highest = -1.0;
    for (double dx : {-kFootRadius, 0.0, kFootRadius})
      for (double dy : {-kFootRadius, 0.0, kFootRadius})
        highest = std::max(highest, t.surfaceHeight(out.foot_world.x() + dx, out.foot_world.y() + dy));
    EXPECT_TRUE(out.ground_contact) << name(leg);
    EXPECT_GE(out.foot_world.z(), t.surfaceHeight(out.foot_world.x(), out.foot_world.y()) + 0.5 * kFootRadius) << name(leg);
    EXPECT_LE(out.foot_world.z(), highest + kFootRadius + 0.002) << name(leg);
  }
}

// L1 lifted and swung forward into a block's face: the foot stops at the face and the leg
// is told (r1), as the avoidance reflex needs.
TEST(MujocoTerrain, AFootSwungIntoAFaceStopsThereAndReportsIt) {
  const RobotGeometry robot = loadRobotGeometry(kRobotFile);
  const MujocoWorld probe(robot, WorldConfig{});
  const Eigen::Vector3d foot = probe.leg(LegId::L1).foot_world;
  WorldConfig config;
  const double face = foot.x() + 0.05;
  config.blocks.push_back(Block{face, face + 0.2, foot.y() - 0.1, foot.y() + 0.1, 0.12});
  MujocoWorld world(robot, config);
  LegCommands c = still();
  const std::size_t l1 = std::size_t(index(LegId::L1));
  c[l1].velocity = JointAngles(0, 1.0, 0);  // lift ~ 3 cm
  stepFor(world, 0.2, c);
  ASSERT_FALSE(world.leg(LegId::L1).ground_contact);
  EXPECT_EQ(world.leg(LegId::L1).obstacle[kFootBlockedForward], 0.0) << "not at the face yet";
  c[l1].velocity = JointAngles(0.8, 0, 0);  // protract
  bool felt = false;
  for (int k = 0; k < 60; ++k) {
    world.step(c);
    felt = felt || world.leg(LegId::L1).obstacle[kFootBlockedForward] > 0;
  }
  EXPECT_TRUE(felt);
  EXPECT_LT(world.leg(LegId::L1).foot_world.x(), face - 0.5 * kFootRadius) << "the face stops the foot";
  EXPECT_EQ(world.leg(LegId::L1).obstacle[kFootBlockedSideways], 0.0);
  EXPECT_GT(world.counters().obstacle_hits, 0u);
  EXPECT_FALSE(world.body().fallen);
}

// clamp_foot: a foot on the ground in its window cannot leave it however its leg pulls;
// after the window it lifts.
TEST(MujocoTerrain, AClampedFootStaysWhereItStoodUntilItsWindowEnds) {
  WorldConfig config;
  config.clamp_foot.push_back(LegWindow{LegId::L2, TimeWindow{0.0, 0.5}});
  MujocoWorld world(loadRobotGeometry(kRobotFile), config);
  const Eigen::Vector3d start = world.leg(LegId::L2).foot_world;
  LegCommands c = still();
  c[std::size_t(index(LegId::L2))].velocity = JointAngles(0, 1.0, 0);  // lift
  stepFor(world, 0.3, c);
  EXPECT_TRUE(world.clamped(LegId::L2));
  EXPECT_LT((world.leg(LegId::L2).foot_world - start).norm(), 0.004);
  stepFor(world, 0.4, c);  // to 0.7 s: released at 0.5 s
  EXPECT_FALSE(world.clamped(LegId::L2));
  EXPECT_GT(world.leg(LegId::L2).foot_world.z() - start.z(), 0.02);
  EXPECT_FALSE(world.leg(LegId::L2).ground_contact);
}

// block_stance: a standing leg in its window keeps its joints, whatever it is commanded.
TEST(MujocoTerrain, ABlockedStanceLegKeepsItsJointsUntilItsWindowEnds) {
  WorldConfig config;
  config.block_stance.push_back(LegWindow{LegId::R2, TimeWindow{0.0, 0.4}});
  MujocoWorld world(loadRobotGeometry(kRobotFile), config);
  const std::size_t r2 = std::size_t(index(LegId::R2));
  const JointAngles target = world.jointTarget(LegId::R2);
  LegCommands c = still();
  c[r2].velocity = JointAngles(0.5, 0, 0);
  stepFor(world, 0.3, c);
  EXPECT_NEAR((world.jointTarget(LegId::R2) - target).norm(), 0.0, 1e-12) << "the motors hold their targets";
  stepFor(world, 0.3, c);  // to 0.6 s: free from 0.4 s
  EXPECT_NEAR(world.jointTarget(LegId::R2)[0] - target[0], 0.5 * 0.2, 0.011);
}

// pull: the body is drawn along the pull at its velocity; with the legs holding still, the
// feet give way (the motors' stiffness, then slip), and after it the legs' springs take
// back part of it.
TEST(MujocoTerrain, APullCarriesTheBodyAlongAtItsVelocity) {
  WorldConfig config;
  config.pull.push_back(BodyPull{TimeWindow{0.2, 0.7}, Eigen::Vector3d(-0.2, 0, 0)});
  MujocoWorld world(loadRobotGeometry(kRobotFile), config);
  stepFor(world, 0.2, still());
  const double x0 = world.body().pose.translation.x();
  stepFor(world, 0.5, still());
  EXPECT_NEAR(world.body().pose.translation.x() - x0, -0.2 * 0.5, 0.01);
  // Released, the body swings on the legs' springs (the joint map's soft, lightly damped
  // motors: about 3 Hz) and comes to rest where the feet slid to (measured: -0.059 m).
  stepFor(world, 2.0, still());
  EXPECT_LT(std::abs(world.body().forward_speed), 0.01) << "after the pull it comes to rest";
  EXPECT_NEAR(world.body().pose.translation.x() - x0, -0.06, 0.02) << "where the feet slid";
  EXPECT_FALSE(world.body().fallen);
}

// Compliant ground: the feet standing on a soft patch sink into it, slowly, to about the
// patch's max_sink (a third of the weight on a foot sinks it max_sink; standing, each
// carries a sixth), and beside the patch they do not.
TEST(MujocoTerrain, FeetOnACompliantPatchSinkIntoItSlowly) {
  WorldConfig config;
  // Under the right legs only (their feet at y < -0.2 m).
  config.compliant.push_back(CompliantPatch{-1.0, 1.0, -1.0, -0.1, 0.03, 0.03, 0.0});
  MujocoWorld world(loadRobotGeometry(kRobotFile), config);
  const auto depth = [&](LegId leg) { return kFootRadius - world.leg(leg).foot_world.z(); };
  const double settled = depth(LegId::R2);  // after the world's 1 s of settling
  stepFor(world, 2.0, still());
  for (LegId leg : {LegId::R1, LegId::R2, LegId::R3}) {
    EXPECT_GT(depth(leg), 0.005) << name(leg) << " sinks";
    EXPECT_LT(depth(leg), 0.03) << name(leg);
    EXPECT_TRUE(world.leg(leg).ground_contact) << name(leg);
  }
  for (LegId leg : {LegId::L1, LegId::L2, LegId::L3}) EXPECT_LT(depth(leg), 0.003) << name(leg) << " on hard ground";
  EXPECT_GT(settled, 0.5 * depth(LegId::R2)) << "sunk mostly while the robot settled";
  EXPECT_FALSE(world.body().fallen);
}

TEST(MujocoTerrain, GroundItDoesNotBuildIsRefusedByName) {
  const RobotGeometry robot = loadRobotGeometry(kRobotFile);
  const auto refusal = [&](const WorldConfig& config) -> std::string {
    try {
      MujocoWorld world(robot, config);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "accepted";
  };
  WorldConfig soft;
  soft.name = "softly";
  soft.compliant.push_back(CompliantPatch{-1, 1, -1, 1, 0.01, 0.02, 0.0});
  soft.ramps.push_back(Ramp{false, 1, 2, 0.1});
  EXPECT_NE(refusal(soft).find("'softly': the physical world does not model compliant ground on a ramped floor"),
            std::string::npos)
      << refusal(soft);
  WorldConfig both;
  both.ramps = {Ramp{false, 1, 2, 0.1}, Ramp{true, 1, 2, 0.1}};
  EXPECT_NE(refusal(both).find("ramps along x and along y"), std::string::npos) << refusal(both);
  WorldConfig fine;
  fine.tiles.push_back(TileField{0, 10, -5, 5, 0.05, 0, 0.02, 1});  // 40 000 tiles
  EXPECT_NE(refusal(fine).find("40000 columns"), std::string::npos) << refusal(fine);
}

}  // namespace
}  // namespace walknet
