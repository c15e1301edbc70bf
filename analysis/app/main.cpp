// walknet_analyse: reads the LCM log of one run and writes summary.json, a gait diagram
// and a trajectory picture (docs/analysis.md).
#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include <chrono>
#include <filesystem>
#include <iostream>

#include "walknet/analysis/gait_timeline.hpp"
#include "walknet/analysis/output_file.hpp"
#include "walknet/analysis/plots.hpp"
#include "walknet/analysis/run_log_reader.hpp"
#include "walknet/analysis/run_summary.hpp"
#include "walknet/config_dir.hpp"
#include "walknet/config_file.hpp"
#include "walknet/kinematics/geometry.hpp"
#include "walknet/message_bus/message_auth.hpp"
#include "walknet/program/process_options.hpp"
#include "walknet/scenario/scenario.hpp"

namespace {

// A number of seconds that must be >= minimum (CLI11's own range check prints DBL_MAX).
CLI::Validator secondsAtLeast(double minimum, bool inclusive) {
  const std::string bound = (inclusive ? ">= " : "> ") + std::to_string(minimum).substr(0, 3) + " s";
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        double value = 0.0;
        try {
          std::size_t used = 0;
          value = std::stod(text, &used);
          if (used != text.size()) throw std::invalid_argument(text);
        } catch (const std::exception&) {
          return "expected a number of seconds, found \"" + text + "\"";
        }
        if (inclusive ? value >= minimum : value > minimum) return "";
        return "must be " + bound + ", found " + text;
      },
      "SECONDS " + bound);
}

// The disturbances of the run's scenario, which the recovery and pull metrics look at.
std::vector<walknet::analysis::Perturbation> perturbationsOf(const walknet::WorldConfig& world) {
  using walknet::analysis::Perturbation;
  using walknet::analysis::PerturbationKind;
  std::vector<Perturbation> out;
  for (const auto& w : world.block_stance)
    out.push_back({PerturbationKind::BlockStance, w.leg, w.window.from, w.window.to, Eigen::Vector3d::Zero()});
  for (const auto& w : world.clamp_foot)
    out.push_back({PerturbationKind::ClampFoot, w.leg, w.window.from, w.window.to, Eigen::Vector3d::Zero()});
  for (const auto& p : world.pull)
    out.push_back({PerturbationKind::Pull, walknet::LegId::L1, p.window.from, p.window.to, p.velocity});
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace walknet;
  using namespace walknet::analysis;

  CLI::App app{"Summarise one walknet run from its LCM log (lcm-logger): writes summary.json, "
               "gait_diagram.svg (Cruse et al. 1998, Fig. 1 style), trajectory.svg (Fig. 6 style), body_height.svg and "
               "foot_height.svg "
               "to --out and prints a short summary. Metrics: docs/analysis.md."};
  std::string log_path, out_dir, prefix, log_level = "info", scenario_file;
  std::string robot_file = configFile("robots/stick_insect.yaml");
  AnalysisOptions options;
  GaitDiagramOptions gait_options;
  app.add_option("log", log_path, "LCM log of the run")->required();
  app.add_option("--out", out_dir, "directory for summary.json and the pictures (created if missing)")
      ->required();
  app.add_option("--prefix", prefix, "channel prefix the run used (its programs' --prefix, e.g. HEX1_)");
  auto* robot_option =
      app.add_option("--robot", robot_file,
                     "robot geometry, for the foot positions (default: the --scenario's robot, else this)")
          ->capture_default_str();
  app.add_option("--scenario", scenario_file,
                 "the scenario file the run used: its block_stance, clamp_foot and pull windows get recovery and "
                 "pull metrics, and its robot is the default --robot")
      ->check(CLI::ExistingFile);
  app.add_option("--skip", options.skip_s, "ignore the first S simulated seconds for the gait metrics [s]")
      ->capture_default_str()
      ->check(secondsAtLeast(0.0, true));
  app.add_option("--gait-window", gait_options.window_s, "the gait diagram shows the last W simulated seconds [s]")
      ->capture_default_str()
      ->check(secondsAtLeast(0.0, false));
  std::string stance_from = "contact";
  app.add_option("--stance-from", stance_from,
                 "contact: a leg stands while its foot touches the ground (the sensors'; the controllers' state where "
                 "a leg has no sensor messages); controller: while its controller is in stance (the coordination's "
                 "intent; in the physical world contact also comes and goes within a swing or a stance)")
      ->check(CLI::IsMember({"contact", "controller"}))
      ->capture_default_str();
  app.add_option("--log-level", log_level, "trace, debug, info, warn, error or off")
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error", "off"}));
  walknet::BusOptions key;
  walknet::addKeyOption(app, key);
  CLI11_PARSE(app, argc, argv);
  setUpLogging("walknet_analyse", log_level);
  options.stance_source = stance_from == "controller" ? StanceSource::ControllerState : StanceSource::GroundContact;
  installStopHandlers();

  try {
    if (!scenario_file.empty()) {
      const WorldConfig world = loadScenario(scenario_file);
      options.perturbations = perturbationsOf(world);
      if (robot_option->count() == 0 && !world.robot_file.empty()) robot_file = world.robot_file;
    }
    const RobotGeometry robot = loadRobotGeometry(robot_file);
    options.robot = robot;
    // Status about once a second while a long log is read.
    auto last_status = std::chrono::steady_clock::now();
    const std::optional<walknet::AuthKey> run_key =
        key.key_file.empty() ? std::nullopt : std::optional<walknet::AuthKey>(walknet::loadAuthKey(key.key_file));
    const RunLog log = readRunLog(
        log_path, prefix,
        [&](std::uint64_t events) {
          const auto now = std::chrono::steady_clock::now();
          if (now - last_status >= std::chrono::seconds(1)) {
            spdlog::info("read {} events of {}", events, log_path);
            last_status = now;
          }
          return !stopRequested();
        },
        run_key);
    if (log.unauthentic > 0)
      spdlog::warn("{} messages were not signed with the run's key (forged, or from another run); dropped",
                   log.unauthentic);
    if (log.undecodable + log.mismatched > 0)
      spdlog::warn("{} messages did not decode as their channel's type, {} named the wrong leg or state; dropped",
                   log.undecodable, log.mismatched);
    if (log.damage.any()) spdlog::warn("{} is damaged: {}; read what could be read", log_path, describe(log.damage));

    const RunSummary summary = summarise(log.record, options);
    const GaitTimeline timeline = buildGaitTimeline(log.record, options.stance_source);
    const std::filesystem::path out(out_dir);
    std::filesystem::create_directories(out);
    writeOutputFile(out / "summary.json", toJson(summary).dump(2) + "\n");
    writeOutputFile(out / "gait_diagram.svg", gaitDiagramSvg(timeline, gait_options));
    writeOutputFile(out / "trajectory.svg", trajectorySvg(log.record, robot, TrajectoryOptions{}));
    writeOutputFile(out / "body_height.svg", bodyHeightSvg(log.record, options.perturbations, HeightPlotOptions{}));
    writeOutputFile(out / "foot_height.svg", footHeightSvg(log.record, robot, FootHeightOptions{}));

    std::cout << humanSummary(summary) << "wrote " << (out / "summary.json").string() << ", "
              << (out / "gait_diagram.svg").string() << ", " << (out / "trajectory.svg").string() << ", "
              << (out / "body_height.svg").string() << ", " << (out / "foot_height.svg").string() << "\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "walknet_analyse: error: " << e.what() << "\n";
    return 1;
  }
}
