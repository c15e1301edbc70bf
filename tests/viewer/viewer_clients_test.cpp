// walknet_view with real clients, replaying a run recorded by scripts/walk (walknet_view
// --log): the page in Debian's headless Chromium (page_check.js, puppeteer-core) and
// Foxglove's reference client (foxglove_check.js). What the page drew is compared here
// with the forward kinematics of the logged angles, read from the log by the project's
// checked log reader: a foot drawn anywhere else fails.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <string>

#include <nlohmann/json.hpp>
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <random>
#include <thread>

#include "../common/child_process.hpp"
#include "../common/hostile_datagrams.hpp"
#include "walknet/analysis/lcm_log_file.hpp"
#include "walknet/kinematics/body_fit.hpp"
#include "walknet/kinematics/leg_kinematics.hpp"
#include "walknet/message_bus/message_auth.hpp"
#include "walknet/message_bus/topics.hpp"
#include "walknet/message_bus/wire_check.hpp"
#include "walknet/viewer/scene.hpp"

namespace walknet {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const std::string kPrefix = "VIEWT_";

fs::path artefacts() {
  const fs::path dir = fs::path(WALKNET_BINARY_DIR) / "tests" / "viewer_artefacts";
  fs::create_directories(dir);
  return dir;
}

// A lockstep walk of 6 s at a tripod's speed, recorded by scripts/walk on a private port.
fs::path recordRun(const std::string& name, int port) {
  const fs::path out = fs::temp_directory_path() / ("walknet_viewer_" + name + "_" + std::to_string(getpid()));
  fs::remove_all(out);
  const std::string command = "WALKNET_BUILD='" WALKNET_BINARY_DIR "' '" WALKNET_SOURCE_DIR
                              "/scripts/walk' --no-build --duration 6 --v-ref 0.3 --prefix " + kPrefix +
                              " --port " + std::to_string(port) + " --out '" + out.string() + "' > '" + out.string() +
                              ".txt' 2>&1";
  EXPECT_EQ(std::system(command.c_str()), 0) << test::slurp(out.string() + ".txt");
  return out / "run.lcmlog";
}

// `file` removed: a child's output file is truncated only once the child runs, and the
// last run's text must not be read as this one's.
fs::path fresh(const fs::path& file) {
  fs::remove(file);
  return file;
}

// walknet_view replaying `log` in a loop on a port the system picks; its URL.
struct View {
  test::ChildProcess process;
  std::string url;
  View(const fs::path& log, const fs::path& output)
      : process({WALKNET_BINARY_DIR "/bin/walknet_view", "--log", log.string(), "--loop", "--prefix", kPrefix, "--port",
                 "0"},
                fresh(output)) {
    EXPECT_TRUE(process.said("walknet_view: http://", std::chrono::seconds(20))) << process.output();
    std::smatch m;
    const std::string out = process.output();
    if (std::regex_search(out, m, std::regex("http://127\\.0\\.0\\.1:([0-9]+)/"))) url = m.str(0);
  }
};

int node(const std::string& script, const std::string& args, const fs::path& transcript) {
  const std::string command = "NODE_PATH='" WALKNET_VIEWER_NODE_MODULES "' '" WALKNET_NODE "' '" WALKNET_SOURCE_DIR
                              "/tests/viewer/" + script + "' " + args + " > '" + transcript.string() + "' 2>&1";
  return std::system(command.c_str());
}

// Every message of the log on `channel` that passes the wire check as Msg, by tick.
template <class Msg>
std::map<std::int64_t, Msg> byTick(const fs::path& log, const std::string& channel) {
  std::ifstream in(log, std::ios::binary);
  analysis::LcmLogReader reader(in);
  analysis::LcmLogEvent e;
  std::map<std::int64_t, Msg> out;
  while (reader.next(e)) {
    if (e.channel != channel) continue;
    Msg m;
    std::string why;
    if (decodeChecked(e.data.data(), sizeWithoutTrailer(e.data.data(), e.data.size()), m, why)) out[m.tick] = m;
  }
  return out;
}

int hexOf(const viewer::Rgba& c) {
  auto byte = [](double v) { return static_cast<int>(std::lround(v * 255.0)); };
  return (byte(c.r) << 16) | (byte(c.g) << 8) | byte(c.b);
}

TEST(ViewerPage, ChromiumDrawsTheReplayedRunAtThirtyFramesASecondWithTheFeetWhereTheKinematicsPutsThem) {
  const fs::path log = recordRun("page", 7771);
  View view(log, artefacts() / "page_view.log");
  ASSERT_FALSE(view.url.empty());
  const fs::path result = artefacts() / "page.json", screenshot = artefacts() / "page.png";
  fs::remove(result);
  ASSERT_EQ(node("page_check.js", "'" + view.url + "' " + kPrefix + " '" + result.string() + "' '" +
                                      screenshot.string() + "'",
                 artefacts() / "page_check.txt"),
            0)
      << test::slurp(artefacts() / "page_check.txt");
  const json r = json::parse(test::slurp(result));
  EXPECT_TRUE(r["errors"].empty()) << r["errors"];
  EXPECT_GE(r["fps"].get<double>(), 30.0);
  EXPECT_GT(r["frames_received_per_s"].get<double>(), 5.0);
  EXPECT_GE(r["terrain_boxes"].get<int>(), 1);
  EXPECT_GT(fs::file_size(screenshot), 10'000u);
  // The page's colours are scene.hpp's, and they differ.
  EXPECT_EQ(r["colours"]["swing"], hexOf(viewer::kSwingColour));
  EXPECT_EQ(r["colours"]["stance"], hexOf(viewer::kStanceColour));
  ASSERT_FALSE(r["drawn"].is_null()) << "no frame with a leg in swing was drawn";
  // Paused: the same frame on screen while more arrived. Followed: the camera on the body.
  const json& p = r["paused"];
  EXPECT_EQ(p["tick_after"], p["tick_before"]);
  EXPECT_GT(p["frames_meanwhile"].get<int>(), 0);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(p["camera_target"][i].get<double>(), p["body"][i].get<double>(), 1e-6);
  // The support polygon as the frame gives it, the trail (begun again when the log loops),
  // and swing bars in the gait diagram.
  EXPECT_GE(p["support_in_frame"].get<int>(), 3);
  EXPECT_EQ(p["support_points"], p["support_in_frame"]);
  EXPECT_GE(p["trail_points"].get<int>(), 2);
  EXPECT_GT(p["gait_ink"].get<int>(), 0);

  const Channels channels(kPrefix);
  const auto bodies = byTick<body_state_t>(log, channels.bodyState().channel);
  const body_state_t& body = bodies.at(r["drawn"]["tick"].get<std::int64_t>());
  const Pose pose = Pose::fromRollPitchYaw({body.orientation[0], body.orientation[1], body.orientation[2]},
                                           {body.position[0], body.position[1], body.position[2]});
  const RobotGeometry geometry = loadRobotGeometry(WALKNET_SOURCE_DIR "/config/robots/stick_insect.yaml");
  int swinging = 0;
  for (const json& leg : r["drawn"]["legs"]) {
    const LegId id = *parseLeg(leg["leg"].get<std::string>());
    const auto sensors = byTick<leg_sensor_t>(log, channels.legSensor(id).channel);
    const leg_sensor_t& s = sensors.at(leg["sensor_tick"].get<std::int64_t>());
    const Eigen::Vector3d expected =
        pose.toWorld(LegKinematics(geometry.leg(id)).footPosition({s.angle[0], s.angle[1], s.angle[2]}));
    ASSERT_EQ(leg["foot"].size(), 3u) << leg;
    const Eigen::Vector3d drawn(leg["foot"][0].get<double>(), leg["foot"][1].get<double>(), leg["foot"][2].get<double>());
    EXPECT_LT((drawn - expected).norm(), 1e-5) << name(id) << " drawn at " << drawn.transpose() << ", kinematics "
                                               << expected.transpose();
    const auto commands = byTick<leg_command_t>(log, channels.legCommand(id).channel);
    const int state = commands.at(leg["command_tick"].get<std::int64_t>()).state;
    if (state == 1) {
      ++swinging;
      EXPECT_EQ(leg["colour"], hexOf(viewer::kSwingColour)) << name(id) << " in swing";
    } else if (state == 0) {
      EXPECT_EQ(leg["colour"], hexOf(viewer::kStanceColour)) << name(id) << " in stance";
    }
  }
  EXPECT_GE(swinging, 1);
}

// Two robots on one network: two walks at once on the same LCM URL with their own prefixes
// (each recorder logs both), replayed with one --prefix each: the page draws both, apart.
TEST(ViewerPage, TwoRobotsOnOneNetworkAreDrawnBoth) {
  const fs::path out = fs::temp_directory_path() / ("walknet_viewer_two_" + std::to_string(getpid()));
  fs::remove_all(out);
  auto walk = [&](const std::string& prefix, const std::string& extra) {
    return "WALKNET_BUILD='" WALKNET_BINARY_DIR "' '" WALKNET_SOURCE_DIR
           "/scripts/walk' --no-build --duration 6 --port 7778 --prefix " + prefix + " " + extra + " --out '" +
           (out / prefix).string() + "' > '" + (out / prefix).string() + ".txt' 2>&1";
  };
  fs::create_directories(out);
  const std::string both = "(" + walk("ROBA_", "--v-ref 0.3") + ") & a=$!; (" +
                           walk("ROBB_", "--v-ref 0.1 --yaw-rate 0.3") + ") & b=$!; wait $a && wait $b";
  ASSERT_EQ(std::system(both.c_str()), 0) << test::slurp(out / "ROBA_.txt") << test::slurp(out / "ROBB_.txt");
  test::ChildProcess view({WALKNET_BINARY_DIR "/bin/walknet_view", "--log", (out / "ROBA_" / "run.lcmlog").string(),
                           "--loop", "--prefix", "ROBA_", "--prefix", "ROBB_", "--port", "0"},
                          fresh(artefacts() / "two_view.log"));
  ASSERT_TRUE(view.said("walknet_view: http://")) << view.output();
  std::smatch m;
  const std::string said = view.output();
  ASSERT_TRUE(std::regex_search(said, m, std::regex("http://127\\.0\\.0\\.1:[0-9]+/")));
  const fs::path result = fresh(artefacts() / "two.json");
  ASSERT_EQ(node("robots_check.js", "'" + m.str(0) + "' '" + result.string() + "' ROBA_ ROBB_", artefacts() / "two.txt"), 0)
      << test::slurp(artefacts() / "two.txt");
  const json r = json::parse(test::slurp(result));
  EXPECT_EQ(r["listed"].size(), 2u) << r;
  ASSERT_EQ(r["drawn"].size(), 2u);
  for (const json& robot : r["drawn"]) {
    ASSERT_EQ(robot["body"].size(), 3u) << robot;
    ASSERT_EQ(robot["foot_L1"].size(), 3u) << robot;
  }
  // Each its own body: where the two walks put them differs.
  double apart = 0;
  for (int i = 0; i < 3; ++i) apart += std::abs(r["drawn"][0]["body"][i].get<double>() - r["drawn"][1]["body"][i].get<double>());
  EXPECT_GT(apart, 1e-3) << r;
}

TEST(ViewerFoxglove, TheReferenceClientGetsEveryChannelWithItsSchemaAndMessagesThatValidate) {
  const fs::path log = recordRun("foxglove", 7772);
  View view(log, artefacts() / "foxglove_view.log");
  ASSERT_FALSE(view.url.empty());
  const std::string ws = std::regex_replace(view.url, std::regex("^http"), "ws");
  const fs::path result = artefacts() / "foxglove.json";
  fs::remove(result);
  ASSERT_EQ(node("foxglove_check.js", "'" + ws + "' '" + result.string() + "'", artefacts() / "foxglove_check.txt"), 0)
      << test::slurp(artefacts() / "foxglove_check.txt");
  const json r = json::parse(test::slurp(result));
  EXPECT_EQ(r["server_info"]["name"], "walknet_view");
  std::map<std::string, json> advertised;
  for (const json& c : r["channels"]) advertised[c["topic"].get<std::string>()] = c;
  for (const ChannelInfo& row : Channels(kPrefix).table()) {
    ASSERT_TRUE(advertised.count(row.channel)) << row.channel;
    EXPECT_EQ(advertised[row.channel]["schemaName"], row.type_name);
    EXPECT_EQ(advertised[row.channel]["encoding"], "json");
    EXPECT_EQ(advertised[row.channel]["schemaEncoding"], "jsonschema");
  }
  for (const std::string& topic : {"walknet_view/" + kPrefix + "frame", "walknet_view/" + kPrefix + "scene",
                                  std::string("walknet_view/terrain"), std::string("walknet_view/terrain_scene")})
    EXPECT_TRUE(advertised.count(topic)) << topic;
  EXPECT_EQ(advertised["walknet_view/" + kPrefix + "scene"]["schemaName"], "foxglove.SceneUpdate");
  EXPECT_TRUE(r["schema_errors"].empty()) << r["schema_errors"];
  EXPECT_TRUE(r["invalid"].empty()) << r["invalid"];
  EXPECT_EQ(r["decode_errors"], 0);
  const Channels c(kPrefix);
  std::vector<std::string> must = {c.bodyState().channel, c.supervisorCommand().channel,
                                   "walknet_view/" + kPrefix + "frame", "walknet_view/" + kPrefix + "scene",
                                   "walknet_view/terrain"};
  for (LegId leg : kAllLegs) {
    must.push_back(c.legSensor(leg).channel);
    must.push_back(c.legCommand(leg).channel);
    must.push_back(c.legCoordination(leg).channel);
  }
  for (const std::string& topic : must) EXPECT_GT(r["counts"].value(topic, 0), 0) << topic;
  // Four hostile client messages, four statuses; the messages went on regardless.
  EXPECT_GE(r["statuses"], 4);
  // At most 60 a second on one channel (3 s subscribed, and what arrived at subscribing).
  EXPECT_LE(r["count_before_unsubscribe"].get<int>(), 3 * 60 + 10);
  EXPECT_EQ(r["after_unsubscribe"], 0);
}

// The status line of an HTTP GET of `path` from 127.0.0.1:port, or "" without an answer.
std::string httpStatus(int port, const std::string& path) {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in to{};
  to.sin_family = AF_INET;
  to.sin_port = htons(static_cast<std::uint16_t>(port));
  inet_pton(AF_INET, "127.0.0.1", &to.sin_addr);
  std::string answer;
  if (connect(fd, reinterpret_cast<sockaddr*>(&to), sizeof to) == 0) {
    const std::string request = "GET " + path + " HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\n\r\n";
    (void)!send(fd, request.data(), request.size(), 0);
    char buf[512];
    const ssize_t n = recv(fd, buf, sizeof buf, 0);
    if (n > 0) answer.assign(buf, static_cast<std::size_t>(n));
  }
  close(fd);
  return answer.substr(0, answer.find("\r\n"));
}

// Live on udpm://: datagrams that crash LCM's own receiver and malformed payloads on every
// channel of the table are dropped and counted, the well-formed messages among them are
// read, and the page is still served.
TEST(ViewerHostile, HostileDatagramsAreDroppedAndTheViewServesOn) {
  const std::string url = "udpm://239.255.76.67:7777?ttl=0", prefix = "VIEWH_";
  const fs::path output = fresh(artefacts() / "hostile_view.log");
  int port = 0;
  {
    test::ChildProcess view({WALKNET_BINARY_DIR "/bin/walknet_view", "--lcm-url", url, "--prefix", prefix, "--port", "0"},
                            output);
    ASSERT_TRUE(view.said("walknet_view: http://")) << view.output();
    std::smatch m;
    const std::string said = view.output();
    ASSERT_TRUE(std::regex_search(said, m, std::regex("127\\.0\\.0\\.1:([0-9]+)/")));
    port = std::stoi(m.str(1));
    test::RawSender sender(url);
    for (const auto& datagram : test::lcmReceiverKiller()) sender.send(datagram);
    std::mt19937_64 rng(16);
    int crafted = 0;
    for (int i = 0; i < 5; ++i)
      for (const ChannelInfo& row : Channels(prefix).table()) {
        const Schema* schema = test::schemaNamed(row.type_name);
        ASSERT_NE(schema, nullptr) << row.type_name;
        sender.send(row.channel, test::craftedPayload(*schema, row.fingerprint, rng, 0.5));
        ++crafted;
        std::this_thread::sleep_for(std::chrono::microseconds(200));
      }
    body_state_t body{};
    for (int i = 0; i < 5; ++i) {
      body.tick = i;
      sender.send(Channels(prefix).bodyState().channel, encodePayload(body));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    EXPECT_EQ(httpStatus(port, "/"), "HTTP/1.1 200 OK");
    EXPECT_EQ(httpStatus(port, "/../../etc/passwd"), "HTTP/1.1 404 Not Found");
    ASSERT_GT(crafted, 100);
  }
  // Its last line, on SIGTERM: what it read and what it dropped.
  const std::string said = test::slurp(output);
  std::smatch m;
  ASSERT_TRUE(std::regex_search(said, m, std::regex("([0-9]+) robot messages .* ([0-9]+) dropped by the bus"))) << said;
  EXPECT_EQ(std::stoi(m.str(1)), 5) << said;
  EXPECT_GE(std::stoi(m.str(2)), 150) << said;
}

// A recorded run as MCAP (walknet_mcap), read back by @mcap/core's reader: every message
// of every channel of the log, each channel with its schema, the frames and scenes one per
// tick, the log times in order, every message valid against its channel's schema.
TEST(ViewerMcap, ALogBecomesAnMcapFileTheReferenceReaderReadsWhole) {
  const fs::path log = recordRun("mcap", 7776);
  const fs::path mcap = artefacts() / "run.mcap", result = artefacts() / "mcap.json";
  fs::remove(result);
  const std::string convert = "'" WALKNET_BINARY_DIR "/bin/walknet_mcap' '" + log.string() + "' '" + mcap.string() +
                              "' --prefix " + kPrefix + " > '" + (artefacts() / "mcap.txt").string() + "' 2>&1";
  ASSERT_EQ(std::system(convert.c_str()), 0) << test::slurp(artefacts() / "mcap.txt");
  ASSERT_EQ(node("mcap_check.js", "'" + mcap.string() + "' '" + result.string() + "'", artefacts() / "mcap_check.txt"), 0)
      << test::slurp(artefacts() / "mcap_check.txt");
  const json r = json::parse(test::slurp(result));
  EXPECT_TRUE(r["done"]);
  EXPECT_EQ(r["records"]["Header"], 1);
  EXPECT_EQ(r["records"]["DataEnd"], 1);
  EXPECT_EQ(r["records"]["Footer"], 1);
  EXPECT_EQ(r["unknown_channel"], 0);
  EXPECT_TRUE(r["in_order"]);
  EXPECT_TRUE(r["invalid"].empty()) << r["invalid"];
  std::map<std::string, std::string> schema_of;
  for (const json& c : r["channels"]) schema_of[c["topic"].get<std::string>()] = c["schema"].is_null() ? "" : c["schema"].get<std::string>();
  // Every message the log holds on the prefix's channels, counted here by the project's reader.
  std::map<std::string, std::int64_t> in_log;
  {
    std::ifstream in(log, std::ios::binary);
    analysis::LcmLogReader reader(in);
    analysis::LcmLogEvent e;
    while (reader.next(e)) ++in_log[e.channel];
  }
  int compared = 0;
  for (const ChannelInfo& row : Channels(kPrefix).table()) {
    EXPECT_EQ(schema_of[row.channel], row.type_name) << row.channel;
    if (!in_log.count(row.channel)) continue;
    EXPECT_EQ(r["counts"].value(row.channel, 0), in_log[row.channel]) << row.channel;
    ++compared;
  }
  EXPECT_GE(compared, 20);  // the body, the supervisor, 18 leg channels at least
  const auto ticks = in_log[Channels(kPrefix).bodyState().channel];
  EXPECT_EQ(r["counts"].value("walknet_view/" + kPrefix + "frame", 0), ticks);
  EXPECT_EQ(r["counts"].value("walknet_view/" + kPrefix + "scene", 0), ticks);
  EXPECT_EQ(schema_of["walknet_view/" + kPrefix + "scene"], "foxglove.SceneUpdate");
  EXPECT_EQ(r["counts"].value("walknet_view/terrain", 0), 1);
  EXPECT_EQ(r["counts"].value("walknet_view/terrain_scene", 0), 1);
  // Read again through its index: every message, in order, from the chunks.
  std::int64_t total = 0;
  for (const auto& [topic, n] : r["counts"].items()) total += n.get<std::int64_t>();
  const json& indexed = r["indexed"];
  EXPECT_EQ(indexed["messages"], total);
  EXPECT_EQ(indexed["statistics_messages"], total);
  EXPECT_TRUE(indexed["in_order"]);
  EXPECT_GE(indexed["chunks"].get<int>(), 1);
  EXPECT_EQ(indexed["channels"].get<std::size_t>(), schema_of.size());
}

// A live run as MCAP (walknet_mcap --lcm-url, until SIGTERM), read back by @mcap/core's
// reader: every well-formed message sent on the robot's channels while it recorded, in
// order, valid against its schema; the datagrams that kill LCM's own receiver dropped and
// counted; the file finished (summary, footer) on the signal.
TEST(ViewerMcap, ALiveRunIsRecordedAsItGoesAndFinishedOnSigterm) {
  const std::string url = "udpm://239.255.76.67:7778?ttl=0", prefix = "VIEWM_";
  const fs::path mcap = fresh(artefacts() / "live.mcap"), result = fresh(artefacts() / "live.json");
  const fs::path output = fresh(artefacts() / "live_mcap.log");
  constexpr int kBodyStates = 40;
  {
    test::ChildProcess recorder(
        {WALKNET_BINARY_DIR "/bin/walknet_mcap", "--lcm-url", url, "--prefix", prefix, mcap.string()}, output);
    ASSERT_TRUE(recorder.said("recording")) << recorder.output();
    test::RawSender sender(url);
    for (const auto& datagram : test::lcmReceiverKiller()) sender.send(datagram);
    body_state_t body{};
    for (int i = 0; i < kBodyStates; ++i) {
      body.tick = i;
      body.utime = i * 10000;
      sender.send(Channels(prefix).bodyState().channel, encodePayload(body));
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
  }  // SIGTERM
  const std::string said = test::slurp(output);
  std::smatch m;
  ASSERT_TRUE(std::regex_search(said, m, std::regex("([0-9]+) robot messages in .* ([0-9]+) dropped by the checks")))
      << said;
  EXPECT_EQ(std::stoi(m.str(1)), kBodyStates) << said;
  EXPECT_GE(std::stoi(m.str(2)), static_cast<int>(test::lcmReceiverKiller().size())) << said;
  ASSERT_EQ(node("mcap_check.js", "'" + mcap.string() + "' '" + result.string() + "'", artefacts() / "live_check.txt"), 0)
      << test::slurp(artefacts() / "live_check.txt");
  const json r = json::parse(test::slurp(result));
  EXPECT_TRUE(r["done"]);
  EXPECT_EQ(r["records"]["Footer"], 1);
  EXPECT_TRUE(r["in_order"]);
  EXPECT_TRUE(r["invalid"].empty()) << r["invalid"];
  EXPECT_EQ(r["counts"].value(Channels(prefix).bodyState().channel, 0), kBodyStates);
  EXPECT_EQ(r["counts"].value("walknet_view/terrain", 0), 1);
}

// The viewer only reads: a lockstep walk with the view open in a browser that receives its
// frames throughout (the walk waits for the page: --view-wait) is the same walk, summary.json to the last digit, as one without.
TEST(ViewerWalk, ALockstepWalkWithTheViewOpenInABrowserIsTheWalkWithout) {
  auto walk = [](const std::string& name, const std::string& options) {
    const fs::path out = fs::temp_directory_path() / ("walknet_viewer_" + name + "_" + std::to_string(getpid()));
    fs::remove_all(out);
    const std::string command = "WALKNET_BUILD='" WALKNET_BINARY_DIR "' '" WALKNET_SOURCE_DIR
                                "/scripts/walk' --no-build --duration 20 --v-ref 0.25 --prefix VIEWL_ --out '" +
                                out.string() + "' " + options + " > '" + out.string() + ".txt' 2>&1";
    EXPECT_EQ(std::system(command.c_str()), 0) << test::slurp(out.string() + ".txt");
    return out;
  };
  const fs::path plain = walk("plain", "--port 7774");
  setenv("NODE_PATH", WALKNET_VIEWER_NODE_MODULES, 1);
  const fs::path result = fresh(artefacts() / "attach.json");
  test::ChildProcess browser({WALKNET_NODE, WALKNET_SOURCE_DIR "/tests/viewer/attach.js", "http://127.0.0.1:8774/",
                              result.string()},
                             fresh(artefacts() / "attach.txt"));
  ASSERT_TRUE(browser.said("browser launched")) << browser.output();
  const fs::path viewed = walk("viewed", "--port 7775 --view --view-port 8774 --view-wait 60 --view-linger 2");
  const json a = json::parse(test::slurp(plain / "summary.json"));
  const json b = json::parse(test::slurp(viewed / "summary.json"));
  EXPECT_EQ(a["missing_ticks"], 0);
  EXPECT_EQ(a.dump(2), b.dump(2));
  // The live view sent frames to the browser during the walk (its count at exit), and the
  // page drew them.
  std::smatch m;
  const std::string said = test::slurp(viewed / "logs" / "walknet_view.log");
  ASSERT_TRUE(std::regex_search(said, m, std::regex("([0-9]+) messages sent to clients"))) << said;
  EXPECT_GT(std::stoll(m.str(1)), 10) << said;
  EXPECT_GT(json::parse(test::slurp(result)).value("frames_received", 0), 10) << test::slurp(artefacts() / "attach.txt");
}

}  // namespace
}  // namespace walknet
