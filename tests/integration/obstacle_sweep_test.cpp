// The obstacle behaviour (docs/behaviour.md, 4) wherever the bar stands: the bar of
// config/scenarios/behaviour/obstacle.yaml (0.20 m high, the body clearance is 0.15 m)
// moved along the path in 12.5 mm steps, so that the left legs meet it at every phase of
// their swings: how often the avoidance reflex gets every left leg over it without a fall.
// The falls: a foot that comes down on the bar's top and stands there (the leg raises its
// corner of the body and it tips — uneven ground, docs/behaviour.md "Not done"), or a
// hind leg that meets the bar close behind its insertion and does not get over. All eight
// components in one process on memq://, lockstep (in_process_system.hpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <optional>

#include "in_process_system.hpp"

namespace walknet {
namespace {

constexpr double kHindInsertion = 0.30;  // behind the body origin [m]

struct BarRun {
  double bar_x = 0;
  Outcome outcome;
  std::optional<double> first_fall_s, stood_on_bar_s;  // simulated time
  std::array<double, kLegCount> max_swing_z{};         // highest foot while off the ground [m]
  bool passed() const { return outcome.counters.falls == 0 && outcome.position.x() - kHindInsertion > bar_x + 0.3; }
};

std::vector<BarRun> sweep(double height) {
  const WorldConfig obstacle = loadScenario(kConfig + "scenarios/behaviour/obstacle.yaml");
  std::vector<BarRun> runs;
  for (int i = 0; i < 29; ++i) {
    BarRun run;
    run.bar_x = 0.60 + 0.0125 * i;
    WorldConfig world = obstacle;
    Block& bar = world.blocks.at(0);
    const double thickness = bar.x_hi - bar.x_lo;
    bar.x_lo = run.bar_x;
    bar.x_hi = run.bar_x + thickness;
    bar.height = height;
    run.outcome = walkInOneProcess(20.0, 0.2, world, [&](const KinematicWorld& w) {
      if (w.body().fallen && !run.first_fall_s) run.first_fall_s = w.time();
      for (LegId leg : kAllLegs) {
        const LegOutput& l = w.leg(leg);
        if (!l.ground_contact) run.max_swing_z[index(leg)] = std::max(run.max_swing_z[index(leg)], l.foot_world.z());
        if (l.ground_contact && l.foot_world.z() > height - 0.01 && !run.stood_on_bar_s) run.stood_on_bar_s = w.time();
      }
    });
    std::printf("bar %.2f m high at x = %.4f m: %.2f m walked, %llu falls (first at %.2f s), a foot on the bar "
                "from %.2f s, left feet up to %.2f %.2f %.2f m\n",
                height, run.bar_x, run.outcome.position.x(), static_cast<unsigned long long>(run.outcome.counters.falls),
                run.first_fall_s.value_or(-1.0), run.stood_on_bar_s.value_or(-1.0), run.max_swing_z[index(LegId::L1)],
                run.max_swing_z[index(LegId::L2)], run.max_swing_z[index(LegId::L3)]);
    runs.push_back(run);
  }
  return runs;
}

int report(const std::vector<BarRun>& runs, double height) {
  const int passed = static_cast<int>(std::count_if(runs.begin(), runs.end(), [](const BarRun& r) { return r.passed(); }));
  const int stood = static_cast<int>(std::count_if(runs.begin(), runs.end(), [](const BarRun& r) { return r.stood_on_bar_s.has_value(); }));
  std::printf("bar %.2f m: passed without a fall at %d of %zu placements; a foot stood on its top in %d\n", height,
              passed, runs.size(), stood);
  return passed;
}

TEST(ObstacleSweep, TheLeftLegsStepOverABarAsHighAsTheLegInsertionsAtMostPlacements) {
  const std::vector<BarRun> runs = sweep(0.20);
  for (const BarRun& r : runs) {
    SCOPED_TRACE("bar at x = " + std::to_string(r.bar_x));
    EXPECT_GT(r.outcome.counters.obstacle_hits, 0u) << "the bar is in the left legs' path";
    if (!r.passed()) continue;
    // Walked past it: every left foot went over the bar, none through or round it.
    for (LegId leg : {LegId::L1, LegId::L2, LegId::L3})
      EXPECT_GE(r.max_swing_z[index(leg)], 0.20) << name(leg);
  }
  // Measured 21 of 29 (docs/behaviour.md: of the 8 falls, 6 follow a foot that came down
  // on the bar's top and stood there, 2 a hind leg that did not get over); a regression
  // guard, with room for the chaos of a walk that meets the bar at another phase.
  EXPECT_GE(report(runs, 0.20), 20);
}

// A measurement for docs/behaviour.md, not a claim: 0.25 m, 67 % above the body clearance
// (run with --gtest_also_run_disabled_tests).
TEST(ObstacleSweep, DISABLED_BarHigherThanTheLegInsertions) { report(sweep(0.25), 0.25); }

}  // namespace
}  // namespace walknet
