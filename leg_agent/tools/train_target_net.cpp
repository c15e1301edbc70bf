// Trains the four TargetNets (rule 4) off-line from the robot's kinematics and writes their
// weights, e.g.:  train_target_net --out config/target_net.yaml
#include <CLI/CLI.hpp>

#include <fstream>
#include <iostream>
#include <sstream>

#include "walknet/config_dir.hpp"
#include "walknet/kinematics/geometry.hpp"
#include "walknet/leg_agent/target_net_training.hpp"

int main(int argc, char** argv) {
  std::string robot_file = walknet::configFile("robots/stick_insect.yaml");
  std::string controller_file = walknet::configFile("controller.yaml");
  // In the working directory, not over the shipped config/target_net.yaml (installed, that
  // is the package's /usr/share/walknet/config): a trained set replaces it only when asked.
  std::string out_file = "target_net.yaml";
  int samples = 800, iterations = 20000;
  unsigned seed = 1;
  CLI::App app{"Train the rule-4 target nets (3-3-3, logistic hidden units) from the leg kinematics."};
  app.add_option("--robot", robot_file, "robot geometry YAML")->capture_default_str();
  app.add_option("--controller", controller_file, "controller parameters YAML (step geometry)")->capture_default_str();
  app.add_option("--out", out_file,
                 "where to write the weights; leg_agent --target-nets FILE runs with them (--out config/target_net.yaml "
                 "replaces the source tree's set)")
      ->capture_default_str();
  app.add_option("--samples", samples, "training samples per leg")->capture_default_str()->check(CLI::Range(50, 100000));
  app.add_option("--iterations", iterations, "gradient steps")->capture_default_str()->check(CLI::Range(1, 1000000));
  app.add_option("--seed", seed, "random seed")->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  try {
    const walknet::RobotGeometry robot = walknet::loadRobotGeometry(robot_file);
    const walknet::ControllerParameters params = walknet::loadControllerParameters(controller_file);
    std::array<std::optional<walknet::TargetNetWeights>, walknet::kLegCount> nets;
    std::ostringstream report;
    report << "TargetNet weights (rule 4), written by train_target_net; do not edit by hand.\n"
           << "robot " << robot.name << ", " << samples << " samples, " << iterations << " iterations, seed " << seed
           << ". Landing error on a fresh test set:\n";
    std::mt19937 rng(seed);
    for (walknet::LegId leg : walknet::kAllLegs) {
      if (walknet::segment(leg) == walknet::kFront) continue;
      const auto& caudal = robot.leg(leg);
      const auto& rostral = robot.leg(*walknet::rostral(leg));
      const auto train = walknet::targetNetSamples(rostral, caudal, params.step, samples, rng);
      const auto test = walknet::targetNetSamples(rostral, caudal, params.step, 400, rng);
      nets[walknet::index(leg)] = walknet::trainTargetNet(train, iterations, rng);
      const auto error = walknet::landingError(walknet::TargetNet(*nets[walknet::index(leg)]), caudal, test);
      report << "  " << walknet::name(leg) << ": mean " << error.mean * 1000 << " mm, max " << error.max * 1000 << " mm\n";
      std::cerr << walknet::name(leg) << ": landing error mean " << error.mean * 1000 << " mm, max "
                << error.max * 1000 << " mm\n";
    }
    std::ofstream out(out_file);
    if (!out) throw std::runtime_error("cannot write " + out_file);
    out << walknet::targetNetsToYaml(nets, report.str());
    std::cerr << "wrote " << out_file << "\n";
  } catch (const std::exception& e) {
    std::cerr << "train_target_net: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
