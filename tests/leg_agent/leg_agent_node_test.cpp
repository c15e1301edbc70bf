// LegAgentNode on one memq:// bus with a fake clock: the tick rule (sensors of k,
// neighbours of k-1), silent neighbours, re-sent ticks, skipped ticks, bad messages.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "walknet/leg_agent/leg_agent_node.hpp"
#include "walknet/message_bus/lcm_bus.hpp"
#include "walknet/message_bus/process_status.hpp"

namespace walknet {
namespace {

using std::chrono::milliseconds;
const std::string kConfig = std::string(WALKNET_SOURCE_DIR) + "/config/";

class LegAgentNodeTest : public ::testing::Test {
 protected:
  LegAgentNodeTest()
      : robot_(loadRobotGeometry(kConfig + "robots/stick_insect.yaml")),
        params_(loadControllerParameters(kConfig + "controller.yaml")),
        node_(bus_, clock_, channels_, LegController(robot_.leg(LegId::L2), params_, std::nullopt), params_.timing) {
    commands_sub_ = bus_.subscribe<leg_command_t>(channels_.legCommand(LegId::L2),
                                                  [this](const leg_command_t& c) { commands_.push_back(c); });
  }
  void deliver() {
    bus_.handle(milliseconds(5));
    node_.poll();
  }
  void sendWorld(int64_t tick, double alpha = 0.0, bool lockstep = true) {
    body_state_t b{};
    b.lockstep = lockstep;
    b.tick = tick;
    b.utime = tick * 10000;
    bus_.publish(channels_.bodyState(), b);
    leg_sensor_t s{};
    s.tick = tick;
    s.utime = tick * 10000;
    s.leg = static_cast<int8_t>(index(LegId::L2));
    s.angle[0] = alpha;
    s.angle[1] = 0.39;
    s.angle[2] = -0.48;
    s.ground_contact = true;
    bus_.publish(channels_.legSensor(LegId::L2), s);
  }
  // on_ground: with ground contact, its foot 0.24 m beside its insertion on flat ground.
  void sendNeighbour(LegId leg, int64_t tick, bool on_ground = false) {
    leg_coordination_t c{};
    c.tick = tick;
    c.leg = static_cast<int8_t>(index(leg));
    c.state = 0;
    c.step_position = 0.5;
    c.ground_contact = on_ground;
    const Eigen::Vector3d& insertion = robot_.leg(leg).insertion;
    c.foot[0] = insertion.x();
    c.foot[1] = insertion.y() + (insertion.y() > 0 ? 0.24 : -0.24);
    c.foot[2] = -params_.step.body_height;
    bus_.publish(channels_.legCoordination(leg), c);
  }
  void sendSupervisor(int64_t tick) {
    supervisor_command_t c{};
    c.tick = tick;
    c.walking_on = true;
    c.v_ref = 0.15;
    bus_.publish(channels_.supervisorCommand(), c);
  }
  // The neighbours announce themselves (status "ready") and the supervisor speaks.
  void neighboursAndSupervisorAt(int64_t tick) {
    ProcessStatus ready;
    ready.state = StatusState::Ready;
    for (LegId leg : {LegId::L1, LegId::L3, LegId::R2})
      publishProcessStatus(bus_, channels_, "leg_agent_" + std::string(name(leg)), ready, 0);
    sendSupervisor(tick);
  }

  LcmBus bus_{"memq://"};
  FakeClock clock_;
  Channels channels_{"NODE_"};
  RobotGeometry robot_;
  ControllerParameters params_;
  LegAgentNode node_;
  std::vector<leg_command_t> commands_;
  Subscription commands_sub_;
};

TEST_F(LegAgentNodeTest, TickKWaitsForTheNeighboursTickKMinus1WhateverTheArrivalOrder) {
  neighboursAndSupervisorAt(-1);
  sendWorld(0);
  deliver();
  ASSERT_EQ(commands_.size(), 1u) << "tick 0 needs nothing from anybody";
  EXPECT_EQ(commands_[0].tick, 0);
  sendWorld(1);  // the world's tick 1 arrives before the neighbours' tick 0
  deliver();
  EXPECT_EQ(commands_.size(), 1u) << "must wait for the live neighbours' tick 0";
  sendNeighbour(LegId::L1, 0);
  sendNeighbour(LegId::L3, 0);
  sendSupervisor(0);
  deliver();
  EXPECT_EQ(commands_.size(), 1u) << "R2 is still missing";
  sendNeighbour(LegId::R2, 0);
  deliver();
  ASSERT_EQ(commands_.size(), 2u);
  EXPECT_EQ(commands_[1].tick, 1);
}

// The feet of all the other legs are the height calibration's reference (the plane they
// stand on), so until the leg is calibrated it waits for every leg that announced itself,
// as for a neighbour; from then on for its neighbours only.
TEST_F(LegAgentNodeTest, UntilTheLegIsCalibratedItWaitsForEveryOtherLegAndThenForItsNeighbours) {
  ProcessStatus ready;
  ready.state = StatusState::Ready;
  for (LegId leg : kAllLegs)
    if (leg != LegId::L2) publishProcessStatus(bus_, channels_, "leg_agent_" + std::string(name(leg)), ready, 0);
  sendSupervisor(-1);
  sendWorld(0);
  deliver();
  ASSERT_EQ(commands_.size(), 1u);
  sendWorld(1);
  for (LegId leg : {LegId::L1, LegId::L3, LegId::R2}) sendNeighbour(leg, 0, true);
  sendSupervisor(0);
  deliver();
  EXPECT_EQ(commands_.size(), 1u) << "R1 and R3 have not sent tick 0";
  sendNeighbour(LegId::R1, 0, true);
  deliver();
  EXPECT_EQ(commands_.size(), 1u) << "R3 has not sent tick 0";
  sendNeighbour(LegId::R3, 0, true);
  deliver();
  ASSERT_EQ(commands_.size(), 2u) << "all five feet heard: calibrated at tick 1";
  sendWorld(2);
  for (LegId leg : {LegId::L1, LegId::L3, LegId::R2}) sendNeighbour(leg, 1, true);
  sendSupervisor(1);
  deliver();
  ASSERT_EQ(commands_.size(), 3u) << "calibrated: R1 and R3 are not waited for";
  EXPECT_EQ(commands_[2].tick, 2);
}

TEST_F(LegAgentNodeTest, InARealTimeWorldALostBodyStateIsNotWaitedFor) {
  neighboursAndSupervisorAt(-1);
  sendWorld(0, 0.0, false);
  deliver();
  neighboursAndSupervisorAt(0);
  for (LegId leg : {LegId::L1, LegId::L3, LegId::R2}) sendNeighbour(leg, 0);
  leg_sensor_t s{};  // tick 1: the sensors arrive, the body state was lost
  s.tick = 1;
  s.utime = 10000;
  s.leg = static_cast<int8_t>(index(LegId::L2));
  s.angle[1] = 0.39;
  s.angle[2] = -0.48;
  s.ground_contact = true;
  bus_.publish(channels_.legSensor(LegId::L2), s);
  deliver();
  ASSERT_EQ(commands_.size(), 2u) << "the world steps on regardless; the newest body state will do";
  EXPECT_EQ(commands_[1].tick, 1);
}

TEST_F(LegAgentNodeTest, InALockstepWorldTheBodyStateOfTheTickIsWaitedFor) {
  neighboursAndSupervisorAt(-1);
  sendWorld(0);
  deliver();
  neighboursAndSupervisorAt(0);
  for (LegId leg : {LegId::L1, LegId::L3, LegId::R2}) sendNeighbour(leg, 0);
  leg_sensor_t s{};
  s.tick = 1;
  s.utime = 10000;
  s.leg = static_cast<int8_t>(index(LegId::L2));
  s.ground_contact = true;
  bus_.publish(channels_.legSensor(LegId::L2), s);
  deliver();
  EXPECT_EQ(commands_.size(), 1u) << "lockstep: tick 1 needs the body state of tick 1";
}

TEST_F(LegAgentNodeTest, ASilentNeighbourIsNotWaitedFor) {
  neighboursAndSupervisorAt(-1);
  sendWorld(0);
  deliver();
  clock_.advance(std::chrono::seconds(1));  // longer than neighbour_timeout: all silent now
  sendSupervisor(0);
  sendWorld(1);
  deliver();
  ASSERT_EQ(commands_.size(), 2u);
  EXPECT_EQ(commands_[1].tick, 1);
}

// alpha -0.4 puts L2's foot about 1.7 cm behind its PEP, short of its posterior limit: a leg
// free to lift does.
constexpr double kBehindThePep = -0.4;

TEST_F(LegAgentNodeTest, ALegBehindItsPepLiftsBesideNeighboursThatNeverSpoke) {
  sendSupervisor(-1);
  sendWorld(0, kBehindThePep);
  deliver();
  ASSERT_EQ(commands_.size(), 1u);
  EXPECT_EQ(commands_[0].state, static_cast<int8_t>(LegState::Swing)) << "no neighbour: nothing inhibits it";
}

TEST_F(LegAgentNodeTest, ANeighbourThatFellSilentKeepsTheLegOnTheGroundAsASwingingOneWould) {
  neighboursAndSupervisorAt(-1);
  sendWorld(0);
  deliver();
  for (LegId leg : {LegId::L1, LegId::L3, LegId::R2}) sendNeighbour(leg, 0);  // they walked ...
  deliver();
  clock_.advance(std::chrono::seconds(1));  // ... and fell silent (longer than neighbour_timeout)
  sendSupervisor(0);
  sendWorld(1, kBehindThePep);
  deliver();
  ASSERT_EQ(commands_.size(), 2u);
  EXPECT_EQ(commands_[1].state, static_cast<int8_t>(LegState::Stance))
      << "a silent neighbour's foot may be in the air: lifting beside it took away the support";
}

TEST_F(LegAgentNodeTest, ANeighbourOnlyAnnouncedThatFallsQuietDoesNotInhibit) {
  // Announced (status) but never ticked: its leg has not moved. Status comes about once per
  // neighbour_timeout, so counting it would make the first ticks depend on wall-clock time.
  neighboursAndSupervisorAt(-1);
  deliver();
  clock_.advance(std::chrono::seconds(1));
  sendSupervisor(-1);
  sendWorld(0, kBehindThePep);
  deliver();
  ASSERT_EQ(commands_.size(), 1u);
  EXPECT_EQ(commands_[0].state, static_cast<int8_t>(LegState::Swing));
}

TEST_F(LegAgentNodeTest, AReSentTickGetsTheSameAnswer) {
  neighboursAndSupervisorAt(-1);
  sendWorld(0, 0.05);
  deliver();
  sendWorld(0, 0.05);
  deliver();
  ASSERT_EQ(commands_.size(), 2u);
  EXPECT_EQ(commands_[0].tick, commands_[1].tick);
  for (int j = 0; j < 3; ++j) EXPECT_EQ(commands_[0].velocity[j], commands_[1].velocity[j]);
  EXPECT_EQ(node_.ticksComputed(), 1);
}

TEST_F(LegAgentNodeTest, AfterASkippedTickItDoesNotWaitForNeighboursWhoSkippedItToo) {
  neighboursAndSupervisorAt(-1);
  sendWorld(0);
  deliver();
  sendWorld(2);  // a real-time world moved on: tick 1 never reached this agent
  deliver();
  ASSERT_EQ(commands_.size(), 2u) << "waiting for tick 1 of the others would stall everyone";
  EXPECT_EQ(commands_[1].tick, 2);
}

TEST_F(LegAgentNodeTest, InputsThatNeverCompleteAreGivenUpAfterTheInputTimeout) {
  neighboursAndSupervisorAt(-1);
  sendWorld(0);
  deliver();
  sendWorld(1);  // neighbours alive but their tick 0 never comes
  deliver();
  EXPECT_EQ(commands_.size(), 1u);
  clock_.advance(fromSeconds(params_.timing.input_timeout));
  node_.poll();
  deliver();
  ASSERT_EQ(commands_.size(), 2u);
  EXPECT_EQ(commands_[1].tick, 1);
}

TEST_F(LegAgentNodeTest, NonFiniteSensorsAreCountedAndDropped) {
  neighboursAndSupervisorAt(-1);
  leg_sensor_t s{};
  s.leg = static_cast<int8_t>(index(LegId::L2));
  s.angle[1] = std::nan("");
  bus_.publish(channels_.legSensor(LegId::L2), s);
  deliver();
  EXPECT_TRUE(commands_.empty());
  EXPECT_EQ(node_.dropped(), 1u);
  s.angle[1] = 0.0;
  s.load = std::numeric_limits<double>::infinity();  // the height controller reads it
  bus_.publish(channels_.legSensor(LegId::L2), s);
  deliver();
  EXPECT_TRUE(commands_.empty());
  EXPECT_EQ(node_.dropped(), 2u);
}

TEST_F(LegAgentNodeTest, WithoutASupervisorTheLegStands) {
  sendWorld(0);
  deliver();
  ASSERT_EQ(commands_.size(), 1u);
  EXPECT_EQ(commands_[0].state, static_cast<int8_t>(LegState::Standing));
  EXPECT_EQ(commands_[0].velocity[0], 0.0);
}

}  // namespace
}  // namespace walknet
