#pragma once
// The robustness benchmark: N seeded episodes (episode.hpp) through the in-process closed
// loop (closed_loop.hpp), in parallel over the cores, and the figures the report and the
// CI subset judge them by (docs/robustness.md).

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "walknet/kinematics/geometry.hpp"
#include "walknet/leg_agent/parameters.hpp"
#include "walknet/leg_agent/target_net.hpp"
#include "walknet/robustness/closed_loop.hpp"
#include "walknet/robustness/episode.hpp"
#include "walknet/robustness/episode_result.hpp"

namespace walknet::robustness {

struct BenchmarkSetup {
  ControllerParameters parameters;
  TargetNetSet target_nets;
  RobotGeometry nominal_robot;
  std::string nominal_robot_yaml;  // its file's text, the base of every episode's robot file
  EpisodeRanges ranges;
  std::string seed_set = "A";
  WorldFactory make_world;  // the world the episodes run in; empty: the kinematic world
};

// Reads config/controller.yaml, config/target_net.yaml and the robot file of a config
// directory (or the files given); throws ConfigError naming the file and field.
BenchmarkSetup loadBenchmarkSetup(const std::string& controller_file, const std::string& target_net_file,
                                  const std::string& robot_file);

ClosedLoopSetup closedLoopSetup(const BenchmarkSetup& setup, const Episode& episode);

// A scenario file's world (its terrain, blocks, soft ground, disturbances) walked by the
// nominal robot from the scenario's start at a held reference — the terrain scenarios of
// tests/robustness and walknet_robustness --scenario. The file's robot and run sections are
// not read: the reference and duration are the caller's.
ClosedLoopSetup scenarioLoopSetup(const BenchmarkSetup& setup, const std::string& scenario_file, double v_ref,
                                  double yaw_rate_ref, double duration_s);

// What a walk did: falls (each time the body went down), the body origin's path over the
// ground (summed every 0.5 s, so that the sway within a step does not count) and where
// it ended.
struct WalkSummary {
  int falls = 0;
  double path_m = 0.0;
  Eigen::Vector3d end = Eigen::Vector3d::Zero();
};
WalkSummary walkSummary(const ClosedLoopSetup& setup);

struct EpisodeRun {
  Episode episode;
  EpisodeResult result;
};

// Draws and runs episodes first .. first + count - 1 on `jobs` threads (0: one per core);
// `progress` is called (from one thread at a time) after each episode, in finishing order.
// The result is in episode order and does not depend on `jobs`.
std::vector<EpisodeRun> runBenchmark(const BenchmarkSetup& setup, int first, int count, int jobs,
                                     const std::function<void(int done, int total, const EpisodeRun&)>& progress = {});

// A proportion with its 95 % Wilson score interval.
struct Proportion {
  int hits = 0, trials = 0;
  double rate() const { return trials > 0 ? double(hits) / trials : 0.0; }
  double low() const;
  double high() const;
};

// The figures issue #12 names (docs/robustness.md, "What is judged").
struct BenchmarkFigures {
  Proportion no_fall;                     // episodes without a fall
  Proportion no_fall_flat, no_fall_compliant, no_fall_tiles, no_fall_steps, no_fall_ramps, no_fall_slope;
  Proportion stood_up;                    // of the episodes that fell: upright at the end
  Proportion speed_within_10;             // judged held references, |speed error| <= 10 %
  Proportion yaw_within_25;               // |yaw-rate error| <= 25 %
  Proportion settled_within_5;            // episodes whose first reference could be judged
  Proportion slow_gait;                   // gait-judged references at v_ref <= 0.1 with the slow-gait pattern
  Proportion slow_gait_straight, slow_gait_turning;  // the same with yaw_rate_ref 0 and not 0
  Proportion fast_tripod;                 // gait-judged references at v_ref >= 0.4 called tripod
  std::vector<double> speed_errors, yaw_rate_errors;  // of the judged references
  std::vector<int> steps_to_settle;
};
// Slow-gait pattern: >= 4 legs down >= 95 % of the time, back-to-front waves on both
// sides, every contralateral phase within 0.5 ± 0.15.
bool slowGaitPattern(const SegmentResult& segment);
BenchmarkFigures benchmarkFigures(const std::vector<EpisodeRun>& runs);

}  // namespace walknet::robustness
