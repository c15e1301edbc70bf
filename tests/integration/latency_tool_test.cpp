// walknet_latency on real processes over udpm:// (private ports): it sees every agent's
// command for every tick of a lockstep run of the real programs, and of walknet_lcm_baseline
// on both its transports (so the baseline makes the same traffic); and hostile datagrams
// on its channels are counted and dropped, never measured, never a crash.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "../common/child_process.hpp"
#include "../common/hostile_datagrams.hpp"
#include "walknet/message_bus/topics.hpp"
#include "walknet/message_bus/wire_check.hpp"

namespace walknet {
namespace {

namespace fs = std::filesystem;

const std::string kBin = WALKNET_BINARY_DIR "/bin/";

// A fresh folder for one test's outputs, removed unless the test failed.
class TestDir {
 public:
  explicit TestDir(const std::string& name)
      : path_(fs::temp_directory_path() / ("walknet_latency_" + name + "_" + std::to_string(getpid()))) {
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TestDir() {
    if (!::testing::Test::HasFailure()) fs::remove_all(path_);
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

// The numbers of one row of the tool's table: answered p50 p99 p99.9 max late missed duplicates.
std::vector<double> tableRow(const std::string& report, const std::string& agent) {
  std::istringstream lines(report);
  for (std::string line; std::getline(lines, line);)
    if (line.rfind(agent + " ", 0) == 0) {
      std::istringstream numbers(line.substr(agent.size()));
      std::vector<double> row;
      for (double v; numbers >> v;) row.push_back(v);
      if (row.size() == 8) return row;
    }
  return {};
}

std::vector<std::string> latencyTool(const std::string& url, const std::string& prefix, const fs::path& out,
                                     std::vector<std::string> extra = {}) {
  std::vector<std::string> args = {kBin + "walknet_latency", "--lcm-url", url, "--prefix", prefix, "--idle-exit", "1",
                                   "--out", out.string()};
  args.insert(args.end(), extra.begin(), extra.end());
  return args;
}

// Every agent answered all `ticks` ticks, none missed, none late (lockstep).
void expectEveryCommandOfEveryTick(const std::string& report, int ticks) {
  EXPECT_NE(report.find("ticks " + std::to_string(ticks) + " (0 not seen"), std::string::npos) << report;
  EXPECT_NE(report.find("lockstep: nothing is late"), std::string::npos) << report;
  for (const char* agent : {"L1", "L2", "L3", "R1", "R2", "R3"}) {
    const auto row = tableRow(report, agent);
    ASSERT_EQ(row.size(), 8u) << agent << "\n" << report;
    EXPECT_EQ(row[0], ticks) << agent << " answered every tick";
    EXPECT_EQ(row[5], 0) << agent << " late";
    EXPECT_EQ(row[6], 0) << agent << " missed";
  }
}

TEST(LatencyTool, SeesEveryAgentsCommandForEveryTickOfALockstepRunOfTheRealPrograms) {
  const std::string url = "udpm://239.255.76.67:7761?ttl=0", prefix = "LATTEST1_";
  TestDir dir("real");
  const std::string key = (dir.path() / "key").string();
  ASSERT_EQ(std::system((kBin + "walknet_keygen '" + key + "' 2>/dev/null").c_str()), 0);
  const std::vector<std::string> bus = {"--lcm-url", url, "--prefix", prefix, "--key-file", key};
  auto with = [&](std::vector<std::string> args) {
    args.insert(args.end(), bus.begin(), bus.end());
    return args;
  };

  test::ChildProcess tool(latencyTool(url, prefix, dir.path(), {"--key-file", key}), dir.path() / "tool.txt");
  ASSERT_TRUE(tool.said("listening on")) << tool.output();
  test::ChildProcess supervisor(with({kBin + "body_supervisor", "--min-legs", "0"}), dir.path() / "supervisor.txt");
  std::vector<std::unique_ptr<test::ChildProcess>> agents;
  for (const char* leg : {"L1", "L2", "L3", "R1", "R2", "R3"})
    agents.push_back(std::make_unique<test::ChildProcess>(with({kBin + "leg_agent", "--leg", leg}),
                                               dir.path() / ("agent_" + std::string(leg) + ".txt")));
  // 2 s of lockstep: ticks 0 to 200 (the world publishes its last tick and ends).
  test::ChildProcess world(with({kBin + "sim_kinematic", "--mode", "lockstep", "--duration", "2"}), dir.path() / "world.txt");
  ASSERT_EQ(world.waitForExit(std::chrono::seconds(90)), 0) << world.output();
  ASSERT_EQ(tool.waitForExit(std::chrono::seconds(30)), 0) << tool.output();

  const std::string report = test::slurp(dir.path() / "latency.txt");
  expectEveryCommandOfEveryTick(report, 201);
  EXPECT_GT(tableRow(report, "all").at(1), 0.0) << "a median delay was measured";
  EXPECT_NE(report.find("messages dropped (malformed, not authentic or inconsistent): 0"), std::string::npos) << report;
  EXPECT_NE(test::slurp(dir.path() / "latency.svg").find("</svg>"), std::string::npos);
  // Second by second: every tick in one row, none late (lockstep), each row with its
  // steal column (empty where the second was not sampled whole).
  std::istringstream csv(test::slurp(dir.path() / "latency_seconds.csv"));
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "second,ticks,late,longest_gap_ms,steal_percent");
  long ticks = 0;
  while (std::getline(csv, line)) {
    EXPECT_EQ(std::count(line.begin(), line.end(), ','), 4) << line;
    std::istringstream fields(line);
    std::string second, n, late;
    std::getline(fields, second, ',');
    std::getline(fields, n, ',');
    std::getline(fields, late, ',');
    ticks += std::stol(n);
    EXPECT_EQ(late, "0") << line;
  }
  EXPECT_EQ(ticks, 201);
}

class LatencyToolOnTheBaseline : public ::testing::TestWithParam<const char*> {};

TEST_P(LatencyToolOnTheBaseline, SeesEveryAgentsCommandForEveryTick) {
  const std::string transport = GetParam();
  const std::string url = "udpm://239.255.76.67:" + std::string(transport == "lcm" ? "7762" : "7765") + "?ttl=0";
  const std::string prefix = "LATTEST2_";
  TestDir dir("baseline_" + transport);
  const std::vector<std::string> bus = {"--lcm-url", url, "--prefix", prefix, "--transport", transport};
  auto baseline = [&](std::vector<std::string> args) {
    args.insert(args.begin(), kBin + "walknet_lcm_baseline");
    args.insert(args.end(), bus.begin(), bus.end());
    return args;
  };

  test::ChildProcess tool(latencyTool(url, prefix, dir.path()), dir.path() / "tool.txt");
  ASSERT_TRUE(tool.said("listening on")) << tool.output();
  test::ChildProcess supervisor(baseline({"--role", "supervisor"}), dir.path() / "supervisor.txt");
  std::vector<std::unique_ptr<test::ChildProcess>> agents;
  for (const char* leg : {"L1", "L2", "L3", "R1", "R2", "R3"})
    agents.push_back(std::make_unique<test::ChildProcess>(baseline({"--role", "agent", "--leg", leg}),
                                                          dir.path() / ("agent_" + std::string(leg) + ".txt")));
  test::ChildProcess world(baseline({"--role", "world", "--ticks", "300"}), dir.path() / "world.txt");
  ASSERT_EQ(world.waitForExit(std::chrono::seconds(90)), 0) << world.output();
  EXPECT_NE(world.output().find("300 ticks at "), std::string::npos) << world.output();
  ASSERT_EQ(tool.waitForExit(std::chrono::seconds(30)), 0) << tool.output();

  const std::string report = test::slurp(dir.path() / "latency.txt");
  expectEveryCommandOfEveryTick(report, 300);
  EXPECT_GT(tableRow(report, "all").at(1), 0.0) << "a median delay was measured";
}

// LCM's own library ("raw LCM") and walknet's transport.
INSTANTIATE_TEST_SUITE_P(Transports, LatencyToolOnTheBaseline, ::testing::Values("lcm", "walknet"));

TEST(LatencyTool, CountsAndDropsHostileDatagramsAndMeasuresOnlyTheWellFormed) {
  const std::string url = "udpm://239.255.76.67:7763?ttl=0", prefix = "LATTEST3_";
  TestDir dir("hostile");
  const Channels channels(prefix);
  test::ChildProcess tool(latencyTool(url, prefix, dir.path()), dir.path() / "tool.txt");
  ASSERT_TRUE(tool.said("listening on")) << tool.output();

  test::RawSender sender(url);
  int hostile = 0;
  for (const auto& datagram : test::lcmReceiverKiller()) {
    sender.send(datagram);
    ++hostile;
  }
  std::mt19937_64 rng(15);
  for (int i = 0; i < 20; ++i) {
    sender.send(channels.bodyState().channel,
                test::craftedPayload(schemaOf<body_state_t>(), body_state_t::getHash(), rng, 0.3));
    sender.send(channels.legCommand(LegId::R1).channel,
                test::craftedPayload(schemaOf<leg_command_t>(), leg_command_t::getHash(), rng, 0.3));
    hostile += 2;
  }
  // Well-formed on the wire, but inconsistent: a command naming another leg, a tick below 0.
  leg_command_t wrong_leg{};
  wrong_leg.leg = 2;
  sender.send(channels.legCommand(LegId::L1).channel, encodePayload(wrong_leg));
  body_state_t negative{};
  negative.tick = -5;
  sender.send(channels.bodyState().channel, encodePayload(negative));
  hostile += 2;

  // Then two good ticks, every agent answering each.
  for (std::int64_t tick = 0; tick < 2; ++tick) {
    body_state_t body{};
    body.tick = tick;
    body.lockstep = 1;
    sender.send(channels.bodyState().channel, encodePayload(body));
    for (LegId leg : kAllLegs) {
      leg_command_t command{};
      command.tick = tick;
      command.leg = static_cast<std::int8_t>(index(leg));
      sender.send(channels.legCommand(leg).channel, encodePayload(command));
    }
  }
  ASSERT_EQ(tool.waitForExit(std::chrono::seconds(30)), 0) << tool.output();
  const std::string report = test::slurp(dir.path() / "latency.txt");
  expectEveryCommandOfEveryTick(report, 2);
  EXPECT_NE(report.find("messages dropped (malformed, not authentic or inconsistent): " + std::to_string(hostile)),
            std::string::npos)
      << report;
}

}  // namespace
}  // namespace walknet
