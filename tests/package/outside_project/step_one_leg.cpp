// step_one_leg CONFIG_DIR: one leg of walknet (L1, its shipped geometry and parameters) in
// a loop of its own: walking_on at 0.15 m/s, the foot on the ground, the joints moving as
// commanded. Every command goes out on an in-process walknet bus and is read back. Prints
// what it saw; exits 1 unless every command came back and the leg moved.
#include <chrono>
#include <iostream>
#include <stdexcept>
#include <string>

#include "walknet/kinematics/geometry.hpp"
#include "walknet/leg_agent/leg_controller.hpp"
#include "walknet/leg_agent/messages.hpp"
#include "walknet/message_bus/lcm_bus.hpp"
#include "walknet/message_bus/topics.hpp"

int main(int argc, char** argv) {
  const char* usage = "usage: step_one_leg CONFIG_DIR (an installed walknet's share/walknet/config)\n";
  if (argc == 2 && std::string(argv[1]) == "--help") {
    std::cout << usage;
    return 0;
  }
  if (argc != 2) {
    std::cerr << usage;
    return 2;
  }
  using namespace walknet;
  const std::string config_dir = argv[1];
  try {
    const RobotGeometry robot = loadRobotGeometry(config_dir + "/robots/stick_insect.yaml");
    const ControllerParameters parameters = loadControllerParameters(config_dir + "/controller.yaml");
    LegController controller(robot.leg(LegId::L1), parameters, std::nullopt);

    LcmBus bus("memq://");
    const Channels channels("OUTSIDE_");
    int commands_received = 0;
    auto subscription =
        bus.subscribe<leg_command_t>(channels.legCommand(LegId::L1), [&](const leg_command_t&) { ++commands_received; });

    constexpr int kTicks = 300;
    LegInputs inputs;
    inputs.supervisor = SupervisorReference{true, 0.15, 0.0};
    inputs.sensors.ground_contact = true;
    const JointAngles start = inputs.sensors.angles;
    int swing_ticks = 0;
    for (int tick = 0; tick < kTicks; ++tick) {
      const LegOutputs out = controller.step(inputs);
      if (!out.velocity.allFinite()) throw std::runtime_error("a command that is not finite at tick " + std::to_string(tick));
      inputs.sensors.velocity = out.velocity;
      inputs.sensors.angles += out.velocity * inputs.dt;
      if (out.state == LegState::Swing) ++swing_ticks;
      bus.publish(channels.legCommand(LegId::L1), toLegCommand(out, LegId::L1, tick, tick * 10000));
      bus.handle(std::chrono::milliseconds(0));
    }
    const double moved = (inputs.sensors.angles - start).norm();
    std::cout << "L1: " << kTicks << " ticks, " << commands_received << " commands read back, " << swing_ticks
              << " ticks in swing, joints moved " << moved << " rad\n";
    return commands_received == kTicks && moved > 0.01 ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "step_one_leg: " << e.what() << "\n";
    return 1;
  }
}
