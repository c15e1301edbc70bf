// Does Walknet walk with dynamics? The real leg controllers (LegController, as
// robustness/closed_loop.cpp drives them with the kinematic world) in the physical world,
// on flat ground. The bounds are what was measured (docs/simulator.md, "The physical
// world"), on both sides: a walk that suddenly went much further would be as suspect as
// one that stalled.
#include <gtest/gtest.h>

#include <array>
#include <string>

#include "walknet/robustness/benchmark.hpp"
#include "walknet/robustness/closed_loop.hpp"
#include "walknet/sim_mujoco/mujoco_world.hpp"

namespace walknet {
namespace {

const std::string kConfig = std::string(WALKNET_SOURCE_DIR) + "/config/";

struct PhysicalWalk {
  int falls = 0;
  double x = 0, y = 0;
  double slip = 0;                    // summed over the feet [m]
  std::array<int, kLegCount> steps{};  // touch-downs per leg
  double lowest = 1e9;                // body height [m]
};

PhysicalWalk walk(double v_ref, double duration) {
  const auto setup = robustness::loadBenchmarkSetup(kConfig + "controller.yaml", kConfig + "target_net.yaml",
                                                    kConfig + "robots/stick_insect.yaml");
  const auto loop = robustness::scenarioLoopSetup(setup, kConfig + "scenarios/flat.yaml", v_ref, 0.0, duration);
  MujocoWorld world(loop.world_robot, loop.world);
  PhysicalWalk w;
  bool fallen = false;
  std::array<bool, kLegCount> contact{};
  for (LegId leg : kAllLegs) contact[std::size_t(index(leg))] = world.leg(leg).ground_contact;
  robustness::runClosedLoopIn(world, loop, [&](const World& now) {
    const BodyOutput& b = now.body();
    if (b.fallen && !fallen) ++w.falls;
    fallen = b.fallen;
    w.lowest = std::min(w.lowest, b.height);
    for (LegId leg : kAllLegs) {
      const int i = index(leg);
      const LegOutput& out = now.leg(leg);
      w.slip += out.slip;
      if (out.ground_contact && !contact[std::size_t(i)]) ++w.steps[std::size_t(i)];
      contact[std::size_t(i)] = out.ground_contact;
    }
  });
  w.x = world.body().pose.translation.x();
  w.y = world.body().pose.translation.y();
  return w;
}

TEST(MujocoWalk, TheLegControllersWalkOnFlatGroundAtTheDefaultReference) {
  const PhysicalWalk w = walk(0.15, 20.0);
  EXPECT_EQ(w.falls, 0);
  EXPECT_GT(w.lowest, 0.15) << "the body never sags far";
  // Measured 2.47 m in 20 s (0.124 m/s against 0.15).
  EXPECT_GT(w.x, 2.0);
  EXPECT_LT(w.x, 3.0);
  EXPECT_LT(std::abs(w.y), 0.5) << "roughly straight";
  for (LegId leg : kAllLegs) {
    // Measured 70-80 touch-downs per leg (contact counts the bounces of a touch-down too).
    EXPECT_GT(w.steps[std::size_t(index(leg))], 15) << name(leg) << " steps";
    EXPECT_LT(w.steps[std::size_t(index(leg))], 150) << name(leg);
  }
  // The feet slip: measured 4.3 m summed over the six feet for 2.5 m walked. The stance
  // legs' commands do not agree as a rigid body's would; the kinematic world makes them
  // agree, here the ground's friction has to.
  EXPECT_GT(w.slip / w.x, 0.5);
  EXPECT_LT(w.slip / w.x, 3.0);
}

}  // namespace
}  // namespace walknet
