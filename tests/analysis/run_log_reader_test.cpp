// The log reader and walknet_analyse on real LCM log files that the test writes itself
// with lcm::LogFile: decoding, prefixes, republished ticks, wrong types, logger
// timestamps ignored, the clear errors for missing, empty and BODY_STATE-less logs, and
// damaged logs (cut off, garbage, bad and huge lengths) read as far as they can be.
#include <gtest/gtest.h>
#include <lcm/lcm-cpp.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>
#include <unistd.h>

#include "synthetic_run.hpp"
#include "walknet/analysis/lcm_log_file.hpp"
#include "walknet/analysis/message_conversion.hpp"
#include "walknet/analysis/run_log_reader.hpp"
#include "walknet/analysis/run_summary.hpp"
#include "walknet/message_bus/topics.hpp"
#include "walknet/message_bus/wire_check.hpp"

namespace walknet::analysis {
namespace {

namespace fs = std::filesystem;

// A fresh directory per test, removed afterwards unless the test failed (then it is kept
// for a look at the log and the pictures).
class ScratchDir {
 public:
  ScratchDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = fs::temp_directory_path() /
            ("walknet_analysis_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~ScratchDir() {
    if (!::testing::Test::HasFailure()) fs::remove_all(path_);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  operator const fs::path&() const { return path_; }
  fs::path operator/(const std::string& name) const { return path_ / name; }

 private:
  fs::path path_;
};

std::string readText(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class LogWriter {
 public:
  explicit LogWriter(const fs::path& file) : log_(file.string(), "w") { EXPECT_TRUE(log_.good()); }
  template <class Msg>
  void write(const std::string& channel, const Msg& msg) {
    std::vector<std::uint8_t> buffer(std::size_t(msg.getEncodedSize()));
    msg.encode(buffer.data(), 0, int(buffer.size()));
    writeRaw(channel, buffer);
  }
  void writeRaw(const std::string& channel, std::vector<std::uint8_t> buffer) {
    lcm::LogEvent event;
    event.timestamp = logger_time_;
    logger_time_ += logger_step_;
    event.channel = channel;
    event.datalen = int(buffer.size());
    event.data = buffer.data();
    ASSERT_EQ(log_.writeEvent(&event), 0);
  }
  void setLoggerClock(std::int64_t start, std::int64_t step) {
    logger_time_ = start;
    logger_step_ = step;
  }

 private:
  lcm::LogFile log_;
  std::int64_t logger_time_ = 1'700'000'000'000'000;
  std::int64_t logger_step_ = 100;
};

struct LogContents {
  bool body = true;
  bool sensors = true;
  bool commands = true;
  bool resend_every_10th = true;
};

// The synthetic tripod run as the system would log it: per tick the world's sensors and
// body state, the agents' commands and coordination messages, now and then a supervisor
// command (free-running: tick -1) and a status message.
void writeTripodLog(LogWriter& log, const std::string& prefix, const LogContents& contents = {}) {
  const Channels ch(prefix);
  const RunRecord run = testing::makeRecord(testing::tripodRun());
  for (std::size_t k = 0; k < run.body.size(); ++k) {
    const int copies = contents.resend_every_10th && k % 10 == 0 ? 2 : 1;
    for (int copy = 0; copy < copies; ++copy) {
      const BodySample& b = run.body[k];
      for (LegId leg : kAllLegs) {
        const LegSensorSample& s = run.sensor(leg)[k];
        if (contents.sensors) {
          leg_sensor_t m{};
          m.utime = s.utime;
          m.tick = s.tick;
          m.leg = std::int8_t(index(leg));
          for (int j = 0; j < 3; ++j) m.angle[j] = s.angles[j];
          m.ground_contact = s.ground_contact;
          log.write(ch.legSensor(leg).channel, m);
        }
        if (contents.commands) {
          leg_command_t c{};
          c.utime = s.utime;
          c.tick = s.tick;
          c.leg = std::int8_t(index(leg));
          c.state = s.ground_contact ? 0 : 1;
          log.write(ch.legCommand(leg).channel, c);
          leg_coordination_t coord{};
          coord.tick = s.tick;
          coord.leg = c.leg;
          log.write(ch.legCoordination(leg).channel, coord);
        }
      }
      if (contents.body) {
        body_state_t m{};
        m.utime = b.utime;
        m.tick = b.tick;
        for (int j = 0; j < 3; ++j) {
          m.position[j] = b.position[j];
          m.orientation[j] = b.roll_pitch_yaw[j];
        }
        m.legs_in_stance = std::int8_t(b.legs_in_stance);
        m.supported = b.supported;
        m.stability_margin = b.stability_margin;
        log.write(ch.bodyState().channel, m);
      }
    }
    if (k % 100 == 0) {
      supervisor_command_t cmd{};
      cmd.tick = -1;
      cmd.seq = std::int64_t(k);
      cmd.walking_on = true;
      cmd.v_ref = k < 600 ? 0.1 : 0.2;
      log.write(ch.supervisorCommand().channel, cmd);
      process_status_t status{};
      status.source = "sim_kinematic";
      log.write(ch.status("sim_kinematic").channel, status);
    }
  }
}

TEST(RunLogReader, ReadsARunLog) {
  const ScratchDir dir;
  const fs::path file = dir / "run.lcmlog";
  {
    LogWriter log(file);
    writeTripodLog(log, "");
    // A message of the wrong type on a known channel is counted and dropped.
    supervisor_command_t wrong{};
    log.write("LEG_SENSOR_L1", wrong);
    log.writeRaw("BODY_STATE", {1, 2, 3});
  }
  const RunLog log = readRunLog(file.string(), "");
  const RunRecord expected = testing::makeRecord(testing::tripodRun());
  ASSERT_EQ(log.record.body.size(), expected.body.size());
  EXPECT_EQ(log.record.body[123].tick, expected.body[123].tick);
  EXPECT_EQ(log.record.body[123].utime, expected.body[123].utime);
  EXPECT_DOUBLE_EQ(log.record.body[123].position.x(), expected.body[123].position.x());
  for (LegId leg : kAllLegs) {
    ASSERT_EQ(log.record.sensor(leg).size(), expected.sensor(leg).size());
    EXPECT_EQ(log.record.sensor(leg)[77].ground_contact, expected.sensor(leg)[77].ground_contact);
    EXPECT_EQ(log.record.command(leg).size(), expected.body.size());
  }
  // Every 10th tick resent: body + 6 sensors + 6 commands per resend.
  EXPECT_EQ(log.record.duplicate_ticks, 13 * ((expected.body.size() + 9) / 10));
  EXPECT_EQ(log.undecodable, 2u);
  EXPECT_EQ(log.channel_counts.at("STATUS_sim_kinematic"), 13u);
  EXPECT_EQ(log.channel_counts.at("LEG_COORD_R3"), expected.body.size() + 121);
  // Free-running supervisor commands apply from the body tick logged before them.
  ASSERT_EQ(log.record.supervisor.size(), 13u);
  EXPECT_EQ(log.record.supervisor[6].from_tick, expected.body[600].tick);
  EXPECT_DOUBLE_EQ(log.record.supervisor[6].v_ref, 0.2);

  const RunSummary s = summarise(log.record, AnalysisOptions{});
  EXPECT_EQ(s.coordination.gait.gait, "tripod");
  // Window 2..12 s: 0.1 m/s until 6 s (400 ticks), then 0.2 (601 ticks).
  EXPECT_NEAR(*s.motion.v_ref_mps, (400 * 0.1 + 601 * 0.2) / 1001.0, 1e-9);
}

TEST(RunLogReader, LoggerTimestampsDoNotMatter) {
  const ScratchDir dir;
  {
    LogWriter a(dir / "a.lcmlog");
    writeTripodLog(a, "");
    LogWriter b(dir / "b.lcmlog");
    b.setLoggerClock(42, 7777);
    writeTripodLog(b, "");
  }
  const auto summary = [](const fs::path& f) {
    return toJson(summarise(readRunLog(f.string(), "").record, AnalysisOptions{}));
  };
  EXPECT_EQ(summary(dir / "a.lcmlog"), summary(dir / "b.lcmlog"));
}

TEST(RunLogReader, PrefixSelectsOneRobot) {
  const ScratchDir dir;
  const fs::path file = dir / "two.lcmlog";
  {
    LogWriter log(file);
    writeTripodLog(log, "HEX1_");
    writeTripodLog(log, "HEX2_", LogContents{true, false, false, false});
  }
  const RunLog one = readRunLog(file.string(), "HEX1_");
  const RunLog two = readRunLog(file.string(), "HEX2_");
  EXPECT_EQ(one.record.duplicate_ticks, 13 * 121u);
  EXPECT_EQ(two.record.duplicate_ticks, 0u);
  EXPECT_FALSE(one.record.sensor(LegId::L2).empty());
  EXPECT_TRUE(two.record.sensor(LegId::L2).empty());
}

TEST(RunLogReader, LogWithoutBodyStateNamesTheChannelsAndThePrefix) {
  const ScratchDir dir;
  {
    LogWriter log(dir / "nobody.lcmlog");
    writeTripodLog(log, "", LogContents{false, true, false, false});
    LogWriter prefixed(dir / "prefixed.lcmlog");
    writeTripodLog(prefixed, "HEX1_", LogContents{true, false, false, false});
  }
  try {
    readRunLog((dir / "nobody.lcmlog").string(), "");
    FAIL() << "expected RunLogError";
  } catch (const RunLogError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("no BODY_STATE messages in"), std::string::npos) << what;
    EXPECT_NE(what.find("was the prefix right"), std::string::npos) << what;
    EXPECT_NE(what.find("channels seen: "), std::string::npos) << what;
    EXPECT_NE(what.find("LEG_SENSOR_L1 (1201)"), std::string::npos) << what;
  }
  try {
    readRunLog((dir / "prefixed.lcmlog").string(), "");
    FAIL() << "expected RunLogError";
  } catch (const RunLogError& e) {
    EXPECT_NE(std::string(e.what()).find("try --prefix HEX1_"), std::string::npos) << e.what();
  }
}

TEST(RunLogReader, MissingAndEmptyLogsAreClearErrors) {
  const ScratchDir dir;
  auto errorOf = [](const fs::path& f) -> std::string {
    try {
      readRunLog(f.string(), "");
    } catch (const RunLogError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_NE(errorOf(dir / "absent.lcmlog").find("no such file"), std::string::npos);
  std::ofstream(dir / "empty.lcmlog").close();
  EXPECT_NE(errorOf(dir / "empty.lcmlog").find("holds no LCM events"), std::string::npos);
  std::ofstream(dir / "text.lcmlog") << "this is not an LCM log\n";
  EXPECT_NE(errorOf(dir / "text.lcmlog").find("holds no LCM events"), std::string::npos);
}

// Damaged logs (every byte of a file is hostile): the reader reads what can be read and
// counts the rest. LCM 1.3.1's reader stopped at the first damage (garbage, bad lengths)
// and read into a failed allocation on a data length of 2^31 - 1.
std::vector<std::uint8_t> readBytes(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}
void writeBytes(const fs::path& file, const std::vector<std::uint8_t>& bytes) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}
// The offset of the first event that starts at or after `from`.
std::size_t eventStartAfter(const std::vector<std::uint8_t>& bytes, std::size_t from) {
  for (std::size_t i = from; i + 4 <= bytes.size(); ++i)
    if (bytes[i] == 0xED && bytes[i + 1] == 0xA1 && bytes[i + 2] == 0xDA && bytes[i + 3] == 0x01) return i;
  return bytes.size();
}
std::vector<std::uint8_t> fakeHeader(std::int32_t channel_len, std::int32_t data_len) {
  LcmLogEvent e;
  e.channel = "";
  std::vector<std::uint8_t> h = encodeLcmLogEvent(e);
  for (int i = 0; i < 4; ++i) {
    h[std::size_t(20 + i)] = std::uint8_t(std::uint32_t(channel_len) >> (24 - 8 * i));
    h[std::size_t(24 + i)] = std::uint8_t(std::uint32_t(data_len) >> (24 - 8 * i));
  }
  return h;
}

class DamagedLog : public ::testing::Test {
 protected:
  void SetUp() override {
    {
      LogWriter log(dir_ / "clean.lcmlog");
      writeTripodLog(log, "");
    }
    clean_ = readBytes(dir_ / "clean.lcmlog");
    reference_ = readRunLog((dir_ / "clean.lcmlog").string(), "");
    ASSERT_FALSE(reference_.damage.any());
    middle_ = eventStartAfter(clean_, clean_.size() / 2);
    ASSERT_LT(middle_, clean_.size());
  }
  // The clean log with `bytes` inserted between two events in its middle.
  RunLog readWithInserted(const std::vector<std::uint8_t>& bytes) {
    std::vector<std::uint8_t> damaged(clean_.begin(), clean_.begin() + std::ptrdiff_t(middle_));
    damaged.insert(damaged.end(), bytes.begin(), bytes.end());
    damaged.insert(damaged.end(), clean_.begin() + std::ptrdiff_t(middle_), clean_.end());
    writeBytes(dir_ / "damaged.lcmlog", damaged);
    return readRunLog((dir_ / "damaged.lcmlog").string(), "");
  }
  void expectEverythingRead(const RunLog& log) {
    EXPECT_EQ(log.events, reference_.events);
    EXPECT_EQ(log.record.body.size(), reference_.record.body.size());
    EXPECT_EQ(log.channel_counts, reference_.channel_counts);
    EXPECT_EQ(log.undecodable, reference_.undecodable);
  }

  ScratchDir dir_;
  std::vector<std::uint8_t> clean_;
  RunLog reference_;
  std::size_t middle_ = 0;
};

TEST_F(DamagedLog, ACutOffTailIsCountedAndTheRestRead) {
  for (std::size_t cut : {std::size_t(1), std::size_t(5), std::size_t(30)}) {
    std::vector<std::uint8_t> damaged(clean_.begin(), clean_.end() - std::ptrdiff_t(cut));
    writeBytes(dir_ / "cut.lcmlog", damaged);
    const RunLog log = readRunLog((dir_ / "cut.lcmlog").string(), "");
    EXPECT_EQ(log.events, reference_.events - 1) << cut;
    EXPECT_TRUE(log.damage.truncated) << cut;
    EXPECT_EQ(log.damage.rejected_events, 0u);
  }
}

TEST_F(DamagedLog, GarbageBetweenEventsIsSkippedAndReadingGoesOn) {
  std::vector<std::uint8_t> garbage(1000);
  for (std::size_t i = 0; i < garbage.size(); ++i) garbage[i] = std::uint8_t(i * 7 + 3);
  const RunLog log = readWithInserted(garbage);
  expectEverythingRead(log);
  EXPECT_EQ(log.damage.skipped_bytes, garbage.size());
  EXPECT_EQ(log.damage.rejected_events, 0u);
}

TEST_F(DamagedLog, BadLengthsAreRejectedAndReadingGoesOn) {
  for (const auto& [channel_len, data_len] : std::vector<std::pair<std::int32_t, std::int32_t>>{
           {1000, 4}, {5000, 4}, {64, 4}, {-3, 4}, {0, 4}, {4, -1}}) {
    const RunLog log = readWithInserted(fakeHeader(channel_len, data_len));
    expectEverythingRead(log);
    EXPECT_EQ(log.damage.rejected_events, 1u) << channel_len << " " << data_len;
  }
}

TEST_F(DamagedLog, AHugeDataLengthIsRejectedWithoutAllocatingIt) {
  for (std::int32_t data_len : {0x7FFFFFFF, 0x7FFFFFFE, 0x40000000, 0x00200000}) {
    std::vector<std::uint8_t> bytes = fakeHeader(10, data_len);
    const std::string channel = "BODY_STATE";
    bytes.insert(bytes.end(), channel.begin(), channel.end());
    bytes.insert(bytes.end(), 64, 0x00);
    const RunLog log = readWithInserted(bytes);
    expectEverythingRead(log);
    EXPECT_EQ(log.damage.rejected_events, 1u) << data_len;
  }
}

TEST_F(DamagedLog, ALyingDataLengthDoesNotSwallowTheNextEvents) {
  // A BODY_STATE event whose data length claims 4000 bytes: the next events' bytes.
  std::vector<std::uint8_t> bytes = fakeHeader(10, 4000);
  const std::string channel = "BODY_STATE";
  bytes.insert(bytes.end(), channel.begin(), channel.end());
  const RunLog log = readWithInserted(bytes);
  expectEverythingRead(log);
  EXPECT_EQ(log.damage.rejected_events, 1u);
}

TEST(RunLogReader, ReadsALogFromMemory) {
  const ScratchDir dir;
  {
    LogWriter log(dir / "run.lcmlog");
    writeTripodLog(log, "");
  }
  const std::vector<std::uint8_t> bytes = readBytes(dir / "run.lcmlog");
  std::istringstream in(std::string(bytes.begin(), bytes.end()));
  const RunLog memory = readRunLog(in, "memory", "");
  const RunLog file = readRunLog((dir / "run.lcmlog").string(), "");
  EXPECT_EQ(memory.events, file.events);
  EXPECT_EQ(memory.record.body.size(), file.record.body.size());
  std::istringstream nothing("");
  EXPECT_THROW(readRunLog(nothing, "memory", ""), RunLogError);
}

TEST(MessageConversion, ConvertsHandBuiltMessages) {
  body_state_t b{};
  b.tick = 9;
  b.utime = 90'000;
  b.position[1] = 0.5;
  b.orientation[2] = -1.0;
  b.fallen = true;
  b.legs_in_stance = 4;
  b.stability_margin = -0.02;
  const BodySample body = toBodySample(b);
  EXPECT_EQ(body.tick, 9);
  EXPECT_EQ(body.position.y(), 0.5);
  EXPECT_EQ(body.roll_pitch_yaw.z(), -1.0);
  EXPECT_TRUE(body.fallen);
  EXPECT_EQ(body.stability_margin, -0.02);
  // Fewer than three feet down: no polygon; the message's -1 m becomes the record's -inf.
  b.legs_in_stance = 2;
  b.stability_margin = -1.0;
  EXPECT_EQ(toBodySample(b).stability_margin, -std::numeric_limits<double>::infinity());

  leg_command_t c{};
  c.state = 2;
  ASSERT_TRUE(toLegCommandSample(c));
  EXPECT_EQ(toLegCommandSample(c)->state, ControllerState::Standing);
  c.state = 7;
  EXPECT_FALSE(toLegCommandSample(c));

  supervisor_command_t s{};
  s.tick = -1;
  EXPECT_EQ(toSupervisorSample(s, 55).from_tick, 55);
  s.tick = 12;
  EXPECT_EQ(toSupervisorSample(s, 55).from_tick, 12);
}

// walknet_analyse as a user runs it.
int run(const std::string& command, const fs::path& out, const fs::path& err) {
  return std::system((command + " >" + out.string() + " 2>" + err.string()).c_str());
}

TEST(WalknetAnalyse, WritesSummaryAndPictures) {
  const ScratchDir dir;
  {
    LogWriter log(dir / "run.lcmlog");
    writeTripodLog(log, "HEX1_");
  }
  const fs::path out = dir / "result";
  ASSERT_EQ(run(std::string(WALKNET_ANALYSE) + " " + (dir / "run.lcmlog").string() + " --out " + out.string() +
                    " --prefix HEX1_ --skip 1 --gait-window 4",
                dir / "stdout", dir / "stderr"),
            0)
      << readText(dir / "stderr");
  const nlohmann::json summary = nlohmann::json::parse(readText(out / "summary.json"));
  EXPECT_EQ(summary["gait"], "tripod");
  EXPECT_DOUBLE_EQ(summary["skip_s"].get<double>(), 1.0);
  EXPECT_GE(summary["legs"]["L1"]["steps"].get<int>(), 10);
  const std::string gait = readText(out / "gait_diagram.svg");
  const std::string trajectory = readText(out / "trajectory.svg");
  EXPECT_EQ(gait.rfind("<?xml", 0), 0u);
  EXPECT_NE(gait.find("</svg>"), std::string::npos);
  EXPECT_NE(gait.find("8.00 to 12.00 s"), std::string::npos);  // --gait-window 4
  EXPECT_NE(trajectory.find("<circle"), std::string::npos);
  const std::string text = readText(dir / "stdout");
  EXPECT_NE(text.find("gait tripod"), std::string::npos) << text;
  EXPECT_NE(text.find("v_ref"), std::string::npos) << text;
  EXPECT_NE(text.find("fell: no"), std::string::npos) << text;
}

TEST(WalknetAnalyse, FailsClearlyOnAWrongPrefix) {
  const ScratchDir dir;
  {
    LogWriter log(dir / "run.lcmlog");
    writeTripodLog(log, "HEX1_", LogContents{true, false, false, false});
  }
  EXPECT_NE(run(std::string(WALKNET_ANALYSE) + " " + (dir / "run.lcmlog").string() + " --out " +
                    (dir / "result").string(),
                dir / "stdout", dir / "stderr"),
            0);
  const std::string err = readText(dir / "stderr");
  EXPECT_NE(err.find("no BODY_STATE messages in"), std::string::npos) << err;
  EXPECT_NE(err.find("try --prefix HEX1_"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(dir / "result" / "summary.json"));
}

TEST(WalknetAnalyse, FailsClearlyOnABadRobotFile) {
  const ScratchDir dir;
  {
    LogWriter log(dir / "run.lcmlog");
    writeTripodLog(log, "", LogContents{true, false, false, false});
  }
  std::ofstream(dir / "robot.yaml") << "name: broken\n";
  EXPECT_NE(run(std::string(WALKNET_ANALYSE) + " " + (dir / "run.lcmlog").string() + " --out " +
                    (dir / "result").string() + " --robot " + (dir / "robot.yaml").string(),
                dir / "stdout", dir / "stderr"),
            0);
  const std::string err = readText(dir / "stderr");
  EXPECT_NE(err.find("robot.yaml"), std::string::npos) << err;
  EXPECT_NE(err.find("body"), std::string::npos) << err;  // the missing field
}

// A signed run's log read with the run's key: a forger's messages (unsigned, or signed
// with another key) are dropped and counted; without the key the trailers are stripped
// and every well-formed message is read.
TEST(RunLogReader, WithTheRunsKeyOnlyItsSignedMessagesAreRead) {
  ScratchDir dir;
  const fs::path file = dir / "signed.lcmlog";
  AuthKey run_key, other_key;
  run_key.fill(1);
  other_key.fill(2);
  MessageAuthenticator run(run_key), forger(other_key);
  {
    LogWriter log(file);
    const Channels ch;
    const auto encoded = [](const auto& m) { return encodePayload(m); };
    for (int tick = 0; tick < 10; ++tick) {
      body_state_t body{};
      body.tick = tick;
      body.utime = tick * 10000;
      body.position[0] = 0.01 * tick;
      auto genuine = encoded(body);
      run.sign(ch.bodyState().channel, genuine);
      log.writeRaw(ch.bodyState().channel, genuine);
    }
    body_state_t fake{};
    fake.tick = 100;
    fake.utime = 1000000;
    fake.position[0] = 5.0;
    log.writeRaw(ch.bodyState().channel, encoded(fake));
    fake.tick = 101;
    fake.utime = 1010000;
    auto signed_fake = encoded(fake);
    forger.sign(ch.bodyState().channel, signed_fake);
    log.writeRaw(ch.bodyState().channel, signed_fake);
  }
  const RunLog checked = readRunLog(file.string(), "", {}, run_key);
  EXPECT_EQ(checked.record.body.size(), 10u);
  EXPECT_EQ(checked.unauthentic, 2u);
  EXPECT_EQ(checked.undecodable, 0u);
  const RunLog unchecked = readRunLog(file.string(), "");
  EXPECT_EQ(unchecked.record.body.size(), 12u) << "without the key the forgeries are read too";
  EXPECT_EQ(unchecked.unauthentic, 0u);
}

}  // namespace
}  // namespace walknet::analysis
