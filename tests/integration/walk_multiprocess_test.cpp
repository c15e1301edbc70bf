// The real programs — sim_kinematic, body_supervisor and six leg_agent processes — walk
// together over udpm:// on a private port (through scripts/walk, the user's own command),
// and the analyser's numbers are asserted. Two lockstep runs with the same options must
// give the same summary.json, although every leg is its own process.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include <unistd.h>

namespace {

namespace fs = std::filesystem;

fs::path outDir(const std::string& name) {
  return fs::temp_directory_path() / ("walknet_itest_" + name + "_" + std::to_string(getpid()));
}

// `environment`: variables for every program of the run, e.g. "WALKNET_RT_PRIORITY=10".
nlohmann::json walk(const std::string& name, const std::string& extra, const std::string& environment = "") {
  const fs::path out = outDir(name);
  fs::remove_all(out);
  const std::string command = environment + " WALKNET_BUILD='" WALKNET_BINARY_DIR "' '" WALKNET_SOURCE_DIR "/scripts/walk' --no-build --out '" +
                              out.string() + "' " + extra + " > '" + out.string() + ".txt' 2>&1";
  const int rc = std::system(command.c_str());
  std::ifstream in(out / "summary.json");
  std::string transcript;
  std::ifstream t(out.string() + ".txt");
  std::getline(t, transcript, '\0');
  EXPECT_EQ(rc, 0) << transcript;
  if (!in) {
    ADD_FAILURE() << "no summary.json; scripts/walk said:\n" << transcript;
    return {};
  }
  return nlohmann::json::parse(in);
}

TEST(WalkMultiProcess, WalksForwardWithoutFallingAndLegsAlternate) {
  const auto s = walk("basic", "--duration 15 --v-ref 0.2 --port 7751 --prefix ITEST1_");
  ASSERT_FALSE(s.is_null());
  EXPECT_EQ(s["fell"], false);
  EXPECT_EQ(s["missing_ticks"], 0);
  EXPECT_GT(s["distance_m"].get<double>(), 5 * 0.4) << "fewer than 5 body lengths... of a 0.4 m leg span";
  const double v = s["mean_speed_mps"], v_ref = s["v_ref_mps"];
  EXPECT_NEAR(v_ref, 0.2, 1e-9);
  EXPECT_GT(v, 0.6 * v_ref);
  EXPECT_LT(v, 1.2 * v_ref);
  EXPECT_LT(std::abs(s["heading_change_deg"].get<double>()), 15.0);
  for (const char* leg : {"L1", "L2", "L3", "R1", "R2", "R3"}) EXPECT_GE(s["legs"][leg]["steps"].get<int>(), 6) << leg;
  for (const auto& [pair, p] : s["phase"]["contralateral"].items()) {
    EXPECT_NEAR(p["phase"].get<double>(), 0.5, 0.15) << pair;
    EXPECT_GT(p["phase_consistency"].get<double>(), 0.8) << pair;
  }
  EXPECT_GE(s["min_legs_in_stance"].get<int>(), 3);
}

std::string fileText(const fs::path& file) {
  std::ifstream in(file);
  std::string text;
  std::getline(in, text, '\0');
  return text;
}

// The second run on SCHED_FIFO with memory locked (docs/performance.md): the faster path
// walks the same walk. As root (CI) the scheduling must have taken effect in every program.
TEST(WalkMultiProcess, LockstepRunsAreIdenticalWithAndWithoutRealTimeScheduling) {
  const auto a = walk("det_a", "--duration 8 --v-ref 0.25 --port 7752 --prefix ITEST2_");
  const auto b = walk("det_b", "--duration 8 --v-ref 0.25 --port 7753 --prefix ITEST2_",
                      "WALKNET_RT_PRIORITY=10 WALKNET_LOCK_MEMORY=1");
  ASSERT_FALSE(a.is_null());
  ASSERT_FALSE(b.is_null());
  EXPECT_EQ(a["missing_ticks"], 0);
  EXPECT_EQ(a.dump(2), b.dump(2));
  // Every program logs it once: the agents and the supervisor into logs/, the world (its
  // log on stdout) into the run's transcript.
  std::string said = fileText(outDir("det_b").string() + ".txt");
  for (const auto& entry : fs::directory_iterator(outDir("det_b") / "logs")) said += fileText(entry.path());
  for (const std::string process : {"sim_kinematic", "body_supervisor", "leg_agent L1", "leg_agent L2", "leg_agent L3",
                                    "leg_agent R1", "leg_agent R2", "leg_agent R3"}) {
    const bool on_fifo = said.find("[" + process + "] [info] SCHED_FIFO at priority 10") != std::string::npos;
    if (geteuid() == 0) {
      EXPECT_TRUE(on_fifo) << process << " ran without SCHED_FIFO";
    }
  }
  EXPECT_EQ(fileText(outDir("det_a").string() + ".txt").find("SCHED_FIFO"), std::string::npos);
}

}  // namespace
