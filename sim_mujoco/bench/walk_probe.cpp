// mujoco_walk_probe: the real leg controllers walk the physical world on flat ground (the
// closed loop of robustness/closed_loop.cpp in one thread); prints the body once a second
// and a summary: distance, falls, touch-downs, slip (all feet, and of feet carrying more
// than 20 N), body height range. For measuring the model's options by hand
// (docs/simulator.md, "The physical world"); the claims are in tests/sim_mujoco.
// Usage: mujoco_walk_probe [v_ref [duration [beta_kp [alpha_gamma_kp [friction [cone [impratio [noslip]]]]]]]]
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "walknet/config_dir.hpp"
#include "walknet/robustness/benchmark.hpp"
#include "walknet/robustness/closed_loop.hpp"
#include "walknet/sim_mujoco/mujoco_world.hpp"

int main(int argc, char** argv) {
  using namespace walknet;
  const auto number = [&](int i, double fallback) {
    if (argc <= i) return fallback;
    char* end = nullptr;
    const double value = std::strtod(argv[i], &end);
    if (end == argv[i] || *end != '\0' || !std::isfinite(value)) {
      std::fprintf(stderr, "mujoco_walk_probe: argument %d '%s' is not a number\n", i, argv[i]);
      std::exit(2);
    }
    return value;
  };
  const double v_ref = number(1, 0.15);
  const double duration = number(2, 20.0);
  PhysicalModelOptions o;
  o.drive[1].kp = number(3, o.drive[1].kp);
  o.drive[0].kp = o.drive[2].kp = number(4, o.drive[0].kp);
  o.friction = number(5, o.friction);
  if (argc > 6) o.friction_cone = argv[6];
  o.impratio = number(7, o.impratio);
  o.noslip_iterations = static_cast<int>(number(8, o.noslip_iterations));
  try {
    const auto setup = robustness::loadBenchmarkSetup(configFile("controller.yaml"), configFile("target_net.yaml"),
                                                      defaultRobotFile());
    const auto loop = robustness::scenarioLoopSetup(setup, configFile("scenarios/flat.yaml"), v_ref, 0.0, duration);
    MujocoWorld world(loop.world_robot, loop.world, o);
    int falls = 0;
    bool fallen = false;
    double slip = 0, loaded_slip = 0, lowest = 1e9, highest = -1e9, next_print = 0;
    robustness::runClosedLoopIn(world, loop, [&](const World& now) {
      const BodyOutput& b = now.body();
      if (b.fallen && !fallen) ++falls;
      fallen = b.fallen;
      for (LegId leg : kAllLegs) {
        slip += now.leg(leg).slip;
        if (now.leg(leg).load > 20) loaded_slip += now.leg(leg).slip;
      }
      lowest = std::min(lowest, b.height);
      highest = std::max(highest, b.height);
      if (now.time() >= next_print) {
        next_print += 1.0;
        std::printf("t %.1f s  x %.3f y %.3f m  height %.3f m  yaw %.2f rad  stance %d%s\n", now.time(),
                    b.pose.translation.x(), b.pose.translation.y(), b.height, b.roll_pitch_yaw.z(), b.legs_in_stance,
                    b.fallen ? "  FALLEN" : "");
      }
    });
    std::printf("v_ref %.2f m/s, %.0f s: x %.3f y %.3f m, falls %d, touch-downs %llu, slip %.3f m (loaded feet %.3f m), "
                "height [%.3f, %.3f] m, %lld physics steps\n",
                v_ref, duration, world.body().pose.translation.x(), world.body().pose.translation.y(), falls,
                static_cast<unsigned long long>(world.counters().touch_downs), slip, loaded_slip, lowest, highest,
                static_cast<long long>(world.physicsSteps()));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mujoco_walk_probe: error: %s\n", e.what());
    return 2;
  }
  return 0;
}
