#include "walknet/robustness/benchmark.hpp"

#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <fstream>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "walknet/config_file.hpp"

namespace walknet::robustness {
namespace {

std::string fileText(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError(path + ": cannot be read");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

constexpr double kZ95 = 1.959963984540054;

}  // namespace

BenchmarkSetup loadBenchmarkSetup(const std::string& controller_file, const std::string& target_net_file,
                                  const std::string& robot_file) {
  BenchmarkSetup s;
  s.parameters = loadControllerParameters(controller_file);
  s.target_nets = loadTargetNets(target_net_file);
  s.nominal_robot = loadRobotGeometry(robot_file);
  s.nominal_robot_yaml = fileText(robot_file);
  return s;
}

ClosedLoopSetup closedLoopSetup(const BenchmarkSetup& setup, const Episode& episode) {
  EpisodeSetup parsed = parseEpisode(episode);
  ClosedLoopSetup loop;
  loop.world_robot = std::move(parsed.world_robot);
  loop.controller_robot = setup.nominal_robot;
  loop.parameters = setup.parameters;
  loop.target_nets = setup.target_nets;
  loop.world = std::move(parsed.world);
  loop.profile = std::move(parsed.profile);
  loop.duration_s = episode.duration_s;
  loop.make_world = setup.make_world;
  return loop;
}

ClosedLoopSetup scenarioLoopSetup(const BenchmarkSetup& setup, const std::string& scenario_file, double v_ref,
                                  double yaw_rate_ref, double duration_s) {
  ClosedLoopSetup loop;
  loop.world_robot = setup.nominal_robot;
  loop.controller_robot = setup.nominal_robot;
  loop.parameters = setup.parameters;
  loop.target_nets = setup.target_nets;
  loop.world = loadScenario(scenario_file);
  loop.profile = SetpointProfile::constant(true, v_ref, yaw_rate_ref);
  loop.duration_s = duration_s;
  loop.make_world = setup.make_world;
  return loop;
}

WalkSummary walkSummary(const ClosedLoopSetup& setup) {
  constexpr double kPathSampleSeconds = 0.5;
  WalkSummary walk;
  bool fallen = false;
  double next_sample = 0.0;
  Eigen::Vector3d last = Eigen::Vector3d::Zero();
  runClosedLoop(setup, [&](const World& w) {
    const BodyOutput& b = w.body();
    if (b.fallen && !fallen) ++walk.falls;
    fallen = b.fallen;
    if (w.time() >= next_sample) {
      if (next_sample > 0) walk.path_m += (b.pose.translation - last).head<2>().norm();
      last = b.pose.translation;
      next_sample += kPathSampleSeconds;
    }
    walk.end = b.pose.translation;
  });
  return walk;
}

std::vector<EpisodeRun> runBenchmark(const BenchmarkSetup& setup, int first, int count, int jobs,
                                     const std::function<void(int, int, const EpisodeRun&)>& progress) {
  if (jobs <= 0) jobs = int(std::max(1u, std::thread::hardware_concurrency()));
  std::vector<EpisodeRun> runs(std::size_t(std::max(count, 0)));
  std::atomic<int> next{0};
  std::mutex report;
  int done = 0;
  std::exception_ptr failure;
  auto worker = [&] {
    for (int i = next++; i < count; i = next++) {
      try {
        const auto started = std::chrono::steady_clock::now();
        EpisodeRun& run = runs[std::size_t(i)];
        run.episode = drawEpisode(setup.seed_set, first + i, setup.ranges, setup.parameters, setup.nominal_robot,
                                  setup.nominal_robot_yaml);
        run.result = evaluateEpisode(run.episode, runClosedLoop(closedLoopSetup(setup, run.episode)));
        run.result.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
        const std::lock_guard<std::mutex> lock(report);
        ++done;
        if (progress) progress(done, count, run);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(report);
        if (!failure) failure = std::current_exception();
        next = count;
      }
    }
  };
  std::vector<std::thread> threads;
  for (int j = 1; j < std::min(jobs, count); ++j) threads.emplace_back(worker);
  worker();
  for (std::thread& t : threads) t.join();
  if (failure) std::rethrow_exception(failure);
  return runs;
}

double Proportion::low() const {
  if (trials == 0) return 0.0;
  const double n = trials, p = rate(), z2 = kZ95 * kZ95;
  return (p + z2 / (2 * n) - kZ95 * std::sqrt(p * (1 - p) / n + z2 / (4 * n * n))) / (1 + z2 / n);
}

double Proportion::high() const {
  if (trials == 0) return 1.0;
  const double n = trials, p = rate(), z2 = kZ95 * kZ95;
  return (p + z2 / (2 * n) + kZ95 * std::sqrt(p * (1 - p) / n + z2 / (4 * n * n))) / (1 + z2 / n);
}

bool slowGaitPattern(const SegmentResult& s) {
  return s.fraction_ge4_stance >= 0.95 && s.back_to_front_left && s.back_to_front_right && s.contralateral_phase_min &&
         *s.contralateral_phase_min >= 0.35 && *s.contralateral_phase_max <= 0.65;
}

namespace {
// By name, not by the enum's value: a ground added to GroundKind is a compile warning
// here, not an index past an array.
Proportion& noFallOn(BenchmarkFigures& f, GroundKind ground) {
  switch (ground) {
    case GroundKind::Flat: return f.no_fall_flat;
    case GroundKind::Compliant: return f.no_fall_compliant;
    case GroundKind::Tiles: return f.no_fall_tiles;
    case GroundKind::Steps: return f.no_fall_steps;
    case GroundKind::Ramps: return f.no_fall_ramps;
    case GroundKind::Slope: return f.no_fall_slope;
  }
  throw std::logic_error("unknown ground kind");
}
}  // namespace

BenchmarkFigures benchmarkFigures(const std::vector<EpisodeRun>& runs) {
  BenchmarkFigures f;
  auto count = [](Proportion& p, bool hit) {
    ++p.trials;
    p.hits += hit ? 1 : 0;
  };
  for (const EpisodeRun& run : runs) {
    const EpisodeResult& r = run.result;
    count(f.no_fall, !r.fell);
    count(noFallOn(f, r.ground), !r.fell);
    if (r.fell) count(f.stood_up, !r.fallen_at_end);
    if (r.steps_to_settle) {
      count(f.settled_within_5, *r.steps_to_settle <= 5);
      f.steps_to_settle.push_back(*r.steps_to_settle);
    }
    for (const SegmentResult& s : r.segments) {
      if (!s.judged) continue;
      if (s.speed_error) {
        count(f.speed_within_10, std::abs(*s.speed_error) <= 0.10);
        f.speed_errors.push_back(*s.speed_error);
      }
      if (s.yaw_rate_error) {
        count(f.yaw_within_25, std::abs(*s.yaw_rate_error) <= 0.25);
        f.yaw_rate_errors.push_back(*s.yaw_rate_error);
      }
      if (!s.gait_judged) continue;
      if (s.v_ref <= 0.1) {
        count(f.slow_gait, slowGaitPattern(s));
        count(s.yaw_rate_ref == 0.0 ? f.slow_gait_straight : f.slow_gait_turning, slowGaitPattern(s));
      }
      if (s.v_ref >= 0.4) count(f.fast_tripod, s.gait == "tripod");
    }
  }
  return f;
}

}  // namespace walknet::robustness
