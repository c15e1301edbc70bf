// SelectorNet, SwingNet, StanceNet and SpeedControl on their own, with the shipped parameters.
#include <gtest/gtest.h>

#include <cmath>

#include "walknet/leg_agent/leg_controller.hpp"
#include "walknet/leg_agent/selector_net.hpp"
#include "walknet/leg_agent/speed_control.hpp"
#include "walknet/leg_agent/stance_net.hpp"
#include "walknet/leg_agent/swing_net.hpp"
#include "walknet/leg_agent/target_net.hpp"

namespace walknet {
namespace {

// The foot lowering a straight leg gets (LegController::footLowering): beta down alone.
const JointAngles kBetaDown(0.0, -1.0, 0.0);

const ControllerParameters& params() {
  static const ControllerParameters p = loadControllerParameters(std::string(WALKNET_SOURCE_DIR) + "/config/controller.yaml");
  return p;
}

TEST(SelectorNet, SwingsAtThePepHoldsThroughTheStarterAndStancesAtGroundContact) {
  SelectorNet s(0.2);
  s.reset(true);
  s.update(false, true, 0.01);
  EXPECT_FALSE(s.swinging());
  s.update(true, true, 0.01);  // foot reached the PEP, still on the ground
  EXPECT_TRUE(s.swinging());
  for (int i = 0; i < 15; ++i) s.update(false, true, 0.01);  // within the swing starter
  EXPECT_TRUE(s.swinging()) << "ground contact during the swing starter must not end the swing";
  for (int i = 0; i < 20; ++i) s.update(false, false, 0.01);  // in the air: held by self-excitation
  EXPECT_TRUE(s.swinging());
  s.update(false, true, 0.01);  // touch-down
  EXPECT_FALSE(s.swinging());
  EXPECT_DOUBLE_EQ(s.ps(), 1.0);
  for (int i = 0; i < 50; ++i) s.update(false, true, 0.01);
  EXPECT_FALSE(s.swinging()) << "stance is held until the next PEP";
}

TEST(SwingNet, MovesTowardsTheTargetLiftingFirst) {
  SwingNet net(params().swing);
  const JointAngles pep(-0.3, 0.3, -0.5), aep(0.3, 0.3, -0.5);
  const JointAngles early = net.velocity(pep, aep, {}, 0.0, SwingNet::arrived(pep, aep));
  EXPECT_NEAR(early[0], 0.0, 1e-12) << "no protraction before the foot is lifted";
  EXPECT_GT(early[1], 0.0) << "beta lifts at the start";
  const JointAngles later = net.velocity(pep, aep, {}, 0.2, SwingNet::arrived(pep, aep));
  EXPECT_GT(later[0], 0.0);
  for (int j = 0; j < 3; ++j) EXPECT_LE(std::abs(later[j]), params().swing.max_joint_speed);
  // The avoidance reflex: r1 lifts the femur and extends the tibia relative to the free
  // swing, and does not protract.
  const JointAngles blocked = net.velocity(pep, aep, {1, 0, 0, 0}, 0.2, SwingNet::arrived(pep, aep));
  EXPECT_LE(blocked[0], later[0]);
  EXPECT_GT(blocked[1], later[1]);
  EXPECT_GT(blocked[2], later[2]);
}

TEST(SwingNet, DisturbedSwingsReturnToTheTarget) {
  // The vector-field attractor of Fig. 5: integrate from several disturbed starts (the
  // field alone, without the search at its end).
  SwingParameters field = params().swing;
  field.search_velocity = 0.0;
  SwingNet net(field);
  const JointAngles target(0.3, 0.35, -0.45);
  for (const JointAngles& start : {JointAngles(-0.3, 0.3, -0.5), JointAngles(0.0, 0.8, -0.2), JointAngles(0.1, 0.0, -0.9)}) {
    JointAngles q = start;
    for (int i = 0; i < 300; ++i) q += 0.01 * net.velocity(q, target, {}, 0.01 * i, SwingNet::arrived(q, target));
    EXPECT_NEAR(q[0], target[0], 0.01);
    EXPECT_NEAR(q[1], target[1] + params().swing.beta_target_offset, 0.02) << "ends below the target: seeks the ground";
  }
}

// A swing that has arrived without touching the ground (it is lower than the leg expected)
// goes on lowering the foot; one still on its way is the field's.
TEST(SwingNet, ASwingThatArrivesWithoutGroundContactSearchesDown) {
  ASSERT_GT(params().swing.search_velocity, 0.0);
  SwingNet net(params().swing);
  const JointAngles target(0.3, 0.35, -0.45);
  JointAngles q = target;
  q[1] = target[1] + params().swing.beta_target_offset;  // where the field alone would stop
  EXPECT_DOUBLE_EQ(net.velocity(q, target, {}, 1.0, SwingNet::arrived(q, target))[1], -params().swing.search_velocity);
  for (int i = 0; i < 50; ++i) q += 0.01 * net.velocity(q, target, {}, 1.0 + 0.01 * i, SwingNet::arrived(q, target));
  EXPECT_LT(q[1], target[1] + params().swing.beta_target_offset - 0.4) << "half a second of search";
  JointAngles far = target;
  far[0] -= 0.5;
  EXPECT_GT(net.velocity(far, target, {}, 1.0, SwingNet::arrived(far, target))[1], 0.0) << "far from the target the field still lifts";
}

TEST(StanceNet, WalkingOnRetractsAndATugNeverDrivesTheLegBackwards) {
  StanceNet net(LegId::L2, params().stance, 0.2);
  const SupervisorReference walk{true, 0.2, 0.0};
  LegSensors s;
  s.ground_contact = true;
  s.velocity = JointAngles(0.4, 0.0, 0.0);  // the body was pulled back: the leg protracted passively
  const JointAngles w = net.velocity(s, 0.2, BodyMotion{-0.05, 0}, walk, false, 2.0, kBetaDown);
  EXPECT_LE(w[0], -params().stance.walking_on_velocity);
  s.velocity = JointAngles(-0.5, 0, 0);  // normal retraction is fed back, times the speed factor
  EXPECT_DOUBLE_EQ(net.velocity(s, 0.2, BodyMotion{0.1, 0}, walk, false, 1.5, kBetaDown)[0], -0.75);
  EXPECT_DOUBLE_EQ(net.velocity(s, 0.2, BodyMotion{0.1, 0}, walk, true, 1.5, kBetaDown)[0], -params().stance.walking_on_velocity)
      << "the swing's last velocity is not fed back";
  // Standing: alpha holds.
  EXPECT_DOUBLE_EQ(net.velocity(s, 0.2, BodyMotion{}, SupervisorReference{}, false, 1.5, kBetaDown)[0], 0.0);
}

// Off the ground a joint measures its own command: fed back times a speed factor above 1,
// a free leg would speed up every tick until the joint-speed limit.
TEST(StanceNet, NoPositiveFeedbackWithoutGroundContact) {
  StanceNet net(LegId::L2, params().stance, 0.2);
  const SupervisorReference walk{true, 0.2, 0.0};
  LegSensors s;
  s.ground_contact = false;
  s.velocity = JointAngles(-0.5, 0.0, 0.3);
  JointAngles w = net.velocity(s, 0.2, BodyMotion{0.1, 0}, walk, false, 2.0, kBetaDown);
  EXPECT_DOUBLE_EQ(w[0], -params().stance.walking_on_velocity);
  EXPECT_DOUBLE_EQ(w[2], 0.0);
  for (int tick = 0; tick < 50; ++tick) {  // the free joint moves as commanded
    s.velocity = w;
    w = net.velocity(s, 0.2, BodyMotion{0.1, 0}, walk, false, 2.0, kBetaDown);
  }
  EXPECT_DOUBLE_EQ(w[0], -params().stance.walking_on_velocity) << "no run-away";
}

TEST(SpeedControl, AmplifiesWhenTheGroundUnderTheFootIsSlowAndDampsWhenFast) {
  SpeedControl slow(params().stance), fast(params().stance);
  EXPECT_GT(slow.factor(0.2, 0.1, 0.01), 1.0);
  EXPECT_LT(fast.factor(0.2, 0.3, 0.01), 1.0);
  SpeedControl saturated(params().stance);
  EXPECT_DOUBLE_EQ(saturated.factor(0.2, 0.0, 1000.0), params().stance.speed_factor_max);
  EXPECT_DOUBLE_EQ(saturated.factor(0.2, 2.0, 1000.0), params().stance.speed_factor_min);
  saturated.reset();
  EXPECT_DOUBLE_EQ(saturated.integral(), 0.0);
  SpeedControl learnt(params().stance);
  learnt.factor(0.2, 0.1, 0.01);
  const double before = learnt.integral();
  EXPECT_DOUBLE_EQ(learnt.factor(0.2, std::nan(""), 0.01), 1.0);
  EXPECT_DOUBLE_EQ(learnt.integral(), before) << "a non-finite speed is not learnt";
}

// In a curve an inner leg's stance is scaled so that it would keep the outer legs' step
// period: the ratio of the speeds the reference asks under the two feet, by the share.
TEST(CurveStanceScale, ShortensOnlyTheInnerLegsStanceByTheShareOfTheSpeedRatio) {
  const double y = 0.3;  // a left foot, 0.3 m from the body's axis
  EXPECT_DOUBLE_EQ(curveStanceScale(0.1, 0.0, y, 0.5), 1.0) << "straight";
  EXPECT_DOUBLE_EQ(curveStanceScale(0.1, -0.2, y, 0.5), 1.0) << "outer leg of a right turn";
  // Left turn: under this foot 0.1 - 0.2 * 0.3 = 0.04 m/s, under the outer feet 0.16.
  EXPECT_NEAR(curveStanceScale(0.1, 0.2, y, 0.5), 1.0 - 0.5 * (1.0 - 0.04 / 0.16), 1e-12);
  EXPECT_NEAR(curveStanceScale(0.1, 0.2, y, 1.0), 0.25, 1e-12);
  EXPECT_DOUBLE_EQ(curveStanceScale(0.1, 0.2, y, 0.0), 1.0) << "share 0: off";
  EXPECT_DOUBLE_EQ(curveStanceScale(0.0, 0.0, y, 0.5), 1.0) << "standing";
  EXPECT_NEAR(curveStanceScale(0.05, 0.5, y, 0.5), 0.5, 1e-12) << "the ground under the foot moves back: ratio 0";
}

// The loop the speed factor closes, reduced to one line: each tick the positive feedback
// carries the speed on times the factor, and loses a fixed share of it (a leg touching down
// from rest, the fit of legs that disagree). The integral part makes the loss good: the
// speed settles at the reference, not below it, and it settles without the tick-to-tick
// oscillation a high proportional gain gives at high speed.
TEST(SpeedControl, TheIntegralRemovesASteadyLossAndTheLoopSettlesAtEverySpeed) {
  for (double v_ref : {0.05, 0.2, 0.5}) {
    SpeedControl control(params().stance);
    const double loss = 0.03;  // per tick
    double v = 0.5 * v_ref, low = 1e9, high = 0;
    for (int tick = 0; tick < 2000; ++tick) {
      v *= control.factor(v_ref, v, 0.01) * (1.0 - loss);
      if (tick >= 1900) low = std::min(low, v), high = std::max(high, v);
    }
    EXPECT_NEAR(v, v_ref, 0.01 * v_ref) << "v_ref " << v_ref;
    EXPECT_LT(high - low, 0.01 * v_ref) << "still oscillating at v_ref " << v_ref;
  }
}

TEST(SpeedControl, InACurveTheOuterFootIsDrivenFasterThanTheInner) {
  // Turning left (yaw_rate_ref > 0) while the body still goes straight at v_ref.
  const double v_ref = 0.2, yaw_rate_ref = 0.3, y = 0.31;
  SpeedControl left(params().stance), right(params().stance);
  const double inner = left.factor(forwardSpeedAt(v_ref, yaw_rate_ref, y), forwardSpeedAt(v_ref, 0.0, y), 0.01);
  const double outer = right.factor(forwardSpeedAt(v_ref, yaw_rate_ref, -y), forwardSpeedAt(v_ref, 0.0, -y), 0.01);
  EXPECT_LT(inner, 1.0);
  EXPECT_GT(outer, 1.0);
}

TEST(StanceNet, HeightIsNegativeFeedbackOnBeta) {
  StanceNet net(LegId::R1, params().stance, 0.2);
  LegSensors s;
  s.ground_contact = true;
  s.load = 2 * params().stance.height_lowering_min_load;
  EXPECT_LT(net.velocity(s, 0.18, BodyMotion{}, SupervisorReference{}, false, 1.0, kBetaDown)[1], 0.0) << "too low: push the foot down";
  EXPECT_GT(net.velocity(s, 0.22, BodyMotion{}, SupervisorReference{}, false, 1.0, kBetaDown)[1], 0.0) << "too high: lift the foot";
  s.ground_contact = false;
  EXPECT_DOUBLE_EQ(net.velocity(s, 0.22, BodyMotion{}, SupervisorReference{}, false, 1.0, kBetaDown)[1],
                   -params().stance.ground_search_velocity)
      << "a stance foot that lost the ground searches for it";
}

// A leg lowers the body by lifting its foot against the other legs. One that carries little
// — its foot on the lower side of a step, the others holding the body up — would only lift
// its foot off the ground: it holds its height instead. Raising the body it always may.
// Proportional up to max_height_error, constant beyond: a body put down level on a 15°
// slope is 0.2 m too high over its downhill feet, and those legs lifted their feet at
// full gain so fast that the world took them off the ground at the first tick.
TEST(StanceNet, TheHeightCorrectionSaturatesAtTheLargestHeightError) {
  const StanceParameters& p = params().stance;
  ASSERT_LT(p.max_height_error, 0.15);
  StanceNet net(LegId::R1, p, 0.2);
  LegSensors s;
  s.ground_contact = true;
  s.load = 2 * p.height_lowering_min_load;
  auto beta = [&](double height) { return net.velocity(s, height, BodyMotion{}, SupervisorReference{}, false, 1.0, kBetaDown)[1]; };
  EXPECT_DOUBLE_EQ(beta(0.2 + 0.5 * p.max_height_error), 0.5 * p.height_gain * p.max_height_error);
  EXPECT_DOUBLE_EQ(beta(0.2 + p.max_height_error), p.height_gain * p.max_height_error);
  EXPECT_DOUBLE_EQ(beta(0.35), p.height_gain * p.max_height_error) << "0.15 m too high";
  EXPECT_DOUBLE_EQ(beta(0.05), -p.height_gain * p.max_height_error) << "0.15 m too low";
}

TEST(StanceNet, ALegThatCarriesLittleDoesNotLiftItsFootToLowerTheBody) {
  StanceNet net(LegId::L3, params().stance, 0.2);
  LegSensors s;
  s.ground_contact = true;
  const double min_load = params().stance.height_lowering_min_load;
  ASSERT_GT(min_load, 0.0);
  s.load = 1.1 * min_load;
  EXPECT_GT(net.velocity(s, 0.3, BodyMotion{}, SupervisorReference{}, false, 1.0, kBetaDown)[1], 0.0);
  s.load = 0.9 * min_load;
  EXPECT_DOUBLE_EQ(net.velocity(s, 0.3, BodyMotion{}, SupervisorReference{}, false, 1.0, kBetaDown)[1], 0.0);
  EXPECT_LT(net.velocity(s, 0.15, BodyMotion{}, SupervisorReference{}, false, 1.0, kBetaDown)[1], 0.0)
      << "too low: it pushes however little it carries";
}

// The paper's steering impulses (off in the shipped parameters, docs/controller.md).
TEST(StanceNet, YawErrorActsOnFrontAndHindLegsWithOppositeSigns) {
  const SupervisorReference turn_left{true, 0.0, 0.2};
  LegSensors s;
  StanceParameters steering = params().stance;
  steering.yaw_gain = 0.6;
  auto alpha = [&](LegId leg) {
    return StanceNet(leg, steering, 0.2).velocity(s, 0.2, BodyMotion{0, 0}, turn_left, false, 1.0, kBetaDown)[0];
  };
  EXPECT_GT(alpha(LegId::L1), alpha(LegId::R1)) << "left legs retract less, right legs more";
  EXPECT_GT(alpha(LegId::L3), alpha(LegId::R3));
  EXPECT_DOUBLE_EQ(alpha(LegId::L2), alpha(LegId::R2)) << "middle legs do not steer";
}

// Two neighbours that decide to lift at the same tick: the lift-off tick only announces
// the swing, and the one further from the end of its stance gives way.
TEST(LegController, OfTwoNeighboursLiftingAtOneTickTheLessUrgentGivesWay) {
  const RobotGeometry robot = loadRobotGeometry(std::string(WALKNET_SOURCE_DIR) + "/config/robots/stick_insect.yaml");
  auto liftingController = [&](LegId leg, double foot_x_from_insertion, LegInputs& in) {
    LegController c(robot.leg(leg), params(), std::nullopt);
    LegKinematics k(robot.leg(leg));
    const auto& g = robot.leg(leg);
    in.sensors.angles =
        k.inverse(g.insertion + Eigen::Vector3d(foot_x_from_insertion, sideSign(leg) * 0.243, -0.2)).angles;
    in.sensors.ground_contact = true;
    in.supervisor = SupervisorReference{true, 0.15, 0};
    return c;
  };
  LegInputs in_l, in_r;
  // Both hind legs behind their PEP (-0.16 m); L3 further back, so R3 must give way.
  LegController l3 = liftingController(LegId::L3, -0.19, in_l);
  LegController r3 = liftingController(LegId::R3, -0.17, in_r);
  const LegOutputs a = l3.step(in_l), b = r3.step(in_r);
  ASSERT_TRUE(a.coordination.lift_off);
  ASSERT_TRUE(b.coordination.lift_off);
  EXPECT_TRUE(a.velocity.isZero()) << "the lift-off tick only announces the swing";
  in_l.neighbours.contralateral = b.coordination;
  in_r.neighbours.contralateral = a.coordination;
  EXPECT_EQ(l3.step(in_l).state, LegState::Swing);
  EXPECT_NE(r3.step(in_r).state, LegState::Swing);
}

// A stance leg at its posterior limit that may not lift (its contralateral neighbour
// swings) holds the body: it stops retracting, and so does every leg its hold reaches, one
// neighbour further per tick; the hold ends when no leg within reach holds any more.
TEST(LegController, ALegHeldAtItsPosteriorLimitStopsTheStanceOfTheLegsWithinReach) {
  const RobotGeometry robot = loadRobotGeometry(std::string(WALKNET_SOURCE_DIR) + "/config/robots/stick_insect.yaml");
  const ControllerParameters& p = params();
  ASSERT_GE(p.coordination.hold_reach, 2);
  auto standing = [&](LegId leg, double foot_x) {
    LegKinematics k(robot.leg(leg));
    LegInputs in;
    in.sensors.angles =
        k.inverse(robot.leg(leg).insertion + Eigen::Vector3d(foot_x, sideSign(leg) * 0.243, -0.2)).angles;
    in.sensors.velocity = JointAngles(-0.5, 0, 0);  // retracting
    in.sensors.ground_contact = true;
    in.supervisor = SupervisorReference{true, 0.3, 0};
    return in;
  };
  const double pep = p.step.aep_x[kMiddle] - p.step.step_length;
  CoordinationSignal swinging;
  swinging.leg = LegId::R2;
  swinging.state = LegState::Swing;

  // L2 behind its posterior limit, R2 swinging: L2 stays down and holds.
  LegController l2(robot.leg(LegId::L2), p, std::nullopt);
  LegInputs in = standing(LegId::L2, pep - p.step.posterior_limit - 0.01);
  in.neighbours.contralateral = swinging;
  LegOutputs held = l2.step(in);
  EXPECT_EQ(held.state, LegState::Stance);
  EXPECT_EQ(held.coordination.hold_distance, 0);
  EXPECT_DOUBLE_EQ(held.velocity[0], 0.0);

  // Mid-stance, the same leg retracts when nobody holds, and stops when a neighbour does.
  LegController l2_free(robot.leg(LegId::L2), p, std::nullopt);
  LegInputs mid = standing(LegId::L2, pep + 0.08);
  EXPECT_LT(l2_free.step(mid).velocity[0], 0.0);
  EXPECT_EQ(l2_free.step(mid).coordination.hold_distance, kNoHold);
  mid.neighbours.rostral = held.coordination;
  LegOutputs second = l2_free.step(mid);
  EXPECT_EQ(second.coordination.hold_distance, 1);
  EXPECT_DOUBLE_EQ(second.velocity[0], 0.0);

  // A hold that has travelled hold_reach neighbours goes no further, so a derived hold
  // cannot keep itself up once its origin has lifted.
  CoordinationSignal far = held.coordination;
  far.hold_distance = p.coordination.hold_reach;
  mid.neighbours.rostral = far;
  LegOutputs beyond = l2_free.step(mid);
  EXPECT_EQ(beyond.coordination.hold_distance, kNoHold);
  EXPECT_LT(beyond.velocity[0], 0.0);
}

// A front leg in a curve reaches its alpha limit with the foot still ahead of the posterior
// limit: it cannot retract further, so it holds there as at the posterior limit.
TEST(LegController, ALegAtItsAlphaLimitHoldsAsAtThePosteriorLimit) {
  const RobotGeometry robot = loadRobotGeometry(std::string(WALKNET_SOURCE_DIR) + "/config/robots/stick_insect.yaml");
  const ControllerParameters& p = params();
  const LegGeometry& g = robot.leg(LegId::L1);
  LegKinematics k(g);
  LegInputs in;
  in.sensors.angles = k.inverse(g.insertion + Eigen::Vector3d(0.0, 0.13, -0.2)).angles;
  in.sensors.angles[0] = g.limits[0].lo;  // the foot swung inwards, alpha at its limit
  const double foot_x = (k.footPosition(in.sensors.angles) - g.insertion).x();
  ASSERT_GT(foot_x, p.step.aep_x[kFront] - p.step.step_length - p.step.posterior_limit)
      << "the foot is ahead of the posterior limit";
  in.sensors.velocity = JointAngles(-0.5, 0, 0);
  in.sensors.ground_contact = true;
  in.supervisor = SupervisorReference{true, 0.3, 0};
  in.neighbours.contralateral = CoordinationSignal{};
  in.neighbours.contralateral->leg = LegId::R1;
  in.neighbours.contralateral->state = LegState::Swing;
  in.neighbours.contralateral->lift_off = false;
  LegController l1(g, p, std::nullopt);
  const LegOutputs out = l1.step(in);
  EXPECT_EQ(out.coordination.hold_distance, 0);
  EXPECT_GE(out.velocity[0], 0.0) << "no retraction beyond the joint limit";
  in.sensors.angles[0] = g.limits[0].lo + 0.1;
  LegController free(g, p, std::nullopt);
  EXPECT_EQ(free.step(in).coordination.hold_distance, kNoHold);
}

// A stance leg that lost the ground at its posterior limit steps (after a fall a front leg
// folded under the rising body, at its alpha limit, lifted its foot as its ground search
// lowered beta, and stayed in the air for the rest of the walk); one that lost it
// mid-stance searches straight down, until the search reaches a joint limit, and then steps.
TEST(LegController, AStanceLegThatLostTheGroundAtItsPosteriorLimitSteps) {
  const RobotGeometry robot = loadRobotGeometry(std::string(WALKNET_SOURCE_DIR) + "/config/robots/stick_insect.yaml");
  const ControllerParameters& p = params();
  const LegGeometry& g = robot.leg(LegId::L2);
  LegKinematics k(g);
  auto stanceLeg = [&](double foot_x) {
    LegInputs in;
    in.sensors.angles = k.inverse(g.insertion + Eigen::Vector3d(foot_x, 0.243, -0.2)).angles;
    in.sensors.ground_contact = true;
    in.supervisor = SupervisorReference{true, 0.2, 0};
    return in;
  };
  const double pep = p.step.aep_x[kMiddle] - p.step.step_length;
  for (double foot_x : {pep - p.step.posterior_limit - 0.005, pep + 0.08}) {
    LegController c(g, p, std::nullopt);
    LegInputs in = stanceLeg(foot_x);
    in.neighbours.contralateral = CoordinationSignal{};
    in.neighbours.contralateral->leg = LegId::R2;
    in.neighbours.contralateral->state = LegState::Swing;  // rule 1: stay down
    ASSERT_EQ(c.step(in).state, LegState::Stance);
    in.sensors.ground_contact = false;
    const LegOutputs out = c.step(in);
    if (foot_x < pep) {
      EXPECT_EQ(out.state, LegState::Swing) << "lost the ground at the posterior limit";
    } else {
      EXPECT_EQ(out.state, LegState::Stance) << "lost the ground mid-stance";
      // The joints move the foot down, the faster of beta and gamma at the search speed.
      EXPECT_NEAR(std::max(std::abs(out.velocity[1]), std::abs(out.velocity[2])), p.stance.ground_search_velocity, 1e-12);
      // Followed tick by tick with no ground under it: the foot only goes down, straight
      // down, and where the joints can take it no further the leg steps.
      const Eigen::Vector3d start = k.footPosition(in.sensors.angles);
      Eigen::Vector3d foot = start;
      LegOutputs now = out;
      int ticks = 0;
      for (; now.state == LegState::Stance && ticks < 2000; ++ticks) {
        for (int j = 1; j < 3; ++j)
          in.sensors.angles[j] = g.limits[std::size_t(j)].clamp(in.sensors.angles[j] + now.velocity[j] * 0.01);
        const Eigen::Vector3d next = k.footPosition(in.sensors.angles);
        EXPECT_LE(next.z(), foot.z() + 1e-9) << "tick " << ticks;
        foot = next;
        now = c.step(in);
      }
      EXPECT_EQ(now.state, LegState::Swing) << "a ground search at its end steps";
      EXPECT_LT(foot.z(), start.z() - 0.05) << "it searched down first";
      EXPECT_NEAR(foot.y(), start.y(), 0.02) << "straight down";
    }
  }
}

// How a fall left a front leg: the femur down, the tibia folded back under it at gamma's
// limit. Lowering beta there lifts the foot (the leg searched upwards for 1.5 s and came
// down under the body as it rose: it fell again); the search moves the foot down.
TEST(LegController, AFoldedLegsGroundSearchLowersItsFootWhereBetaAloneWouldLiftIt) {
  const RobotGeometry robot = loadRobotGeometry(std::string(WALKNET_SOURCE_DIR) + "/config/robots/stick_insect.yaml");
  const LegGeometry& g = robot.leg(LegId::L1);
  LegKinematics k(g);
  LegController c(g, params(), std::nullopt);
  LegInputs in;
  in.supervisor = SupervisorReference{false, 0.0, 0};  // standing at the reference height: calibrated
  in.sensors.angles = k.inverse(g.insertion + Eigen::Vector3d(0.05, 0.243, -0.2)).angles;
  in.sensors.ground_contact = true;
  ASSERT_EQ(c.step(in).state, LegState::Standing);
  in.supervisor = SupervisorReference{true, 0.2, 0};
  in.sensors.angles = JointAngles(0.49, -0.96, -1.19);  // the foot 5 cm under the coxa
  in.sensors.ground_contact = false;
  const LegOutputs out = c.step(in);
  ASSERT_EQ(out.state, LegState::Stance);
  const Eigen::Matrix3d jacobian = k.jacobian(in.sensors.angles);
  ASSERT_GT((jacobian * kBetaDown).z(), 0.0) << "the case: beta alone lifts this foot";
  const Eigen::Vector3d foot_velocity = jacobian * JointAngles(0.0, out.velocity[1], out.velocity[2]);
  EXPECT_LT(foot_velocity.z(), -0.05) << "the search lowers it";
  EXPECT_LT(foot_velocity.head<2>().norm(), 1e-3) << "straight down";
}

// The avoidance reflex outlasts the contact that set it off: the foot leaves the face
// within a tick, and a reflex that ended with it would chatter on and off at the face.
TEST(LegController, AnObstacleInputDecaysAfterTheContactEnds) {
  const RobotGeometry robot = loadRobotGeometry(std::string(WALKNET_SOURCE_DIR) + "/config/robots/stick_insect.yaml");
  const double dt = 0.01;
  auto swinging = [&](bool hit) {
    LegController c(robot.leg(LegId::L1), params(), std::nullopt);
    LegInputs in;
    in.dt = dt;
    in.sensors.angles = JointAngles(-0.3, 0.4, -0.5);
    in.sensors.ground_contact = true;
    in.supervisor = SupervisorReference{true, 0.2, 0};
    c.step(in);  // stance
    in.sensors.angles = JointAngles(-0.5, 0.4, -0.5);  // behind the PEP: lift-off
    c.step(in);
    in.sensors.ground_contact = false;
    c.step(in);  // swinging
    in.sensors.obstacle = {hit ? 1.0 : 0.0, 0, 0, 0};
    c.step(in);
    in.sensors.obstacle = {};
    std::vector<double> gamma;
    for (int k = 0; k < 40; ++k) gamma.push_back(c.step(in).velocity[2]);
    return gamma;
  };
  const std::vector<double> free = swinging(false), hit = swinging(true);
  const double weight = params().swing.avoidance[0][2];
  const double tau = params().swing.avoidance_time;
  ASSERT_GT(tau, 0.0);
  // Below the joint speed limit the difference is the r1 weight times the trace exp(-t / tau).
  for (int k : {10, 20}) {
    ASSERT_LT(std::abs(hit[k]), params().swing.max_joint_speed) << k;
    EXPECT_NEAR(hit[k] - free[k], weight * std::exp(-(k + 1) * dt / tau), 1e-9) << k;
  }
  EXPECT_NEAR(hit[39], free[39], std::abs(weight) * 0.1);
}

TEST(LegController, NonFiniteSensorsNeverGiveNonFiniteCommands) {
  const RobotGeometry robot = loadRobotGeometry(std::string(WALKNET_SOURCE_DIR) + "/config/robots/stick_insect.yaml");
  LegController c(robot.leg(LegId::L1), params(), std::nullopt);
  LegInputs in;
  in.sensors.angles = JointAngles(0.1, 0.3, -0.5);
  in.sensors.velocity = JointAngles(std::nan(""), 0, 0);
  in.sensors.ground_contact = true;
  in.supervisor = SupervisorReference{true, 0.2, 0};
  EXPECT_TRUE(c.step(in).velocity.allFinite());
}


// Injured leg (Cruse et al. 1998, p. 635): L2's tibia is half as long, the controller
// knows only the nominal geometry. Its angles when standing on the ground at 0.2 m.
struct InjuredL2 {
  RobotGeometry nominal = loadRobotGeometry(std::string(WALKNET_SOURCE_DIR) + "/config/robots/stick_insect.yaml");
  RobotGeometry injured =
      loadRobotGeometry(std::string(WALKNET_SOURCE_DIR) + "/config/robots/stick_insect_short_tibia.yaml");
  JointAngles standing() const {
    const LegGeometry& g = injured.leg(LegId::L2);
    return LegKinematics(g).inverse(g.insertion + Eigen::Vector3d(0.0, 0.243, -0.2)).angles;
  }
  // Where the nominal geometry puts the foot for these angles, below the insertion [m].
  double nominalHeight(const JointAngles& q) const {
    const LegGeometry& g = nominal.leg(LegId::L2);
    return g.insertion.z() - LegKinematics(g).footPosition(q).z();
  }
};

// What the five other legs' coordination messages say of their feet when they stand
// healthy 0.243 m beside their insertions on the ground z = z0 + tan(roll)·y (body frame).
std::vector<Eigen::Vector3d> otherFeet(const RobotGeometry& robot, LegId self, double z0 = -0.2, double roll = 0.0) {
  std::vector<Eigen::Vector3d> feet;
  for (LegId leg : kAllLegs) {
    if (leg == self) continue;
    const LegGeometry& g = robot.leg(leg);
    const double y = g.insertion.y() + (g.insertion.y() > 0 ? 0.243 : -0.243);
    feet.emplace_back(g.insertion.x(), y, z0 + std::tan(roll) * y);
  }
  return feet;
}

TEST(LegController, ALegCalibratesItsHeightReadingAtItsFirstGroundContact) {
  const InjuredL2 robot;
  ASSERT_GT(robot.nominalHeight(robot.standing()), 0.3) << "the nominal geometry reads the short leg far too high";
  LegInputs in;
  in.sensors.angles = robot.standing();
  in.sensors.ground_contact = true;  // standing, supervisor silent: only the height controller acts
  in.sensors.load = 2 * params().stance.height_lowering_min_load;  // it carries a share of the weight
  in.other_feet_on_ground = otherFeet(robot.nominal, LegId::L2);
  LegController calibrated(robot.nominal.leg(LegId::L2), params(), std::nullopt);
  EXPECT_NEAR(calibrated.step(in).velocity[1], 0.0, 1e-9) << "at the standing height the foot stays where it is";
  EXPECT_NEAR(calibrated.heightCalibration(), robot.nominalHeight(robot.standing()) - params().step.body_height, 1e-9);
  ControllerParameters off = params();
  off.step.max_height_calibration = 0.0;
  LegController uncalibrated(robot.nominal.leg(LegId::L2), off, std::nullopt);
  EXPECT_DOUBLE_EQ(uncalibrated.step(in).velocity[1], params().stance.height_gain * params().stance.max_height_error)
      << "uncalibrated, it lifts the foot off the ground as fast as the height controller lifts";
  ControllerParameters bounded = params();
  bounded.step.max_height_calibration = 0.05;
  LegController small(robot.nominal.leg(LegId::L2), bounded, std::nullopt);
  small.step(in);
  EXPECT_DOUBLE_EQ(small.heightCalibration(), 0.05) << "the offset is bounded";
}

// The plane of the others' feet is the reference, not body_height: on a slope, or with the
// body standing higher than it should, a healthy leg learns nothing, and the short-tibia
// leg learns its own error whatever the slope.
TEST(LegController, TheHeightCalibrationIsAgainstThePlaneOfTheOtherFeetNotTheBodyHeight) {
  const InjuredL2 robot;
  const LegGeometry& l2 = robot.nominal.leg(LegId::L2);
  const double roll = 15.0 * M_PI / 180, y = l2.insertion.y() + 0.243;
  for (double z0 : {-0.2, -0.24}) {
    const Eigen::Vector3d foot(0.0, y, z0 + std::tan(roll) * y);
    LegInputs in;
    in.sensors.angles = LegKinematics(l2).inverse(foot).angles;
    in.sensors.ground_contact = true;
    in.other_feet_on_ground = otherFeet(robot.nominal, LegId::L2, z0, roll);
    LegController healthy(l2, params(), std::nullopt);
    healthy.step(in);
    ASSERT_TRUE(healthy.calibrated());
    EXPECT_NEAR(healthy.heightCalibration(), 0.0, 1e-9) << "a slope of 15 degrees, body at " << -z0;

    const LegGeometry& real = robot.injured.leg(LegId::L2);
    in.sensors.angles = LegKinematics(real).inverse(foot).angles;
    LegController injured(l2, params(), std::nullopt);
    injured.step(in);
    // Where the nominal geometry reads the short leg's foot, and the slope's height there.
    const Eigen::Vector3d read = LegKinematics(l2).footPosition(in.sensors.angles);
    EXPECT_NEAR(injured.heightCalibration(), z0 + std::tan(roll) * read.y() - read.z(), 1e-9);
    EXPECT_GT(injured.heightCalibration(), 0.1) << "the short tibia reads itself far too high";
  }
}

// Beside fewer than three feet on the ground (the first tick, before the others have
// spoken) its reading against body_height stands in, until the plane can be had.
TEST(LegController, ALegBesideFewerThanThreeFeetOnTheGroundCalibratesAgainstTheBodyHeightUntilThePlaneIsThere) {
  const InjuredL2 robot;
  const LegGeometry& l2 = robot.nominal.leg(LegId::L2);
  LegController c(l2, params(), std::nullopt);
  LegInputs in;
  const double roll = 0.2, y = l2.insertion.y() + 0.243;
  in.sensors.angles = LegKinematics(l2).inverse(Eigen::Vector3d(0.0, y, -0.2 + std::tan(roll) * y)).angles;
  in.sensors.ground_contact = true;
  in.other_feet_on_ground = otherFeet(robot.nominal, LegId::L2, -0.2, roll);
  in.other_feet_on_ground.resize(2);
  c.step(in);
  EXPECT_FALSE(c.calibrated());
  EXPECT_NEAR(c.heightCalibration(), 0.2 - std::tan(roll) * y - params().step.body_height, 1e-9);
  in.other_feet_on_ground = otherFeet(robot.nominal, LegId::L2, -0.2, roll);
  in.other_feet_on_ground.resize(3);
  c.step(in);
  EXPECT_TRUE(c.calibrated());
  EXPECT_NEAR(c.heightCalibration(), 0.0, 1e-9) << "on the slope of the others";
}

TEST(LegController, ALegInTheAirAtItsFirstTickCalibratesLaterOnTheGround) {
  const InjuredL2 robot;
  LegController c(robot.nominal.leg(LegId::L2), params(), std::nullopt);
  LegInputs in;
  in.sensors.angles = JointAngles(0.0, 0.5, -0.5);
  in.sensors.ground_contact = false;
  c.step(in);
  EXPECT_EQ(c.heightCalibration(), 0.0);
  in.sensors.angles = robot.standing();
  in.sensors.ground_contact = true;
  in.other_feet_on_ground = otherFeet(robot.nominal, LegId::L2);
  c.step(in);
  EXPECT_GT(c.heightCalibration(), 0.1);
}

TEST(LegController, TheSwingTargetIsNeverBelowTheGroundTheLegExpects) {
  const InjuredL2 robot;
  const TargetNetSet nets = loadTargetNets(std::string(WALKNET_SOURCE_DIR) + "/config/target_net.yaml");
  const LegGeometry& l3 = robot.nominal.leg(LegId::L3);
  const LegKinematics k3(l3);
  LegController c(l3, params(), nets.for_leg[index(LegId::L3)]);
  // Rule 4 follows a rostral foot that stands in the front of its step.
  auto rostralStanding = [](const JointAngles& angles) {
    CoordinationSignal s;
    s.state = LegState::Stance;
    s.step_position = 1.0;
    s.angles = angles;
    return s;
  };
  auto targetHeight = [&](const JointAngles& rostral_angles) {
    Neighbours n;
    n.rostral = rostralStanding(rostral_angles);
    return l3.insertion.z() - k3.footPosition(c.swingTarget(n)).z();
  };
  // A healthy L2 on the ground: the target net's answer is on the ground already.
  const LegGeometry& l2 = robot.nominal.leg(LegId::L2);
  const JointAngles healthy = LegKinematics(l2).inverse(l2.insertion + Eigen::Vector3d(0.0, 0.243, -0.2)).angles;
  Neighbours n;
  n.rostral = rostralStanding(healthy);
  EXPECT_EQ(c.swingTarget(n), l3.clampToLimits(nets.for_leg[index(LegId::L3)]->target(healthy)))
      << "on flat ground the target net's answer is kept";
  // The injured L2's angles read through the nominal geometry put its foot 0.14 m below
  // the ground; the hind leg must not aim there (it would press its lifting foot down).
  EXPECT_NEAR(targetHeight(robot.standing()), params().step.body_height, 1e-6);
}

TEST(LegController, ALegThatReadsItselfTooHighAimsItsSwingLower) {
  const InjuredL2 robot;
  const TargetNetSet nets = loadTargetNets(std::string(WALKNET_SOURCE_DIR) + "/config/target_net.yaml");
  LegController c(robot.nominal.leg(LegId::L2), params(), nets.for_leg[index(LegId::L2)]);
  LegInputs in;
  in.sensors.angles = robot.standing();
  in.sensors.ground_contact = true;
  in.other_feet_on_ground = otherFeet(robot.nominal, LegId::L2);
  c.step(in);
  ASSERT_GT(c.heightCalibration(), 0.1);
  const LegGeometry& l1 = robot.nominal.leg(LegId::L1);
  Neighbours n;
  n.rostral = CoordinationSignal{};
  n.rostral->state = LegState::Stance;  // in the front of its step: rule 4 follows it
  n.rostral->step_position = 1.0;
  n.rostral->angles = LegKinematics(l1).inverse(l1.insertion + Eigen::Vector3d(0.0, 0.243, -0.2)).angles;
  // In the leg's own (nominal) reading the target is as far below the ground as the leg
  // read itself too high; with the real, short tibia those angles reach the ground.
  const JointAngles target = c.swingTarget(n);
  EXPECT_NEAR(robot.nominalHeight(target), params().step.body_height + c.heightCalibration(), 1e-6);
  const LegGeometry& real = robot.injured.leg(LegId::L2);
  EXPECT_NEAR(real.insertion.z() - LegKinematics(real).footPosition(target).z(), params().step.body_height, 0.03);
}

}  // namespace
}  // namespace walknet
