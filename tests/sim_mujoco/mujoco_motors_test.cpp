// The physical world's CAN mode (docs/simulator.md, "CAN mode"): MujocoWorld behind
// WorldMotors on fake CAN buses, driven by MIT frames as hw_bridge sends them. What the
// motors get on the wire is what the joints obey at every physics step; the replies carry
// the physics' angle, velocity and the torque it applied.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <string>

#include "walknet/actuator/fake_can_bus.hpp"
#include "walknet/actuator/mit_motor_codec.hpp"
#include "walknet/sim_mujoco/mujoco_motors.hpp"

namespace walknet {
namespace {

constexpr double kG = 9.81;
constexpr double kStep = 0.01;  // the node's step at 100 Hz: ten ticks of the world's 1 ms
// One count of the 12-bit torque field: 36 N m (AK80-9) or 50 N m (AK70-10) over 4095.
constexpr double kTorqueCount = 50.0 / 4095.0;

RobotGeometry robot() { return loadRobotGeometry(std::string(WALKNET_SOURCE_DIR) + "/config/robots/stick_insect.yaml"); }
JointMap shippedMap() { return loadJointMap(std::string(WALKNET_SOURCE_DIR) + "/config/hardware/joint_map.yaml"); }
WorldConfig servoRate() {
  WorldConfig c;
  c.dt = 0.001;  // as sim_mujoco --io can: one tick per physics step
  return c;
}

// The physical world as the 18 motors, a host endpoint per bus to talk to them.
class Rig {
 public:
  Rig() : world_(robot(), servoRate(), withJointMapTorques({}, shippedMap())), motor_world_(world_), map_(shippedMap()) {
    std::map<std::string, CanBus*> motor_side;
    for (const auto& name : map_.buses()) {
      networks_[name] = std::make_unique<FakeCanNetwork>(name);
      motor_side[name] = &networks_[name]->endpoint();
      host_[name] = &networks_[name]->endpoint();
    }
    motors_ = std::make_unique<WorldMotors>(motor_world_, map_, codec_, motor_side);
  }

  // Sends `frame` to the motor of `c`, lets the motors answer, returns the replies.
  std::vector<CanFrame> exchange(const JointConfig& c, const CanFrame& frame) {
    host_.at(c.bus)->send(frame);
    last_[&c] = frame;
    motors_->serviceBuses();
    std::vector<CanFrame> replies;
    host_.at(c.bus)->receive(replies);
    return replies;
  }
  // The joint's state as its motor reports it on a state request (its last frame again),
  // on the joint side.
  JointState request(const JointConfig& c) {
    const auto replies = exchange(c, last_.at(&c));
    EXPECT_EQ(replies.size(), 1u) << c.label();
    const auto r = replies.empty() ? std::nullopt : codec_.decodeReply(replies[0], c.model.ranges);
    EXPECT_TRUE(r.has_value()) << c.label();
    if (!r) return {};
    return {c.jointAngle(r->position), c.jointVelocity(r->velocity), c.jointTorque(r->torque * c.model.reply_torque_scale)};
  }
  // An impedance command of joint-side values, as hw_bridge encodes it.
  CanFrame command(const JointConfig& c, double target, double velocity, double kp, double kd, double torque = 0.0) {
    const MotorCommand m{c.motorPosition(target), c.motorVelocity(velocity), c.motorGain(kp), c.motorGain(kd),
                         c.motorTorque(torque)};
    return codec_.encodeCommand(c.motor_id, m, c.model.ranges).value();
  }
  void enterMotorMode() {
    for (const JointConfig& c : map_.joints) exchange(c, codec_.encodeSpecial(c.motor_id, SpecialCommand::EnterMotorMode));
  }
  // Every joint held where it is with the joint map's gains.
  void holdAll() {
    for (const JointConfig& c : map_.joints) exchange(c, command(c, angle(c), 0.0, c.kp, c.kd));
  }
  void run(double seconds) {
    for (long i = std::lround(seconds / kStep); i > 0; --i) motors_->step(kStep);
  }
  double angle(const JointConfig& c) const { return world_.leg(c.leg).angles[c.joint]; }
  double feetLoad() const {
    double sum = 0;
    for (LegId leg : kAllLegs) sum += world_.leg(leg).load;
    return sum;
  }

  MujocoWorld world_;
  MujocoMotorWorld motor_world_;
  JointMap map_;
  MitMotorCodec codec_;
  std::map<std::string, std::unique_ptr<FakeCanNetwork>> networks_;
  std::map<std::string, CanBus*> host_;
  std::map<const JointConfig*, CanFrame> last_;
  std::unique_ptr<WorldMotors> motors_;
};

TEST(MujocoMotors, TheRobotIsHeldAtItsStartUntilAMotorEntersMotorMode) {
  Rig rig;
  const double height = rig.world_.body().height;
  rig.run(0.5);
  EXPECT_EQ(rig.world_.tick(), 0) << "no physics before a motor is switched on";
  EXPECT_TRUE(rig.motor_world_.held());
  EXPECT_DOUBLE_EQ(rig.world_.body().height, height);
  rig.enterMotorMode();
  rig.run(0.5);
  EXPECT_FALSE(rig.motor_world_.held());
  EXPECT_EQ(rig.world_.tick(), 500) << "0.5 s in ticks of 1 ms";
}

TEST(MujocoMotors, WithoutTorqueTheRobotFallsOntoItsBelly) {
  // Motor mode without a command is no torque (the firmware's zero command): nothing
  // holds the legs, they fold to their joint stops, and the body comes down onto the
  // ground (measured: its origin at 0.072 m after 3 s, from 0.199 m).
  Rig rig;
  rig.enterMotorMode();
  rig.run(3.0);
  EXPECT_TRUE(rig.world_.body().fallen);
  EXPECT_EQ(rig.world_.counters().falls, 1u);
  EXPECT_GT(rig.world_.body().height, 0.05);
  EXPECT_LT(rig.world_.body().height, 0.08);
  for (LegId leg : kAllLegs) EXPECT_EQ(rig.world_.jointTorque(leg), JointAngles::Zero()) << name(leg);
}

TEST(MujocoMotors, HoldingTheMeasuredAnglesWithTheMapsGainsKeepsTheRobotStanding) {
  Rig rig;
  const double start = rig.world_.body().height;
  rig.enterMotorMode();
  rig.holdAll();
  rig.run(2.0);
  // Measured: the body sinks 11 mm (the targets are the settled, already sagging angles,
  // and the legs sag under the load again) and stands.
  EXPECT_NEAR(rig.world_.body().height - start, -0.011, 0.005);
  EXPECT_FALSE(rig.world_.body().fallen);
  EXPECT_EQ(rig.world_.body().legs_in_stance, 6);
  EXPECT_NEAR(rig.feetLoad(), rig.world_.totalMass() * kG, 0.03 * rig.world_.totalMass() * kG);
  EXPECT_NEAR(rig.world_.body().forward_speed, 0.0, 1e-3);
}

TEST(MujocoMotors, RepliesCarryThePhysicsAngleVelocityAndTheTorqueItApplied) {
  Rig rig;
  rig.enterMotorMode();
  rig.holdAll();
  rig.run(1.0);
  for (const JointConfig& c : rig.map_.joints) {
    const JointState s = rig.request(c);
    EXPECT_NEAR(s.angle, rig.angle(c), 5e-4) << c.label();  // 16 bits over 25 rad
    EXPECT_NEAR(s.velocity, rig.world_.jointVelocity(c.leg)[c.joint], 0.02) << c.label();  // 12 bits over 100 rad/s
    EXPECT_NEAR(s.torque, rig.world_.jointTorque(c.leg)[c.joint], kTorqueCount) << c.label();
  }
  // The stance legs carry the weight: the beta motors work against it (4-5 N m measured).
  for (LegId leg : kAllLegs) {
    const double beta = std::abs(rig.world_.jointTorque(leg)[1]);
    EXPECT_GT(beta, 2.0) << name(leg);
    EXPECT_LT(beta, 8.0) << name(leg);
  }
}

TEST(MujocoMotors, ACommandedTargetMovesTheJointAndOutOfMotorModeItHangsUnderGravity) {
  Rig rig;
  rig.enterMotorMode();
  rig.holdAll();
  rig.run(0.5);
  // L1 beta + lifts the front-left foot: p* 0.2 rad above (below its 0.8 rad stop), the
  // map's gains.
  const JointConfig& c = rig.map_.joint(LegId::L1, 1);
  const double lifted = rig.angle(c) + 0.2;
  ASSERT_LT(lifted, 0.75);
  rig.exchange(c, rig.command(c, lifted, 0.0, c.kp, c.kd));
  rig.run(1.0);
  // Measured 8 mrad below p*: the leg's weight against kp 60 N m/rad.
  EXPECT_NEAR(rig.angle(c), lifted - 0.008, 0.004);
  const double foot_up = rig.world_.leg(LegId::L1).foot_world.z();
  EXPECT_FALSE(rig.world_.leg(LegId::L1).ground_contact);
  EXPECT_FALSE(rig.world_.body().fallen);

  // Out of motor mode: no torque, and the leg falls back down.
  rig.exchange(c, rig.codec_.encodeSpecial(c.motor_id, SpecialCommand::ExitMotorMode));
  rig.run(0.5);
  EXPECT_FALSE(rig.motors_->inMotorMode(LegId::L1, 1));
  EXPECT_EQ(rig.world_.jointTorque(LegId::L1)[1], 0.0);
  EXPECT_NEAR(rig.request(c).torque, 0.0, kTorqueCount);
  // It falls until the foot is on the ground again (measured: from 35 mm up to the foot's
  // radius, 0.094 rad below the lifted angle).
  EXPECT_NEAR(lifted - rig.angle(c), 0.094, 0.03);
  EXPECT_GT(foot_up, 0.025);
  EXPECT_NEAR(rig.world_.leg(LegId::L1).foot_world.z(), 0.015, 0.003);
  // Its other joints still hold.
  EXPECT_TRUE(rig.motors_->inMotorMode(LegId::L1, 0));
  EXPECT_GT(std::abs(rig.world_.jointTorque(LegId::L1)[2]), 0.0);
}

TEST(MujocoMotors, TheTorqueIsClampedToTheMotorsRangeAndTheFeedForwardIsApplied) {
  Rig rig;
  rig.enterMotorMode();
  rig.holdAll();
  rig.run(0.5);
  // L1 alpha asked 1 rad ahead at the firmware's largest kp: the AK80-9's 18 N m, no more,
  // as applied and as reported (one tick: the joint has not got there yet).
  const JointConfig& alpha = rig.map_.joint(LegId::L1, 0);
  rig.exchange(alpha, rig.command(alpha, rig.angle(alpha) + 1.0, 0.0, 500.0, 0.0));
  rig.motors_->step(0.001);
  EXPECT_DOUBLE_EQ(rig.world_.jointTorque(LegId::L1)[0], 18.0);
  EXPECT_NEAR(rig.request(alpha).torque, 18.0, kTorqueCount);
  // R2 gamma turns the other way round (direction -1): a joint-side feed-forward of
  // -1.5 N m, no gains, reaches its joint as -1.5 N m.
  const JointConfig& gamma = rig.map_.joint(LegId::R2, 2);
  ASSERT_EQ(gamma.direction, -1.0);
  rig.exchange(gamma, rig.command(gamma, 0.0, 0.0, 0.0, 0.0, -1.5));
  rig.motors_->step(0.001);
  EXPECT_NEAR(rig.world_.jointTorque(LegId::R2)[2], -1.5, kTorqueCount);
  EXPECT_NEAR(rig.request(gamma).torque, -1.5, 2 * kTorqueCount);
}

TEST(MujocoMotors, HostileFramesAndNonFiniteCommandsChangeNothing) {
  // Two robots holding; one also gets malformed variants of a command to every motor, and
  // frames for ids no motor has. After a second they are the same to the last bit.
  Rig plain, attacked;
  for (Rig* rig : {&plain, &attacked}) {
    rig->enterMotorMode();
    rig->holdAll();
  }
  std::size_t sent = 0;
  for (const JointConfig& c : attacked.map_.joints) {
    const CanFrame good = attacked.command(c, attacked.angle(c) + 0.5, 3.0, 500.0, 5.0, 10.0);
    for (CanFrame bad : {good, good, good, good, good}) {
      switch (sent++ % 5) {
        case 0: bad.rtr = true; break;
        case 1: bad.extended = true; break;
        case 2: bad.error = true; break;
        case 3: bad.length = 7; break;
        case 4: bad.length = 255; break;
      }
      attacked.host_.at(c.bus)->send(bad);
    }
    CanFrame stranger = good;
    stranger.id = 0x55;  // no motor's id
    attacked.host_.at(c.bus)->send(stranger);
  }
  attacked.motors_->serviceBuses();
  for (Rig* rig : {&plain, &attacked}) rig->run(1.0);
  EXPECT_EQ(attacked.motors_->counters().commands, plain.motors_->counters().commands);
  EXPECT_EQ(attacked.motors_->counters().replies_sent, plain.motors_->counters().replies_sent) << "none answered";
  EXPECT_EQ(attacked.world_.body().pose.translation, plain.world_.body().pose.translation);
  for (LegId leg : kAllLegs) EXPECT_EQ(attacked.world_.leg(leg).angles, plain.world_.leg(leg).angles) << name(leg);

  // The world's own guard: a command with a NaN or an infinity is no command (no torque),
  // counted, and the state stays finite.
  JointImpedances commands = attacked.motors_->commands();
  commands[0][1]->position = std::numeric_limits<double>::quiet_NaN();
  commands[0][2]->kd = std::numeric_limits<double>::infinity();
  attacked.world_.stepMotors(commands);
  EXPECT_EQ(attacked.world_.counters().non_finite_commands, 2u);
  EXPECT_EQ(attacked.world_.jointTorque(LegId::L1)[1], 0.0);
  EXPECT_EQ(attacked.world_.jointTorque(LegId::L1)[2], 0.0);
  EXPECT_NE(attacked.world_.jointTorque(LegId::L1)[0], 0.0);
  for (LegId leg : kAllLegs) EXPECT_TRUE(attacked.world_.leg(leg).angles.allFinite()) << name(leg);
}

}  // namespace
}  // namespace walknet
