// The behaviours Cruse et al. (1998) claim emerge from Walknet (docs/model.md,
// "Behaviour targets"; docs/behaviour.md), each asserted on a run of the real programs:
// scripts/walk --no-build --scenario config/scenarios/behaviour/<name>.yaml over udpm on a
// private port, the claims of the scenario's expect: section checked against the
// analyser's summary.json. Sweeps (speed, curve) also compare their runs with each other.
#include <gtest/gtest.h>

#include <cmath>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "walknet/analysis/expectations.hpp"
#include "walknet/config_file.hpp"

namespace {

namespace fs = std::filesystem;
using walknet::ConfigNode;
using walknet::analysis::checkExpectations;
using walknet::analysis::ClaimResult;

struct ScenarioRun {
  std::string name;
  nlohmann::json summary;  // null when the run failed
};

std::string scenarioFile(const std::string& name) {
  return std::string(WALKNET_SOURCE_DIR) + "/config/scenarios/behaviour/" + name + ".yaml";
}

// Runs one scenario with the real programs in `world` (scripts/walk --world) and checks
// its expect: claims.
ScenarioRun runScenario(const std::string& name, int port, const std::string& world = "kinematic") {
  const fs::path out = fs::path(WALKNET_BINARY_DIR) / (world == "kinematic" ? "behaviour_runs" : "behaviour_runs_" + world) / name;
  fs::remove_all(out);
  fs::create_directories(out);
  std::string prefix = "BH" + std::to_string(port) + "_";
  const std::string transcript_file = out.string() + ".txt";
  const std::string command = "WALKNET_BUILD='" WALKNET_BINARY_DIR "' '" WALKNET_SOURCE_DIR
                              "/scripts/walk' --no-build --world " + world + " --scenario '" + scenarioFile(name) + "' --out '" +
                              out.string() + "' --port " + std::to_string(port) + " --prefix " + prefix + " > '" +
                              transcript_file + "' 2>&1";
  const int rc = std::system(command.c_str());
  std::string transcript;
  std::ifstream t(transcript_file);
  std::getline(t, transcript, '\0');
  ScenarioRun run{name, nullptr};
  EXPECT_EQ(rc, 0) << name << ": scripts/walk said:\n" << transcript;
  std::ifstream in(out / "summary.json");
  if (!in) {
    ADD_FAILURE() << name << ": no summary.json; scripts/walk said:\n" << transcript;
    return run;
  }
  run.summary = nlohmann::json::parse(in);
  EXPECT_EQ(run.summary["missing_ticks"], 0) << name << ": the log lost ticks, the numbers are not trustworthy";
  const ConfigNode expect = ConfigNode::loadFile(scenarioFile(name))["expect"];
  for (const ClaimResult& c : checkExpectations(expect, run.summary))
    EXPECT_TRUE(c.passed) << name << ": " << c.field << " " << c.claim << ", measured " << c.measured
                          << " (outputs in " << out.string() << ")";
  return run;
}

double numberAt(const ScenarioRun& run, const std::string& path) {
  const nlohmann::json* v = walknet::analysis::findField(run.summary, path);
  if (!v || !v->is_number()) {
    ADD_FAILURE() << run.name << ": " << path << " is not a number in summary.json";
    return std::nan("");
  }
  return v->get<double>();
}

TEST(Behaviour, SpeedSweepTetrapodToTripodStanceShortensSwingConstant) {
  const std::vector<std::string> speeds = {"0.05", "0.1", "0.2", "0.3", "0.4"};
  std::vector<ScenarioRun> runs;
  for (std::size_t i = 0; i < speeds.size(); ++i) runs.push_back(runScenario("speed_" + speeds[i], 7960 + int(i)));
  for (const ScenarioRun& r : runs) ASSERT_FALSE(r.summary.is_null()) << r.name;
  // A faster walk shortens mainly the stance; the swing takes about the same time at every
  // speed (docs/model.md, "Behaviour targets").
  std::vector<double> stance, swing, period, four_down;
  for (const ScenarioRun& r : runs) {
    stance.push_back(numberAt(r, "leg_means.stance_duration_s"));
    swing.push_back(numberAt(r, "leg_means.swing_duration_s"));
    period.push_back(numberAt(r, "leg_means.step_period_s"));
    four_down.push_back(numberAt(r, "fraction_time_ge4_stance"));
  }
  for (std::size_t i = 1; i < runs.size(); ++i) {
    EXPECT_LT(stance[i], stance[i - 1]) << "stance must shorten from " << runs[i - 1].name << " to " << runs[i].name;
    EXPECT_LT(period[i], period[i - 1]) << "period must shorten from " << runs[i - 1].name << " to " << runs[i].name;
    // Cruse et al. 1998, p. 634: four or more legs down at slow and medium speeds, the
    // tripod (three) at high speed. Not fallen only means three, so this is the claim.
    EXPECT_LE(four_down[i], four_down[i - 1])
        << "the time with >= 4 legs down must not grow from " << runs[i - 1].name << " to " << runs[i].name;
  }
  const auto [lo, hi] = std::minmax_element(swing.begin(), swing.end());
  constexpr double kSwingMaxRatio = 1.3;  // "about constant": within 30 % over an 8-fold speed range
  EXPECT_LE(*hi / *lo, kSwingMaxRatio) << "swing durations from " << *lo << " to " << *hi << " s";
  EXPECT_GE(stance.front() / stance.back(), 2.0 * (*hi / *lo))
      << "the period must change mainly through the stance: stance " << stance.front() << " -> " << stance.back();
}

TEST(Behaviour, PerturbedLegRecoversWithinAboutTwoSteps) { runScenario("block_stance", 7966); }

// Tighter for larger references: a smaller radius, a faster heading change.
void expectTighterForTheLargerReference(const ScenarioRun& left1, const ScenarioRun& left2, const ScenarioRun& right1,
                                        const ScenarioRun& right2) {
  EXPECT_LT(numberAt(left2, "turning.radius_m"), numberAt(left1, "turning.radius_m"));
  EXPECT_LT(numberAt(right2, "turning.radius_m"), numberAt(right1, "turning.radius_m"));
  EXPECT_GT(numberAt(left2, "turning.heading_rate_deg_per_s"), numberAt(left1, "turning.heading_rate_deg_per_s"));
  EXPECT_LT(numberAt(right2, "turning.heading_rate_deg_per_s"), numberAt(right1, "turning.heading_rate_deg_per_s"));
}

TEST(Behaviour, CurveWalkingFollowsTheYawReference) {
  const ScenarioRun left1 = runScenario("curve_left_0.1", 7967), left2 = runScenario("curve_left_0.2", 7968);
  const ScenarioRun right1 = runScenario("curve_right_0.1", 7969), right2 = runScenario("curve_right_0.2", 7970);
  const ScenarioRun straight = runScenario("curve_straight", 7971);
  for (const ScenarioRun* r : {&left1, &left2, &right1, &right2, &straight}) ASSERT_FALSE(r->summary.is_null()) << r->name;
  expectTighterForTheLargerReference(left1, left2, right1, right2);
  // That the straight run turns slower than the 0.1 rad/s ones needs no comparison here:
  // their direction claims (straight: under 1 deg/s; left, right: at least 1 deg/s) say it.
}

TEST(Behaviour, StepsOverAnObstacleHigherThanTheBodyClearance) { runScenario("obstacle", 7972); }
TEST(Behaviour, KeepsWalkingWithHalfATibia) { runScenario("injured_leg", 7973); }
TEST(Behaviour, KeepsWalkingOnACompliantSubstrate) { runScenario("compliant", 7974); }
TEST(Behaviour, FallsWithThreeTarsiClampedAndStandsUpAgain) { runScenario("fall_and_righting", 7975); }
TEST(Behaviour, WalkingOnStartsTheWalkFromStanding) { runScenario("standing_start", 7976); }
TEST(Behaviour, NoWalkingBackwardsAfterAPullWithThePositiveFeedbackOn) { runScenario("pull_while_walking", 7978); }
TEST(Behaviour, WalksWithLongerSegmentsAndAxisErrors) { runScenario("changed_geometry", 7977); }

// The behaviours that hold in the physical world too (sim_mujoco; docs/behaviour.md, "Both
// worlds", has all of them): the same scenarios, programs and claims.
// From the slow wave (>= 4 legs down, back-to-front waves) to 0.3 m/s, each at its speed.
TEST(BehaviourPhysical, WalksFromTheSlowWaveToTheMediumSpeed) {
  for (const char* speed : {"0.05", "0.1", "0.2", "0.3"})
    runScenario(std::string("speed_") + speed, 7984, "mujoco");
}
TEST(BehaviourPhysical, CurveWalkingFollowsTheYawReference) {
  const ScenarioRun left1 = runScenario("curve_left_0.1", 7985, "mujoco"),
                    left2 = runScenario("curve_left_0.2", 7986, "mujoco");
  const ScenarioRun right1 = runScenario("curve_right_0.1", 7987, "mujoco"),
                    right2 = runScenario("curve_right_0.2", 7988, "mujoco");
  for (const ScenarioRun* r : {&left1, &left2, &right1, &right2}) ASSERT_FALSE(r->summary.is_null()) << r->name;
  expectTighterForTheLargerReference(left1, left2, right1, right2);
}
TEST(BehaviourPhysical, KeepsWalkingWithHalfATibia) { runScenario("injured_leg", 7989, "mujoco"); }
TEST(BehaviourPhysical, KeepsWalkingOnACompliantSubstrate) { runScenario("compliant", 7992, "mujoco"); }
TEST(BehaviourPhysical, WalkingOnStartsTheWalkFromStanding) { runScenario("standing_start", 7990, "mujoco"); }
TEST(BehaviourPhysical, WalksWithLongerSegmentsAndAxisErrors) { runScenario("changed_geometry", 7991, "mujoco"); }

}  // namespace
