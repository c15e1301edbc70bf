// The view's pure core: messages as JSON by their wire schemas, a robot's frame from the
// forward kinematics, the terrain from the simulator's surface, the Foxglove protocol's
// server side against hostile clients, the page's files against hostile paths, and the
// log replay's pace.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <map>
#include <random>
#include <sstream>

#include "walknet/analysis/lcm_log_file.hpp"
#include "walknet/kinematics/body_fit.hpp"
#include "walknet/message_bus/lcm_bus.hpp"
#include "walknet/scenario/scenario.hpp"
#include "walknet/viewer/foxglove_hub.hpp"
#include "walknet/viewer/json_message.hpp"
#include "walknet/viewer/log_replay.hpp"
#include "walknet/viewer/mcap_writer.hpp"
#include "walknet/viewer/robot_view.hpp"
#include "walknet/viewer/scene.hpp"
#include "walknet/viewer/static_files.hpp"
#include "walknet/viewer/terrain_view.hpp"
#include "walknet/viewer/view_node.hpp"

namespace walknet::viewer {
namespace {

using nlohmann::json;

RobotGeometry robot() { return loadRobotGeometry(std::string(WALKNET_SOURCE_DIR) + "/config/robots/stick_insect.yaml"); }

TEST(JsonMessage, APayloadBecomesItsFieldsAndFitsItsSchema) {
  body_state_t m{};
  m.utime = 1234567;
  m.tick = -5;
  m.position[0] = 0.25;
  m.position[2] = 0.2;
  m.orientation[2] = -0.5;
  m.legs_in_stance = 4;
  m.supported = 1;
  m.stability_margin = 0.07;
  const auto payload = encodePayload(m);
  ASSERT_EQ(checkWire(schemaOf<body_state_t>(), body_state_t::getHash(), payload.data(), payload.size()), "");
  const json j = payloadToJson(schemaOf<body_state_t>(), payload.data(), payload.size());
  EXPECT_EQ(j["utime"], 1234567);
  EXPECT_EQ(j["tick"], -5);
  EXPECT_EQ(j["position"], json({0.25, 0.0, 0.2}));
  EXPECT_EQ(j["orientation"][2], -0.5);
  EXPECT_EQ(j["legs_in_stance"], 4);
  EXPECT_EQ(j["supported"], true);
  EXPECT_EQ(j["fallen"], false);
  EXPECT_EQ(j["stability_margin"], 0.07);
  const json schema = jsonSchemaOf(schemaOf<body_state_t>());
  EXPECT_EQ(schema["title"], "walknet.body_state_t");
  EXPECT_EQ(schema["required"].size(), j.size());
  for (auto& [field, value] : j.items()) EXPECT_TRUE(schema["properties"].contains(field)) << field;
  EXPECT_EQ(schema["properties"]["position"]["maxItems"], 3);
}

TEST(JsonMessage, StringsAndAPayloadCutShort) {
  process_status_t m{};
  m.source = "leg_agent_L1";
  m.detail = "fine";
  const auto payload = encodePayload(m);
  const json j = payloadToJson(schemaOf<process_status_t>(), payload.data(), payload.size());
  EXPECT_EQ(j["source"], "leg_agent_L1");
  EXPECT_EQ(j["detail"], "fine");
  EXPECT_THROW(payloadToJson(schemaOf<process_status_t>(), payload.data(), payload.size() - 3), std::invalid_argument);
}

TEST(RobotView, TheFeetAreWhereTheForwardKinematicsOfTheAnglesPutsThemInTheWorld) {
  const RobotGeometry g = robot();
  RobotView view("HEX_", g);
  EXPECT_FALSE(view.hasNewFrame());
  analysis::BodySample body;
  body.tick = 7;
  body.position = {1.0, -0.5, 0.2};
  body.roll_pitch_yaw = {0.05, -0.02, 0.8};
  view.onBody(body);
  for (LegId leg : kAllLegs) {
    analysis::LegSensorSample s;
    s.tick = 7;
    s.angles = JointAngles(0.1 * index(leg) - 0.2, -0.3, 0.2);
    s.ground_contact = leg != LegId::L2;
    view.onSensor(leg, s);
  }
  view.onCommand(LegId::L2, {7, analysis::ControllerState::Swing});
  view.onCommand(LegId::L2, {8, analysis::ControllerState::Stance});
  ASSERT_TRUE(view.hasNewFrame());
  const ViewFrame f = view.frame();
  EXPECT_FALSE(view.hasNewFrame());
  const Pose pose = Pose::fromRollPitchYaw(body.roll_pitch_yaw, body.position);
  for (LegId leg : kAllLegs) {
    const JointAngles q(0.1 * index(leg) - 0.2, -0.3, 0.2);
    EXPECT_LT((f.legs[index(leg)].points[3] - pose.toWorld(LegKinematics(g.leg(leg)).footPosition(q))).norm(), 1e-12);
    EXPECT_LT((f.legs[index(leg)].points[0] - pose.toWorld(g.leg(leg).insertion)).norm(), 1e-12);
  }
  // L2 swung between the frames though its last command is stance; the others never did.
  EXPECT_TRUE(f.legs[index(LegId::L2)].swung);
  EXPECT_EQ(f.legs[index(LegId::L2)].state, analysis::ControllerState::Stance);
  EXPECT_EQ(f.legs[index(LegId::L2)].command_tick, 8);
  EXPECT_FALSE(f.legs[index(LegId::L1)].swung);
  EXPECT_FALSE(f.legs[index(LegId::L1)].state.has_value());
  // Five feet down, all on the hull of this stance.
  EXPECT_EQ(f.support.size(), 5u);
  view.onBody(body);
  EXPECT_FALSE(view.frame().legs[index(LegId::L2)].swung);
  const json j = toJson(f, g);
  EXPECT_EQ(j["legs"][1]["state"], "stance");
  EXPECT_EQ(j["legs"][0]["state"], "unknown");
  EXPECT_EQ(j["legs"][1]["points"].size(), 4u);
  EXPECT_EQ(j["body"]["stability_margin"], 0.0);
}

TEST(RobotView, NoMarginIsNullInJson) {
  RobotView view("", robot());
  analysis::BodySample body;
  body.stability_margin = -std::numeric_limits<double>::infinity();
  view.onBody(body);
  const json j = toJson(view.frame(), robot());
  EXPECT_TRUE(j["body"]["stability_margin"].is_null());
  EXPECT_TRUE(j["legs"][0]["points"].empty());
  EXPECT_TRUE(j["reference"].is_null());
}

TEST(TerrainView, APlatformIsTheSimulatorsSurfaceInFewBoxes) {
  const WorldConfig world = loadScenario(std::string(WALKNET_SOURCE_DIR) + "/config/scenarios/platform_0.10.yaml");
  const TerrainView t = terrainView(world);
  // Before, on and after the platform (0.7 to 1.7 m, 0.10 m high): three boxes.
  ASSERT_EQ(t.boxes.size(), 3u);
  double area_on_top = 0;
  for (const TerrainBox& b : t.boxes) {
    if (b.top == 0.10) {
      EXPECT_NEAR(b.x_lo, 0.70, 0.021);
      EXPECT_NEAR(b.x_hi, 1.70, 0.021);
      area_on_top += (b.x_hi - b.x_lo) * (b.y_hi - b.y_lo);
    } else {
      EXPECT_EQ(b.top, 0.0);
    }
  }
  EXPECT_NEAR(area_on_top, 4.0, 0.1);
  EXPECT_LT(t.bottom, 0.0);
  EXPECT_EQ(sceneUpdate(t)["entities"][0]["cubes"].size(), 3u);
}

TEST(TerrainView, CompliantPatchesLieOnTheSurface) {
  WorldConfig world;
  world.steps = {{0.5, 0.05}};
  world.compliant = {{1.0, 2.0, -0.5, 0.5, 0.01, 0.01, 0.0}};
  const TerrainView t = terrainView(world);
  ASSERT_EQ(t.compliant.size(), 1u);
  EXPECT_EQ(t.compliant[0].top, 0.05);
  EXPECT_THROW(terrainView(world, {0, 0, 0, 1, 0.1}), std::invalid_argument);
}

// A client link that keeps what it was sent.
struct FakeLink : ClientLink {
  std::vector<std::string>* texts;
  std::vector<std::vector<std::uint8_t>>* frames;
  std::size_t* buffered_bytes;
  FakeLink(std::vector<std::string>* t, std::vector<std::vector<std::uint8_t>>* f, std::size_t* b)
      : texts(t), frames(f), buffered_bytes(b) {}
  void sendText(const std::string& text) override { texts->push_back(text); }
  void sendBinary(const std::vector<std::uint8_t>& bytes) override { frames->push_back(bytes); }
  std::size_t buffered() const override { return *buffered_bytes; }
};

class Hub : public ::testing::Test {
 protected:
  FakeClock clock;
  FoxgloveHub hub{clock, 50.0, "test"};
  std::vector<std::string> texts;
  std::vector<std::vector<std::uint8_t>> frames;
  std::size_t buffered = 0;
  ClientId connect() { return hub.connect(std::make_unique<FakeLink>(&texts, &frames, &buffered)); }
  json lastText() const { return json::parse(texts.back()); }
};

TEST_F(Hub, AClientIsToldTheServerAndEveryChannelThenGetsWhatItSubscribed) {
  const ChannelId a = hub.addChannel({"A", "walknet.a", "{}", false});
  const ChannelId b = hub.addChannel({"B", "walknet.b", "{}", false});
  const ClientId c = connect();
  ASSERT_EQ(texts.size(), 2u);
  EXPECT_EQ(json::parse(texts[0])["op"], "serverInfo");
  const json adv = json::parse(texts[1]);
  EXPECT_EQ(adv["op"], "advertise");
  ASSERT_EQ(adv["channels"].size(), 2u);
  EXPECT_EQ(adv["channels"][1]["topic"], "B");
  EXPECT_EQ(adv["channels"][1]["encoding"], "json");
  EXPECT_EQ(adv["channels"][1]["schemaEncoding"], "jsonschema");
  EXPECT_FALSE(hub.wanted(a));
  hub.receiveText(c, R"({"op":"subscribe","subscriptions":[{"id":42,"channelId":)" + std::to_string(a) + "}]}");
  ASSERT_TRUE(hub.wanted(a));
  EXPECT_FALSE(hub.wanted(b));
  hub.publish(a, 0x0102030405060708ull, R"({"x":1})");
  ASSERT_EQ(frames.size(), 1u);
  const auto& f = frames[0];
  ASSERT_EQ(f.size(), 13u + 7u);
  EXPECT_EQ(f[0], 0x01);
  EXPECT_EQ(f[1], 42);  // subscription id, little-endian
  EXPECT_EQ(f[5], 0x08);  // time, little-endian
  EXPECT_EQ(f[12], 0x01);
  EXPECT_EQ(std::string(f.begin() + 13, f.end()), R"({"x":1})");
  // 50 Hz: not again within 20 ms.
  EXPECT_FALSE(hub.wanted(a));
  clock.advance(std::chrono::milliseconds(20));
  EXPECT_TRUE(hub.wanted(a));
  hub.receiveText(c, R"({"op":"unsubscribe","subscriptionIds":[42]})");
  EXPECT_FALSE(hub.wanted(a));
  EXPECT_EQ(hub.counts().rejected_client_messages, 0u);
  // A channel added later is advertised to the client already there.
  hub.addChannel({"C", "walknet.c", "{}", false});
  EXPECT_EQ(lastText()["channels"][0]["topic"], "C");
}

TEST_F(Hub, HostileClientMessagesAreCountedAnsweredAndIgnored) {
  const ChannelId a = hub.addChannel({"A", "walknet.a", "{}", false});
  const ClientId c = connect();
  const std::vector<std::string> hostile = {
      "", "not json", "[1,2]", R"({"op":5})", R"({"op":"advertise","channels":[]})", R"({"op":"subscribe"})",
      R"({"op":"subscribe","subscriptions":[{"id":-1,"channelId":1}]})",
      R"({"op":"subscribe","subscriptions":[{"id":1,"channelId":99999}]})",
      R"({"op":"subscribe","subscriptions":[{"id":4294967296,"channelId":1}]})",
      R"({"op":"subscribe","subscriptions":[7]})", R"({"op":"unsubscribe","subscriptionIds":[3]})",
      R"({"op":"unsubscribe","subscriptionIds":"x"})", std::string("\x00\xff{", 3),
      // As deep as a message the transport lets through can nest (256 KiB).
      std::string(100000, '[') + std::string(100000, ']'), std::string(120000, '[')};
  for (const auto& h : hostile) hub.receiveText(c, h);
  hub.receiveBinary(c, 100);
  EXPECT_EQ(hub.counts().rejected_client_messages, hostile.size() + 1);
  EXPECT_EQ(lastText()["op"], "status");
  EXPECT_EQ(lastText()["level"], 2);
  EXPECT_FALSE(hub.wanted(a));
  // A subscription id used twice is refused; the first stays.
  hub.receiveText(c, R"({"op":"subscribe","subscriptions":[{"id":1,"channelId":1},{"id":1,"channelId":1}]})");
  EXPECT_EQ(hub.counts().rejected_client_messages, hostile.size() + 2);
  EXPECT_TRUE(hub.wanted(a));
  // Random bytes and mangled subscriptions: each counted unless still a
  // well-formed subscription.
  std::mt19937 rng(3);
  const std::string good = R"({"op":"subscribe","subscriptions":[{"id":5,"channelId":1}]})";
  std::uint64_t taken = 0;
  for (int i = 0; i < 2000; ++i) {
    std::string m = good;
    for (int k = 0; k < 1 + i % 4; ++k) m[rng() % m.size()] = static_cast<char>(rng());
    if (i % 7 == 0) m.resize(rng() % m.size());
    const auto before = hub.counts().rejected_client_messages;
    hub.receiveText(c, m);
    if (hub.counts().rejected_client_messages == before) ++taken;
  }
  // A flip that leaves a well-formed subscription (another id) may be taken; few do.
  EXPECT_LT(taken, 200u);
  hub.receiveText(99, "not json");  // a client that is gone
  hub.disconnect(c);
  EXPECT_FALSE(hub.wanted(a));
}

TEST_F(Hub, ALatchedChannelReachesALateSubscriberAndASlowClientMissesMessages) {
  const ChannelId t = hub.addChannel({"T", "walknet.terrain", "{}", true});
  EXPECT_TRUE(hub.wanted(t));
  hub.publish(t, 5, R"({"terrain":1})");
  const ClientId c = connect();
  hub.receiveText(c, R"({"op":"subscribe","subscriptions":[{"id":3,"channelId":)" + std::to_string(t) + "}]}");
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(std::string(frames[0].begin() + 13, frames[0].end()), R"({"terrain":1})");
  buffered = FoxgloveHub::kMaxBufferedBytes + 1;
  clock.advance(std::chrono::seconds(1));
  hub.publish(t, 6, "{}");
  EXPECT_EQ(frames.size(), 1u);
  EXPECT_EQ(hub.counts().skipped_for_slow_clients, 1u);
}

TEST(StaticFiles, OnlyThePageAndThreeJsAreServed) {
  EXPECT_EQ(staticFile("/w", "/")->path, "/w/index.html");
  EXPECT_EQ(staticFile("/w", "/?x=1")->content_type, "text/html; charset=utf-8");
  EXPECT_EQ(staticFile("/w", "/view.js")->path, "/w/view.js");
  EXPECT_EQ(staticFile("/w", "/three/build/three.module.js")->path, "/w/node_modules/three/build/three.module.js");
  EXPECT_EQ(staticFile("/w", "/three/examples/jsm/controls/OrbitControls.js")->content_type,
            "text/javascript; charset=utf-8");
  for (const char* bad : {"", "x", "/../etc/passwd", "/three/build/../../../../etc/passwd", "/.hidden.js",
                          "/package.json", "/node_modules/three/build/three.module.js", "/three/src/Three.js",
                          "//etc/passwd.js", "/a%2e%2e/b.js", "/a\\b.js", "/three/build/x.js\r\nX: y"})
    EXPECT_FALSE(staticFile("/w", bad).has_value()) << bad;
  EXPECT_FALSE(staticFile("/w", "/" + std::string(300, 'a') + ".js").has_value());
}

TEST(LogReplay, EventsComeAtTheirRecordedPaceAndAgainWhenLooping) {
  const std::string path = std::string(WALKNET_BINARY_DIR) + "/tests/viewer_core_test_replay.lcmlog";
  {
    std::ofstream out(path, std::ios::binary);
    for (int i = 0; i < 3; ++i) {
      const auto bytes = analysis::encodeLcmLogEvent({i, 1'000'000 + i * 100'000, "CH", {std::uint8_t(i)}});
      out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    }
  }
  FakeClock clock;
  LogReplay replay(path, 2.0, true, clock);
  std::vector<int> seen;
  auto emit = [&](const analysis::LcmLogEvent& e) { seen.push_back(e.data[0]); };
  EXPECT_TRUE(replay.play(emit));
  EXPECT_EQ(seen, std::vector<int>({0}));
  EXPECT_EQ(replay.untilNext(), std::chrono::milliseconds(50));  // 100 ms recorded, twice as fast
  clock.advance(std::chrono::milliseconds(49));
  replay.play(emit);
  EXPECT_EQ(seen.size(), 1u);
  clock.advance(std::chrono::milliseconds(51));
  replay.play(emit);  // the last two; then it starts again
  EXPECT_EQ(seen, std::vector<int>({0, 1, 2}));
  replay.play(emit);
  EXPECT_EQ(seen, std::vector<int>({0, 1, 2, 0}));
  EXPECT_EQ(replay.loops(), 1u);
  LogReplay once(path, 1.0, false, clock);
  clock.advance(std::chrono::seconds(1));
  EXPECT_FALSE(once.play([](const analysis::LcmLogEvent&) {}));
  EXPECT_THROW(LogReplay("/nonexistent/log", 1.0, false, clock), std::runtime_error);
}

// The records at the top level of an MCAP file's bytes between its magics: opcode and content.
std::vector<std::pair<std::uint8_t, std::string>> mcapRecords(const std::string& s, std::size_t from, std::size_t to) {
  std::vector<std::pair<std::uint8_t, std::string>> out;
  while (from + 9 <= to) {
    std::uint64_t length = 0;
    for (int i = 7; i >= 0; --i) length = (length << 8) | static_cast<std::uint8_t>(s[from + 1 + i]);
    out.emplace_back(static_cast<std::uint8_t>(s[from]), s.substr(from + 9, length));
    from += 9 + length;
  }
  EXPECT_EQ(from, to);  // the records end where they should
  return out;
}

TEST(McapWriter, MagicRecordsAChunkedMessageByteForByteAndTheSummary) {
  std::ostringstream out;
  {
    McapWriter mcap(out);
    const ChannelId a = mcap.addChannel({"A", "walknet.a", "{}", false});
    const ChannelId b = mcap.addChannel({"B", "walknet.a", "{}", false});  // the same schema, written once
    EXPECT_EQ(b, a + 1);
    mcap.publish(a, 0x0102030405060708ull, "{}");
    mcap.publish(99, 1, "{}");  // no such channel: nothing
    EXPECT_EQ(mcap.messages(), 1u);
  }
  const std::string s = out.str();
  const std::string magic("\x89MCAP0\r\n", 8);
  ASSERT_GT(s.size(), 16u);
  EXPECT_EQ(s.substr(0, 8), magic);
  EXPECT_EQ(s.substr(s.size() - 8), magic);
  const auto records = mcapRecords(s, 8, s.size() - 8);
  std::map<int, int> count;
  std::string chunk, footer;
  for (const auto& [opcode, content] : records) {
    ++count[opcode];
    if (opcode == 0x06) chunk = content;
    if (opcode == 0x02) footer = content;
  }
  EXPECT_EQ(records.front().first, 0x01);  // the header first, the footer last
  EXPECT_EQ(records.back().first, 0x02);
  EXPECT_EQ(count[0x03], 2);  // the schema once in the data, once in the summary
  EXPECT_EQ(count[0x04], 4);  // the channels likewise
  EXPECT_EQ(count[0x06], 1);
  EXPECT_EQ(count[0x07], 1);  // one message index: one channel had messages
  EXPECT_EQ(count[0x08], 1);
  EXPECT_EQ(count[0x0B], 1);
  EXPECT_EQ(count[0x0E], 4);  // where the schemas, channels, statistics and chunk indexes are
  // In the chunk: start and end time, sizes, no CRC, no compression, then its records.
  ASSERT_GT(chunk.size(), 40u);
  const auto inner = mcapRecords(chunk, 40, chunk.size());
  ASSERT_EQ(inner.size(), 1u);
  EXPECT_EQ(inner[0].first, 0x05);
  // channel id (uint16), sequence (uint32), log time and publish time (uint64), the JSON.
  const std::string expected("\x01\x00" "\x00\x00\x00\x00" "\x08\x07\x06\x05\x04\x03\x02\x01"
                             "\x08\x07\x06\x05\x04\x03\x02\x01" "{}", 24);
  EXPECT_EQ(inner[0].second, expected);
  // The footer points at the summary, which starts with a schema record.
  ASSERT_EQ(footer.size(), 20u);
  std::uint64_t summary_start = 0;
  for (int i = 7; i >= 0; --i) summary_start = (summary_start << 8) | static_cast<std::uint8_t>(footer[i]);
  ASSERT_LT(summary_start, s.size());
  EXPECT_EQ(s[summary_start], '\x03');
}

// The converter on an in-process bus: a body state and the legs' sensors become a frame
// on the frame channel, a message that fails the wire check reaches nothing; a second
// prefix is a second robot.
TEST(ViewNode, MessagesOnTheBusBecomeFramesAndHostileOnesAreDropped) {
  LcmBus bus("memq://");
  FakeClock clock;
  FoxgloveHub hub(clock, 0.0, "test");
  std::vector<std::string> texts;
  std::vector<std::vector<std::uint8_t>> frames;
  std::size_t buffered = 0;
  ViewNode node(bus, hub, robot(), {"V_", "W_"}, std::nullopt, [] { return std::uint64_t{0}; });
  const ClientId c = hub.connect(std::make_unique<FakeLink>(&texts, &frames, &buffered));
  std::optional<ChannelId> frame_channel, sensor_channel, other_robot;
  const json advertised = json::parse(texts.at(1));
  for (const auto& ch : advertised["channels"]) {
    if (ch["topic"] == frameTopic("V_")) frame_channel = ch["id"].get<ChannelId>();
    if (ch["topic"] == frameTopic("W_")) other_robot = ch["id"].get<ChannelId>();
    if (ch["topic"] == "V_LEG_SENSOR_L1") sensor_channel = ch["id"].get<ChannelId>();
  }
  ASSERT_TRUE(frame_channel && sensor_channel);
  // Two robots: each prefix its own channels, table and frame.
  EXPECT_TRUE(other_robot.has_value());
  EXPECT_EQ(advertised["channels"].size(), 2 * (Channels("V_").table().size() + 2));
  hub.receiveText(c, R"({"op":"subscribe","subscriptions":[{"id":1,"channelId":)" + std::to_string(*frame_channel) +
                         R"(},{"id":2,"channelId":)" + std::to_string(*sensor_channel) + "}]}");
  const Channels channels("V_");
  const std::uint8_t garbage[] = {1, 2, 3, 4, 5, 6, 7, 8, 9};
  bus.publishRaw(channels.bodyState().channel, garbage, sizeof garbage);
  bus.handle(std::chrono::milliseconds(10));
  node.flush();
  EXPECT_TRUE(frames.empty());
  EXPECT_EQ(bus.drops().total(), 1u);
  body_state_t body{};
  body.tick = 3;
  body.position[2] = 0.2;
  bus.publish(channels.bodyState(), body);
  leg_sensor_t sensor{};
  sensor.tick = 3;
  sensor.leg = 0;
  sensor.angle[1] = -0.3;
  bus.publish(channels.legSensor(LegId::L1), sensor);
  sensor.leg = 4;  // on L1's channel: refused
  bus.publish(channels.legSensor(LegId::L1), sensor);
  while (bus.handle(std::chrono::milliseconds(10)) > 0) {
  }
  node.flush();
  EXPECT_EQ(bus.drops().total(), 2u);
  ASSERT_EQ(frames.size(), 2u);  // the genuine sensor message as it came (JSON), then the frame
  const json f = json::parse(std::string(frames[1].begin() + 13, frames[1].end()));
  EXPECT_EQ(f["tick"], 3);
  EXPECT_EQ(f["legs"][0]["sensor_tick"], 3);
  EXPECT_TRUE(f["legs"][1]["sensor_tick"].is_null());
  const json s = json::parse(std::string(frames[0].begin() + 13, frames[0].end()));
  EXPECT_EQ(s["angle"][1], -0.3);
}

}  // namespace
}  // namespace walknet::viewer
