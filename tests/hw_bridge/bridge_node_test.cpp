// hw_bridge's process logic (BridgeNode) on one in-process memq:// bus, emulated motors on
// fake CAN buses and a fake clock: the messages of a cycle and their order, the answers
// acting in the cycle they answer, motor mode only with a key or --insecure, the
// emergency stop, the status, and lockstep's robot time and waits.
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>

#include "bridge_rig.hpp"
#include "walknet/actuator/fake_can_bus.hpp"
#include "walknet/actuator/mit_motor_codec.hpp"
#include "walknet/actuator/motor_emulator.hpp"
#include "walknet/message_bus/lcm_bus.hpp"

namespace walknet {
namespace {

const std::string kConfig = std::string(WALKNET_SOURCE_DIR) + "/config/";
constexpr double kRate = 100.0;

class BridgeNodeTest : public ::testing::Test {
 protected:
  BridgeNodeTest() : map_(loadJointMap(kConfig + "hardware/joint_map.yaml")), geometry_(loadRobotGeometry(kConfig + "robots/stick_insect.yaml")), codec_(map_.host_id) {
    std::map<std::string, CanBus*> buses;
    for (const auto& name : map_.buses()) {
      auto& net = networks_.emplace_back(std::make_unique<FakeCanNetwork>(name));
      buses[name] = &net->endpoint();
      motors_.emplace_back(&net->endpoint(), std::make_unique<MotorEmulator>(codec_, emulatedMotors(map_, name)));
    }
    bridge_ = std::make_unique<HardwareBridge>(map_, geometry_, codec_, buses);
    clock_.set(TimePoint{} + std::chrono::seconds(100));
    record_ = bus_.subscribeRaw(channels_.prefix() + ".*", [this](const std::string& channel, const void*, std::size_t) {
      channels_seen_.push_back(channel.substr(channels_.prefix().size()));
    });
  }
  ~BridgeNodeTest() override { bus_.unsubscribe(record_); }

  // `meanwhile`: what runs while the node waits for messages (as inProcessWaits).
  BridgeNode& start(BridgeNodeOptions options, std::function<bool()> meanwhile = {}) {
    options.rate_hz = kRate;
    options.rest_height = geometry_.body.rest_height;
    options.wall_utime = [this] {
      return std::chrono::duration_cast<std::chrono::microseconds>(clock_.now().time_since_epoch()).count();
    };
    node_ = std::make_unique<BridgeNode>(bus_, clock_, *bridge_, channels_, options,
                                         inProcessWaits(bus_, clock_, [this] { return motorsAnswer(0.0); }, std::move(meanwhile)));
    motorsAnswer(0.0);  // the replies to the enter-motor-mode frames
    return *node_;
  }
  BridgeNode& startActive(BridgeNodeOptions options = {}, std::function<bool()> meanwhile = {}) {
    options.auto_activate = true;
    options.insecure = true;
    return start(options, std::move(meanwhile));
  }
  // The motors answer what reached them, then move for `dt`. True if any answered.
  bool motorsAnswer(double dt) {
    bool answered = false;
    for (auto& [endpoint, emulator] : motors_) {
      std::vector<CanFrame> frames;
      endpoint->receive(frames);
      for (const auto& f : frames)
        if (auto reply = emulator->handle(f)) answered = endpoint->send(*reply) || answered;
      emulator->step(dt);
    }
    return answered;
  }
  // A period of the clock, then one cycle of the node; the motors take the commands.
  CycleOutput cycle(double period = 1.0 / kRate) {
    clock_.advance(fromSeconds(period));
    channels_seen_.clear();
    const CycleOutput out = node_->cycle();
    motorsAnswer(period);
    return out;
  }
  int motorsInMotorMode() const {
    int n = 0;
    for (const auto& [endpoint, emulator] : motors_) n += emulator->motorsInMotorMode();
    return n;
  }
  EmulatedMotorState motor(LegId leg, int joint) const {
    const JointConfig& c = map_.joint(leg, joint);
    for (const auto& [endpoint, emulator] : motors_)
      if (endpoint->name() == c.bus) return emulator->state(c.motor_id);
    throw std::logic_error("no motor");
  }

  JointMap map_;
  RobotGeometry geometry_;
  MitMotorCodec codec_;
  std::vector<std::unique_ptr<FakeCanNetwork>> networks_;
  std::vector<std::pair<FakeCanEndpoint*, std::unique_ptr<MotorEmulator>>> motors_;
  std::unique_ptr<HardwareBridge> bridge_;
  LcmBus bus_{"memq://"};
  const Channels channels_{"BNODE_"};
  FakeClock clock_;
  ConstantVelocityLegs legs_{bus_, channels_};
  std::unique_ptr<BridgeNode> node_;
  SubscriptionId record_ = 0;
  std::vector<std::string> channels_seen_;
};

TEST_F(BridgeNodeTest, ACyclePublishesTheBodyStateThenTheSixSensorsAndSendsTheirAnswersInTheSameCycle) {
  BridgeNode& node = startActive();
  ASSERT_EQ(bridge_->state(), LifecycleState::Active);
  cycle();
  legs_.setAll({0.0, 0.3, 0.0});
  cycle();
  const std::vector<std::string> expected = {
      "BODY_STATE",       "LEG_SENSOR_L1",    "LEG_SENSOR_L2",    "LEG_SENSOR_L3",    "LEG_SENSOR_R1",
      "LEG_SENSOR_R2",    "LEG_SENSOR_R3",    "LEG_COMMAND_L1",   "LEG_COMMAND_L2",   "LEG_COMMAND_L3",
      "LEG_COMMAND_R1",   "LEG_COMMAND_R2",   "LEG_COMMAND_R3"};
  EXPECT_EQ(channels_seen_, expected);
  EXPECT_EQ(node.tick(), 2);
  EXPECT_EQ(node.lateTicks(), 0u);
  // The answers to this cycle's sensors went out in this cycle: the beta motors were told
  // to move at 0.3 rad/s (12 bits over the velocity range) after this cycle, not the next.
  for (LegId leg : kAllLegs) {
    const JointConfig& beta = map_.joint(leg, 1);
    EXPECT_NEAR(motor(leg, 1).command.velocity, beta.motorVelocity(0.3), 0.02) << name(leg);
    EXPECT_EQ(bridge_->legMode(leg), LegMode::Commanded);
  }
}

TEST_F(BridgeNodeTest, MotorModeNeedsAKeyOrInsecure) {
  BridgeNodeOptions options;
  options.auto_activate = true;
  start(options);
  EXPECT_EQ(bridge_->state(), LifecycleState::Inactive) << "no key and not insecure: no auto-activation";
  lifecycle_command_t activate{};
  activate.target = BridgeNode::kProcessName;
  activate.transition = 1;
  activate.reason = "test";
  bus_.publish(channels_.lifecycleCommand(), activate);
  bus_.handle(std::chrono::milliseconds(0));
  EXPECT_EQ(bridge_->state(), LifecycleState::Inactive) << "nor by message";
  EXPECT_EQ(motorsInMotorMode(), 0);
  cycle();
  EXPECT_EQ(node_->tick(), 0) << "no motor replies, no sensors";
}

TEST_F(BridgeNodeTest, TheInsecureBridgeIsActivatedByItsLifecycleCommand) {
  BridgeNodeOptions options;
  options.insecure = true;
  start(options);
  EXPECT_EQ(bridge_->state(), LifecycleState::Inactive);
  lifecycle_command_t activate{};
  activate.target = "another_process";
  activate.transition = 1;
  bus_.publish(channels_.lifecycleCommand(), activate);
  bus_.handle(std::chrono::milliseconds(0));
  EXPECT_EQ(bridge_->state(), LifecycleState::Inactive) << "addressed to another process";
  activate.target = BridgeNode::kProcessName;
  bus_.publish(channels_.lifecycleCommand(), activate);
  bus_.handle(std::chrono::milliseconds(0));
  EXPECT_EQ(bridge_->state(), LifecycleState::Active);
  motorsAnswer(0.0);
  EXPECT_EQ(motorsInMotorMode(), kJointCount);
}

TEST_F(BridgeNodeTest, TheEmergencyStopLeavesMotorModeAtOnceAndTheStatusSaysSo) {
  std::vector<process_status_t> status;
  auto sub = bus_.subscribe<process_status_t>(channels_.status(BridgeNode::kProcessName),
                                              [&](const process_status_t& s) { status.push_back(s); });
  startActive();
  for (int i = 0; i < 3; ++i) cycle();
  ASSERT_EQ(motorsInMotorMode(), kJointCount);
  emergency_stop_t stop{};
  stop.source = "test";
  stop.engaged = true;
  stop.reason = "a test";
  bus_.publish(channels_.emergencyStop(), stop);
  bus_.handle(std::chrono::milliseconds(0));
  motorsAnswer(0.0);
  EXPECT_EQ(motorsInMotorMode(), 0) << "the exit frames go out in the handler, not at the next cycle";
  clock_.advance(std::chrono::seconds(1));
  cycle();
  bus_.handle(std::chrono::milliseconds(0));
  ASSERT_EQ(status.size(), 1u);
  EXPECT_EQ(status[0].state, 4);
  EXPECT_EQ(status[0].source, BridgeNode::kProcessName);
  EXPECT_EQ(status[0].tick, node_->tick() - 1);
}

TEST_F(BridgeNodeTest, LockstepStampsTheRobotsTimeAndStopsWaitingForASilentLeg) {
  std::vector<std::int64_t> utimes;
  auto sub = bus_.subscribe<body_state_t>(channels_.bodyState(), [&](const body_state_t& b) {
    EXPECT_TRUE(b.lockstep);
    utimes.push_back(b.utime);
  });
  BridgeNodeOptions options;
  options.lockstep = true;
  options.answer_timeout = 0.2;
  startActive(options);
  legs_.setSilent(LegId::R2, true);
  for (int i = 0; i < 4; ++i) {
    cycle();
    clock_.advance(std::chrono::milliseconds(37 * i));  // the robot's time does not see the wall clock's
  }
  bus_.handle(std::chrono::milliseconds(0));
  ASSERT_EQ(utimes.size(), 4u);
  for (std::size_t i = 1; i < utimes.size(); ++i) EXPECT_EQ(utimes[i] - utimes[i - 1], 10000) << i;
  // R2 was waited for at tick 0 (up to the timeout), then no more: it missed that tick.
  EXPECT_EQ(node_->lateTicks(), 1u);
}

// A CAN cycle ten times faster than the ticks (the servo loop of a legged robot, agents at
// 100 Hz): every CAN cycle commands every motor once with the agents' latest answer, every
// tenth publishes a tick, and the state a tick carries is the latest CAN cycle's.
TEST_F(BridgeNodeTest, AFasterCanCycleCommandsEveryMotorEveryCycleAndPublishesEveryTenthFromTheLatestState) {
  BridgeNodeOptions options;
  options.can_rate_hz = 10 * kRate;
  const double can_period = 1.0 / options.can_rate_hz;
  std::vector<double> published_beta, true_beta;
  auto sub = bus_.subscribe<leg_sensor_t>(channels_.legSensor(LegId::L1), [&](const leg_sensor_t& s) {
    published_beta.push_back(s.angle[1]);
    true_beta.push_back(map_.joint(LegId::L1, 1).jointAngle(motor(LegId::L1, 1).position));
  });
  BridgeNode& node = startActive(options);
  constexpr double kBetaSpeed = 2.0;  // [rad/s]: 0.02 rad per tick, 0.002 per CAN cycle
  legs_.setAll({0.0, kBetaSpeed, 0.0});
  const std::uint64_t sent_before = bridge_->counters().frames_sent;
  int body_states = 0;
  for (int i = 0; i < 100; ++i) {
    cycle(can_period);
    body_states += static_cast<int>(std::count(channels_seen_.begin(), channels_seen_.end(), "BODY_STATE"));
  }
  bus_.handle(std::chrono::milliseconds(0));
  EXPECT_EQ(node.canCycles(), 100u);
  EXPECT_EQ(node.tick(), 10);
  EXPECT_EQ(body_states, 10);
  EXPECT_EQ(bridge_->counters().frames_sent - sent_before, 100u * kJointCount) << "one exchange per motor and CAN cycle";
  EXPECT_EQ(node.lateTicks(), 0u) << "every answer came before the next tick";
  // The tick's state is at most one CAN cycle old (the replies to the last commands): the
  // joint moves 0.002 rad in one, 0.02 rad in a tick; 0.0004 rad is the protocol's step.
  ASSERT_EQ(published_beta.size(), 10u);
  for (std::size_t k = 2; k < published_beta.size(); ++k)
    EXPECT_NEAR(published_beta[k], true_beta[k], kBetaSpeed * can_period + 0.0008) << "tick " << k;
  EXPECT_GT(true_beta.back() - true_beta[1], 0.8 * kBetaSpeed * 0.08) << "the legs' command moved the joint";
}

// Run on its clock, the node reports the CAN cycle's rate, its lateness and each bus's
// frames and load in its status: 6 motors per bus, each a command and a reply of 111 bits
// per CAN cycle at 1 kHz, is 133.2 % of 1 Mbit/s (a real bus could not carry it: the
// bridge warns at start; vcan and these fake buses have no bitrate).
TEST_F(BridgeNodeTest, TheStatusGivesTheCanCyclesTheirLatenessAndEachBusLoad) {
  std::vector<process_status_t> status;
  auto sub = bus_.subscribe<process_status_t>(channels_.status(BridgeNode::kProcessName),
                                              [&](const process_status_t& s) { status.push_back(s); });
  BridgeNodeOptions options;
  options.can_rate_hz = 10 * kRate;
  BridgeNode& node = startActive(options, [this] { return motorsAnswer(0.0); });
  const TimePoint end = clock_.now() + std::chrono::milliseconds(1500);
  node.run([&] { return clock_.now() >= end; });
  bus_.handle(std::chrono::milliseconds(0));
  ASSERT_EQ(status.size(), 1u);
  EXPECT_NEAR(status[0].rate_hz, kRate, 1.0);
  const std::string& d = status[0].detail;
  EXPECT_NE(d.find("CAN cycles 1000/s, started late p50 0 us, p99 0 us, max 0 us, busiest bus 133.2 % (can0)"),
            std::string::npos)
      << d;
  // Per bus: enter motor mode, one command per motor and CAN cycle, exit motor mode at the
  // stop; a reply to each but the last cycle's commands and the exits.
  ASSERT_EQ(node.canCycles(), 1500u);
  for (const auto& [bus, traffic] : bridge_->busTraffic()) {
    EXPECT_EQ(traffic.frames_sent, 6u * (1 + 1500 + 1)) << bus;
    EXPECT_EQ(traffic.frames_received, 6u * (1 + 1499)) << bus;
    EXPECT_EQ(traffic.bits, 111u * (traffic.frames_sent + traffic.frames_received)) << bus;
  }
  EXPECT_EQ(node.cycleStartLateness().count(), node.canCycles());
  EXPECT_EQ(node.cycleStartLateness().max(), Duration::zero()) << "a fake clock is never late";
}

// Ticks keep the clock, not a count of CAN cycles: with every CAN cycle 2.5 ms instead of
// 1 ms apart (a loaded machine), 100 ms still give 10 ticks, each from the first cycle of
// its period; after a 55 ms stall one tick follows, not five.
TEST_F(BridgeNodeTest, AFasterCanCycleThatFallsBehindStillTicksAtTheRate) {
  BridgeNodeOptions options;
  options.can_rate_hz = 10 * kRate;
  BridgeNode& node = startActive(options);
  for (int i = 0; i < 40; ++i) cycle(0.0025);
  EXPECT_EQ(node.canCycles(), 40u);
  EXPECT_EQ(node.tick(), 10) << "100 ms at 100 Hz";
  cycle(0.055);
  EXPECT_EQ(node.tick(), 11);
  for (int i = 0; i < 4; ++i) cycle(0.0025);
  EXPECT_EQ(node.tick(), 12) << "the tick after the stall is due a period after it";
}

TEST_F(BridgeNodeTest, ACanRateThatIsNoWholeMultipleOfTheRateOrFasterInLockstepIsRefusedNamingTheOption) {
  BridgeNodeOptions options;
  options.can_rate_hz = 250;
  try {
    startActive(options);
    ADD_FAILURE() << "250 Hz is no whole multiple of 100 Hz";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("--can-rate 250 must be a whole multiple of --rate 100"), std::string::npos)
        << e.what();
  }
  options.can_rate_hz = 1000;
  options.lockstep = true;
  try {
    startActive(options);
    ADD_FAILURE() << "lockstep steps the world once per state request";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("--can-rate above --rate needs real time"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace walknet
