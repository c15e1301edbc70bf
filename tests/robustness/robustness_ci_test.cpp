// The CI-sized robustness benchmark: a fixed seed set of randomised episodes (start
// postures, references, pulls, blocked stances, changed legs, flat and compliant ground)
// through the in-process loop, on every core. Five tests:
//  - RegressionGuard asserts the figures this controller reaches on this seed set, with a
//    margin of about two standard errors below them, so that a change that makes the walk
//    worse fails here;
//  - TerrainRegressionGuard does the same on uneven ground (issue #13): tiles up to 5 cm,
//    full-width steps up to 10 cm, ramps rising up to 0.134 m (slopes up to 9.5 degrees),
//    and starts on a slope of up to 15 degrees in any direction, the body level;
//  - HeldReferenceGaitGuard does the same for the gaits on held references from random
//    start postures (judged after every leg's fifth step): slow straight, slow turning, fast;
//  - IssueTargets and HeldReferenceIssueTargets assert the figures the controller is meant
//    to reach (issue #12). They do not hold yet: labelled robustness_pending, left out of
//    ./scripts/test, run by ./scripts/test -L pending. The numbers the guards were set from
//    are in docs/robustness.md and docs/robustness_held.md.
#include <gtest/gtest.h>

#include <string>

#include "walknet/robustness/benchmark.hpp"

namespace walknet::robustness {
namespace {

const std::string kConfig = std::string(WALKNET_SOURCE_DIR) + "/config/";
constexpr int kEpisodes = 400;
// Measured at this commit on seed set "ci" (docs/robustness.md), less about two standard
// errors: raise them when the controller gets better.
constexpr double kGuardNoFall = 0.99;     // measured 0.998 (399 of 400)
constexpr double kGuardSpeed = 0.93;      // measured 0.949 (789 of 831)
constexpr double kGuardYaw = 0.935;       // measured 0.953 (792 of 831)
constexpr double kGuardTripod = 0.92;     // measured 0.956 (175 of 183)
constexpr double kGuardSlowGait = 0.13;   // measured 0.171 (21 of 123)
constexpr double kGuardStoodUp = 0.5;     // measured 1.0 (1 of 1)
constexpr int kTerrainEpisodes = 100;     // per ground
constexpr double kGuardTilesNoFall = 0.89;  // measured 0.96 (96 of 100)
constexpr double kGuardStepsNoFall = 0.85;  // measured 0.88 (88 of 100)
constexpr double kGuardRampsNoFall = 0.95;  // measured 1.0 (100 of 100)
constexpr double kGuardSlopeNoFall = 0.90;  // measured 0.95 (95 of 100); calibrated against body_height 0.85
// Speed within 10 % on those grounds: standing at the first edge does not fall either.
constexpr double kGuardTilesSpeed = 0.25;   // measured 0.307 (63 of 205); without the swing's search 0.137
constexpr double kGuardStepsSpeed = 0.26;   // measured 0.344 (67 of 195); without it 0.029
constexpr double kGuardRampsSpeed = 0.81;   // measured 0.863 (177 of 205); without it 0.557
constexpr double kGuardSlopeSpeed = 0.83;   // measured 0.877 (178 of 203); calibrated against body_height 0.646
constexpr int kHeldEpisodes = 60;              // per population
constexpr double kGuardHeldSlowStraight = 0.49;  // measured 0.617 (37 of 60)
constexpr double kGuardHeldSlowTurning = 0.09;   // measured 0.184 (9 of 49)
constexpr double kGuardHeldTripod = 0.93;        // measured 1.0 (60 of 60)
constexpr double kGuardHeldNoFall = 0.96;        // measured 1.0 (60 of 60, each)

// The shipped controller and robot on seed set "ci", episodes of 20 s.
BenchmarkSetup ciSetup() {
  BenchmarkSetup setup =
      loadBenchmarkSetup(kConfig + "controller.yaml", kConfig + "target_net.yaml", kConfig + "robots/stick_insect.yaml");
  setup.seed_set = "ci";
  setup.ranges.duration_s = 20.0;
  return setup;
}

const BenchmarkFigures& figures() {
  static const BenchmarkFigures f = benchmarkFigures(runBenchmark(ciSetup(), 0, kEpisodes, 0));
  return f;
}

void report(const char* what, const Proportion& p) {
  std::printf("%-40s %5.1f %% (%d of %d)\n", what, 100 * p.rate(), p.hits, p.trials);
}

TEST(RobustnessCi, RegressionGuard) {
  const BenchmarkFigures& f = figures();
  report("episodes without a fall", f.no_fall);
  report("speed within 10 %", f.speed_within_10);
  report("yaw rate within 25 %", f.yaw_within_25);
  report("slow gait pattern (v_ref <= 0.1)", f.slow_gait);
  report("tripod (v_ref >= 0.4)", f.fast_tripod);
  report("settled within 5 steps", f.settled_within_5);
  report("fallen episodes upright at the end", f.stood_up);
  ASSERT_EQ(f.no_fall.trials, kEpisodes);
  EXPECT_GE(f.no_fall.rate(), kGuardNoFall);
  EXPECT_GE(f.speed_within_10.rate(), kGuardSpeed);
  EXPECT_GE(f.yaw_within_25.rate(), kGuardYaw);
  EXPECT_GE(f.fast_tripod.rate(), kGuardTripod);
  EXPECT_GE(f.slow_gait.rate(), kGuardSlowGait);
  EXPECT_GE(f.stood_up.rate(), kGuardStoodUp);
}

BenchmarkFigures terrainFigures(GroundKind ground, double height) {
  BenchmarkSetup setup = ciSetup();
  setup.ranges.ground = ground;
  setup.ranges.terrain_height = height;
  return benchmarkFigures(runBenchmark(setup, 0, kTerrainEpisodes, 0));
}

TEST(RobustnessCi, TerrainRegressionGuard) {
  struct Ground {
    const char* name;
    GroundKind kind;
    double height;
    double guard_no_fall, guard_speed;
  };
  // Speed within 10 % too: a robot that stands at the first edge does not fall either.
  const Ground grounds[] = {{"tiles up to 5 cm", GroundKind::Tiles, 0.05, kGuardTilesNoFall, kGuardTilesSpeed},
                            {"steps up to 10 cm", GroundKind::Steps, 0.10, kGuardStepsNoFall, kGuardStepsSpeed},
                            {"ramps up to 9.5 degrees", GroundKind::Ramps, 0.134, kGuardRampsNoFall, kGuardRampsSpeed},
                            {"a start on a slope up to 15 degrees", GroundKind::Slope, 0.27, kGuardSlopeNoFall,
                             kGuardSlopeSpeed}};
  for (const Ground& g : grounds) {
    const BenchmarkFigures f = terrainFigures(g.kind, g.height);
    report((std::string(g.name) + ": without a fall").c_str(), f.no_fall);
    report((std::string(g.name) + ": speed within 10 %").c_str(), f.speed_within_10);
    ASSERT_EQ(f.no_fall.trials, kTerrainEpisodes) << g.name;
    EXPECT_GE(f.no_fall.rate(), g.guard_no_fall) << g.name;
    EXPECT_GE(f.speed_within_10.rate(), g.guard_speed) << g.name;
  }
}

// Held references (walknet_robustness --held): one reference per episode from a random
// start posture, the gait judged after every leg's fifth step.
BenchmarkFigures heldFigures(double v_min, double v_max, double yaw_rate_max) {
  BenchmarkSetup setup = ciSetup();
  setup.ranges.duration_s = 30.0;  // at least; a slow reference lasts 10 strokes
  setup.ranges.held_reference = true;
  setup.ranges.v_ref_min = v_min;
  setup.ranges.v_ref_max = v_max;
  setup.ranges.yaw_rate_max = yaw_rate_max;
  return benchmarkFigures(runBenchmark(setup, 0, kHeldEpisodes, 0));
}

struct HeldFigures {
  BenchmarkFigures straight, turning, fast;  // slow straight, slow turning, fast
};
const HeldFigures& held() {
  static const HeldFigures f{heldFigures(0.02, 0.1, 0.0), heldFigures(0.02, 0.1, 0.5), heldFigures(0.4, 0.5, 0.5)};
  return f;
}

TEST(RobustnessCi, HeldReferenceGaitGuard) {
  const auto& [straight, turning, fast] = held();
  report("slow, straight: slow-gait pattern", straight.slow_gait);
  report("slow, turning: slow-gait pattern", turning.slow_gait_turning);
  report("fast: tripod", fast.fast_tripod);
  report("all three: without a fall", Proportion{straight.no_fall.hits + turning.no_fall.hits + fast.no_fall.hits,
                                                 3 * kHeldEpisodes});
  ASSERT_EQ(straight.slow_gait_turning.trials, 0);
  EXPECT_GE(straight.slow_gait.rate(), kGuardHeldSlowStraight);
  EXPECT_GE(turning.slow_gait_turning.rate(), kGuardHeldSlowTurning);
  EXPECT_GE(fast.fast_tripod.rate(), kGuardHeldTripod);
  EXPECT_GE(straight.no_fall.rate(), kGuardHeldNoFall);
  EXPECT_GE(turning.no_fall.rate(), kGuardHeldNoFall);
  EXPECT_GE(fast.no_fall.rate(), kGuardHeldNoFall);
}

// Issue #12: from any start posture the gait its speed gives, within five steps of each leg.
TEST(RobustnessCi, HeldReferenceIssueTargets) {
  EXPECT_GE(held().straight.slow_gait.rate(), 0.9);
  EXPECT_GE(held().turning.slow_gait_turning.rate(), 0.9);
  EXPECT_GE(held().fast.fast_tripod.rate(), 0.9);
}

TEST(RobustnessCi, IssueTargets) {
  const BenchmarkFigures& f = figures();
  EXPECT_GE(f.no_fall.rate(), 0.995);
  EXPECT_GE(f.speed_within_10.rate(), 0.99);
  EXPECT_GE(f.yaw_within_25.rate(), 0.99);
  EXPECT_GE(f.slow_gait.rate(), 0.9);
  EXPECT_GE(f.fast_tripod.rate(), 0.9);
  EXPECT_GE(f.settled_within_5.rate(), 0.9);
  EXPECT_GE(f.stood_up.rate(), 0.99);  // after any fall it stands up and walks on
}

}  // namespace
}  // namespace walknet::robustness
