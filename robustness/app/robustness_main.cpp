// walknet_robustness: runs N seeded, randomised episodes of the closed loop in one process
// (the real leg controllers, world and setpoint profile, the tick rule of the programs),
// in parallel over the cores, and writes what they did (docs/robustness.md).
#include <CLI/CLI.hpp>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <thread>

#include "walknet/analysis/gait_timeline.hpp"
#include "walknet/analysis/plots.hpp"
#include "walknet/config_dir.hpp"
#include "walknet/config_file.hpp"
#ifdef WALKNET_WITH_MUJOCO
#include "walknet/sim_mujoco/mujoco_world.hpp"
#endif
#include "walknet/robustness/benchmark.hpp"
#include "walknet/robustness/leg_trace.hpp"
#include "walknet/robustness/report.hpp"

namespace {

namespace fs = std::filesystem;
using namespace walknet::robustness;

void writeFile(const fs::path& file, const std::string& text) {
  std::ofstream out(file);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + file.string() + " (is the --out directory writable?)");
}

std::string machine() {
  std::string cpu = "?";
  std::ifstream info("/proc/cpuinfo");
  for (std::string line; std::getline(info, line);)
    if (line.rfind("model name", 0) == 0) {
      cpu = line.substr(line.find(':') + 2);
      break;
    }
  return cpu + ", " + std::to_string(std::thread::hardware_concurrency()) + " cores";
}

// "[#####.....] 120/1000  falls 3  ETA 4 min" on a terminal, a line per 10 % otherwise.
class ProgressBar {
 public:
  explicit ProgressBar(bool quiet) : quiet_(quiet), tty_(isatty(STDERR_FILENO) != 0), start_(std::chrono::steady_clock::now()) {}
  void update(int done, int total, bool fell) {
    falls_ += fell ? 1 : 0;
    if (quiet_) return;
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    const double eta = done > 0 ? elapsed * (total - done) / done : 0.0;
    if (tty_) {
      const int width = 30, filled = total > 0 ? width * done / total : width;
      std::fprintf(stderr, "\r[%s%s] %d/%d  falls %d  ETA %.0f s ", std::string(std::size_t(filled), '#').c_str(),
                   std::string(std::size_t(width - filled), '.').c_str(), done, total, falls_, eta);
      if (done == total) std::fprintf(stderr, "\n");
    } else if (done == total || done * 10 / total != (done - 1) * 10 / total) {
      std::fprintf(stderr, "walknet_robustness: %d/%d episodes, %d fell, ETA %.0f s\n", done, total, falls_, eta);
    }
  }

 private:
  bool quiet_, tty_;
  std::chrono::steady_clock::time_point start_;
  int falls_ = 0;
};

// The options of an envelope other than the default one, as they were given.
std::string envelopeText(const EpisodeRanges& e) {
  const EpisodeRanges d;
  std::ostringstream text;
  if (e.v_ref_min != d.v_ref_min) text << " --v-ref-min " << e.v_ref_min;
  if (e.v_ref_max != d.v_ref_max) text << " --v-ref-max " << e.v_ref_max;
  if (e.yaw_rate_max != d.yaw_rate_max) text << " --yaw-rate-max " << e.yaw_rate_max;
  return text.str();
}

}  // namespace

int main(int argc, char** argv) {
  const std::string config_dir = walknet::configDir() + "/";
  std::string controller_file = config_dir + "controller.yaml";
  std::string target_net_file = config_dir + "target_net.yaml";
  std::string robot_file = config_dir + "robots/stick_insect.yaml";
  std::string seed_set = "A", ground = "mixed", out_dir = "robustness", report_file;
  int episodes = 200, first = 0, jobs = 0, worst = 3;
  double duration = 30.0, terrain_height = 0.05;
  walknet::robustness::EpisodeRanges envelope;
  bool quiet = false, held = false;

  CLI::App app{
      "walknet_robustness: N seeded, randomised episodes of the closed loop in one process — random start "
      "postures, reference profiles (v_ref 0.02-0.5 m/s, yaw rate up to 0.5 rad/s at a turning radius of at "
      "least 0.5 m; held, stepped, ramped, stopped), pulls, blocked stances, changed legs, flat and compliant "
      "ground. Writes results.json, report.md, fall_rate.svg, the gait diagrams of the worst episodes, and "
      "every episode that fell as a scenario file (failing/) that ./scripts/walk --scenario replays."};
  app.option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);  // a later option wins (scripts/robustness)
  app.add_option("-n,--episodes", episodes, "how many episodes")->check(CLI::Range(1, 1000000))->capture_default_str();
  app.add_option("--first", first, "index of the first episode (episode i is the same on every run)")
      ->check(CLI::NonNegativeNumber)->capture_default_str();
  app.add_option("--seed-set", seed_set, "name of the seed set the episodes are drawn from")->capture_default_str();
  app.add_option("-j,--jobs", jobs, "threads (0: one per core)")->check(CLI::NonNegativeNumber)->capture_default_str();
  app.add_option("--duration", duration, "simulated seconds per episode")->check(CLI::Range(5.0, 600.0))->capture_default_str();
  app.add_option("--ground", ground,
                 "flat, compliant, or mixed (each episode draws one of them); tiles, steps, or uneven (each episode "
                 "draws one of them); ramps; slope: the whole ground, the start too, one plane in a random "
                 "direction (docs/robustness.md)")
      ->check(CLI::IsMember({"flat", "compliant", "mixed", "tiles", "steps", "uneven", "ramps", "slope"}))
      ->capture_default_str();
  app.add_option("--terrain-height", terrain_height,
                 "the tiles' highest top, the steps' and the ramps' largest rise (a ramp runs 0.8-1.5 m) [m]; a "
                 "slope's largest gradient (rise per metre: 0.27 is 15 degrees)")
      ->check(CLI::Range(0.005, 0.3))->capture_default_str();
  app.add_option("--out", out_dir, "output directory")->capture_default_str();
  app.add_option("--report", report_file, "also write the report here (docs/robustness.md), with its pictures and the worst episodes' scenario files in a folder of the report's name beside it");
  app.add_option("--worst", worst, "gait diagrams of this many worst episodes")->check(CLI::Range(0, 50))->capture_default_str();
  app.add_option("--config", controller_file, "controller parameters (YAML)")->capture_default_str();
  app.add_option("--target-net", target_net_file, "rule-4 target nets (YAML)")->capture_default_str();
  app.add_option("--robot", robot_file, "the nominal robot (YAML); episodes change one leg of it")->capture_default_str();
  app.add_flag("--held", held,
               "held-reference episodes: one reference each, held from a walking start, without stands or "
               "disturbances, long enough for 10 stance strokes at v_ref (at least --duration); the gait is "
               "judged after every leg's fifth step (docs/robustness_held.md)");
  app.add_option("--v-ref-min", envelope.v_ref_min, "the slowest v_ref drawn [m/s]")
      ->check(CLI::Range(0.01, 0.6))->capture_default_str();
  app.add_option("--v-ref-max", envelope.v_ref_max, "the fastest v_ref drawn [m/s]")
      ->check(CLI::Range(0.01, 0.6))->capture_default_str();
  app.add_option("--yaw-rate-max", envelope.yaw_rate_max,
                 "the largest |yaw_rate_ref| drawn (0: straight only; the turning radius stays >= 0.5 m) [rad/s]")
      ->check(CLI::Range(0.0, 1.0))->capture_default_str();
  std::string trace_leg;
  app.add_option("--trace", trace_leg,
                 "also write, for every episode run, trace_<episode>_<LEG>.csv: that leg step by step (the controller's "
                 "state, contact, load, joint angles, the foot's position and the ground under it, the obstacle inputs, "
                 "the body's height), or all six legs with `all`; e.g. -n 1 --first 10 --trace L2 for one episode")
      ->check(CLI::IsMember({"L1", "L2", "L3", "R1", "R2", "R3", "all"}));
  std::string scenario_file;
  double v_ref = 0.15, yaw_rate_ref = 0.0;
  app.add_option("--scenario", scenario_file,
                 "instead of episodes, walk this scenario file's world (config/scenarios/) with the nominal robot at "
                 "a held --v-ref and --yaw-rate for --duration s, as the terrain tests do; prints falls and the path, "
                 "and with --trace writes trace_<scenario>_<LEG>.csv")
      ->check(CLI::ExistingFile);
  app.add_option("--v-ref", v_ref, "with --scenario: the held forward speed [m/s]")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  app.add_option("--yaw-rate", yaw_rate_ref, "with --scenario: the held yaw rate [rad/s]")
      ->check(CLI::Range(-1.0, 1.0))
      ->capture_default_str();
  std::string world = "kinematic";
  app.add_option("--world", world,
                 "kinematic: the paper's world (sim_kinematic's); mujoco: the physical world (sim_mujoco's: masses, "
                 "motors, contact forces; compliant ground as soft contacts)")
      ->check(CLI::IsMember({"kinematic", "mujoco"}))
      ->capture_default_str();
  app.add_flag("-q,--quiet", quiet, "no progress bar");
  CLI11_PARSE(app, argc, argv);
  // The legs --trace names.
  std::vector<walknet::LegId> traced;
  for (walknet::LegId leg : walknet::kAllLegs)
    if (trace_leg == "all" || walknet::parseLeg(trace_leg) == leg) traced.push_back(leg);

  try {
    BenchmarkSetup setup = loadBenchmarkSetup(controller_file, target_net_file, robot_file);
    setup.seed_set = seed_set;
    setup.ranges.duration_s = duration;
    if (world == "mujoco") {
#ifdef WALKNET_WITH_MUJOCO
      setup.make_world = [](const walknet::RobotGeometry& robot, const walknet::WorldConfig& config) {
        return std::make_unique<walknet::MujocoWorld>(robot, config);
      };
#else
      throw std::invalid_argument("--world mujoco: this walknet_robustness was built without MuJoCo (Debian: "
                                  "libmujoco-dev; ./scripts/test installs it)");
#endif
    }
    const std::map<std::string, GroundKind> kinds = {{"flat", GroundKind::Flat},
                                                     {"compliant", GroundKind::Compliant},
                                                     {"tiles", GroundKind::Tiles},
                                                     {"steps", GroundKind::Steps},
                                                     {"ramps", GroundKind::Ramps},
                                                     {"slope", GroundKind::Slope}};
    if (kinds.count(ground)) setup.ranges.ground = kinds.at(ground);
    if (ground == "uneven") setup.ranges.ground_mix = GroundMix::TilesOrSteps;
    setup.ranges.terrain_height = terrain_height;
    setup.ranges.held_reference = held;
    if (envelope.v_ref_min > envelope.v_ref_max) throw std::invalid_argument("--v-ref-min is above --v-ref-max");
    setup.ranges.v_ref_min = envelope.v_ref_min;
    setup.ranges.v_ref_max = envelope.v_ref_max;
    setup.ranges.yaw_rate_max = envelope.yaw_rate_max;
    if (jobs == 0) jobs = int(std::max(1u, std::thread::hardware_concurrency()));
    if (!scenario_file.empty()) {
      const ClosedLoopSetup loop = scenarioLoopSetup(setup, scenario_file, v_ref, yaw_rate_ref, duration);
      const WalkSummary walk = walkSummary(loop);
      std::printf("%s at v_ref %g m/s, yaw rate %g rad/s, %g s: %d falls, path %.2f m, body at x %.2f y %.2f z %.3f m\n",
                  loop.world.name.c_str(), v_ref, yaw_rate_ref, duration, walk.falls, walk.path_m, walk.end.x(),
                  walk.end.y(), walk.end.z());
      const fs::path out(out_dir);
      if (!traced.empty()) fs::create_directories(out);
      for (walknet::LegId leg : traced) {
        const fs::path file = out / ("trace_" + loop.world.name + "_" + std::string(walknet::name(leg)) + ".csv");
        writeFile(file, legTraceCsv(loop, leg));
        std::cout << "trace: " << file.string() << "\n";
      }
      return 0;
    }

    ProgressBar bar(quiet);
    const auto started = std::chrono::steady_clock::now();
    const std::vector<EpisodeRun> runs =
        runBenchmark(setup, first, episodes, jobs, [&](int done, int total, const EpisodeRun& run) {
          bar.update(done, total, run.result.fell);
        });
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();

    const fs::path out(out_dir);
    fs::create_directories(out);
    ReportContext context;
    std::ostringstream height_text;
    height_text << terrain_height;
    context.command = std::string("walknet_robustness ") + (held ? "--held " : "") + "--episodes " +
                      std::to_string(episodes) + " --seed-set " + seed_set +
                      (first ? " --first " + std::to_string(first) : "") + envelopeText(envelope) + " --ground " + ground +
                      (ground == "tiles" || ground == "steps" || ground == "uneven" || ground == "ramps" || ground == "slope"
                           ? " --terrain-height " + height_text.str()
                           : "");
    context.machine = machine();
    context.wall_seconds = wall;
    context.jobs = jobs;
    context.heat_map_file = "fall_rate.svg";
    writeFile(out / context.heat_map_file, walknet::analysis::heatMapSvg(fallRateMap(runs)));
    int failing = 0;
    for (const EpisodeRun& run : runs)
      if (run.result.fell) {
        writeEpisode(run.episode, (out / "failing").string());
        ++failing;
      }
    if (failing > 0) context.failing_dir = "failing/";
    for (const EpisodeRun* run : worstEpisodes(runs, std::size_t(worst))) {
      // Re-run (episodes are deterministic) to draw what it did.
      const walknet::analysis::RunRecord record = runClosedLoop(closedLoopSetup(setup, run->episode));
      walknet::analysis::GaitDiagramOptions options;
      options.window_s = run->episode.duration_s;
      options.width_px = 1400;
      const std::string file = "gait_" + run->episode.id + ".svg";
      writeFile(out / file, walknet::analysis::gaitDiagramSvg(walknet::analysis::buildGaitTimeline(record), options));
      context.worst.emplace_back(run->episode.id, file);
    }
    for (const EpisodeRun& run : runs)
      for (walknet::LegId leg : traced) {
        const std::string file = "trace_" + run.episode.id + "_" + std::string(walknet::name(leg)) + ".csv";
        writeFile(out / file, legTraceCsv(closedLoopSetup(setup, run.episode), leg));
        std::cout << "trace: " << (out / file).string() << "\n";
      }
    const BenchmarkFigures figures = benchmarkFigures(runs);
    writeFile(out / "report.md", reportMarkdown(runs, figures, context));
    if (!report_file.empty()) {
      // The report for the docs: its pictures and the worst episodes' scenario files beside
      // it in <report name>/ (the full outputs, results.json and every failing episode, stay
      // in --out).
      const fs::path report = fs::absolute(report_file);
      const fs::path assets = report.parent_path() / report.stem();
      fs::create_directories(assets);
      // The pictures and episodes of an earlier report, which may have had other worst episodes.
      fs::remove_all(assets / "episodes");
      for (const auto& entry : fs::directory_iterator(assets))
        if (entry.path().filename().string().rfind("gait_", 0) == 0 && entry.path().extension() == ".svg")
          fs::remove(entry.path());
      const std::string prefix = report.stem().string() + "/";
      ReportContext linked = context;
      fs::copy_file(out / context.heat_map_file, assets / context.heat_map_file, fs::copy_options::overwrite_existing);
      linked.heat_map_file = prefix + context.heat_map_file;
      for (auto& [id, picture] : linked.worst) {
        fs::copy_file(out / picture, assets / picture, fs::copy_options::overwrite_existing);
        picture = prefix + picture;
      }
      linked.failing_dir.clear();
      for (const EpisodeRun* run : worstEpisodes(runs, std::size_t(worst)))
        if (run->result.fell) {
          writeEpisode(run->episode, (assets / "episodes").string());
          linked.failing_dir = prefix + "episodes/";
        }
      writeFile(report, reportMarkdown(runs, figures, linked));
    }
    writeFile(out / "results.json", resultsJson(runs).dump(1) + "\n");

    double simulated = 0;
    for (const EpisodeRun& r : runs) simulated += r.episode.duration_s;
    std::printf("%d episodes (%s), %.0f simulated s in %.1f s on %d threads: %.0f sim s per wall s per thread\n",
                episodes, seed_set.c_str(), simulated, wall, jobs, simulated / wall / jobs);
    std::printf("no fall: %d of %d (%.2f %%, 95 %% CI %.2f-%.2f %%); %d fell -> %s\n", figures.no_fall.hits,
                figures.no_fall.trials, 100 * figures.no_fall.rate(), 100 * figures.no_fall.low(),
                100 * figures.no_fall.high(), failing, (out / "failing").string().c_str());
    std::printf("speed within 10 %%: %.1f %% of %d held references; yaw rate within 25 %%: %.1f %% of %d\n",
                100 * figures.speed_within_10.rate(), figures.speed_within_10.trials, 100 * figures.yaw_within_25.rate(),
                figures.yaw_within_25.trials);
    std::printf("slow gait pattern: %.1f %% of %d (straight %.1f %% of %d); tripod at >= 0.4 m/s: %.1f %% of %d; settled within 5 steps: %.1f %% of %d\n",
                100 * figures.slow_gait.rate(), figures.slow_gait.trials, 100 * figures.slow_gait_straight.rate(),
                figures.slow_gait_straight.trials, 100 * figures.fast_tripod.rate(),
                figures.fast_tripod.trials, 100 * figures.settled_within_5.rate(), figures.settled_within_5.trials);
    std::printf("report: %s\n", (out / "report.md").string().c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "walknet_robustness: %s\n", e.what());
    return 1;
  }
  return 0;
}
