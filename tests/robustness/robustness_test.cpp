// The robustness benchmark's parts in one process: episodes are reproducible and inside
// the envelope they claim, their scenario text is what runs, and the closed loop and the
// parallel runner give results that do not depend on the run or the thread count.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>
#include <sstream>

#include "walknet/analysis/coordination_metrics.hpp"
#include "walknet/analysis/gait_timeline.hpp"
#include "walknet/robustness/benchmark.hpp"
#include "walknet/robustness/leg_trace.hpp"
#include "walknet/robustness/report.hpp"
#include "walknet/scenario/scenario.hpp"
#include "walknet/sim_kinematic/kinematic_world.hpp"

namespace walknet::robustness {
namespace {

const std::string kConfig = std::string(WALKNET_SOURCE_DIR) + "/config/";

const BenchmarkSetup& setup() {
  static const BenchmarkSetup s =
      loadBenchmarkSetup(kConfig + "controller.yaml", kConfig + "target_net.yaml", kConfig + "robots/stick_insect.yaml");
  return s;
}

Episode draw(const std::string& set, int i, EpisodeRanges ranges = {}) {
  return drawEpisode(set, i, ranges, setup().parameters, setup().nominal_robot, setup().nominal_robot_yaml);
}

TEST(RobustnessEpisode, IsTheSameForTheSameSeedAndDiffersBetweenSeeds) {
  EXPECT_EQ(draw("A", 7).scenario_yaml, draw("A", 7).scenario_yaml);
  EXPECT_EQ(draw("A", 7).robot_yaml, draw("A", 7).robot_yaml);
  EXPECT_NE(draw("A", 7).scenario_yaml, draw("A", 8).scenario_yaml);
  EXPECT_NE(draw("A", 7).scenario_yaml, draw("B", 7).scenario_yaml);
}

TEST(RobustnessEpisode, DrawsEveryReferenceInsideTheEnvelope) {
  const EpisodeRanges r;
  std::set<StartKind> kinds;
  int ramps = 0, stops = 0, pulls = 0, blocks = 0, changed = 0, compliant = 0;
  for (int i = 0; i < 300; ++i) {
    const Episode e = draw("envelope", i);
    kinds.insert(e.start_kind);
    const EpisodeSetup parsed = parseEpisode(e);
    ASSERT_EQ(parsed.profile.setpoints().size(), e.profile.size()) << e.id;
    for (std::size_t k = 0; k < e.profile.size(); ++k) {
      const Setpoint& s = parsed.profile.setpoints()[k];
      // Read back from the text exactly as drawn.
      EXPECT_EQ(s.v_ref, e.profile[k].v_ref) << e.id;
      EXPECT_EQ(s.time, e.profile[k].time) << e.id;
      EXPECT_GE(s.v_ref, r.v_ref_min - 1e-12) << e.id;
      EXPECT_LE(s.v_ref, r.v_ref_max + 1e-12) << e.id;
      EXPECT_LE(std::abs(s.yaw_rate_ref), r.yaw_rate_max + 1e-12) << e.id;
      EXPECT_LE(std::abs(s.yaw_rate_ref) * r.min_turn_radius, s.v_ref + 1e-9) << e.id << " at t=" << s.time;
      if (k > 0 && s.time - e.profile[k - 1].time < 0.26 && s.walking_on) ++ramps;
      if (!s.walking_on) ++stops;
    }
    pulls += e.disturbances.pull.has_value();
    blocks += e.disturbances.block_stance.has_value();
    compliant += e.ground == GroundKind::Compliant;
    if (e.disturbances.changed_leg) {
      ++changed;
      const LegGeometry& world = parsed.world_robot.leg(*e.disturbances.changed_leg);
      const LegGeometry& nominal = setup().nominal_robot.leg(*e.disturbances.changed_leg);
      for (double ratio : {world.coxa / nominal.coxa, world.femur / nominal.femur, world.tibia / nominal.tibia}) {
        EXPECT_GE(ratio, 0.8 - 1e-3) << e.id;
        EXPECT_LE(ratio, 1.2 + 1e-3) << e.id;
      }
    }
    if (e.disturbances.pull) {
      EXPECT_EQ(parsed.world.pull.size(), 1u);
      EXPECT_TRUE(parsed.profile.at(e.disturbances.pull->window.from).walking_on) << e.id << ": a pull while walking";
    }
  }
  EXPECT_EQ(kinds.size(), 4u);
  // Each kind of variation occurs, near its probability (300 draws; loose bounds).
  EXPECT_GT(ramps, 50);
  EXPECT_GT(stops, 30);
  EXPECT_NEAR(pulls / 300.0, 0.3, 0.1);
  EXPECT_NEAR(blocks / 300.0, 0.3, 0.1);
  EXPECT_NEAR(changed / 300.0, 0.3, 0.1);
  EXPECT_NEAR(compliant / 300.0, 0.5, 0.1);
}

TEST(RobustnessEpisode, StartPostureIsTheDrawnStepPosition) {
  const StepParameters& step = setup().parameters.step;
  for (int i = 0; i < 40; ++i) {
    const Episode e = draw("start", i);
    const WorldConfig world = parseEpisode(e).world;
    for (LegId leg : kAllLegs) {
      const double expected = step.aep_x[std::size_t(segment(leg))] - (1 - e.start_step_position[index(leg)]) * step.step_length;
      EXPECT_NEAR(world.start.foot_x[index(leg)], expected, 1e-4) << e.id << " " << name(leg);
    }
    if (e.start_kind == StartKind::SameStep) {
      for (LegId leg : kAllLegs) EXPECT_EQ(e.start_step_position[index(leg)], e.start_step_position[0]);
    }
  }
}

TEST(RobustnessEpisode, WrittenScenarioLoadsAsTheProgramsLoadIt) {
  EpisodeRanges ranges;
  ranges.geometry_change_probability = 1.0;
  const Episode e = draw("file", 3, ranges);
  const std::filesystem::path dir = std::filesystem::path(WALKNET_BINARY_DIR) / "robustness_test_files";
  const std::string file = writeEpisode(e, dir.string());
  const WorldConfig from_file = loadScenario(file);
  EXPECT_EQ(from_file.start.foot_x, parseEpisode(e).world.start.foot_x);
  const RobotGeometry robot = loadRobotGeometry(from_file.robot_file);
  EXPECT_EQ(robot.leg(*e.disturbances.changed_leg).tibia, parseEpisode(e).world_robot.leg(*e.disturbances.changed_leg).tibia);
  EXPECT_NE(robot.leg(*e.disturbances.changed_leg).tibia, setup().nominal_robot.leg(*e.disturbances.changed_leg).tibia);
}

// Uneven ground (issue #13) is drawn only when asked, from its own generator: the rest of an
// episode is what the same index draws on flat or compliant ground, so the default
// "mixed" episodes are those of before.
TEST(RobustnessEpisode, UnevenGroundIsDrawnOnlyWhenAskedAndChangesNothingElse) {
  EpisodeRanges uneven;
  uneven.ground_mix = GroundMix::TilesOrSteps;
  uneven.terrain_height = 0.04;
  int tiles = 0, steps = 0;
  for (int i = 0; i < 40; ++i) {
    const Episode mixed = draw("uneven", i), e = draw("uneven", i, uneven);
    EXPECT_TRUE(mixed.ground == GroundKind::Flat || mixed.ground == GroundKind::Compliant) << mixed.id;
    ASSERT_TRUE(e.ground == GroundKind::Tiles || e.ground == GroundKind::Steps) << e.id;
    EXPECT_EQ(e.robot_yaml, mixed.robot_yaml) << e.id;
    EXPECT_EQ(e.start_step_position, mixed.start_step_position) << e.id;
    EXPECT_EQ(e.seed, mixed.seed) << e.id;
    ASSERT_EQ(e.profile.size(), mixed.profile.size()) << e.id;
    for (std::size_t k = 0; k < e.profile.size(); ++k) EXPECT_EQ(e.profile[k].v_ref, mixed.profile[k].v_ref) << e.id;
    const EpisodeSetup parsed = parseEpisode(e);
    EXPECT_TRUE(parsed.world.compliant.empty());
    const KinematicWorld world(parsed.world_robot, parsed.world);
    EXPECT_EQ(world.body().legs_in_stance, 6) << e.id;
    // The start square is flat, at z = 0 (its edges belong to the terrain around it); the
    // terrain around it within its heights.
    for (double x = -0.49; x < 0.7; x += 0.1)
      for (double y = -0.59; y < 0.6; y += 0.1) ASSERT_EQ(world.terrain().surfaceHeight(x, y), 0.0) << e.id;
    double lowest = 0.0, highest = 0.0;
    for (double x = -15; x <= 15; x += 0.37)
      for (double y : {-5.0, 0.0, 3.0}) {
        lowest = std::min(lowest, world.terrain().surfaceHeight(x, y));
        highest = std::max(highest, world.terrain().surfaceHeight(x, y));
      }
    if (e.ground == GroundKind::Tiles) {
      ++tiles;
      ASSERT_EQ(parsed.world.tiles.size(), 4u) << e.id;
      EXPECT_EQ(parsed.world.tiles[0].height_hi, 0.04);
      EXPECT_GE(lowest, 0.0) << e.id;
      EXPECT_LE(highest, 0.04) << e.id;
      EXPECT_GT(highest, 0.03) << e.id;
    } else {
      ++steps;
      EXPECT_GT(parsed.world.steps.size(), 15u) << e.id;
      EXPECT_GE(lowest, -0.08 - 1e-9) << e.id;
      EXPECT_LE(highest, 0.08 + 1e-9) << e.id;
      EXPECT_GT(highest - lowest, 0.04) << e.id;
    }
  }
  EXPECT_GT(tiles, 10);
  EXPECT_GT(steps, 10);
}

TEST(RobustnessEpisode, RampsAreDrawnOnlyWhenAskedAheadOfAFlatStart) {
  EpisodeRanges ramps;
  ramps.ground = GroundKind::Ramps;
  ramps.terrain_height = 0.2;
  for (int i = 0; i < 20; ++i) {
    const Episode mixed = draw("ramps", i), e = draw("ramps", i, ramps);
    EXPECT_NE(mixed.ground, GroundKind::Ramps) << mixed.id;
    ASSERT_EQ(e.ground, GroundKind::Ramps) << e.id;
    EXPECT_EQ(e.seed, mixed.seed) << e.id;
    const EpisodeSetup parsed = parseEpisode(e);
    ASSERT_GT(parsed.world.ramps.size(), 5u) << e.id;
    const KinematicWorld world(parsed.world_robot, parsed.world);
    EXPECT_EQ(world.body().legs_in_stance, 6) << e.id;
    for (double x = -10; x < 0.7; x += 0.1) ASSERT_EQ(world.terrain().surfaceHeight(x, 0.3), 0.0) << e.id << " x " << x;
    double lowest = 0.0, highest = 0.0, steepest = 0.0;
    for (const Ramp& r : parsed.world.ramps) {
      EXPECT_FALSE(r.along_y);
      EXPECT_GE(std::abs(r.rise), 0.1 - 1e-9) << e.id;
      EXPECT_LE(std::abs(r.rise), 0.2 + 1e-9) << e.id;
      steepest = std::max(steepest, std::abs(r.rise) / (r.to - r.from));
    }
    for (double x = 0.7; x <= 15; x += 0.05) {
      lowest = std::min(lowest, world.terrain().surfaceHeight(x, 0.0));
      highest = std::max(highest, world.terrain().surfaceHeight(x, 0.0));
    }
    EXPECT_GE(lowest, -0.4 - 1e-9) << e.id;
    EXPECT_LE(highest, 0.4 + 1e-9) << e.id;
    EXPECT_GT(highest - lowest, 0.15) << e.id;
    EXPECT_LE(steepest, 0.2 / 0.8 + 1e-9) << e.id;
  }
}

// A slope is under the start: one plane, its gradient within terrain_height and drawn
// over the range, in every direction; the body starts level on it, higher than
// body_height by 0-6 cm, with every foot on the ground.
TEST(RobustnessEpisode, ASlopeEpisodeStartsLevelOnAPlaneOfAnyDirection) {
  EpisodeRanges slope;
  slope.ground = GroundKind::Slope;
  slope.terrain_height = 0.27;
  double steepest = 0.0, gentlest = 1.0;
  int quadrants[4] = {};
  for (int i = 0; i < 40; ++i) {
    const Episode e = draw("slope", i, slope);
    ASSERT_EQ(e.ground, GroundKind::Slope) << e.id;
    const EpisodeSetup parsed = parseEpisode(e);
    ASSERT_EQ(parsed.world.ramps.size(), 2u) << e.id;
    const KinematicWorld world(parsed.world_robot, parsed.world);
    EXPECT_EQ(world.body().legs_in_stance, 6) << e.id;
    EXPECT_NEAR(world.body().roll_pitch_yaw.head<2>().norm(), 0.0, 1e-12) << e.id << ": level";
    const Terrain& t = world.terrain();
    const double z0 = t.surfaceHeight(0, 0), gx = (t.surfaceHeight(1, 0) - z0), gy = (t.surfaceHeight(0, 1) - z0);
    EXPECT_NEAR(t.surfaceHeight(1, 1) - z0, gx + gy, 1e-9) << e.id << ": one plane";
    const double gradient = std::hypot(gx, gy);
    EXPECT_LE(gradient, 0.27 + 0.002) << e.id;
    steepest = std::max(steepest, gradient);
    gentlest = std::min(gentlest, gradient);
    if (gradient > 0.05) ++quadrants[(gx >= 0 ? 0 : 1) + (gy >= 0 ? 0 : 2)];
    const double above = world.body().pose.translation.z() - z0;
    EXPECT_GE(above, 0.2 - 1e-9) << e.id;
    EXPECT_LE(above, 0.26 + 1e-9) << e.id;
    EXPECT_EQ(t.surfaceHeight(2.5, 2.5), t.surfaceHeight(4, 4)) << e.id << ": level beyond 1.8 m";
  }
  EXPECT_GT(steepest, 0.2);
  EXPECT_LT(gentlest, 0.07);
  for (int q : quadrants) EXPECT_GT(q, 2);
}

TEST(RobustnessEpisode, ATerrainEpisodeWrittenOutLoadsAsTheProgramsLoadIt) {
  EpisodeRanges ranges;
  ranges.ground = GroundKind::Tiles;
  const Episode e = draw("uneven", 3, ranges);
  const std::string dir = ::testing::TempDir() + "robustness_terrain_episode";
  const WorldConfig loaded = loadScenario(writeEpisode(e, dir));
  const WorldConfig parsed = parseEpisode(e).world;
  ASSERT_EQ(loaded.tiles.size(), parsed.tiles.size());
  const Terrain a(loaded.blocks, loaded.steps, loaded.tiles), b(parsed.blocks, parsed.steps, parsed.tiles);
  for (double x = -3; x < 3; x += 0.013) EXPECT_EQ(a.surfaceHeight(x, 0.9), b.surfaceHeight(x, 0.9));
  std::filesystem::remove_all(dir);
}

TEST(RobustnessEpisode, AHeldReferenceEpisodeHoldsOneReferenceWithoutDisturbancesForTenStrokes) {
  EpisodeRanges held;
  held.held_reference = true;
  const double step = setup().parameters.step.step_length;
  int longer = 0;
  for (int i = 0; i < 100; ++i) {
    const Episode e = draw("held", i, held);
    ASSERT_EQ(e.profile.size(), 1u) << e.id;
    const Setpoint& s = e.profile.front();
    EXPECT_TRUE(s.walking_on) << e.id;
    EXPECT_EQ(s.time, 0.0) << e.id;
    EXPECT_FALSE(e.disturbances.pull || e.disturbances.block_stance || e.disturbances.changed_leg) << e.id;
    EXPECT_TRUE(e.held_reference);
    // Ten strokes of a step at v_ref (on a 0.1 s grid), never shorter than --duration.
    EXPECT_GE(e.duration_s, held.duration_s) << e.id;
    EXPECT_NEAR(e.duration_s, std::clamp(10 * step / s.v_ref, held.duration_s, 600.0), 0.05) << e.id;
    EXPECT_NE(e.scenario_yaml.find("run: {duration: " + std::to_string(int(e.duration_s))), std::string::npos) << e.id;
    longer += e.duration_s > held.duration_s;
  }
  EXPECT_GT(longer, 5);  // the slow references (v_ref < 0.053 m/s) last longer than 30 s
}

TEST(RobustnessResult, AHeldEpisodesGaitIsJudgedFromEveryLegsFifthStep) {
  EpisodeRanges held;
  held.held_reference = true;
  Episode e;
  for (int i = 0;; ++i) {  // a fast reference: a short episode
    e = draw("held", i, held);
    if (e.profile.front().v_ref > 0.3) break;
  }
  const analysis::RunRecord record = runClosedLoop(closedLoopSetup(setup(), e));
  const SegmentResult seg = evaluateEpisode(e, record).segments.at(0);
  ASSERT_TRUE(seg.gait_judged);
  const analysis::GaitTimeline timeline = analysis::buildGaitTimeline(record);
  int at_fifth = 0;
  for (LegId leg : kAllLegs) {
    const analysis::LegSteps steps = analysis::findSteps(timeline, leg, 0.0, seg.gait_from_s);
    EXPECT_GE(steps.lift_offs.size(), 5u) << name(leg);  // every leg made its five steps before
    at_fifth += steps.lift_offs.size() == 5 && steps.lift_offs.back() == seg.gait_from_s;
  }
  EXPECT_GE(at_fifth, 1);  // and the last of them made its fifth just then
  // The waves are judged by the four ipsilateral phases, which the results carry.
  auto wave = [&](std::size_t rostral_pair) {
    const auto lags = [&](std::size_t i) {
      return seg.ipsilateral_phase[i] && *seg.ipsilateral_phase[i] >= analysis::kWaveLagMin &&
             *seg.ipsilateral_phase[i] <= analysis::kWaveLagMax && seg.ipsilateral_consistency[i] &&
             *seg.ipsilateral_consistency[i] >= analysis::kWaveMinConsistency;
    };
    return lags(rostral_pair) && lags(rostral_pair + 1);
  };
  EXPECT_EQ(seg.back_to_front_left, wave(0));
  EXPECT_EQ(seg.back_to_front_right, wave(2));
  const nlohmann::ordered_json json = resultsJson({EpisodeRun{e, evaluateEpisode(e, record)}});
  const auto& phases = json.at(0).at("segments").at(0).at("ipsilateral_phase");
  ASSERT_EQ(phases.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) EXPECT_DOUBLE_EQ(phases.at(i).get<double>(), *seg.ipsilateral_phase[i]) << i;
  // The same run judged as a reference of a changing profile: from 2 s on.
  Episode changing = e;
  changing.held_reference = false;
  EXPECT_EQ(evaluateEpisode(changing, record).segments.at(0).gait_from_s, ResultThresholds::kSettleSeconds);
}

TEST(RobustnessClosedLoop, IsDeterministicAndWalks) {
  ClosedLoopSetup loop = closedLoopSetup(setup(), draw("loop", 0));
  loop.profile = SetpointProfile::constant(true, 0.2, 0.0);
  loop.world = WorldConfig{};
  loop.duration_s = 8.0;
  const analysis::RunRecord a = runClosedLoop(loop), b = runClosedLoop(loop);
  ASSERT_EQ(a.body.size(), 801u);
  ASSERT_EQ(a.body.size(), b.body.size());
  EXPECT_EQ(a.body.back().position, b.body.back().position);
  // It walks: the default start at 0.2 m/s covers about 1.6 m in 8 s.
  EXPECT_GT(a.body.back().position.x(), 1.0);
  EXPECT_LT(a.body.back().position.x(), 1.8);
}

// walknet_robustness --scenario and the terrain tests: a scenario file's world, the nominal
// robot, the caller's held reference and duration; the walk's path is the body's way over
// the ground, which walking straight ahead is where it ends.
TEST(RobustnessScenarioWalk, AScenarioWorldIsWalkedByTheNominalRobotAtTheHeldReference) {
  const ClosedLoopSetup loop = scenarioLoopSetup(setup(), kConfig + "scenarios/step_up_0.10.yaml", 0.2, 0.0, 6.0);
  ASSERT_EQ(loop.world.steps.size(), 1u);
  EXPECT_DOUBLE_EQ(loop.world.steps[0].x, 0.7);
  EXPECT_DOUBLE_EQ(loop.world.steps[0].z, 0.10);
  EXPECT_EQ(loop.world_robot.legs[0].tibia, setup().nominal_robot.legs[0].tibia);
  EXPECT_EQ(loop.world.name, "step_up_0.10");
  EXPECT_DOUBLE_EQ(loop.profile.at(3.0).v_ref, 0.2);
  EXPECT_DOUBLE_EQ(loop.duration_s, 6.0);
  const WalkSummary walk = walkSummary(loop);
  EXPECT_EQ(walk.falls, 0);
  // From standing, at 0.2 m/s for 6 s: about 1.2 m, up the step at 0.7 m.
  EXPECT_GT(walk.path_m, 1.0);
  EXPECT_LT(walk.path_m, 1.4);
  EXPECT_NEAR(walk.end.z(), 0.10 + setup().parameters.step.body_height, 0.03) << "on the step";
  EXPECT_NEAR(walk.end.x(), walk.path_m, 0.05);
  EXPECT_NEAR(walk.end.y(), 0.0, 0.05);
  EXPECT_EQ(walkSummary(loop).path_m, walk.path_m) << "deterministic";
}

// A leg's trace is one row per world step of the very run the benchmark judges: on flat
// ground a foot in contact stands on the ground, and the leg steps (both states appear).
TEST(RobustnessTrace, OneRowPerStepWithTheFootOnTheGroundWhileInContact) {
  ClosedLoopSetup loop = closedLoopSetup(setup(), draw("trace", 0));
  loop.profile = SetpointProfile::constant(true, 0.2, 0.0);
  loop.world = WorldConfig{};
  loop.duration_s = 4.0;
  std::istringstream csv(legTraceCsv(loop, LegId::L2));
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "t_s,state,contact,load_n,alpha,beta,gamma,foot_x,foot_y,foot_z,ground_z,r1,r2,r3,r4,body_z");
  std::vector<std::vector<std::string>> rows;
  while (std::getline(csv, line)) {
    std::vector<std::string> f;
    std::istringstream fields(line);
    for (std::string v; std::getline(fields, v, ',');) f.push_back(v);
    ASSERT_EQ(f.size(), 16u) << line;
    rows.push_back(f);
  }
  ASSERT_EQ(rows.size(), 400u) << "4 s of 10 ms steps";
  int swings = 0, stances = 0, stances_grounded = 0, grounded_in_flight = 0;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto& f = rows[i];
    EXPECT_NEAR(std::stod(f[0]), 0.01 * double(i + 1), 1e-9);
    const bool swing = f[1] == "swing", contact = f[2] == "1";
    const bool first_of_swing = swing && (i == 0 || rows[i - 1][1] != "swing");
    const bool touch_down = swing && i + 1 < rows.size() && rows[i + 1][1] == "stance";
    swings += first_of_swing;
    stances += f[1] == "stance";
    stances_grounded += f[1] == "stance" && contact;
    // The lift-off step only announces the swing, and the last one lands the foot.
    grounded_in_flight += swing && contact && !first_of_swing && !touch_down;
    if (contact) {
      EXPECT_NEAR(std::stod(f[9]), std::stod(f[10]), 0.005) << "a foot in contact is on the ground, t " << f[0];
    }
  }
  EXPECT_GE(swings, 2) << "at 0.2 m/s a middle leg steps every second or so";
  EXPECT_EQ(stances_grounded, stances) << "on flat ground every stance step is in contact";
  EXPECT_EQ(grounded_in_flight, 0) << "between lift-off and touch-down the foot is in the air";
}

TEST(RobustnessBenchmark, ResultsDoNotDependOnTheThreadCount) {
  BenchmarkSetup s = setup();
  s.seed_set = "threads";
  s.ranges.duration_s = 6.0;
  const auto one = runBenchmark(s, 0, 4, 1), two = runBenchmark(s, 0, 4, 2);
  ASSERT_EQ(one.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(one[i].episode.id, "threads-" + std::to_string(i));
    EXPECT_EQ(one[i].result.path_length_m, two[i].result.path_length_m);
    EXPECT_EQ(one[i].result.fell, two[i].result.fell);
  }
}

TEST(RobustnessFigures, WilsonIntervalBracketsTheRate) {
  Proportion p{995, 1000};
  EXPECT_NEAR(p.rate(), 0.995, 1e-12);
  EXPECT_NEAR(p.low(), 0.98837, 2e-4);
  EXPECT_NEAR(p.high(), 0.99786, 2e-4);
  Proportion all{50, 50};
  EXPECT_NEAR(all.high(), 1.0, 1e-12);
  EXPECT_NEAR(all.low(), 0.9287, 2e-4);
}

}  // namespace
}  // namespace walknet::robustness
