// The benchmark's in-process loop against the programs: a sample of episodes, each written
// as the scenario file the benchmark writes for a failing episode, walked by the real
// processes over udpm (scripts/walk --no-build, lockstep), and analysed from their log.
// The analyser's summary of the log must be the summary of the in-process record.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "walknet/analysis/run_summary.hpp"
#include "walknet/robustness/benchmark.hpp"

namespace walknet::robustness {
namespace {

namespace fs = std::filesystem;
const std::string kConfig = std::string(WALKNET_SOURCE_DIR) + "/config/";

// What depends on the scenario's disturbances or the log (faults, duplicates) rather
// than on the walk: the analyser gets the disturbances from the scenario file, this test
// does not recompute them.
nlohmann::ordered_json walkOnly(nlohmann::ordered_json summary) {
  for (const char* key : {"recovery", "recovery_thresholds", "pulls", "stance_foot_height", "swing_foot_height",
                          "duplicate_ticks", "active_fault_count", "rejected_samples", "warnings", "options"})
    summary.erase(key);
  return summary;
}

void expectProgramsWalkAsTheLoop(const std::string& seed_set, int index, const EpisodeRanges& ranges, int port) {
  BenchmarkSetup setup =
      loadBenchmarkSetup(kConfig + "controller.yaml", kConfig + "target_net.yaml", kConfig + "robots/stick_insect.yaml");
  setup.ranges = ranges;
  const Episode episode = drawEpisode(seed_set, index, ranges, setup.parameters, setup.nominal_robot, setup.nominal_robot_yaml);
  const analysis::RunRecord record = runClosedLoop(closedLoopSetup(setup, episode));
  analysis::AnalysisOptions options;  // walknet_analyse's defaults
  const nlohmann::ordered_json in_process = walkOnly(analysis::toJson(analysis::summarise(record, options)));

  const fs::path out = fs::path(WALKNET_BINARY_DIR) / "robustness_programs" / episode.id;
  fs::remove_all(out);
  const std::string scenario = writeEpisode(episode, out.string());
  const std::string command = "WALKNET_BUILD='" WALKNET_BINARY_DIR "' '" WALKNET_SOURCE_DIR
                              "/scripts/walk' --no-build --scenario '" + scenario + "' --out '" + (out / "run").string() +
                              "' --port " + std::to_string(port) + " --prefix RB" + std::to_string(port) + "_ > '" +
                              (out / "walk.txt").string() + "' 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << "scripts/walk failed; see " << (out / "walk.txt").string();
  std::ifstream in(out / "run" / "summary.json");
  ASSERT_TRUE(in) << "no summary.json in " << (out / "run").string();
  const nlohmann::ordered_json programs = walkOnly(nlohmann::ordered_json::parse(in));
  ASSERT_EQ(programs["missing_ticks"], 0) << "the log lost ticks; the comparison would not mean anything";
  EXPECT_EQ(programs.dump(1), in_process.dump(1)) << episode.id << " (scenario " << scenario << ")";
  // Not a trivial match: the episode walked.
  EXPECT_GT(in_process["path_length_m"].get<double>(), 0.5) << episode.id;
}

EpisodeRanges sampleRanges() {
  EpisodeRanges r;
  r.duration_s = 12.0;
  return r;
}

TEST(RobustnessPrograms, EpisodeWithEveryDisturbanceOnCompliantGround) {
  EpisodeRanges r = sampleRanges();
  r.pull_probability = r.block_stance_probability = r.geometry_change_probability = 1.0;
  r.ground = GroundKind::Compliant;
  expectProgramsWalkAsTheLoop("programs", 0, r, 7981);
}

TEST(RobustnessPrograms, EpisodeWithChangingReferencesOnFlatGround) {
  EpisodeRanges r = sampleRanges();
  r.segment_min_s = 2.0;
  r.segment_max_s = 3.0;
  r.ramp_probability = 0.5;
  r.ground = GroundKind::Flat;
  expectProgramsWalkAsTheLoop("programs", 1, r, 7982);
}

TEST(RobustnessPrograms, EpisodeFromTheBenchmarksEnvelope) { expectProgramsWalkAsTheLoop("programs", 2, sampleRanges(), 7983); }

}  // namespace
}  // namespace walknet::robustness
