// sim_kinematic's CAN mode: the kinematic world as the robot's motors. The PD-to-velocity
// law, the motor side of the protocol (replies, motor mode, direction), the synthesised
// stance torques, and the whole chain in one process: hw_bridge's node -> fake CAN ->
// WorldMotors -> KinematicWorld -> fake CAN -> the node, on memq:// and a fake clock.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "bridge_rig.hpp"
#include "walknet/actuator/fake_can_bus.hpp"
#include "walknet/actuator/mit_motor_codec.hpp"
#include "walknet/message_bus/lcm_bus.hpp"
#include "walknet/sim_kinematic/can_motors.hpp"
#include "walknet/sim_kinematic/can_motors_node.hpp"

namespace walknet {
namespace {

constexpr double kG = 9.81;
constexpr double kDt = 0.02;  // the 50 Hz of the hardware-in-the-loop test

JointMap shippedMap() { return loadJointMap(std::string(WALKNET_SOURCE_DIR) + "/config/hardware/joint_map.yaml"); }
RobotGeometry robot() { return loadRobotGeometry(std::string(WALKNET_SOURCE_DIR) + "/config/robots/stick_insect.yaml"); }

TEST(JointVelocity, PdWithoutInertiaIntegratesExactly) {
  // q' = v* + (kp/kd)(p* - q) from q = 0: q(dt) = (p* + v* kd/kp)(1 - exp(-dt kp/kd)).
  const JointImpedance c{0.1, 0.5, 40.0, 1.0};
  const double dq = (0.1 + 0.5 / 40.0) * (1.0 - std::exp(-40.0 * kDt));
  EXPECT_NEAR(jointVelocity(c, 0.0, kDt), dq / kDt, 1e-12);
  // Stable at any step: a long step lands on p* + v* kd/kp, never beyond.
  EXPECT_NEAR(jointVelocity(c, 0.0, 10.0) * 10.0, 0.1 + 0.5 / 40.0, 1e-9);
  // At the target with no velocity: still.
  EXPECT_DOUBLE_EQ(jointVelocity({0.3, 0.0, 40.0, 1.0}, 0.3, kDt), 0.0);
}

TEST(JointVelocity, HoldLimpAndStiff) {
  EXPECT_DOUBLE_EQ(jointVelocity({0.7, 0.0, 0.0, 1.0}, 0.2, kDt), 0.0);   // the bridge's hold: damping only
  EXPECT_DOUBLE_EQ(jointVelocity({0.7, 0.4, 0.0, 1.0}, 0.2, kDt), 0.4);   // damping tracks v*
  EXPECT_DOUBLE_EQ(jointVelocity({0.7, 0.4, 0.0, 0.0}, 0.2, kDt), 0.0);   // no gains: no torque
  EXPECT_NEAR(jointVelocity({0.7, 0.0, 40.0, 0.0}, 0.2, kDt), 0.5 / kDt, 1e-12);  // stiffness only: there in one step
  EXPECT_THROW(jointVelocity({}, 0.0, 0.0), std::invalid_argument);
}

// The world's motors on three fake buses, with a host endpoint per bus to talk to them.
class WorldMotorsTest : public ::testing::Test {
 protected:
  WorldMotorsTest() : world_(robot(), WorldConfig{}), map_(shippedMap()) {
    std::map<std::string, CanBus*> motor_side, host_side;
    for (const auto& name : map_.buses()) {
      networks_[name] = std::make_unique<FakeCanNetwork>(name);
      motor_side[name] = &networks_[name]->endpoint();
      host_side[name] = &networks_[name]->endpoint();
    }
    host_ = host_side;
    motors_ = std::make_unique<WorldMotors>(world_, map_, codec_, motor_side);
  }

  std::vector<CanFrame> exchange(const JointConfig& c, const CanFrame& frame) {
    host_.at(c.bus)->send(frame);
    motors_->serviceBuses();
    std::vector<CanFrame> replies;
    host_.at(c.bus)->receive(replies);
    return replies;
  }
  MotorReply decode(const JointConfig& c, const CanFrame& frame) {
    const auto r = codec_.decodeReply(frame, c.model.ranges);
    EXPECT_TRUE(r.has_value());
    return r.value_or(MotorReply{});
  }
  CanFrame command(const JointConfig& c, double joint_target, double joint_velocity) {
    const MotorCommand m{c.motorPosition(joint_target), c.motorVelocity(joint_velocity), c.motorGain(c.kp),
                         c.motorGain(c.kd), 0.0};
    return codec_.encodeCommand(c.motor_id, m, c.model.ranges).value();
  }

  KinematicWorld world_;
  JointMap map_;
  MitMotorCodec codec_;
  std::map<std::string, std::unique_ptr<FakeCanNetwork>> networks_;
  std::map<std::string, CanBus*> host_;
  std::unique_ptr<WorldMotors> motors_;
};

TEST_F(WorldMotorsTest, EveryFrameGetsOneReplyWithTheWorldsAngleInMotorCoordinates) {
  for (const JointConfig& c : map_.joints) {
    const auto replies = exchange(c, codec_.encodeSpecial(c.motor_id, SpecialCommand::EnterMotorMode));
    ASSERT_EQ(replies.size(), 1u) << c.label();
    const MotorReply r = decode(c, replies[0]);
    EXPECT_EQ(r.motor_id, c.motor_id);
    // 16 bits over 25 rad: 0.4 mrad resolution.
    EXPECT_NEAR(c.jointAngle(r.position), world_.leg(c.leg).angles[c.joint], 5e-4) << c.label();
    EXPECT_EQ(r.error_code.value_or(-1), 0);
  }
  EXPECT_EQ(motors_->motorsInMotorMode(), kJointCount);
  // R2.gamma turns the other way round: its motor position is the negated joint angle.
  const JointConfig& r2g = map_.joint(LegId::R2, 2);
  ASSERT_EQ(r2g.direction, -1.0);
  const MotorReply r = decode(r2g, exchange(r2g, codec_.encodeSpecial(r2g.motor_id, SpecialCommand::EnterMotorMode))[0]);
  EXPECT_NEAR(r.position, -world_.leg(LegId::R2).angles[2], 5e-4);
  // A frame for an id no motor of that bus has is not answered.
  EXPECT_TRUE(exchange(r2g, codec_.encodeSpecial(0x55, SpecialCommand::EnterMotorMode)).empty());
  EXPECT_EQ(motors_->counters().unknown_frames, 0u);  // filtered out on the bus, never seen
}

TEST_F(WorldMotorsTest, CommandsMoveTheJointOnlyInMotorMode) {
  // L1 beta lifts the front-left foot: a swing movement, so the world moves it as commanded.
  const JointConfig& c = map_.joint(LegId::L1, 1);
  const double start = world_.leg(LegId::L1).angles[1];
  exchange(c, command(c, start + 0.2, 0.0));  // not in motor mode: ignored
  motors_->step(kDt);
  EXPECT_DOUBLE_EQ(world_.leg(LegId::L1).angles[1], start);
  EXPECT_EQ(motors_->counters().ignored_commands, 1u);

  exchange(c, codec_.encodeSpecial(c.motor_id, SpecialCommand::EnterMotorMode));
  motors_->step(kDt);  // motor mode without a command: no torque, the joint stays
  EXPECT_DOUBLE_EQ(world_.leg(LegId::L1).angles[1], start);
  exchange(c, command(c, start + 0.2, 0.0));
  for (int i = 0; i < 25; ++i) motors_->step(kDt);
  // kp/kd = 60 per s: after 0.5 s the error is 0.2 exp(-30), i.e. gone (16-bit scaling aside).
  EXPECT_NEAR(world_.leg(LegId::L1).angles[1], start + 0.2, 1e-3);
  EXPECT_FALSE(world_.leg(LegId::L1).ground_contact);

  exchange(c, codec_.encodeSpecial(c.motor_id, SpecialCommand::ExitMotorMode));
  exchange(c, command(c, start, 0.0));  // ignored again
  const double held = world_.leg(LegId::L1).angles[1];
  for (int i = 0; i < 5; ++i) motors_->step(kDt);
  EXPECT_DOUBLE_EQ(world_.leg(LegId::L1).angles[1], held);
  EXPECT_FALSE(motors_->inMotorMode(LegId::L1, 1));
}

TEST_F(WorldMotorsTest, StanceTorquesCarryTheBodyWeight) {
  // Standing on six feet: f = J^-T(-tau) recovers the vertical mass g / 6 on every foot.
  for (LegId leg : kAllLegs) {
    ASSERT_TRUE(world_.leg(leg).ground_contact);
    const Eigen::Matrix3d jac = world_.kinematics(leg).jacobian(world_.leg(leg).angles);
    const Eigen::Vector3d f = -jac.transpose().inverse() * motors_->jointTorques(leg);
    EXPECT_NEAR(f.z(), 12.0 * kG / 6.0, 1e-6) << name(leg);
    EXPECT_NEAR(f.x(), 0.0, 1e-6);
    EXPECT_NEAR(f.y(), 0.0, 1e-6);
  }
}

// The full chain on one fake clock: hw_bridge's node cycles (asks for the state, the
// motors answer, it senses and publishes, legs at set velocities answer, the commands go
// out), the motors take the commands and the world steps.
class FullLoopTest : public WorldMotorsTest {
 protected:
  FullLoopTest() : bridge_(map_, robot(), codec_, host_) {
    BridgeNodeOptions options;
    options.rate_hz = 1.0 / kDt;
    options.insecure = true;  // memq:// in this process only
    options.rest_height = robot().body.rest_height;
    options.wall_utime = [this] {
      return std::chrono::duration_cast<std::chrono::microseconds>(clock_.now().time_since_epoch()).count();
    };
    node_ = std::make_unique<BridgeNode>(bus_, clock_, bridge_, channels_, options,
                                         inProcessWaits(bus_, clock_, [this] { return motors_->serviceBuses() > 0; }));
    EXPECT_EQ(bridge_.state(), LifecycleState::Inactive) << "configured";
  }

  CycleOutput cycle(const std::array<std::array<double, 3>, kLegCount>& velocity) {
    clock_.advance(fromSeconds(kDt));
    for (LegId leg : kAllLegs) legs_.set(leg, velocity[static_cast<std::size_t>(index(leg))]);
    CycleOutput out = node_->cycle();
    motors_->serviceBuses();
    motors_->step(kDt);
    return out;
  }

  FakeClock clock_;
  HardwareBridge bridge_;
  LcmBus bus_{"memq://"};
  const Channels channels_{"FULLLOOP_"};
  ConstantVelocityLegs legs_{bus_, channels_};
  std::unique_ptr<BridgeNode> node_;
};

TEST_F(FullLoopTest, ALiftedLegLosesItsLoadAndTheOthersTakeIt) {
  ASSERT_TRUE(bridge_.transition(LifecycleTransition::Activate, clock_.now()).ok);
  const std::array<std::array<double, 3>, kLegCount> still{};
  CycleOutput out;
  for (int i = 0; i < 3; ++i) out = cycle(still);
  for (LegId leg : kAllLegs) {
    const LegSensorState& s = out.legs[static_cast<std::size_t>(index(leg))];
    ASSERT_TRUE(s.measured) << name(leg);
    EXPECT_NEAR(s.load, 12.0 * kG / 6.0, 0.5) << name(leg);  // torque fields are 12 bit over 36 N m
    EXPECT_TRUE(s.ground_contact);
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(s.angle[j], world_.leg(leg).angles[j], 5e-4);
  }
  EXPECT_EQ(out.body.feet_in_contact, 6);

  // L1 beta at +0.5 rad/s for 0.4 s: the foot lifts by 0.2 rad of beta.
  auto lift = still;
  lift[0][1] = 0.5;
  const double beta0 = world_.leg(LegId::L1).angles[1];
  for (int i = 0; i < 20; ++i) out = cycle(lift);
  for (int i = 0; i < 5; ++i) out = cycle(still);
  EXPECT_NEAR(world_.leg(LegId::L1).angles[1] - beta0, 0.2, 0.02);
  EXPECT_FALSE(world_.leg(LegId::L1).ground_contact);
  const LegSensorState& l1 = out.legs[0];
  EXPECT_NEAR(l1.angle[1], world_.leg(LegId::L1).angles[1], 5e-4);
  EXPECT_NEAR(l1.load, 0.0, 0.5);
  EXPECT_FALSE(l1.ground_contact);
  for (LegId leg : {LegId::L2, LegId::L3, LegId::R1, LegId::R2, LegId::R3}) {
    EXPECT_NEAR(out.legs[static_cast<std::size_t>(index(leg))].load, 12.0 * kG / 5.0, 0.5) << name(leg);
    EXPECT_TRUE(out.legs[static_cast<std::size_t>(index(leg))].ground_contact);
  }
  EXPECT_EQ(out.body.feet_in_contact, 5);
}

TEST_F(FullLoopTest, StanceLegsMoveTheBodyAndTheEmergencyStopFreezesEveryJoint) {
  ASSERT_TRUE(bridge_.transition(LifecycleTransition::Activate, clock_.now()).ok);
  // All six legs retract (alpha backwards) as one stance: the body moves forward. The
  // right legs' alpha is + = protraction as well (foot forward on both sides).
  std::array<std::array<double, 3>, kLegCount> retract{};
  for (auto& v : retract) v[0] = -0.2;
  const double x0 = world_.body().pose.translation.x();
  CycleOutput out;
  for (int i = 0; i < 25; ++i) out = cycle(retract);
  const double moved = world_.body().pose.translation.x() - x0;
  EXPECT_GT(moved, 0.02);
  EXPECT_FALSE(world_.body().fallen);
  // The bridge's odometry (the same stance-foot fit) sees the same motion.
  EXPECT_NEAR(out.body.pose.translation.x() - x0, moved, 0.01);

  emergency_stop_t stop{};
  stop.source = "test";
  stop.engaged = true;
  bus_.publish(channels_.emergencyStop(), stop);
  bus_.handle(std::chrono::milliseconds(0));
  motors_->serviceBuses();
  EXPECT_EQ(motors_->motorsInMotorMode(), 0);
  const KinematicWorld before = world_;
  for (int i = 0; i < 10; ++i) cycle(retract);
  // Still up to the rounding of the world's body re-fit each step.
  for (LegId leg : kAllLegs)
    EXPECT_LT((world_.leg(leg).angles - before.leg(leg).angles).norm(), 1e-9) << name(leg);
  EXPECT_LT((world_.body().pose.translation - before.body().pose.translation).norm(), 1e-9);
}

TEST(CanMotorsNode, StepsAtItsRateAndPublishesTheTruthOnItsOwnChannel) {
  KinematicWorld world(robot(), WorldConfig{});
  const JointMap map = shippedMap();
  std::map<std::string, std::unique_ptr<FakeCanNetwork>> networks;
  std::map<std::string, CanBus*> buses;
  for (const auto& name : map.buses()) {
    networks[name] = std::make_unique<FakeCanNetwork>(name);
    buses[name] = &networks[name]->endpoint();
  }
  const MitMotorCodec codec;
  WorldMotors motors(world, map, codec, buses);
  LcmBus bus("memq://");
  const Channels channels("CANNODE_");
  std::vector<std::int64_t> truth_ticks;
  int body_states = 0;
  auto truth = bus.subscribe<body_state_t>(channels.simGroundTruth(), [&](const body_state_t& b) { truth_ticks.push_back(b.tick); });
  auto body = bus.subscribe<body_state_t>(channels.bodyState(), [&](const body_state_t&) { ++body_states; });
  FakeClock clock;
  CanMotorsNodeOptions options;
  options.rate_hz = 50.0;
  options.duration = 1.0;
  options.print_status = false;
  CanMotorsNode node(bus, clock, world, motors, channels, options);
  node.run([] { return false; }, [&](Duration timeout) { clock.advance(timeout); });
  bus.handle(std::chrono::milliseconds(0));
  // 1 s at 50 Hz: 49 or 50 steps (the last may fall on the end), each on SIM_GROUND_TRUTH,
  // none on BODY_STATE (hw_bridge's channel).
  EXPECT_GE(truth_ticks.size(), 49u);
  EXPECT_LE(truth_ticks.size(), 50u);
  for (std::size_t i = 0; i < truth_ticks.size(); ++i) EXPECT_EQ(truth_ticks[i], static_cast<std::int64_t>(i) + 1);
  EXPECT_EQ(body_states, 0);
  EXPECT_NEAR(world.time(), 0.02 * static_cast<double>(truth_ticks.size()), 1e-9);
  EXPECT_EQ(node.overruns(), 0u);
}

// The CAN world's stepping on the frames, on a fake clock: a scripted bridge at 10 Hz sends
// bursts of frames to all 18 motors (enter motor mode, commands, state requests = the
// motor's last frame again), and the run's `wait` delivers them at their times.
class FrameSteppingTest : public ::testing::Test {
 public:
  enum class Burst { Enter, Commands, Request, RequestFirstHalf, RequestSecondHalf, Exit };
  struct Event {
    double t;
    Burst burst;
    double target;  // joint target of the commands
  };

 protected:

  FrameSteppingTest() : world_(robot(), WorldConfig{}), map_(shippedMap()) {
    for (const auto& name : map_.buses()) {
      networks_[name] = std::make_unique<FakeCanNetwork>(name);
      motor_side_[name] = &networks_[name]->endpoint();
      host_[name] = &networks_[name]->endpoint();
    }
    motors_ = std::make_unique<WorldMotors>(world_, map_, codec_, motor_side_);
  }

  void send(const Event& e) {
    std::size_t i = 0;
    for (const JointConfig& c : map_.joints) {
      const bool first_half = i++ < map_.joints.size() / 2;
      if ((e.burst == Burst::RequestFirstHalf && !first_half) || (e.burst == Burst::RequestSecondHalf && first_half))
        continue;
      const std::size_t key = i;
      CanFrame f;
      if (e.burst == Burst::Enter || e.burst == Burst::Exit) {
        f = codec_.encodeSpecial(c.motor_id, e.burst == Burst::Enter ? SpecialCommand::EnterMotorMode
                                                                      : SpecialCommand::ExitMotorMode);
      } else if (e.burst == Burst::Commands) {
        const MotorCommand m{c.motorPosition(e.target), 0.0, c.motorGain(c.kp), c.motorGain(c.kd), 0.0};
        f = codec_.encodeCommand(c.motor_id, m, c.model.ranges).value();
      } else {
        f = last_[key];  // a state request: the motor's last frame again
      }
      last_[key] = f;
      host_.at(c.bus)->send(f);
    }
    for (auto& [name, bus] : host_) {  // the replies are not looked at here
      std::vector<CanFrame> replies;
      bus->receive(replies);
    }
  }

  // Runs the node for `duration` s at 10 Hz with the bursts of `events` (sorted by time).
  CanMotorsNode& run(bool lockstep, std::vector<Event> events, double duration) {
    CanMotorsNodeOptions options;
    options.rate_hz = 10.0;
    options.duration = duration;
    options.print_status = false;
    options.lockstep = lockstep;
    node_ = std::make_unique<CanMotorsNode>(bus_, clock_, world_, *motors_, Channels("FRAMESTEP_"), options);
    const TimePoint start = clock_.now();
    std::size_t next = 0;
    truth_ = bus_.subscribe<body_state_t>(Channels("FRAMESTEP_").simGroundTruth(), [&](const body_state_t&) {
      step_times_.push_back(seconds(clock_.now() - start));
    });
    node_->run([] { return false; },
               [&](Duration timeout) {
                 bus_.handle(std::chrono::milliseconds(0));  // the steps of now, stamped now
                 const TimePoint until = clock_.now() + timeout;
                 if (next < events.size() && start + fromSeconds(events[next].t) <= until) {
                   clock_.set(std::max(clock_.now(), start + fromSeconds(events[next].t)));
                   send(events[next++]);
                 } else {
                   clock_.set(until);
                 }
               });
    bus_.handle(std::chrono::milliseconds(0));
    return *node_;
  }

  KinematicWorld world_;
  JointMap map_;
  MitMotorCodec codec_;
  std::map<std::string, std::unique_ptr<FakeCanNetwork>> networks_;
  std::map<std::string, CanBus*> motor_side_, host_;
  std::unique_ptr<WorldMotors> motors_;
  std::map<std::size_t, CanFrame> last_;
  LcmBus bus_{"memq://"};
  FakeClock clock_;
  std::unique_ptr<CanMotorsNode> node_;
  Subscription truth_;
  std::vector<double> step_times_;  // clock seconds of each step (its SIM_GROUND_TRUTH)
};

// The bridge's cycles, one of them with a long wait for the agents (0.75 s between the
// request at 0.2 s and the commands at 0.95 s), one request read in two parts.
std::vector<FrameSteppingTest::Event> bridgeCycles() {
  using B = FrameSteppingTest::Burst;
  return {{0.05, B::Enter, 0}, {0.10, B::Request, 0},           {0.15, B::Commands, 0.1},
          {0.20, B::Request, 0}, {0.95, B::Commands, 0.2},        {1.00, B::RequestFirstHalf, 0},
          {1.001, B::RequestSecondHalf, 0}, {1.05, B::Commands, 0.3}};
}

TEST_F(FrameSteppingTest, RealTimeStepsOnFramesThreeQuartersOfAPeriodAfterTheLastStepByTheElapsedTime) {
  const CanMotorsNode& node = run(false, bridgeCycles(), 1.3);
  // Frame steps at 0.10 and 0.20 (the requests), 0.95 (the late commands: in real time the
  // world cannot tell them from a request) and 1.05 (0.10 after it; the request at 1.00 was
  // too soon); on the clock at 0.35 ... 0.85 (no frames for 1.5 periods) and 1.2.
  EXPECT_EQ(node.frameSteps(), 4u);
  ASSERT_FALSE(step_times_.empty());
  EXPECT_NEAR(step_times_[0], 0.10, 1e-9);
  EXPECT_NEAR(world_.time(), step_times_.back(), 1e-6) << "real time: the world's time is the clock's";
}

TEST_F(FrameSteppingTest, LockstepStepsOnePeriodPerRequestAfterNewCommandsWhateverTheTime) {
  std::vector<Event> events = bridgeCycles();
  events.push_back({1.95, Burst::Exit, 0});  // the e-stop
  const CanMotorsNode& node = run(true, events, 2.22);
  // Steps on the requests at 0.10 (after the enter frames), 0.20 and 1.00 (once, though read
  // in two parts), never on commands, also not on the late ones, and not on the clock while
  // the motors are in motor mode (0.95 s without a request: a stalled bridge); then, out of
  // motor mode, on the clock: 2.0, 2.1, 2.2.
  EXPECT_EQ(node.frameSteps(), 3u);
  ASSERT_EQ(step_times_.size(), 6u);
  EXPECT_NEAR(step_times_[0], 0.10, 1e-9);
  EXPECT_NEAR(step_times_[1], 0.20, 1e-9);
  EXPECT_NEAR(step_times_[2], 1.00, 1e-9);
  EXPECT_NEAR(step_times_[3], 2.00, 0.051) << "the first clock step after the exit frames";
  EXPECT_NEAR(world_.time(), 0.1 * 6, 1e-9) << "one period per step, not the elapsed time";
  // The world moved with the commands of 0.95 s (target 0.2) in the step at 1.00; those of
  // 1.05 s were never stepped with before the motors went limp.
  EXPECT_NEAR(world_.leg(LegId::L1).angles[0], 0.2, 0.02);
}

}  // namespace
}  // namespace walknet
