// The bridge core against emulated motors on in-process CAN buses, with a fake clock:
// lifecycle, command integration, watchdog, limits, emergency stop, faults, contact and
// body state. Each cycle of the core seen from the commands: the bridge sends them, the
// motors answer and move, the bridge asks for their state, they answer, it senses. The
// process's cycle around it (BridgeNode) is bridge_node_test's.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <optional>

#include <Eigen/LU>

#include "walknet/actuator/fake_can_bus.hpp"
#include "walknet/actuator/mit_motor_codec.hpp"
#include "walknet/actuator/motor_emulator.hpp"
#include "walknet/hw_bridge/hardware_bridge.hpp"
#include "walknet/kinematics/leg_kinematics.hpp"

namespace walknet {
namespace {

using std::chrono::milliseconds;

JointMap shippedMap() { return loadJointMap(std::string(WALKNET_SOURCE_DIR) + "/config/hardware/joint_map.yaml"); }
RobotGeometry robot() { return loadRobotGeometry(std::string(WALKNET_SOURCE_DIR) + "/config/robots/stick_insect.yaml"); }

int countSpecial(const std::vector<CanFrame>& log, SpecialCommand s) {
  const MitMotorCodec codec;
  int n = 0;
  for (const auto& f : log) n += codec.decodeSpecial(f) == s ? 1 : 0;
  return n;
}

class BridgeTest : public ::testing::Test {
 protected:
  explicit BridgeTest(JointMap map = shippedMap()) : map_(std::move(map)) { build(); }

  void build() {
    std::map<std::string, CanBus*> buses;
    for (const auto& name : map_.buses()) {
      auto& bus = buses_[name];
      bus.network = std::make_unique<FakeCanNetwork>(name);
      bus.host = &bus.network->endpoint();
      bus.motor_side = &bus.network->endpoint();
      bus.motors = std::make_unique<MotorEmulator>(codec_, emulatedMotors(map_, name));
      buses[name] = bus.host;
    }
    bridge_ = std::make_unique<HardwareBridge>(map_, robot(), codec_, buses);
  }

  // The motors answer whatever reached them, then move for `dt`.
  void motorsRespond(double dt) {
    for (auto& [name, bus] : buses_) {
      std::vector<CanFrame> frames;
      bus.motor_side->receive(frames);
      for (const auto& f : frames)
        if (auto reply = bus.motors->handle(f)) bus.motor_side->send(*reply);
      bus.motors->step(dt);
    }
  }

  // One cycle of the core, seen from the commands: those set before the call go out
  // (actuate), the motors answer and move for dt, then the bridge asks for their state
  // (sample), they answer, and it senses: the output holds the state the commands led to
  // and the faults raised on the way.
  CycleOutput cycle(double dt = 0.01) {
    clock_.advance(fromSeconds(dt));
    bridge_->actuate(clock_.now());
    motorsRespond(dt);
    bridge_->sample(clock_.now());
    motorsRespond(0);
    CycleOutput out = bridge_->sense(clock_.now());
    for (auto& f : out.faults) faults_.push_back(f);
    return out;
  }

  void command(LegId leg, std::array<double, 3> v) { bridge_->setLegCommand(leg, {v, 0}, clock_.now()); }
  void commandAll(std::array<double, 3> v = {0, 0, 0}) {
    for (LegId leg : kAllLegs) command(leg, v);
  }

  void activate() {
    ASSERT_TRUE(bridge_->transition(LifecycleTransition::Configure, clock_.now()).ok);
    ASSERT_TRUE(bridge_->transition(LifecycleTransition::Activate, clock_.now()).ok);
    motorsRespond(0.0);
  }

  EmulatedMotorState motorOf(LegId leg, int joint) {
    const JointConfig& c = map_.joint(leg, joint);
    return buses_.at(c.bus).motors->state(c.motor_id);
  }
  std::vector<CanFrame> allTraffic() {
    std::vector<CanFrame> out;
    for (auto& [name, bus] : buses_) out.insert(out.end(), bus.network->log().begin(), bus.network->log().end());
    return out;
  }
  void clearTraffic() {
    for (auto& [name, bus] : buses_) bus.network->clearLog();
  }
  int framesToMotors() {
    int n = 0;
    for (const auto& f : allTraffic()) n += f.id != map_.host_id ? 1 : 0;
    return n;
  }
  const BridgeFault* findFault(int code) const {
    for (const auto& f : faults_)
      if (f.code == code && f.active) return &f;
    return nullptr;
  }

  struct Bus {
    std::unique_ptr<FakeCanNetwork> network;
    FakeCanEndpoint* host = nullptr;
    FakeCanEndpoint* motor_side = nullptr;
    std::unique_ptr<MotorEmulator> motors;
  };
  JointMap map_;
  MitMotorCodec codec_;
  FakeClock clock_;
  std::map<std::string, Bus> buses_;
  std::unique_ptr<HardwareBridge> bridge_;
  std::vector<BridgeFault> faults_;
};

TEST_F(BridgeTest, NothingIsCommandedUntilAnExplicitActivate) {
  commandAll({0.5, 0, 0});
  cycle();
  EXPECT_TRUE(allTraffic().empty()) << "unconfigured";
  ASSERT_TRUE(bridge_->transition(LifecycleTransition::Configure, clock_.now()).ok);
  EXPECT_EQ(bridge_->state(), LifecycleState::Inactive);
  for (int k = 0; k < 10; ++k) {
    commandAll({0.5, 0, 0});
    cycle();
  }
  EXPECT_TRUE(allTraffic().empty()) << "inactive: nothing commanded";
  ASSERT_TRUE(bridge_->transition(LifecycleTransition::Activate, clock_.now()).ok);
  EXPECT_EQ(countSpecial(allTraffic(), SpecialCommand::EnterMotorMode), kJointCount);
  motorsRespond(0);
  for (LegId leg : kAllLegs)
    for (int j = 0; j < 3; ++j) EXPECT_TRUE(motorOf(leg, j).motor_mode);
  clearTraffic();
  commandAll();
  cycle();
  EXPECT_EQ(framesToMotors(), 2 * kJointCount) << "per motor and cycle its command and the request for its state";
}

TEST_F(BridgeTest, LifecycleTransitionsAreCheckedAndDeactivateLeavesMotorMode) {
  EXPECT_FALSE(bridge_->transition(LifecycleTransition::Activate, clock_.now()).ok);
  EXPECT_FALSE(bridge_->transition(LifecycleTransition::Deactivate, clock_.now()).ok);
  activate();
  EXPECT_EQ(bridge_->state(), LifecycleState::Active);
  EXPECT_FALSE(bridge_->transition(LifecycleTransition::Cleanup, clock_.now()).ok) << "cleanup while active";
  clearTraffic();
  ASSERT_TRUE(bridge_->transition(LifecycleTransition::Deactivate, clock_.now()).ok);
  EXPECT_EQ(countSpecial(allTraffic(), SpecialCommand::ExitMotorMode), kJointCount);
  motorsRespond(0);
  for (auto& [name, bus] : buses_) EXPECT_EQ(bus.motors->motorsInMotorMode(), 0);
  clearTraffic();
  cycle();
  EXPECT_TRUE(allTraffic().empty());
  EXPECT_TRUE(bridge_->transition(LifecycleTransition::Cleanup, clock_.now()).ok);
  EXPECT_EQ(bridge_->state(), LifecycleState::Unconfigured);
}

TEST_F(BridgeTest, VelocityCommandsIntegrateIntoATargetTheMotorFollows) {
  activate();
  for (int k = 0; k < 3; ++k) {
    commandAll();
    cycle();
  }
  const double start = bridge_->target(LegId::L1, 0);
  for (int k = 0; k < 20; ++k) {  // 0.5 rad/s for 0.2 s
    commandAll();
    command(LegId::L1, {0.5, 0, 0});
    cycle();
  }
  EXPECT_NEAR(bridge_->target(LegId::L1, 0) - start, 0.1, 1e-9);
  EXPECT_NEAR(bridge_->target(LegId::R1, 0) - start, 0.0, 1e-9);
  for (int k = 0; k < 30; ++k) {
    commandAll();
    cycle();
  }
  const CycleOutput out = cycle();
  EXPECT_NEAR(out.legs[index(LegId::L1)].angle[0], start + 0.1, 0.01);
  EXPECT_TRUE(out.legs[index(LegId::L1)].measured);
  EXPECT_EQ(bridge_->legMode(LegId::L1), LegMode::Commanded);
}

TEST_F(BridgeTest, DirectionAndZeroOffsetMapJointsToMotors) {
  activate();
  for (int k = 0; k < 20; ++k) {
    commandAll();
    command(LegId::R2, {0, 0.5, 0});  // beta of R2 has direction -1 in the shipped map
    cycle();
  }
  for (int k = 0; k < 30; ++k) {
    commandAll();
    cycle();
  }
  EXPECT_LT(motorOf(LegId::R2, 1).position, -0.08) << "joint + is motor - for direction -1";
  EXPECT_GT(cycle().legs[index(LegId::R2)].angle[1], 0.08);
}

TEST_F(BridgeTest, StaleCommandsHoldWithDampingThenGoPassive) {
  activate();
  for (int k = 0; k < 5; ++k) {
    commandAll();
    cycle();
  }
  // L2's agent falls silent; the others keep talking.
  auto others = [&] {
    for (LegId leg : kAllLegs)
      if (leg != LegId::L2) command(leg, {0, 0, 0});
  };
  for (int k = 0; k < 4; ++k) {  // the last L2 command is now 0.05 s old
    others();
    cycle();
  }
  EXPECT_EQ(bridge_->legMode(LegId::L2), LegMode::Commanded) << "exactly command_timeout is not stale yet";
  others();
  cycle();
  EXPECT_EQ(bridge_->legMode(LegId::L2), LegMode::Holding);
  ASSERT_TRUE(findFault(bridge_fault::kCommandStaleHold));
  EXPECT_EQ(findFault(bridge_fault::kCommandStaleHold)->leg, index(LegId::L2));
  others();
  cycle();
  for (int j = 0; j < 3; ++j) {
    EXPECT_TRUE(motorOf(LegId::L2, j).motor_mode);
    EXPECT_EQ(motorOf(LegId::L2, j).command.kp, 0.0) << "hold: no stiffness";
    EXPECT_NEAR(motorOf(LegId::L2, j).command.kd, map_.settings.hold_kd, 5.0 / 4095);
  }
  EXPECT_GT(motorOf(LegId::L1, 0).command.kp, 10.0) << "other legs keep their stiffness";
  while (seconds(clock_.now().time_since_epoch()) < 0.05 + 0.5 + 0.0) {
    others();
    cycle();
  }
  for (int k = 0; k < 3; ++k) {
    others();
    cycle();
  }
  EXPECT_EQ(bridge_->legMode(LegId::L2), LegMode::Passive);
  ASSERT_TRUE(findFault(bridge_fault::kCommandStalePassive));
  for (int j = 0; j < 3; ++j) EXPECT_FALSE(motorOf(LegId::L2, j).motor_mode);
  for (LegId leg : {LegId::L1, LegId::L3, LegId::R1, LegId::R2, LegId::R3})
    EXPECT_TRUE(motorOf(leg, 0).motor_mode) << name(leg);
  // A passive leg stays passive when its agent returns, until an explicit re-activation.
  commandAll();
  cycle();
  EXPECT_EQ(bridge_->legMode(LegId::L2), LegMode::Passive);
  EXPECT_FALSE(motorOf(LegId::L2, 0).motor_mode);
}

TEST_F(BridgeTest, HoldingLegResumesWhenCommandsComeBack) {
  activate();
  commandAll();
  for (int k = 0; k < 8; ++k) cycle();
  EXPECT_EQ(bridge_->legMode(LegId::L1), LegMode::Holding);
  commandAll();
  cycle();
  EXPECT_EQ(bridge_->legMode(LegId::L1), LegMode::Commanded);
  EXPECT_GT(motorOf(LegId::L1, 0).command.kp, 10.0);
}

TEST_F(BridgeTest, VelocityAndJointLimitsClamp) {
  activate();
  commandAll();
  cycle();
  cycle();
  const double start = bridge_->target(LegId::L1, 2);
  commandAll();
  command(LegId::L1, {0, 0, 100.0});  // far beyond max_velocity 6.2
  cycle();
  EXPECT_NEAR(bridge_->target(LegId::L1, 2) - start, 6.2 * 0.01, 1e-9);
  EXPECT_GT(bridge_->counters().clamped_velocities, 0u);
  for (int k = 0; k < 200; ++k) {  // 2 s of protraction at 6.2 rad/s
    commandAll();
    command(LegId::L1, {100.0, 0, -100.0});
    cycle();
  }
  const JointConfig& alpha = map_.joint(LegId::L1, 0);
  const JointConfig& gamma = map_.joint(LegId::L1, 2);
  EXPECT_DOUBLE_EQ(bridge_->target(LegId::L1, 0), alpha.limits.hi);
  EXPECT_DOUBLE_EQ(bridge_->target(LegId::L1, 2), gamma.limits.lo);
  EXPECT_LE(motorOf(LegId::L1, 0).command.position, alpha.motorPosition(alpha.limits.hi) + 25.0 / 65535);
  EXPECT_EQ(motorOf(LegId::L1, 0).command.velocity, uintToFloat(floatToUint(0, alpha.model.ranges.velocity, 12),
                                                                alpha.model.ranges.velocity, 12))
      << "no feed-forward velocity into a limit";
  EXPECT_GT(bridge_->counters().clamped_positions, 0u);
}

TEST_F(BridgeTest, NonFiniteCommandsAreRejected) {
  activate();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(bridge_->setLegCommand(LegId::L1, {{nan, 0, 0}, 0}, clock_.now()));
  EXPECT_FALSE(bridge_->setLegCommand(LegId::L1, {{0, std::numeric_limits<double>::infinity(), 0}, 0}, clock_.now()));
  EXPECT_EQ(bridge_->counters().rejected_commands, 2u);
  commandAll();
  cycle();
  EXPECT_TRUE(std::isfinite(bridge_->target(LegId::L1, 0)));
}

TEST_F(BridgeTest, EmergencyStopLeavesMotorModeOnEveryMotorAtOnce) {
  activate();
  for (int k = 0; k < 3; ++k) {
    commandAll();
    cycle();
  }
  clearTraffic();
  bridge_->emergencyStop(true, "test", clock_.now());
  // Before any further cycle: the exit frames are already on every bus.
  EXPECT_EQ(countSpecial(allTraffic(), SpecialCommand::ExitMotorMode), kJointCount);
  EXPECT_EQ(allTraffic().size(), static_cast<std::size_t>(kJointCount));
  motorsRespond(0);
  for (auto& [name, bus] : buses_) EXPECT_EQ(bus.motors->motorsInMotorMode(), 0) << name;
  EXPECT_EQ(bridge_->state(), LifecycleState::Inactive);
  const auto out = cycle();
  ASSERT_FALSE(out.faults.empty());
  EXPECT_EQ(out.faults[0].code, bridge_fault::kEmergencyStop);
  EXPECT_EQ(out.faults[0].severity, fault_severity::kRobotSafe);
  clearTraffic();
  commandAll();
  cycle();
  EXPECT_TRUE(allTraffic().empty()) << "no commands after an e-stop";
  EXPECT_FALSE(bridge_->transition(LifecycleTransition::Activate, clock_.now()).ok) << "latched";
  bridge_->emergencyStop(false, "test", clock_.now());
  EXPECT_EQ(bridge_->state(), LifecycleState::Inactive) << "a release does not re-enable";
  EXPECT_TRUE(bridge_->transition(LifecycleTransition::Activate, clock_.now()).ok);
}

TEST_F(BridgeTest, AMotorErrorCodeMakesItsLegSafe) {
  activate();
  commandAll();
  cycle();
  buses_.at(map_.joint(LegId::L3, 1).bus).motors->injectFault(map_.joint(LegId::L3, 1).motor_id, EmulatedFault::ErrorCode);
  commandAll();
  cycle();  // the motor answers with the error code
  commandAll();
  cycle();
  const BridgeFault* f = findFault(bridge_fault::kMotorError);
  ASSERT_TRUE(f);
  EXPECT_EQ(f->leg, index(LegId::L3));
  EXPECT_EQ(f->joint, 1);
  EXPECT_EQ(f->severity, fault_severity::kLegSafe);
  EXPECT_NE(f->reason.find("error code 7"), std::string::npos) << f->reason;
  EXPECT_NE(f->reason.find("L3.beta"), std::string::npos) << f->reason;
  EXPECT_EQ(bridge_->legMode(LegId::L3), LegMode::Faulted);
  for (int j = 0; j < 3; ++j) EXPECT_FALSE(motorOf(LegId::L3, j).motor_mode);
  EXPECT_EQ(bridge_->legMode(LegId::R3), LegMode::Commanded) << "R3 shares the bus but is not faulted";
  EXPECT_TRUE(motorOf(LegId::R3, 1).motor_mode);
}

TEST_F(BridgeTest, OverTemperatureIsAFault) {
  activate();
  commandAll();
  cycle();
  buses_.at(map_.joint(LegId::R1, 2).bus).motors->injectFault(map_.joint(LegId::R1, 2).motor_id,
                                                              EmulatedFault::OverTemperature);
  for (int k = 0; k < 2; ++k) {
    commandAll();
    cycle();
  }
  const BridgeFault* f = findFault(bridge_fault::kOverTemperature);
  ASSERT_TRUE(f);
  EXPECT_EQ(f->leg, index(LegId::R1));
  EXPECT_NE(f->reason.find("temperature 120.0"), std::string::npos) << f->reason;
  EXPECT_EQ(bridge_->legMode(LegId::R1), LegMode::Faulted);
}

TEST_F(BridgeTest, AMissingReplyIsAFaultAfterTheReplyTimeout) {
  activate();
  commandAll();
  cycle();
  buses_.at(map_.joint(LegId::L1, 0).bus).motors->injectFault(map_.joint(LegId::L1, 0).motor_id, EmulatedFault::Silent);
  for (int k = 0; k < 5; ++k) {
    commandAll();
    cycle();
  }
  EXPECT_FALSE(findFault(bridge_fault::kMissingReply)) << "silent for 0.05 s = reply_timeout: not yet";
  commandAll();
  cycle();
  commandAll();
  cycle();
  const BridgeFault* f = findFault(bridge_fault::kMissingReply);
  ASSERT_TRUE(f);
  EXPECT_EQ(f->leg, index(LegId::L1));
  EXPECT_EQ(f->joint, 0);
  EXPECT_EQ(bridge_->legMode(LegId::L1), LegMode::Faulted);
}

TEST_F(BridgeTest, ErrorFramesAndBusOffMakeTheLegsOnThatBusSafe) {
  activate();
  commandAll();
  cycle();
  CanFrame err;
  err.error = true;
  err.error_class = can_error::kController;
  buses_.at("can1").network->inject(err);
  commandAll();
  cycle();
  EXPECT_EQ(bridge_->legMode(LegId::L2), LegMode::Faulted);
  EXPECT_EQ(bridge_->legMode(LegId::R2), LegMode::Faulted);
  EXPECT_EQ(bridge_->legMode(LegId::L1), LegMode::Commanded);
  ASSERT_TRUE(findFault(bridge_fault::kCanErrorFrame));
  EXPECT_NE(findFault(bridge_fault::kCanErrorFrame)->reason.find("can1"), std::string::npos);
  err.error_class = can_error::kBusOff;
  buses_.at("can2").network->inject(err);
  commandAll();
  cycle();
  ASSERT_TRUE(findFault(bridge_fault::kBusOff));
  EXPECT_NE(findFault(bridge_fault::kBusOff)->reason.find("bus off"), std::string::npos);
  EXPECT_EQ(bridge_->legMode(LegId::L3), LegMode::Faulted);
  EXPECT_EQ(bridge_->legMode(LegId::R3), LegMode::Faulted);
  EXPECT_EQ(bridge_->legMode(LegId::R1), LegMode::Commanded);
}

TEST_F(BridgeTest, SendFailuresAreCountedAndShowAsMissingReplies) {
  activate();
  commandAll();
  cycle();
  buses_.at("can0").network->setSendFails(true);
  for (int k = 0; k < 8; ++k) {
    commandAll();
    cycle();
  }
  EXPECT_GT(bridge_->counters().send_failures, 0u);
  EXPECT_EQ(bridge_->legMode(LegId::L1), LegMode::Faulted);
  EXPECT_EQ(bridge_->legMode(LegId::L2), LegMode::Commanded);
}

class RobotPolicyBridgeTest : public BridgeTest {
 protected:
  static JointMap robotPolicy() {
    JointMap map = shippedMap();
    map.settings.fault_policy = FaultPolicy::Robot;
    return map;
  }
  RobotPolicyBridgeTest() : BridgeTest(robotPolicy()) {}
};

TEST_F(RobotPolicyBridgeTest, OneMotorFaultMakesTheWholeRobotSafe) {
  activate();
  commandAll();
  cycle();
  buses_.at(map_.joint(LegId::R2, 0).bus).motors->injectFault(map_.joint(LegId::R2, 0).motor_id, EmulatedFault::ErrorCode);
  for (int k = 0; k < 3; ++k) {
    commandAll();
    cycle();
  }
  int robot_faults = 0;
  for (const auto& f : faults_) robot_faults += f.severity == fault_severity::kRobotSafe ? 1 : 0;
  EXPECT_EQ(robot_faults, 1);
  for (LegId leg : kAllLegs) EXPECT_EQ(bridge_->legMode(leg), LegMode::Faulted) << name(leg);
  for (auto& [name, bus] : buses_) EXPECT_EQ(bus.motors->motorsInMotorMode(), 0) << name;
}

// The core's three calls of a cycle (docs/hardware.md, "Lifecycle and the cycle"; the
// order is BridgeNode::cycle's): sample() asks every motor for its state with its last
// frame again, sense() reads the replies, actuate() sends the commands given meanwhile.
// The motors answer between the calls.
class SampledCycleTest : public BridgeTest {
 protected:
  // One cycle of `dt`: sample, the motors answer (without moving), sense, then the legs'
  // commands (set by `answer`), actuate, and the motors answer and move for `dt`.
  CycleOutput sampledCycle(const std::function<void()>& answer, double dt = 0.01) {
    clock_.advance(fromSeconds(dt));
    bridge_->sample(clock_.now());
    sampled_ = allTraffic();
    motorsRespond(0.0);
    bridge_->readReplies(clock_.now());
    outstanding_after_replies_ = bridge_->repliesOutstanding();
    CycleOutput out = bridge_->sense(clock_.now());
    answer();
    clearTraffic();
    bridge_->actuate(clock_.now());
    actuated_ = allTraffic();
    clearTraffic();
    motorsRespond(dt);
    return out;
  }
  static int toMotors(const std::vector<CanFrame>& frames, std::uint32_t host) {
    int n = 0;
    for (const auto& f : frames) n += f.id != host ? 1 : 0;
    return n;
  }
  std::vector<CanFrame> sampled_, actuated_;
  int outstanding_after_replies_ = -1;
};

TEST_F(SampledCycleTest, SampleResendsEachMotorsLastFrameAndSenseReadsTheReplies) {
  activate();
  sampledCycle([&] { commandAll(); });  // the first commands after the enter-motor-mode frames
  clearTraffic();
  std::vector<CanFrame> last_commands;
  sampledCycle([&] { commandAll({0.2, 0, 0}); });
  last_commands = actuated_;
  ASSERT_EQ(toMotors(last_commands, map_.host_id), kJointCount);
  clock_.advance(milliseconds(10));
  clearTraffic();
  bridge_->sample(clock_.now());
  EXPECT_EQ(bridge_->repliesOutstanding(), kJointCount);
  const std::vector<CanFrame> requests = allTraffic();
  ASSERT_EQ(toMotors(requests, map_.host_id), kJointCount) << "one state request per motor";
  // The request is the motor's last frame again: the same command changes nothing.
  std::vector<CanFrame> to_motors;
  for (const auto& f : requests)
    if (f.id != map_.host_id) to_motors.push_back(f);
  for (const auto& f : to_motors)
    EXPECT_NE(std::find(last_commands.begin(), last_commands.end(), f), last_commands.end()) << "id " << f.id;
  motorsRespond(0.0);
  bridge_->readReplies(clock_.now());
  EXPECT_EQ(bridge_->repliesOutstanding(), 0);
  const CycleOutput out = bridge_->sense(clock_.now());
  for (LegId leg : kAllLegs) EXPECT_TRUE(out.legs[index(leg)].measured) << name(leg);
  // Nothing is commanded by sample() or sense(): the motors got the requests only.
  EXPECT_EQ(toMotors(allTraffic(), map_.host_id), kJointCount);
}

TEST_F(SampledCycleTest, ActuateSendsTheAnswerToTheStateJustSensedOneFramePerMotor) {
  activate();
  for (int k = 0; k < 3; ++k) sampledCycle([&] { commandAll(); });
  const double start = motorOf(LegId::L1, 0).position;
  // The command given after sense() goes out in the same cycle's actuate(), not one later.
  sampledCycle([&] {
    commandAll();
    command(LegId::L1, {1.0, 0, 0});
  });
  EXPECT_EQ(outstanding_after_replies_, 0);
  EXPECT_EQ(toMotors(sampled_, map_.host_id), kJointCount);
  EXPECT_EQ(toMotors(actuated_, map_.host_id), kJointCount) << "two frames per motor and cycle: request, command";
  const JointConfig& c = map_.joint(LegId::L1, 0);
  const double moved = c.jointAngle(motorOf(LegId::L1, 0).position) - c.jointAngle(start);
  EXPECT_GT(moved, 0.002) << "the motor moves towards the new target within the cycle";
  EXPECT_NEAR(bridge_->target(LegId::L1, 0) - c.jointAngle(start), 0.01, 2e-3);
  // The next sample reports where the motor went.
  const CycleOutput out = sampledCycle([&] { commandAll(); });
  EXPECT_NEAR(out.legs[index(LegId::L1)].angle[0], c.jointAngle(motorOf(LegId::L1, 0).position), 0.01);
}

// The replies to the last commands wait on the buses until the next sample(); they carry
// the state from before the motors moved and must not count as the answers to its request.
TEST_F(SampledCycleTest, RepliesToTheLastCommandsAreNotTheAnswerToTheRequest) {
  activate();
  for (int k = 0; k < 3; ++k) sampledCycle([&] { commandAll(); });
  const JointConfig& c = map_.joint(LegId::L1, 0);
  sampledCycle([&] {  // the motors reply to these commands, then move for 0.1 s
    commandAll();
    command(LegId::L1, {1.0, 0, 0});
  }, 0.1);
  const double moved_to = c.jointAngle(motorOf(LegId::L1, 0).position);
  clock_.advance(milliseconds(100));
  bridge_->sample(clock_.now());
  bridge_->readReplies(clock_.now());
  EXPECT_EQ(bridge_->repliesOutstanding(), kJointCount) << "the old replies do not answer the request";
  motorsRespond(0.0);
  bridge_->readReplies(clock_.now());
  EXPECT_EQ(bridge_->repliesOutstanding(), 0);
  const CycleOutput out = bridge_->sense(clock_.now());
  EXPECT_NEAR(out.legs[index(LegId::L1)].angle[0], moved_to, 1e-3) << "the state of now, not of the last command";
}

TEST_F(SampledCycleTest, SampleAsksNothingWhileInactiveAndNotTheMotorsOutOfMotorMode) {
  ASSERT_TRUE(bridge_->transition(LifecycleTransition::Configure, clock_.now()).ok);
  bridge_->sample(clock_.now());
  EXPECT_EQ(bridge_->repliesOutstanding(), 0);
  EXPECT_TRUE(allTraffic().empty());
  ASSERT_TRUE(bridge_->transition(LifecycleTransition::Activate, clock_.now()).ok);
  motorsRespond(0.0);
  sampledCycle([&] { commandAll(); });
  bridge_->emergencyStop(true, "test", clock_.now());
  motorsRespond(0.0);
  clearTraffic();
  bridge_->sample(clock_.now());
  EXPECT_EQ(bridge_->repliesOutstanding(), 0);
  EXPECT_TRUE(allTraffic().empty()) << "no request to a motor out of motor mode";
}

TEST_F(SampledCycleTest, CompliantStanceTargetsStartFromTheMeasuredAngle) {
  map_.settings.compliant_stance = true;
  map_.settings.gravity_feed_forward = false;
  build();
  activate();
  for (int k = 0; k < 3; ++k) sampledCycle([&] { commandAll(); });
  const JointConfig& c = map_.joint(LegId::L2, 0);
  const double before = bridge_->target(LegId::L2, 0);
  // The body pushes the stance leg's alpha (the emulator's shaft is moved by 0.05 rad).
  buses_.at(c.bus).motors->setPosition(c.motor_id, c.motorPosition(c.jointAngle(motorOf(LegId::L2, 0).position) + 0.05));
  sampledCycle([&] {
    commandAll();
    bridge_->setLegCommand(LegId::L2, {{0.0, 0, 0}, 0, true}, clock_.now());
  });
  EXPECT_NEAR(bridge_->target(LegId::L2, 0), before + 0.05, 2e-3) << "stance: target = measured angle + v dt";
  // In swing the target is integrated: the measured displacement is not taken over.
  const double swing_before = bridge_->target(LegId::L3, 0);
  const JointConfig& c3 = map_.joint(LegId::L3, 0);
  buses_.at(c3.bus).motors->setPosition(c3.motor_id, c3.motorPosition(c3.jointAngle(motorOf(LegId::L3, 0).position) + 0.05));
  sampledCycle([&] {
    commandAll();
    bridge_->setLegCommand(LegId::L3, {{0.0, 0, 0}, 0, false}, clock_.now());
  });
  EXPECT_NEAR(bridge_->target(LegId::L3, 0), swing_before, 1e-9);
}

// With integrated stance targets (compliant_stance false) a loaded stance joint lags its
// target; the swing that follows starts from the measured angle, not from the lagging target.
TEST_F(SampledCycleTest, ASwingStartsItsTargetsFromTheMeasuredAngles) {
  map_.settings.compliant_stance = false;
  map_.settings.gravity_feed_forward = false;  // the targets alone
  build();
  activate();
  const JointConfig& c = map_.joint(LegId::L2, 1);
  const auto stance = [&] { bridge_->setLegCommand(LegId::L2, {{0.0, 0, 0}, 0, true}, clock_.now()); };
  for (int k = 0; k < 3; ++k) sampledCycle([&] { commandAll(); stance(); });
  const double held = bridge_->target(LegId::L2, 1);
  // The load bends the stance leg's beta by 0.1 rad away from its target.
  buses_.at(c.bus).motors->setPosition(c.motor_id, c.motorPosition(c.jointAngle(motorOf(LegId::L2, 1).position) + 0.1));
  sampledCycle([&] { commandAll(); stance(); });
  EXPECT_NEAR(bridge_->target(LegId::L2, 1), held, 1e-9) << "in stance the target is integrated, not the angle";
  const double v = 1.0, dt = 0.01;  // sampledCycle's period
  const CycleOutput out = sampledCycle([&] {
    commandAll();
    bridge_->setLegCommand(LegId::L2, {{0.0, v, 0}, 0, false}, clock_.now());
  });
  const double measured = out.legs[std::size_t(index(LegId::L2))].angle[1];
  EXPECT_GT(measured - held, 0.05) << "the joint still stands away from the held target";
  EXPECT_NEAR(bridge_->target(LegId::L2, 1), measured + v * dt, 2e-3) << "the swing starts from the measured angle";
}

// gravity_feed_forward: the stance legs' commands carry the torques that hold the body's
// weight on their feet, balanced about the centre of mass; swinging legs' carry none.
TEST_F(SampledCycleTest, TheGravityFeedForwardCarriesTheWeightOnTheStanceFeet) {
  map_.settings.compliant_stance = false;
  map_.settings.gravity_feed_forward = true;
  build();
  activate();
  const RobotGeometry geometry = robot();
  const auto four_stand = [&] {
    for (LegId leg : kAllLegs) {
      const bool stance = leg == LegId::L1 || leg == LegId::R2 || leg == LegId::L3 || leg == LegId::R1;
      bridge_->setLegCommand(leg, {{0.0, 0, 0}, 0, stance}, clock_.now());
    }
  };
  for (int k = 0; k < 3; ++k) sampledCycle(four_stand);
  // The next cycle's commands, decoded per bus.
  clock_.advance(milliseconds(10));
  bridge_->sample(clock_.now());
  motorsRespond(0.0);
  bridge_->readReplies(clock_.now());
  bridge_->sense(clock_.now());
  four_stand();
  clearTraffic();
  bridge_->actuate(clock_.now());
  double weight = 0.0;
  Eigen::Vector2d moment = Eigen::Vector2d::Zero();
  for (LegId leg : kAllLegs) {
    Eigen::Vector3d tau, q;
    for (int j = 0; j < kJointsPerLeg; ++j) {
      const JointConfig& c = map_.joint(leg, j);
      std::optional<MotorCommand> command;
      for (const CanFrame& f : buses_.at(c.bus).network->log())
        if (f.id == std::uint32_t(c.motor_id)) command = codec_.decodeCommand(f, c.model.ranges);
      ASSERT_TRUE(command.has_value()) << name(leg) << " " << j;
      tau[j] = c.jointTorque(command->torque);
      q[j] = c.jointAngle(motorOf(leg, j).position);
    }
    const LegKinematics kin(geometry.leg(leg));
    if (leg == LegId::L2 || leg == LegId::R3) {
      EXPECT_NEAR(tau.norm(), 0.0, 0.02) << name(leg) << " swings: no feed-forward";
      continue;
    }
    // The foot force the torques hold: J^T f = -tau.
    const Eigen::Vector3d f = -kin.jacobian(q).transpose().partialPivLu().solve(tau);
    EXPECT_NEAR(f.x(), 0.0, 0.3) << name(leg);
    EXPECT_NEAR(f.y(), 0.0, 0.3) << name(leg);
    EXPECT_GT(f.z(), 5.0) << name(leg);
    weight += f.z();
    moment += f.z() * (kin.footPosition(q).head<2>() - geometry.body.centre_of_mass.head<2>());
  }
  EXPECT_NEAR(weight, geometry.body.mass * 9.81, 0.5);
  EXPECT_NEAR(moment.norm(), 0.0, 0.2);
}

TEST(BridgeConstruction, AMissingBusIsNamed) {
  const JointMap map = shippedMap();
  FakeCanNetwork net("can0");
  MitMotorCodec codec;
  try {
    HardwareBridge bridge(map, robot(), codec, {{"can0", &net.endpoint()}});
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("can1"), std::string::npos) << e.what();
  }
}

// Replies with chosen torques, straight from the test, for the load estimate.
TEST(BridgeSensors, FootLoadFromJointTorquesGivesGroundContactAndTheBodyState) {
  const JointMap map = shippedMap();
  const RobotGeometry geometry = robot();
  MitMotorCodec codec;
  std::map<std::string, std::unique_ptr<FakeCanNetwork>> nets;
  std::map<std::string, CanBus*> buses;
  std::map<std::string, FakeCanEndpoint*> motor_side;
  for (const auto& name : map.buses()) {
    nets[name] = std::make_unique<FakeCanNetwork>(name);
    buses[name] = &nets[name]->endpoint();
    motor_side[name] = &nets[name]->endpoint();
  }
  HardwareBridge bridge(map, geometry, codec, buses);
  FakeClock clock;
  ASSERT_TRUE(bridge.transition(LifecycleTransition::Configure, clock.now()).ok);
  // At all angles 0 the stick insect stands with its feet 0.30 m below the insertions.
  // Every leg but R3 carries 40 N; torques as a static leg would need: tau = -J^T f.
  const Eigen::Vector3d force(0, 0, 40.0);
  for (LegId leg : kAllLegs) {
    const Eigen::Vector3d tau = leg == LegId::R3 ? Eigen::Vector3d::Zero()
                                                 : Eigen::Vector3d(-LegKinematics(geometry.leg(leg)).jacobian(JointAngles::Zero()).transpose() * force);
    for (int j = 0; j < 3; ++j) {
      const JointConfig& c = map.joint(leg, j);
      MotorReply r;
      r.motor_id = c.motor_id;
      r.position = c.motorPosition(0.0);
      r.torque = c.motorTorque(tau[j]);
      r.temperature = 30;
      r.error_code = 0;
      motor_side[c.bus]->send(codec.encodeReply(r, c.model.ranges, true));
    }
  }
  clock.advance(milliseconds(10));
  const CycleOutput out = bridge.sense(clock.now());
  for (LegId leg : kAllLegs) {
    const auto& s = out.legs[index(leg)];
    ASSERT_TRUE(s.measured) << name(leg);
    if (leg == LegId::R3) {
      EXPECT_NEAR(s.load, 0.0, 0.5);
      EXPECT_FALSE(s.ground_contact);
    } else {
      EXPECT_NEAR(s.load, 40.0, 1.0) << name(leg);
      EXPECT_TRUE(s.ground_contact) << name(leg);
    }
  }
  EXPECT_TRUE(out.body.determined);
  EXPECT_EQ(out.body.feet_in_contact, 5);
  EXPECT_NEAR(out.body.height, 0.30, 1e-3);
  EXPECT_TRUE(out.body.supported);
}

}  // namespace
}  // namespace walknet
