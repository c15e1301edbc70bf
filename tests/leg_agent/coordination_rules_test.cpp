// Coordination rules 1-3 (Cruse et al. 1998, Fig. 2): sign, sender, window, absence.
#include <gtest/gtest.h>

#include <algorithm>

#include "walknet/leg_agent/coordination_rules.hpp"

namespace walknet {
namespace {

CoordinationParameters params() {
  return loadControllerParameters(std::string(WALKNET_SOURCE_DIR) + "/config/controller.yaml").coordination;
}

CoordinationSignal signal(LegId leg, LegState state, double seconds, double step_position) {
  CoordinationSignal s;
  s.leg = leg;
  s.state = state;
  s.seconds_in_state = seconds;
  s.step_position = step_position;
  return s;
}

TEST(CoordinationRules, AbsentNeighboursExertNoInfluence) {
  CoordinationRules rules(LegId::L2, params(), 0.16);
  EXPECT_DOUBLE_EQ(rules.pepShift(Neighbours{}).total(), 0.0);
}

TEST(CoordinationRules, ASilentNeighbourInhibitsAsASwingingOneAndDoesNothingElse) {
  const CoordinationParameters p = params();
  Neighbours n;
  n.caudal_silent = true;
  n.rostral_silent = true;
  n.contralateral_silent = true;
  const PepShift shift = CoordinationRules(LegId::L2, p, 0.16).pepShift(n);
  EXPECT_NEAR(shift.rule1, p.rule1_ipsilateral + p.rule1_rostral + p.rule1_contralateral, 1e-12);
  EXPECT_DOUBLE_EQ(shift.rule2, 0.0);
  EXPECT_DOUBLE_EQ(shift.rule3, 0.0);
}

TEST(CoordinationRules, Rule1CaudalSwingDelaysTheRostralLeg) {
  CoordinationRules rules(LegId::L2, params(), 0.16);
  Neighbours n;
  n.caudal = signal(LegId::L3, LegState::Swing, 0.1, 0.5);
  EXPECT_NEAR(rules.pepShift(n).rule1, params().rule1_ipsilateral, 1e-12);
  n.caudal = signal(LegId::L3, LegState::Stance, 0.5 * params().rule1_hold, 1.0);  // just touched down: weak
  EXPECT_NEAR(rules.pepShift(n).rule1, params().rule1_ipsilateral * params().rule1_after_touch_down, 1e-12);
  n.caudal = signal(LegId::L3, LegState::Stance, 1.0, 0.5);
  EXPECT_DOUBLE_EQ(rules.pepShift(n).rule1, 0.0);
}

TEST(CoordinationRules, Rule1ComesAlsoFromAStanceNeighbourThatHasLostTheGround) {
  CoordinationRules rules(LegId::L2, params(), 0.16);
  Neighbours n;
  n.contralateral = signal(LegId::R2, LegState::Stance, 1.0, 0.5);
  EXPECT_DOUBLE_EQ(rules.pepShift(n).rule1, 0.0) << "a supporting stance leg does not inhibit";
  n.contralateral->ground_contact = false;  // searching down for a lower step: it carries nothing
  EXPECT_NEAR(rules.pepShift(n).rule1, params().rule1_contralateral, 1e-12);
}

TEST(CoordinationRules, Rule1ActsBetweenTheLegsOfASegmentAndFromTheRostralLeg) {
  Neighbours n;
  n.contralateral = signal(LegId::R1, LegState::Swing, 0.1, 0.5);
  EXPECT_NEAR(CoordinationRules(LegId::L1, params(), 0.16).pepShift(n).rule1, params().rule1_contralateral, 1e-12);
  n.contralateral = signal(LegId::R2, LegState::Swing, 0.1, 0.5);
  EXPECT_NEAR(CoordinationRules(LegId::L2, params(), 0.16).pepShift(n).rule1, params().rule1_contralateral, 1e-12);
  Neighbours r;
  r.rostral = signal(LegId::L2, LegState::Swing, 0.1, 0.5);
  EXPECT_NEAR(CoordinationRules(LegId::L3, params(), 0.16).pepShift(r).rule1, params().rule1_rostral, 1e-12);
}

// On tiles, the touch-downs of the caudal and the contralateral leg (rule 2) and rule 3
// together outweighed the rule 1 of a swinging rostral leg, and two legs of one side were
// in the air at once (docs/controller.md): while the leg in front or behind carries
// nothing, rules 2 and 3 do not act. A swinging contralateral leg does not silence them.
TEST(CoordinationRules, Rules2And3DoNotActWhileTheLegInFrontOrBehindCarriesNothing) {
  const CoordinationParameters p = params();
  const CoordinationRules rules(LegId::L2, p, 0.16);
  const double inside = 0.5 * (p.rule2_start + p.rule2_end);
  Neighbours n;
  n.caudal = signal(LegId::L3, LegState::Stance, inside, 0.95);         // just touched down: rule 2
  n.contralateral = signal(LegId::R2, LegState::Stance, inside, 0.95);  // the same
  n.rostral = signal(LegId::L1, LegState::Stance, 1.0, 0.9);
  const PepShift standing = rules.pepShift(n);
  EXPECT_NEAR(standing.rule2, p.rule2_ipsilateral + p.rule2_contralateral, 1e-12);
  EXPECT_DOUBLE_EQ(standing.rule1, 0.0);

  n.rostral = signal(LegId::L1, LegState::Swing, 0.1, 0.5);
  const PepShift swinging = rules.pepShift(n);
  EXPECT_NEAR(swinging.rule1, p.rule1_rostral, 1e-12);
  EXPECT_DOUBLE_EQ(swinging.rule2, 0.0);
  EXPECT_DOUBLE_EQ(swinging.rule3, 0.0);

  n.rostral = signal(LegId::L1, LegState::Stance, 1.0, 0.9);
  n.rostral->ground_contact = false;  // lost the ground: carries nothing, as a swing
  EXPECT_DOUBLE_EQ(rules.pepShift(n).rule2, 0.0);

  n.rostral = signal(LegId::L1, LegState::Stance, 1.0, 0.9);
  n.caudal = std::nullopt;
  n.caudal_silent = true;  // silent: its foot may be in the air
  EXPECT_DOUBLE_EQ(rules.pepShift(n).rule2, 0.0);

  n.caudal_silent = false;
  n.caudal = signal(LegId::L3, LegState::Stance, inside, 0.95);
  n.contralateral = signal(LegId::R2, LegState::Swing, 0.1, 0.5);
  EXPECT_NEAR(rules.pepShift(n).rule2, p.rule2_ipsilateral, 1e-12) << "the contralateral swing alone does not silence rule 2";
}

TEST(CoordinationRules, Rule2AdvancesShortlyAfterTheCaudalTouchDown) {
  CoordinationRules rules(LegId::R1, params(), 0.16);
  Neighbours n;
  const double inside = 0.5 * (params().rule2_start + params().rule2_end);
  n.caudal = signal(LegId::R2, LegState::Stance, inside, 0.9);
  EXPECT_NEAR(rules.pepShift(n).rule2, params().rule2_ipsilateral, 1e-12);
  n.caudal = signal(LegId::R2, LegState::Stance, params().rule2_end + 0.1, 0.8);
  EXPECT_DOUBLE_EQ(rules.pepShift(n).rule2, 0.0);
}

TEST(CoordinationRules, Rule3ComesFromTheRostralLegInItsWindow) {
  CoordinationRules rules(LegId::L3, params(), 0.16);
  Neighbours n;
  const double inside = 0.5 * (params().rule3_window_start + params().rule3_window_end);
  n.rostral = signal(LegId::L2, LegState::Stance, 0.5, inside);
  EXPECT_NEAR(rules.pepShift(n).rule3, params().rule3_ipsilateral[kHind], 1e-12);
  n.rostral = signal(LegId::L2, LegState::Stance, 0.5, params().rule3_window_start + 0.2);
  EXPECT_DOUBLE_EQ(rules.pepShift(n).rule3, 0.0);
  n.rostral = signal(LegId::L2, LegState::Swing, 0.1, inside);
  EXPECT_DOUBLE_EQ(rules.pepShift(n).rule3, 0.0);
}

// From the contralateral leg rule 3 acts in its own window, earlier in the sender's stance:
// a sender in the ipsilateral window but past the contralateral one does not advance the
// receiver, and one at the start of the contralateral window does.
TEST(CoordinationRules, Rule3FromTheContralateralLegHasItsOwnWindow) {
  const CoordinationParameters& p = params();
  ASSERT_GT(p.rule3_contralateral_window_start, p.rule3_window_start);
  CoordinationRules rules(LegId::R2, p, 0.16);
  Neighbours n;
  const double contra_inside = 0.5 * (p.rule3_contralateral_window_start + p.rule3_contralateral_window_end);
  ASSERT_GT(contra_inside, p.rule3_window_start) << "outside the ipsilateral window";
  n.contralateral = signal(LegId::L2, LegState::Stance, 0.5, contra_inside);
  EXPECT_NEAR(rules.pepShift(n).rule3, p.rule3_contralateral[kMiddle], 1e-12);
  const double ipsi_only = 0.5 * (p.rule3_window_end + std::min(p.rule3_window_start, p.rule3_contralateral_window_end));
  ASSERT_LT(ipsi_only, p.rule3_contralateral_window_end);
  n.contralateral = signal(LegId::L2, LegState::Stance, 0.5, ipsi_only);
  EXPECT_DOUBLE_EQ(rules.pepShift(n).rule3, 0.0);
}

TEST(CoordinationRules, Rule4FollowsARostralFootOnTheGroundInTheFrontOfItsStep) {
  CoordinationRules rules(LegId::L3, params(), 0.16);
  const double window = params().rule4_window_start;
  EXPECT_TRUE(rules.rule4Active(signal(LegId::L2, LegState::Stance, 0.1, window + 0.05)));
  EXPECT_FALSE(rules.rule4Active(signal(LegId::L2, LegState::Stance, 0.1, window - 0.05)))
      << "a rostral foot far back would draw the step short";
  EXPECT_FALSE(rules.rule4Active(signal(LegId::L2, LegState::Swing, 0.1, window + 0.05)))
      << "a rostral foot in the air is no place to step to";
  CoordinationSignal lost = signal(LegId::L2, LegState::Stance, 0.1, window + 0.05);
  lost.ground_contact = false;
  EXPECT_FALSE(rules.rule4Active(lost));
}

TEST(CoordinationRules, WeightsScaleWithTheStepLength) {
  Neighbours n;
  n.caudal = signal(LegId::L3, LegState::Swing, 0.1, 0.5);
  const double base = CoordinationRules(LegId::L2, params(), 0.16).pepShift(n).rule1;
  EXPECT_NEAR(CoordinationRules(LegId::L2, params(), 0.32).pepShift(n).rule1, 2 * base, 1e-12);
}

}  // namespace
}  // namespace walknet
