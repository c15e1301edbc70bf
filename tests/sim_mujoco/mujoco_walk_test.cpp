// Does Walknet walk with dynamics? The real leg controllers (LegController, as
// robustness/closed_loop.cpp drives them with the kinematic world) in the physical world,
// on flat ground. The bounds are what was measured (docs/simulator.md, "The physical
// world"), on both sides: a walk that suddenly went much further would be as suspect as
// one that stalled.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <string>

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
  EXPECT_GT(w.lowest, 0.15) << "the body never sags far";
  // Measured 2.35 m from the start in 20 s (0.118 m/s against 0.15; the kinematic
  // world: 2.99 m, straight). The heading is not held: it drifted 0.68 rad (to the left)
  // over the 20 s; a walk in circles would fail here.
  const double distance = std::hypot(w.x, w.y);
  EXPECT_GT(distance, 1.8);
  EXPECT_LT(distance, 2.8);
  EXPECT_GT(w.x, 1.5) << "forward";
  EXPECT_LT(std::abs(w.yaw), 1.0) << "heading drifts, but it does not turn round";
  for (LegId leg : kAllLegs) {
    // Measured 16-22 swing phases per leg (the kinematic world: 17-18).
    EXPECT_GE(w.swings[std::size_t(index(leg))], 12) << name(leg) << " steps";
    EXPECT_LE(w.swings[std::size_t(index(leg))], 30) << name(leg);
  }
  // The feet slip: measured 4.1 m summed over the six feet for 2.35 m walked (the
  // kinematic world: none). The stance legs' commands do not agree as a rigid body's
  // would, and swinging feet are dragged while the body sags onto them
  // (docs/simulator.md, "Does Walknet walk with dynamics?").
  EXPECT_GT(w.slip / distance, 0.5);
  EXPECT_LT(w.slip / distance, 3.0);
}

// Stiffer motors (kp 150 N m/rad at beta, 100 at alpha and gamma, within the AK motors'
// range): the body sags less onto a lifting leg, swinging feet leave the ground sooner,
// and the walk goes as far and as straight as in the kinematic world.
TEST(MujocoWalk, WithStifferMotorsItWalksAsFarAndAsStraightAsTheKinematicWorld) {
  PhysicalModelOptions stiff;
  stiff.drive[0].kp = stiff.drive[2].kp = 100.0;
  stiff.drive[1].kp = 150.0;
  const PhysicalWalk w = walk(0.15, 20.0, stiff);
  EXPECT_EQ(w.falls, 0);
  // Measured x 3.00 m, y -0.03 m, heading 0.02 rad (the kinematic world: 2.99 m, 0.00).
  EXPECT_GT(w.x, 2.6);
  EXPECT_LT(w.x, 3.3);
  EXPECT_LT(std::abs(w.y), 0.3);
  EXPECT_LT(std::abs(w.yaw), 0.2);
  // Measured 2.7 m of slip: less than with the joint map's gains, not none.
  EXPECT_GT(w.slip / w.x, 0.4);
  EXPECT_LT(w.slip / w.x, 1.5);
}

}  // namespace
}  // namespace walknet
