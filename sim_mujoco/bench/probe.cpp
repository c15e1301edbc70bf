#include "walknet/sim_mujoco/mujoco_world.hpp"
#include "walknet/robustness/benchmark.hpp"
#include "walknet/robustness/closed_loop.hpp"
#include "walknet/config_dir.hpp"
#include <cstdio>
#include <cstdlib>
using namespace walknet;
int main(int argc, char** argv) {
  double v = argc > 1 ? std::atof(argv[1]) : 0.15;
  double dur = argc > 2 ? std::atof(argv[2]) : 20;
  PhysicalModelOptions o;
  if (argc > 3) o.drive[1].kp = std::atof(argv[3]);
  if (argc > 4) o.drive[2].kp = o.drive[0].kp = std::atof(argv[4]);
  if (argc > 5) o.friction = std::atof(argv[5]);
  if (argc > 6) o.friction_cone = argv[6];
  if (argc > 7) o.impratio = std::atof(argv[7]);
  if (argc > 8) o.noslip_iterations = std::atoi(argv[8]);
  const auto setup = robustness::loadBenchmarkSetup(configFile("controller.yaml"), configFile("target_net.yaml"), defaultRobotFile());
  auto loop = robustness::scenarioLoopSetup(setup, configFile("scenarios/flat.yaml"), v, 0.0, dur);
  MujocoWorld w(loop.world_robot, loop.world, o);
  int falls = 0; bool fallen = false; double slip_loaded = 0, slip = 0, maxslip = 0; double minh = 1, maxh = 0; long tds = 0;
  double next = 0;
  robustness::runClosedLoopIn(w, loop, [&](const World& world) {
    const auto& b = world.body();
    if (b.fallen && !fallen) ++falls;
    fallen = b.fallen;
    for (LegId l : kAllLegs) { if (world.leg(l).load > 20) slip_loaded += world.leg(l).slip; slip += world.leg(l).slip; maxslip = std::max(maxslip, world.leg(l).slip); }
    minh = std::min(minh, b.height); maxh = std::max(maxh, b.height);
    if (world.time() >= next) { next += 1.0;
      std::printf("t %.1f x %.3f y %.3f h %.3f yaw %.2f stance %d fallen %d\n", world.time(), b.pose.translation.x(), b.pose.translation.y(), b.height, b.roll_pitch_yaw.z(), b.legs_in_stance, b.fallen); }
  });
  const auto& c = w.counters();
  std::printf("v %.2f: x %.3f y %.3f falls %d touchdowns %lu slip total %.3f max %.4f h [%.3f %.3f] physics steps %ld loaded-slip %.3f\n", v,
              w.body().pose.translation.x(), w.body().pose.translation.y(), falls, (unsigned long)c.touch_downs, slip, maxslip, minh, maxh, (long)w.physicsSteps(), slip_loaded);
}
