// The obstacle behaviour (docs/behaviour.md, 4) at more than one placement: the bar of
// config/scenarios/behaviour/obstacle.yaml, as high as the leg insertions (0.20 m, the body
// clearance is 0.15 m), moved along the path in steps smaller than a step length, so that
// the left legs meet it at every phase of their swings. All eight components in one
// process on memq://, lockstep (in_process_system.hpp).
#include <gtest/gtest.h>

#include <cstdio>

#include "in_process_system.hpp"

namespace walknet {
namespace {

struct SweepResult {
  double bar_x = 0;
  Outcome outcome;
};

std::vector<SweepResult> sweep(double height) {
  const WorldConfig obstacle = loadScenario(kConfig + "scenarios/behaviour/obstacle.yaml");
  std::vector<SweepResult> results;
  for (double bar_x : {0.60, 0.62, 0.65, 0.67, 0.70, 0.72, 0.75, 0.80, 0.85, 0.90}) {
    WorldConfig world = obstacle;
    Block& bar = world.blocks.at(0);
    const double thickness = bar.x_hi - bar.x_lo;
    bar.x_lo = bar_x;
    bar.x_hi = bar_x + thickness;
    bar.height = height;
    results.push_back({bar_x, walkInOneProcess(20.0, 0.2, world)});
    const Outcome& o = results.back().outcome;
    std::printf("bar %.2f m high at x = %.2f m: %.2f m walked, %llu falls, %llu obstacle hits\n", height, bar_x,
                o.position.x(), static_cast<unsigned long long>(o.counters.falls),
                static_cast<unsigned long long>(o.counters.obstacle_hits));
  }
  return results;
}

// The hind insertions are 0.30 m behind the body origin.
constexpr double kHindInsertion = 0.30;

TEST(ObstacleSweep, StepsOverABarAsHighAsTheLegInsertionsWhereverItStands) {
  for (const SweepResult& r : sweep(0.20)) {
    SCOPED_TRACE("bar at x = " + std::to_string(r.bar_x));
    EXPECT_EQ(r.outcome.counters.falls, 0u);
    EXPECT_GT(r.outcome.counters.obstacle_hits, 0u) << "the bar is in the left legs' path";
    EXPECT_GT(r.outcome.position.x() - kHindInsertion, r.bar_x + 0.3) << "the hind legs got past it";
  }
}

// A measurement for docs/behaviour.md, not a claim: 0.25 m, 67 % above the body clearance
// (run with --gtest_also_run_disabled_tests).
TEST(ObstacleSweep, DISABLED_BarHigherThanTheLegInsertions) {
  int passed = 0;
  for (const SweepResult& r : sweep(0.25))
    if (r.outcome.counters.falls == 0 && r.outcome.position.x() - kHindInsertion > r.bar_x + 0.3) ++passed;
  std::printf("0.25 m bar: passed without a fall at %d of 10 placements\n", passed);
}

}  // namespace
}  // namespace walknet
