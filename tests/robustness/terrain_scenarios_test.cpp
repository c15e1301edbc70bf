// Uneven ground (issue #13): the terrain scenarios of config/scenarios/ walked in the closed
// loop (the leg controllers, the world and the supervisor's profile in one process, with
// the tick rule of the lockstep programs) for 30 s at v_ref 0.1, 0.2 and 0.3 m/s, from the
// scenarios' own start posture. Straight, the robot must get past the terrain (body origin
// at x >= 2 m: the hind legs are beyond the step's edge at 0.7 m, or the platform's far
// edge at 1.7 m, or the ramp's top or foot at 1.7 m, by then; 1.3 m into the tiles; 2 m
// along the slope walked across). On a circle of 1 m radius, left and right, it crosses the edge up
// and down again on every lap. Each test walks one scenario at all three speeds; the
// controller was tuned on the randomised terrain benchmark, not on these
// (docs/controller.md). Those that do not hold yet carry the label robustness_pending
// (tests/robustness/CMakeLists.txt) and are named in docs/controller.md.
#include <gtest/gtest.h>

#include <string>

#include "walknet/robustness/benchmark.hpp"

namespace walknet::robustness {
namespace {

const std::string kConfig = std::string(WALKNET_SOURCE_DIR) + "/config/";
constexpr double kDuration = 30.0;
constexpr double kSpeeds[] = {0.1, 0.2, 0.3};
constexpr double kTurnRadius = 1.0;  // [m], the "also turning (radius >= 1 m)"

const BenchmarkSetup& setup() {
  static const BenchmarkSetup s =
      loadBenchmarkSetup(kConfig + "controller.yaml", kConfig + "target_net.yaml", kConfig + "robots/stick_insect.yaml");
  return s;
}

WalkSummary walkScenario(const std::string& scenario, double v_ref, double yaw_rate_ref) {
  return walkSummary(scenarioLoopSetup(setup(), kConfig + "scenarios/" + scenario + ".yaml", v_ref, yaw_rate_ref, kDuration));
}

void walksStraightOver(const std::string& scenario) {
  for (double v : kSpeeds) {
    const WalkSummary w = walkScenario(scenario, v, 0.0);
    EXPECT_EQ(w.falls, 0) << scenario << " at " << v << " m/s";
    EXPECT_GE(w.end.x(), 2.0) << scenario << " at " << v << " m/s: not past the terrain";
  }
}

void walksInCirclesOver(const std::string& scenario) {
  for (double v : kSpeeds)
    for (double side : {1.0, -1.0}) {
      const WalkSummary w = walkScenario(scenario, v, side * v / kTurnRadius);
      EXPECT_EQ(w.falls, 0) << scenario << " at " << v << " m/s turning " << (side > 0 ? "left" : "right");
      // Walking, not standing at the edge: at least half the reference's path.
      EXPECT_GE(w.path_m, 0.5 * v * kDuration) << scenario << " at " << v << " m/s turning " << w.path_m << " m "
                                             << (side > 0 ? "left" : "right");
    }
}

TEST(TerrainScenarios, StepUpOf10cmStraight) { walksStraightOver("step_up_0.10"); }
TEST(TerrainScenarios, StepDownOf10cmStraight) { walksStraightOver("step_down_0.10"); }
TEST(TerrainScenarios, StepUpOf15cmStraight) { walksStraightOver("step_up_0.15"); }
TEST(TerrainScenarios, StepDownOf15cmStraight) { walksStraightOver("step_down_0.15"); }
TEST(TerrainScenarios, PlatformOf10cmStraight) { walksStraightOver("platform_0.10"); }
TEST(TerrainScenarios, GapOf10cmStraight) { walksStraightOver("gap_0.10"); }
TEST(TerrainScenarios, TilesOf5cmStraight) { walksStraightOver("tiles_0.05"); }
TEST(TerrainScenarios, RampUpOf15DegreesStraight) { walksStraightOver("ramp_up_15"); }
TEST(TerrainScenarios, RampDownOf15DegreesStraight) { walksStraightOver("ramp_down_15"); }
TEST(TerrainScenarios, AcrossASlopeOf15DegreesStraight) { walksStraightOver("ramp_across_15"); }
TEST(TerrainScenarios, StepUpOf10cmTurning) { walksInCirclesOver("step_up_0.10"); }
TEST(TerrainScenarios, StepDownOf10cmTurning) { walksInCirclesOver("step_down_0.10"); }
TEST(TerrainScenarios, StepUpOf15cmTurning) { walksInCirclesOver("step_up_0.15"); }
TEST(TerrainScenarios, PlatformOf10cmTurning) { walksInCirclesOver("platform_0.10"); }
TEST(TerrainScenarios, RampUpOf15DegreesTurning) { walksInCirclesOver("ramp_up_15"); }

}  // namespace
}  // namespace walknet::robustness
