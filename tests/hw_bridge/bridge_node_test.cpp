// hw_bridge's process logic (BridgeNode) on one in-process memq:// bus, emulated motors on
// fake CAN buses and a fake clock: the messages of a cycle and their order, the answers
// acting in the cycle they answer, motor mode only with a key or --insecure, the
// emergency stop, the status, and lockstep's robot time and waits.
#include <gtest/gtest.h>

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

  BridgeNode& start(BridgeNodeOptions options) {
    options.rate_hz = kRate;
    options.rest_height = geometry_.body.rest_height;
    options.wall_utime = [this] {
      return std::chrono::duration_cast<std::chrono::microseconds>(clock_.now().time_since_epoch()).count();
    };
    node_ = std::make_unique<BridgeNode>(bus_, clock_, *bridge_, channels_, options,
                                         inProcessWaits(bus_, clock_, [this] { return motorsAnswer(0.0); }));
    motorsAnswer(0.0);  // the replies to the enter-motor-mode frames
    return *node_;
  }
  BridgeNode& startActive(BridgeNodeOptions options = {}) {
    options.auto_activate = true;
    options.insecure = true;
    return start(options);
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
  CycleOutput cycle() {
    clock_.advance(fromSeconds(1.0 / kRate));
    channels_seen_.clear();
    const CycleOutput out = node_->cycle();
    motorsAnswer(1.0 / kRate);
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
  EXPECT_EQ(node.lateCycles(), 0u);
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
  EXPECT_EQ(node_->lateCycles(), 1u);
}

}  // namespace
}  // namespace walknet
