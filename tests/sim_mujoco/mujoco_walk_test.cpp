// Does Walknet walk with dynamics? The real leg controllers (LegController, as
// robustness/closed_loop.cpp drives them with the kinematic world) in the physical world,
// on flat ground. The bounds are what was measured (docs/simulator.md, "The physical
// world"), on both sides: a walk that suddenly went much further would be as suspect as
// one that stalled. Also on the scenarios' ground, and from a start that is no gait.
#include <gtest/gtest.h>

#include <array>
#include <memory>
#include <cmath>
#include <string>

#include "walknet/analysis/run_summary.hpp"
#include "walknet/robustness/benchmark.hpp"
#include "walknet/robustness/closed_loop.hpp"
#include "walknet/sim_mujoco/mujoco_world.hpp"

namespace walknet {
namespace {

const std::string kConfig = std::string(WALKNET_SOURCE_DIR) + "/config/";

struct PhysicalWalk {
  int falls = 0;
  double x = 0, y = 0, yaw = 0;
  double slip = 0;                    // summed over the feet [m]
  std::array<int, kLegCount> swings{};  // the controller's swing phases per leg
  double lowest = 1e9;                // body height [m]
};

PhysicalWalk walk(double v_ref, double duration, const PhysicalModelOptions& model = {}) {
  const auto setup = robustness::loadBenchmarkSetup(kConfig + "controller.yaml", kConfig + "target_net.yaml",
                                                    kConfig + "robots/stick_insect.yaml");
  const auto loop = robustness::scenarioLoopSetup(setup, kConfig + "scenarios/flat.yaml", v_ref, 0.0, duration);
  MujocoWorld world(loop.world_robot, loop.world, model);
  PhysicalWalk w;
  bool fallen = false;
  const analysis::RunRecord record = robustness::runClosedLoopIn(world, loop, [&](const World& now) {
    const BodyOutput& b = now.body();
    if (b.fallen && !fallen) ++w.falls;
    fallen = b.fallen;
    w.lowest = std::min(w.lowest, b.height);
    for (LegId leg : kAllLegs) w.slip += now.leg(leg).slip;
  });
  // Steps by the controllers' state, not by the contact sensor: a swinging foot that the
  // body's sag keeps on the ground is still a step.
  for (LegId leg : kAllLegs) {
    bool swinging = false;
    for (const analysis::LegCommandSample& c : record.command(leg)) {
      const bool now_swinging = c.state == analysis::ControllerState::Swing;
      if (now_swinging && !swinging) ++w.swings[std::size_t(index(leg))];
      swinging = now_swinging;
    }
  }
  w.x = world.body().pose.translation.x();
  w.y = world.body().pose.translation.y();
  w.yaw = world.body().roll_pitch_yaw.z();
  return w;
}

TEST(MujocoWalk, TheLegControllersWalkOnFlatGroundAtTheDefaultReference) {
  const PhysicalWalk w = walk(0.15, 20.0);
  EXPECT_EQ(w.falls, 0);
  EXPECT_GT(w.lowest, 0.18) << "the body never sags far";
  // Measured 3.02 m from the start in 20 s (x 3.01, y -0.19; the kinematic world: 2.99 m,
  // straight), the heading 0.12 rad off at the end: it is not held, but a walk that
  // curved away would fail here.
  const double distance = std::hypot(w.x, w.y);
  EXPECT_GT(distance, 2.6);
  EXPECT_LT(distance, 3.4);
  EXPECT_GT(w.x, 2.5) << "forward";
  EXPECT_LT(std::abs(w.yaw), 0.4);
  for (LegId leg : kAllLegs) {
    // Measured 17-19 swing phases per leg (the kinematic world: 17-18).
    EXPECT_GE(w.swings[std::size_t(index(leg))], 14) << name(leg) << " steps";
    EXPECT_LE(w.swings[std::size_t(index(leg))], 24) << name(leg);
  }
  // The feet slip: measured 0.74 m summed over the six feet for 3.02 m walked (the
  // kinematic world: none): the stance legs' commands do not agree as a rigid body's
  // would (docs/simulator.md, "Does Walknet walk with dynamics?").
  EXPECT_GT(w.slip / distance, 0.1);
  EXPECT_LT(w.slip / distance, 0.6);
}

// What the gravity feed-forward does (PhysicalModelOptions::gravity_feed_forward): without
// it each loaded joint lags its target by tau / kp, the body sags onto a lifting leg
// through the other legs' motors, swinging feet drag, and the feet slip four times as
// much. Measured at 0.15 m/s for 20 s: with it 3.02 m, lowest body height 0.200 m, slip
// 0.74 m; without it 2.74 m, 0.168 m, 3.06 m.
TEST(MujocoWalk, TheGravityFeedForwardKeepsTheBodyUpAndTheFeetFromSlipping) {
  PhysicalModelOptions without;
  without.gravity_feed_forward = false;
  const PhysicalWalk fed = walk(0.15, 20.0), sagging = walk(0.15, 20.0, without);
  EXPECT_EQ(fed.falls, 0);
  EXPECT_EQ(sagging.falls, 0);
  EXPECT_NEAR(fed.lowest, 0.200, 0.01);
  EXPECT_NEAR(sagging.lowest, 0.168, 0.015);
  const double fed_distance = std::hypot(fed.x, fed.y), sagging_distance = std::hypot(sagging.x, sagging.y);
  EXPECT_GT(sagging.slip / sagging_distance, 2.0 * fed.slip / fed_distance);
  EXPECT_NEAR(sagging_distance, 2.74, 0.4);
}

// A walk from a start posture that is no gait (every foot at the middle of its step, as a
// new user's first try was) on flat ground, summarised by the controllers' state (the
// coordination; the feet's contacts come and go within a swing or a stance here) over
// the run after its first `skip` seconds.
struct GaitWalk {
  int falls = 0;
  analysis::RunSummary summary;
};
GaitWalk walkFromMidStep(double v_ref, double duration, double skip) {
  const auto setup = robustness::loadBenchmarkSetup(kConfig + "controller.yaml", kConfig + "target_net.yaml",
                                                    kConfig + "robots/stick_insect.yaml");
  auto loop = robustness::scenarioLoopSetup(setup, kConfig + "scenarios/flat.yaml", v_ref, 0.0, duration);
  const StepParameters& step = setup.parameters.step;
  for (LegId leg : kAllLegs)
    loop.world.start.foot_x[std::size_t(index(leg))] = step.aep_x[std::size_t(segment(leg))] - 0.5 * step.step_length;
  MujocoWorld world(loop.world_robot, loop.world);
  GaitWalk w;
  bool fallen = false;
  const analysis::RunRecord record = robustness::runClosedLoopIn(world, loop, [&](const World& now) {
    if (now.body().fallen && !fallen) ++w.falls;
    fallen = now.body().fallen;
  });
  analysis::AnalysisOptions options;
  options.skip_s = skip;
  options.stance_source = analysis::StanceSource::ControllerState;
  w.summary = analysis::summarise(record, options);
  return w;
}

// The slow gait emerges in physics too, from a start that is no gait: four legs or more
// on the ground, waves from back to front on both sides, contralateral legs in
// alternation, the speed within 10 % (the emergence claims at v_ref <= 0.1).
// Measured (2026-12-25, 40 s, after the first 10 s, by the controllers' state): no fall,
// a wave gait, >= 4 legs 100 % of the time, waves on both sides, contralateral phases
// 0.52 / 0.54 / 0.52, duty factor 0.86, 0.054 m/s.
TEST(MujocoWalk, FromEveryFootAtMidStepTheSlowWalkSettlesIntoBackToFrontWaves) {
  const GaitWalk w = walkFromMidStep(0.05, 40.0, 10.0);
  const analysis::CoordinationSummary& c = w.summary.coordination;
  EXPECT_EQ(w.falls, 0);
  EXPECT_GE(c.evidence.fraction_time_ge4_stance, 0.95);
  EXPECT_TRUE(c.back_to_front_left);
  EXPECT_TRUE(c.back_to_front_right);
  for (const auto& pair : c.evidence.contralateral) {
    ASSERT_TRUE(pair.phase.has_value());
    EXPECT_NEAR(*pair.phase, 0.5, 0.15) << "contralateral legs in alternation";
  }
  ASSERT_TRUE(c.evidence.mean_duty_factor.has_value());
  EXPECT_NEAR(*c.evidence.mean_duty_factor, 0.86, 0.05);
  ASSERT_TRUE(w.summary.motion.mean_speed_mps.has_value());
  EXPECT_NEAR(*w.summary.motion.mean_speed_mps, 0.05, 0.005);
}

// At the top speed neighbours step in alternation, but it is not yet the kinematic
// world's tripod: the stance lasts 62 % of the cycle (a tripod's half) because the body
// goes at 0.33 of the 0.45 m/s the stance legs ask — their commands do not agree as a
// rigid body's motion would, and the feet slip (docs/simulator.md, "Does Walknet walk with
// dynamics?"). Measured (40 s from mid-step, after the first 10 s, by the controllers'
// state): no fall, ipsilateral phases 0.40 / 0.46 / 0.42 / 0.40, contralateral 0.50 / 0.49 /
// 0.55, duty factor 0.62, 0.332 m/s, >= 4 legs 63 % of the time.
TEST(MujocoWalk, FromEveryFootAtMidStepTheFastWalkAlternatesNeighboursButIsSlow) {
  const GaitWalk w = walkFromMidStep(0.45, 40.0, 10.0);
  const analysis::GaitEvidence& e = w.summary.coordination.evidence;
  EXPECT_EQ(w.falls, 0);
  for (const auto& pair : e.ipsilateral) {
    ASSERT_TRUE(pair.phase.has_value());
    EXPECT_NEAR(*pair.phase, 0.43, 0.1);
  }
  for (const auto& pair : e.contralateral) {
    ASSERT_TRUE(pair.phase.has_value());
    EXPECT_NEAR(*pair.phase, 0.5, 0.1);
  }
  ASSERT_TRUE(e.mean_duty_factor.has_value());
  EXPECT_NEAR(*e.mean_duty_factor, 0.62, 0.05);
  ASSERT_TRUE(w.summary.motion.mean_speed_mps.has_value());
  EXPECT_NEAR(*w.summary.motion.mean_speed_mps, 0.332, 0.04);
  EXPECT_NEAR(e.fraction_time_ge4_stance, 0.63, 0.1);
}

// The terrain scenarios (config/scenarios/) the physical world walks without a fall at
// 0.1, 0.2 and 0.3 m/s for 30 s, the body ending at least 2 m on (over or past the step,
// the ramps, the gap, into the tiles): measured 2026-12-25, the body 2.98-6.75 m on;
// docs/simulator.md has the table of every terrain scenario in both worlds (the steps up
// and the 15 cm step down do not hold at every speed yet).
TEST(MujocoWalk, DownAStepUpDownAndAcrossARampOverTilesAndAGapWithoutAFall) {
  auto setup = robustness::loadBenchmarkSetup(kConfig + "controller.yaml", kConfig + "target_net.yaml",
                                              kConfig + "robots/stick_insect.yaml");
  setup.make_world = [](const RobotGeometry& robot, const WorldConfig& config) {
    return std::make_unique<MujocoWorld>(robot, config);
  };
  for (const char* scenario : {"step_down_0.10", "ramp_up_15", "ramp_down_15", "ramp_across_15", "tiles_0.05", "gap_0.10"})
    for (double v : {0.1, 0.2, 0.3}) {
      SCOPED_TRACE(std::string(scenario) + " at " + std::to_string(v) + " m/s");
      const robustness::WalkSummary walked = robustness::walkSummary(
          robustness::scenarioLoopSetup(setup, kConfig + "scenarios/" + scenario + ".yaml", v, 0.0, 30.0));
      EXPECT_EQ(walked.falls, 0);
      EXPECT_GT(walked.end.x(), 2.0);
    }
}

}  // namespace
}  // namespace walknet
