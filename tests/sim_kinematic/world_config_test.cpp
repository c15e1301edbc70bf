// Scenario files: defaults, every shipped scenario, and errors that name file and field.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <utility>

#include "walknet/config_file.hpp"
#include "walknet/sim_kinematic/kinematic_world.hpp"

namespace walknet {
namespace {

const std::string kScenarioDir = std::string(WALKNET_SOURCE_DIR) + "/config/scenarios";

std::string errorOf(const std::string& yaml) {
  try {
    parseScenario(yaml, "bad.yaml");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(WorldConfig, FlatScenarioIsTheBuiltInDefaults) {
  const WorldConfig flat = loadScenario(kScenarioDir + "/flat.yaml");
  const WorldConfig defaults;
  EXPECT_EQ(flat.name, "flat");
  EXPECT_EQ(flat.dt, defaults.dt);
  EXPECT_EQ(flat.seed, defaults.seed);
  EXPECT_EQ(flat.max_joint_speed, defaults.max_joint_speed);
  EXPECT_EQ(flat.lift_off_height, defaults.lift_off_height);
  EXPECT_EQ(flat.start.height, defaults.start.height);
  EXPECT_EQ(flat.start.stance_width, defaults.start.stance_width);
  EXPECT_EQ(flat.start.foot_x, defaults.start.foot_x);
  EXPECT_TRUE(flat.blocks.empty() && flat.compliant.empty() && flat.pull.empty());
  EXPECT_EQ(std::filesystem::path(flat.robot_file), std::filesystem::path(defaultRobotFile()).lexically_normal());
}

TEST(WorldConfig, EveryShippedScenarioLoadsAndStartsStanding) {
  // behaviour/ too: some disturbances (the pulls) have their only scenario there.
  int count = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(kScenarioDir)) {
    if (entry.path().extension() != ".yaml") continue;
    SCOPED_TRACE(entry.path().string());
    const WorldConfig config = loadScenario(entry.path().string());
    KinematicWorld world(loadRobotGeometry(config.robot_file), config);
    EXPECT_EQ(world.body().legs_in_stance, 6);
    EXPECT_TRUE(world.body().supported);
    ++count;
  }
  EXPECT_GE(count, 5 + 18);  // the examples and the behaviour scenarios
}

TEST(WorldConfig, ReadsRampsAndNamesWhatIsWrongWithOne) {
  const WorldConfig c = parseScenario("world:\n  ramps: [{x: [0.7, 1.7], rise: 0.27}, {y: [-1, 1], rise: -0.5}]\n", "r.yaml");
  ASSERT_EQ(c.ramps.size(), 2u);
  EXPECT_FALSE(c.ramps[0].along_y);
  EXPECT_EQ(c.ramps[0].from, 0.7);
  EXPECT_EQ(c.ramps[0].to, 1.7);
  EXPECT_EQ(c.ramps[0].rise, 0.27);
  EXPECT_TRUE(c.ramps[1].along_y);
  EXPECT_NE(errorOf("world:\n  ramps: [{x: [0, 1], y: [0, 1], rise: 0.1}]\n").find("either x"), std::string::npos);
  EXPECT_NE(errorOf("world:\n  ramps: [{rise: 0.1}]\n").find("either x"), std::string::npos);
  EXPECT_NE(errorOf("world:\n  ramps: [{x: [1, 0], rise: 0.1}]\n").find("low < high"), std::string::npos);
  EXPECT_NE(errorOf("world:\n  ramps: [{x: [0, 0.1], rise: 0.2}]\n").find("steeper than 45 degrees"), std::string::npos);
  EXPECT_NE(errorOf("world:\n  ramps: [{x: [0, 1], rise: .nan}]\n").find("rise"), std::string::npos);
}

TEST(WorldConfig, ReadsEveryDisturbanceKind) {
  const WorldConfig c = parseScenario(R"(
world:
  dt: 0.005
  seed: 3
  start: {height: 0.18, foot_x: {L1: 0.05}}
  blocks: [{x: [0.8, 1.0], y: [-1, 1], height: 0.25}]
  compliant: [{x: [0, 2], y: [-1, 1], sink_rate: 0.02, max_sink: 0.01, drift: 0.05}]
  clamp_foot: [{leg: L1, from: 5.0, to: 8.0}]
  block_stance: [{leg: R2, from: 5.0, to: 5.5}]
  pull: [{from: 2.0, to: 2.5, velocity: [-0.05, 0, 0]}]
supervisor: {anything: 1}
controller: {anything: 1}
run: {anything: 1}
expect: {anything: 1}
)", "/some/dir/test.yaml");
  EXPECT_EQ(c.name, "test");
  EXPECT_EQ(c.robot_file, "") << "no robot given: the caller uses defaultRobotFile()";
  EXPECT_EQ(c.dt, 0.005);
  EXPECT_EQ(c.seed, 3u);
  EXPECT_EQ(c.start.height, 0.18);
  EXPECT_EQ(c.start.foot_x[0], 0.05);
  EXPECT_EQ(c.start.foot_x[1], StartPosture{}.foot_x[1]);
  ASSERT_EQ(c.blocks.size(), 1u);
  EXPECT_EQ(c.blocks[0].x_lo, 0.8);
  EXPECT_EQ(c.blocks[0].height, 0.25);
  ASSERT_EQ(c.compliant.size(), 1u);
  EXPECT_EQ(c.compliant[0].max_sink, 0.01);
  ASSERT_EQ(c.clamp_foot.size(), 1u);
  EXPECT_EQ(c.clamp_foot[0].leg, LegId::L1);
  EXPECT_TRUE(c.clamp_foot[0].window.contains(5.0));
  EXPECT_FALSE(c.clamp_foot[0].window.contains(8.0));
  ASSERT_EQ(c.block_stance.size(), 1u);
  EXPECT_EQ(c.block_stance[0].leg, LegId::R2);
  ASSERT_EQ(c.pull.size(), 1u);
  EXPECT_EQ(c.pull[0].velocity, Eigen::Vector3d(-0.05, 0, 0));
}

TEST(WorldConfig, ReadsTheTerrainAndTheLegCompliance) {
  const WorldConfig c = parseScenario(R"(
world:
  leg_compliance: 0.03
  blocks: [{x: [0.6, 1.6], height: 0.10}]
  steps: [{x: 2.0, z: 0.15}, {x: 3.0, z: -0.05}]
  tiles: [{x: [4, 6], y: [-1, 1], size: 0.1, height: [0, 0.05], seed: 9}]
)", "t.yaml");
  EXPECT_EQ(c.leg_compliance, 0.03);
  ASSERT_EQ(c.blocks.size(), 1u);
  EXPECT_EQ(c.blocks[0].y_lo, -kWorldExtent) << "a block without y is full width";
  EXPECT_EQ(c.blocks[0].y_hi, kWorldExtent);
  ASSERT_EQ(c.steps.size(), 2u);
  EXPECT_EQ(c.steps[1].x, 3.0);
  EXPECT_EQ(c.steps[1].z, -0.05);
  ASSERT_EQ(c.tiles.size(), 1u);
  EXPECT_EQ(c.tiles[0].x_hi, 6.0);
  EXPECT_EQ(c.tiles[0].size, 0.1);
  EXPECT_EQ(c.tiles[0].height_lo, 0.0);
  EXPECT_EQ(c.tiles[0].height_hi, 0.05);
  EXPECT_EQ(c.tiles[0].seed, 9u);
  EXPECT_EQ(TileField{}.seed, parseScenario("world: {tiles: [{x: [0, 1], y: [0, 1], size: 0.5, height: [0, 0.1]}]}\n",
                                            "t.yaml").tiles[0].seed);
}

TEST(WorldConfig, BadTerrainNamesTheFieldAndTheProblem) {
  const std::pair<const char*, const char*> cases[] = {
      {"world: {steps: [{x: 1, z: 0.1}, {x: 1, z: 0}]}\n", "world.steps[1].x: expected more than the previous step's x"},
      {"world: {steps: [{x: 1, z: 3}]}\n", "world.steps[0].z"},
      {"world: {steps: [{x: 1}]}\n", "world.steps[0].z: missing"},
      {"world: {tiles: [{x: [0, 1000], y: [-1000, 1000], size: 0.01, height: [0, 0.1]}]}\n",
       "world.tiles[0].size: makes"},
      {"world: {tiles: [{x: [0, 1], y: [0, 1], size: 0.1, height: [0.1, 0]}]}\n",
       "world.tiles[0].height: expected [low, high]"},
      {"world: {tiles: [{x: [0, 1], y: [0, 1], size: 0.1, height: [0, 2]}]}\n",
       "world.tiles[0].height: expected tops within"},
      {"world: {tiles: [{x: [0, 5000], y: [0, 1], size: 1, height: [0, 0.1]}]}\n",
       "world.tiles[0].x: expected a range within the world"},
      {"world: {tiles: [{x: [0, 1], y: [0, 1], size: 0.1, height: [0, 0.1], seed: -1}]}\n", "world.tiles[0].seed"},
      {"world: {leg_compliance: 0.5}\n", "world.leg_compliance"},
  };
  for (const auto& [yaml, expected] : cases) EXPECT_NE(errorOf(yaml).find(expected), std::string::npos) << yaml;
}

TEST(WorldConfig, ARelativeRobotPathIsRelativeToTheScenarioFile) {
  const WorldConfig c = parseScenario("robot: ../robots/x.yaml\n", "/a/scenarios/s.yaml");
  EXPECT_EQ(c.robot_file, "/a/robots/x.yaml");
  EXPECT_EQ(parseScenario("robot: /abs/r.yaml\n", "/a/scenarios/s.yaml").robot_file, "/abs/r.yaml");
}

TEST(WorldConfig, ErrorsNameTheFileTheFieldAndTheProblem) {
  EXPECT_EQ(errorOf("wrold: {}\n").rfind("bad.yaml: wrold: unknown field", 0), 0u) << errorOf("wrold: {}\n");
  EXPECT_NE(errorOf("world: {blocks: [{x: [1, 0], y: [0, 1], height: 1}]}\n").find("world.blocks[0].x: expected [low, high]"),
            std::string::npos);
  EXPECT_NE(errorOf("world: {clamp_foot: [{leg: L4, from: 0, to: 1}]}\n").find("world.clamp_foot[0].leg"),
            std::string::npos);
  EXPECT_NE(errorOf("world: {pull: [{from: 2, to: 1, velocity: [0, 0, 0]}]}\n").find("world.pull[0].to"),
            std::string::npos);
  EXPECT_NE(errorOf("world: {dt: 0}\n").find("world.dt"), std::string::npos);
  EXPECT_NE(errorOf("world: {start: {foot_x: {L7: 0}}}\n").find("world.start.foot_x.L7: unknown field"),
            std::string::npos);
  EXPECT_NE(errorOf("world: {blocks: [{x: [0, 1], y: [0, 1]}]}\n").find("world.blocks[0].height: missing"),
            std::string::npos);
  EXPECT_THROW(loadScenario(kScenarioDir + "/does_not_exist.yaml"), ConfigError);
}

}  // namespace
}  // namespace walknet
