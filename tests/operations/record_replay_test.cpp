// Recording and replaying as docs/operations.md tells a user to: a realtime run recorded
// with LCM's own lcm-logger (a process of the deployment), analysed; the log replayed with
// lcm-logplayer onto another URL, recorded again by walknet_record and analysed: the same
// run comes out (the analyser works on the world's ticks and simulated time, not on when
// a message was received).
#include <gtest/gtest.h>

#include "ops_harness.hpp"

namespace walknet::ops_test {
namespace {

nlohmann::json analyse(const fs::path& log, const fs::path& out, const std::string& prefix) {
  const std::string cmd = binDir() + "/walknet_analyse '" + log.string() + "' --out '" + out.string() + "' --prefix " +
                          prefix + " > '" + out.string() + ".txt' 2>&1";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << slurp(out.string() + ".txt");
  const std::string s = slurp(out / "summary.json");
  return s.empty() ? nlohmann::json() : nlohmann::json::parse(s);
}

TEST(RecordReplay, AReplayedLcmLoggerLogAnalysesAsTheRunItself) {
  const std::string url = "udpm://239.255.76.67:7727?ttl=0", prefix = "OPSREC_";
  const fs::path dir = fs::temp_directory_path() / ("walknet_ops_rec_" + std::to_string(getpid()));
  const fs::path original = dir / "original.lcmlog", replayed = dir / "replayed.lcmlog";
  std::string deployment =
      oneMachineDeployment(url, prefix, "never", "never", "[--mode, realtime, --duration, \"6\"]", ", ends_run: true");
  deployment += "  - {name: lcm_logger, host: here, program: /usr/bin/lcm-logger, args: [\"--lcm-url=" + url + "\", -f, " +
                original.string() + "], bus: false}\n";
  {
    Launch launch(dir / "launch", deployment);  // its folder goes when it ends; the logs stay in dir
    EXPECT_EQ(launch.waitForExit(std::chrono::seconds(40)), 0) << launch.transcript();
  }
  const auto a = analyse(original, dir / "a", prefix);
  ASSERT_FALSE(a.is_null());
  EXPECT_EQ(a["fell"], false);
  EXPECT_GT(a["distance_m"].get<double>(), 0.2);

  // Replay onto a private URL with a recorder listening there.
  const std::string replay_url = "udpm://239.255.76.67:7728?ttl=0";
  const std::string record = binDir() + "/walknet_record --lcm-url '" + replay_url + "' '" + replayed.string() + "' > '" +
                             (dir / "record.txt").string() + "' 2>&1 & echo $!";
  FILE* p = popen(record.c_str(), "r");
  ASSERT_NE(p, nullptr);
  int recorder = 0;
  ASSERT_EQ(fscanf(p, "%d", &recorder), 1);
  pclose(p);
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  const std::string play = "lcm-logplayer --speed=2 --lcm-url='" + replay_url + "' '" + original.string() + "' > '" +
                           (dir / "play.txt").string() + "' 2>&1";
  EXPECT_EQ(std::system(play.c_str()), 0) << slurp(dir / "play.txt");
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  kill(recorder, SIGINT);
  for (int i = 0; i < 50 && kill(recorder, 0) == 0; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(100));
  const auto b = analyse(replayed, dir / "b", prefix);
  ASSERT_FALSE(b.is_null());
  EXPECT_EQ(b["missing_ticks"], a["missing_ticks"]);
  EXPECT_EQ(b["fell"], a["fell"]);
  EXPECT_DOUBLE_EQ(b["distance_m"].get<double>(), a["distance_m"].get<double>());
  for (const char* leg : {"L1", "L2", "L3", "R1", "R2", "R3"}) EXPECT_EQ(b["legs"][leg]["steps"], a["legs"][leg]["steps"]) << leg;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace walknet::ops_test
