// The physical world's core (sim_mujoco/, docs/simulator.md "The physical world"): the
// generated model, standing under gravity, a swing joint that follows its command, bad
// commands, falls, and what it refuses (its ground: mujoco_terrain_test.cpp).
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cmath>
#include <cstring>
#include <memory>
#include <random>
#include <string>

#include "walknet/kinematics/leg_kinematics.hpp"
#include "walknet/sim_mujoco/mujoco_world.hpp"

namespace walknet {
namespace {

const std::string kRobotFile = std::string(WALKNET_SOURCE_DIR) + "/config/robots/stick_insect.yaml";
constexpr double kGravity = 9.81;

// The generated MJCF loaded as MuJoCo sees it, to inspect the model itself.
struct LoadedModel {
  explicit LoadedModel(const std::string& xml) {
    auto vfs = std::make_unique<mjVFS>();
    mj_defaultVFS(vfs.get());
    mj_makeEmptyFileVFS(vfs.get(), "m.xml", static_cast<int>(xml.size()));
    std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), "m.xml")], xml.data(), xml.size());
    char error[1000] = "";
    model = mj_loadXML("m.xml", vfs.get(), error, sizeof error);
    mj_deleteVFS(vfs.get());
    EXPECT_NE(model, nullptr) << error;
    if (model) data = mj_makeData(model);
  }
  ~LoadedModel() {
    if (data) mj_deleteData(data);
    if (model) mj_deleteModel(model);
  }
  mjModel* model = nullptr;
  mjData* data = nullptr;
};

std::string jointName(LegId leg, int j) {
  static const char* names[3] = {"alpha", "beta", "gamma"};
  return std::string(name(leg)) + "_" + names[j];
}

TEST(MujocoModel, Has18HingeJointsWithTheGeometrysLimitsAndAMotorEach) {
  const RobotGeometry robot = loadRobotGeometry(kRobotFile);
  LoadedModel m(mujocoModelXml(robot, PhysicalModelOptions{}));
  ASSERT_NE(m.model, nullptr);
  EXPECT_EQ(m.model->njnt, 19) << "a free joint for the body and 18 hinges";
  EXPECT_EQ(m.model->nu, 18);
  int hinges = 0;
  for (int j = 0; j < m.model->njnt; ++j) hinges += m.model->jnt_type[j] == mjJNT_HINGE;
  EXPECT_EQ(hinges, 18);
  for (LegId leg : kAllLegs)
    for (int j = 0; j < 3; ++j) {
      const int id = mj_name2id(m.model, mjOBJ_JOINT, jointName(leg, j).c_str());
      ASSERT_GE(id, 0) << jointName(leg, j);
      EXPECT_EQ(m.model->jnt_type[id], mjJNT_HINGE);
      EXPECT_TRUE(m.model->jnt_limited[id]) << jointName(leg, j);
      EXPECT_DOUBLE_EQ(m.model->jnt_range[2 * id], robot.leg(leg).limits[std::size_t(j)].lo) << jointName(leg, j);
      EXPECT_DOUBLE_EQ(m.model->jnt_range[2 * id + 1], robot.leg(leg).limits[std::size_t(j)].hi) << jointName(leg, j);
      EXPECT_GE(mj_name2id(m.model, mjOBJ_ACTUATOR, jointName(leg, j).c_str()), 0) << jointName(leg, j);
    }
  // The body's mass from the geometry, the legs' from the documented density.
  double leg_length = 0;
  for (const LegGeometry& g : robot.legs) leg_length += g.coxa + g.femur + g.tibia;
  double total = 0;
  for (int b = 0; b < m.model->nbody; ++b) total += m.model->body_mass[b];
  EXPECT_NEAR(total, robot.body.mass + PhysicalModelOptions{}.leg_linear_density * leg_length, 1e-9);
}

// The model's chain is the one the controller's kinematics assume: at random angles
// (and with axis errors) each foot sphere's centre is LegKinematics::footPosition.
TEST(MujocoModel, FeetAreWhereLegKinematicsPutsThemIncludingAxisErrors) {
  RobotGeometry robot = loadRobotGeometry(kRobotFile);
  robot.leg(LegId::R2).axis_error[1] = Eigen::Vector3d(0.03, -0.02, 0.05);
  robot.leg(LegId::L3).axis_error[0] = Eigen::Vector3d(-0.04, 0.02, 0.01);
  LoadedModel m(mujocoModelXml(robot, PhysicalModelOptions{}));
  ASSERT_NE(m.model, nullptr);
  std::mt19937 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    std::array<JointAngles, kLegCount> q;
    for (LegId leg : kAllLegs)
      for (int j = 0; j < 3; ++j) {
        const JointLimits& l = robot.leg(leg).limits[std::size_t(j)];
        q[std::size_t(index(leg))][j] = std::uniform_real_distribution<double>(l.lo, l.hi)(rng);
        m.data->qpos[m.model->jnt_qposadr[mj_name2id(m.model, mjOBJ_JOINT, jointName(leg, j).c_str())]] =
            q[std::size_t(index(leg))][j];
      }
    m.data->qpos[2] = 0.3;  // body at (0, 0, 0.3), unrotated: body frame = world frame shifted
    m.data->qpos[3] = 1;
    mj_kinematics(m.model, m.data);
    for (LegId leg : kAllLegs) {
      const int foot = mj_name2id(m.model, mjOBJ_GEOM, (std::string(name(leg)) + "_foot").c_str());
      const Eigen::Vector3d world(m.data->geom_xpos[3 * foot], m.data->geom_xpos[3 * foot + 1],
                                  m.data->geom_xpos[3 * foot + 2] - 0.3);
      const Eigen::Vector3d expected = LegKinematics(robot.leg(leg)).footPosition(q[std::size_t(index(leg))]);
      EXPECT_LT((world - expected).norm(), 1e-9) << name(leg) << " trial " << trial;
    }
  }
}

TEST(MujocoModel, AnUnusableGeometryIsRejectedByName) {
  RobotGeometry robot = loadRobotGeometry(kRobotFile);
  robot.leg(LegId::R3).tibia = std::nan("");
  try {
    mujocoModelXml(robot, PhysicalModelOptions{});
    FAIL() << "a NaN tibia was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("R3 tibia"), std::string::npos) << e.what();
  }
}

TEST(MujocoWorld, StandsOnSixFeetUnderGravityWithZeroCommands) {
  MujocoWorld world(loadRobotGeometry(kRobotFile), WorldConfig{});
  const double h0 = world.body().height;
  // Dropped from the start posture and settled: the motors' compliance lets the body sag
  // a little below the kinematic standing height, never to the ground.
  EXPECT_GT(h0, 0.17);
  EXPECT_LT(h0, WorldConfig{}.start.height + world.options().foot_radius);
  double load = 0;
  for (LegId leg : kAllLegs) {
    EXPECT_TRUE(world.leg(leg).ground_contact) << name(leg);
    load += world.leg(leg).load;
  }
  EXPECT_NEAR(load, world.totalMass() * kGravity, 0.02 * world.totalMass() * kGravity) << "the feet carry the weight";
  const LegCommands still{};
  double lowest = h0, highest = h0;
  for (int k = 0; k < 200; ++k) {
    world.step(still);
    lowest = std::min(lowest, world.body().height);
    highest = std::max(highest, world.body().height);
    ASSERT_FALSE(world.body().fallen) << "tick " << k;
  }
  EXPECT_GT(lowest, h0 - 0.005) << "2 s standing: the body holds its height";
  EXPECT_LT(highest, h0 + 0.002);
  EXPECT_EQ(world.body().legs_in_stance, 6);
  EXPECT_TRUE(world.body().supported);
  EXPECT_EQ(world.counters().falls, 0u);
  EXPECT_EQ(world.tick(), 200);
  EXPECT_NEAR(world.time(), 2.0, 1e-12);
  EXPECT_EQ(world.physicsSteps(), 2000) << "10 physics steps of 1 ms per 10 ms tick";
  EXPECT_LT(world.body().pose.translation.head<2>().norm(), 0.005) << "standing, it does not wander";
}

// Lift L2's foot (beta up), then swing it forward (alpha): in the air each joint moves at
// its commanded velocity, as the MIT law's velocity term asks. Lifting first takes up the
// sag of the loaded joint (measured: the foot leaves the ground after 0.11 s at 1 rad/s),
// and the released spring overshoots for about 0.1 s.
TEST(MujocoWorld, ASwingJointMovesAtItsCommandedVelocity) {
  MujocoWorld world(loadRobotGeometry(kRobotFile), WorldConfig{});
  const int l2 = index(LegId::L2);
  LegCommands lift{};
  lift[std::size_t(l2)].valid = true;
  lift[std::size_t(l2)].velocity = JointAngles(0, 1.0, 0);
  int lifted_at = -1;
  for (int k = 0; k < 25; ++k) {
    world.step(lift);
    if (lifted_at < 0 && !world.leg(LegId::L2).ground_contact) lifted_at = k;
  }
  EXPECT_GE(lifted_at, 3) << "the loaded joint's sag is taken up first";
  EXPECT_LE(lifted_at, 15);
  EXPECT_NEAR(world.leg(LegId::L2).velocity[1], 1.0, 0.05) << "in the air, beta at its command";

  LegCommands swing{};
  swing[std::size_t(l2)].valid = true;
  swing[std::size_t(l2)].velocity = JointAngles(0.5, 0, 0);
  for (int k = 0; k < 15; ++k) world.step(swing);  // past the transient
  const double alpha0 = world.leg(LegId::L2).angles[0];
  const double beta0 = world.leg(LegId::L2).angles[1];
  for (int k = 0; k < 40; ++k) {
    world.step(swing);
    EXPECT_FALSE(world.leg(LegId::L2).ground_contact) << "tick " << k;
    EXPECT_NEAR(world.leg(LegId::L2).velocity[0], 0.5, 0.03) << "tick " << k;
  }
  EXPECT_NEAR((world.leg(LegId::L2).angles[0] - alpha0) / 0.4, 0.5, 0.01);
  EXPECT_NEAR(world.leg(LegId::L2).angles[1], beta0, 0.01) << "beta, commanded still, holds";
  EXPECT_FALSE(world.body().fallen) << "five legs hold the body";
}

TEST(MujocoWorld, NonFiniteAndInvalidCommandsKeepTheJointsStill) {
  MujocoWorld world(loadRobotGeometry(kRobotFile), WorldConfig{});
  LegCommands commands{};
  commands[0].valid = true;
  commands[0].velocity = JointAngles(std::nan(""), 1.0, 0.0);
  commands[1].valid = true;
  commands[1].velocity = JointAngles(0.0, std::numeric_limits<double>::infinity(), 0.0);
  commands[2].valid = false;
  commands[2].velocity = JointAngles(3.0, 3.0, 3.0);  // not valid: ignored
  const JointAngles before = world.jointTarget(LegId::L1);
  for (int k = 0; k < 50; ++k) world.step(commands);
  EXPECT_EQ(world.counters().non_finite_commands, 100u) << "two legs, 50 ticks";
  for (LegId leg : kAllLegs) {
    EXPECT_TRUE(world.leg(leg).angles.allFinite());
    EXPECT_LT(world.leg(leg).velocity.norm(), 0.05) << name(leg) << " keeps still";
  }
  EXPECT_TRUE((world.jointTarget(LegId::L1) - before).isZero()) << "NaN never reached the target";
  EXPECT_FALSE(world.body().fallen);
}

TEST(MujocoWorld, CommandsAreCappedAtTheMaximumJointSpeed) {
  WorldConfig config;
  config.max_joint_speed = 2.0;
  MujocoWorld world(loadRobotGeometry(kRobotFile), config);
  LegCommands lift{};
  lift[1].valid = true;
  lift[1].velocity = JointAngles(0, 50.0, 0);
  const double beta0 = world.jointTarget(LegId::L2)[1];
  world.step(lift);
  EXPECT_NEAR(world.jointTarget(LegId::L2)[1] - beta0, 2.0 * 0.01, 1e-9);
}

// All six legs lift their feet at once: the body drops onto its belly, which is a fall
// (the body on the ground, not a rule), counted once.
TEST(MujocoWorld, ABodyThatAllLegsLetGoOfFallsOntoTheGround) {
  MujocoWorld world(loadRobotGeometry(kRobotFile), WorldConfig{});
  LegCommands let_go{};
  for (LegCommandInput& c : let_go) {
    c.valid = true;
    c.velocity = JointAngles(0, 2.0, 2.0);  // femur up, tibia extended: feet above the belly
  }
  int fell_at = -1;
  for (int k = 0; k < 150; ++k) {
    world.step(let_go);
    if (fell_at < 0 && world.body().fallen) fell_at = k;
  }
  EXPECT_GT(fell_at, 5) << "it takes the body a moment to drop";
  EXPECT_LT(fell_at, 100);
  EXPECT_TRUE(world.body().fallen);
  EXPECT_LT(world.body().height, world.robot().body.rest_height + 0.01) << "lying on its belly";
  EXPECT_EQ(world.counters().falls, 1u);
  EXPECT_EQ(world.body().legs_in_stance, 0);
  EXPECT_FALSE(world.body().supported);
}

TEST(MujocoWorld, ADtThatIsNotAWholeNumberOfPhysicsStepsIsRejected) {
  WorldConfig config;
  config.dt = 0.0105;
  EXPECT_THROW(MujocoWorld(loadRobotGeometry(kRobotFile), config), std::invalid_argument);
}

TEST(MujocoWorld, AnUnreachableStartPostureIsRejectedNamingTheLeg) {
  WorldConfig config;
  config.start.height = 0.9;
  try {
    MujocoWorld world(loadRobotGeometry(kRobotFile), config);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("start posture: leg L1"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace walknet
