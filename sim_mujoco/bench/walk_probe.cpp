// mujoco_walk_probe: the real leg controllers walk the physical world on flat ground (the
// closed loop of robustness/closed_loop.cpp in one thread); prints the body once a second
// and a summary: distance, falls, touch-downs, slip (all feet, and of feet carrying more
// than 20 N), body height range. For measuring the model's options by hand
// (docs/simulator.md, "The physical world"); the claims are in tests/sim_mujoco.
// Usage: mujoco_walk_probe [v_ref [duration [beta_kp [alpha_gamma_kp [friction [cone [impratio [noslip]]]]]]]]
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "walknet/sim_kinematic/kinematic_world.hpp"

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
    // MUJOCO_WALK_PROBE_WORLD=kinematic: the same loop in the kinematic world, to compare.
    const char* which = std::getenv("MUJOCO_WALK_PROBE_WORLD");
    std::unique_ptr<World> owned;
    if (which && std::string(which) == "kinematic")
      owned = std::make_unique<KinematicWorld>(loop.world_robot, loop.world);
    else
      owned = std::make_unique<MujocoWorld>(loop.world_robot, loop.world, o);
    World& world = *owned;
    std::array<int, kLegCount> contact_changes{}, swing_starts{};
    std::array<bool, kLegCount> was_contact{};
    std::vector<double> l1_load{world.leg(LegId::L1).load};
    std::array<std::vector<double>, kLegCount> leg_slip;  // per leg per tick, from tick 1
    std::array<std::vector<bool>, kLegCount> leg_contact;
    int falls = 0;
    bool fallen = false;
    double slip = 0, loaded_slip = 0, lowest = 1e9, highest = -1e9, next_print = 0;
    const analysis::RunRecord record = robustness::runClosedLoopIn(world, loop, [&](const World& now) {
      const BodyOutput& b = now.body();
      if (b.fallen && !fallen) ++falls;
      fallen = b.fallen;
      l1_load.push_back(now.leg(LegId::L1).load);
      for (LegId leg : kAllLegs) {
        const std::size_t i = std::size_t(index(leg));
        if (now.leg(leg).ground_contact != was_contact[i]) ++contact_changes[i];
        was_contact[i] = now.leg(leg).ground_contact;
        slip += now.leg(leg).slip;
        leg_slip[i].push_back(now.leg(leg).slip);
        leg_contact[i].push_back(now.leg(leg).ground_contact);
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
                "height [%.3f, %.3f] m, yaw %.2f rad\n",
                v_ref, duration, world.body().pose.translation.x(), world.body().pose.translation.y(), falls,
                static_cast<unsigned long long>(world.counters().touch_downs), slip, loaded_slip, lowest, highest, world.body().roll_pitch_yaw.z());
    std::printf("contact changes per leg:");
    for (int c : contact_changes) std::printf(" %d", c);
    std::printf("\n");
    // The controllers' swing phases: how often each leg's state left stance.
    for (LegId leg : kAllLegs) {
      bool stance = true;
      for (const analysis::LegCommandSample& c : record.command(leg)) {
        const bool now_stance = c.state != analysis::ControllerState::Swing;
        if (stance && !now_stance) ++swing_starts[std::size_t(index(leg))];
        stance = now_stance;
      }
    }
    if (const char* trace = std::getenv("MUJOCO_WALK_PROBE_TRACE_L1")) {
      const int from = std::atoi(trace);
      const auto& sensors = record.sensor(LegId::L1);
      const auto& commands = record.command(LegId::L1);
      for (std::size_t k = std::size_t(from); k < std::size_t(from + 150) && k < sensors.size() && k < commands.size(); ++k)
        std::printf("tick %lld load %.1f contact %d state %d\n", static_cast<long long>(sensors[k].tick), k < l1_load.size() ? l1_load[k] : -1.0,
                    int(sensors[k].ground_contact), int(commands[k].state));
    }
    // Slip and contact by the controller's state of the tick that moved the foot.
    double swing_slip = 0, stance_slip = 0;
    int swing_ticks = 0, swing_ticks_in_contact = 0;
    for (LegId leg : kAllLegs) {
      const std::size_t i = std::size_t(index(leg));
      const auto& commands = record.command(leg);
      for (std::size_t k = 0; k < leg_slip[i].size() && k < commands.size(); ++k) {
        const bool swing = commands[k].state == analysis::ControllerState::Swing;
        (swing ? swing_slip : stance_slip) += leg_slip[i][k];
        if (swing) {
          ++swing_ticks;
          swing_ticks_in_contact += leg_contact[i][k];
        }
      }
    }
    std::printf("slip in swing %.3f m, in stance %.3f m; swing ticks %d, of them with the foot on the ground %d (%.0f %%)\n",
                swing_slip, stance_slip, swing_ticks, swing_ticks_in_contact,
                swing_ticks > 0 ? 100.0 * swing_ticks_in_contact / swing_ticks : 0.0);
    std::printf("swing phases per leg:");
    for (int c : swing_starts) std::printf(" %d", c);
    std::printf("\n");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mujoco_walk_probe: error: %s\n", e.what());
    return 2;
  }
  return 0;
}
