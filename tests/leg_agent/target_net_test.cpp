// Rule 4: the TargetNet lands the caudal foot where it should, both freshly trained and
// with the shipped weights.
#include <gtest/gtest.h>

#include "walknet/leg_agent/target_net_training.hpp"

namespace walknet {
namespace {

const std::string kSource = WALKNET_SOURCE_DIR;

TEST(TargetNet, TrainingReachesMillimetreLandingError) {
  const RobotGeometry robot = loadRobotGeometry(kSource + "/config/robots/stick_insect.yaml");
  const auto step = loadControllerParameters(kSource + "/config/controller.yaml").step;
  std::mt19937 rng(3);
  const auto train = targetNetSamples(robot.leg(LegId::L1), robot.leg(LegId::L2), step, 300, rng);
  const auto test = targetNetSamples(robot.leg(LegId::L1), robot.leg(LegId::L2), step, 200, rng);
  const TargetNet untrained(TargetNetWeights{});
  const TargetNet net(trainTargetNet(train, 3000, rng));
  const LandingError before = landingError(untrained, robot.leg(LegId::L2), test);
  const LandingError after = landingError(net, robot.leg(LegId::L2), test);
  EXPECT_GT(before.mean, 0.02);
  EXPECT_LT(after.mean, 0.005);
  EXPECT_LT(after.max, 0.02);
}

TEST(TargetNet, ShippedWeightsLandWithinMillimetres) {
  const RobotGeometry robot = loadRobotGeometry(kSource + "/config/robots/stick_insect.yaml");
  const auto step = loadControllerParameters(kSource + "/config/controller.yaml").step;
  const TargetNetSet nets = loadTargetNets(kSource + "/config/target_net.yaml");
  std::mt19937 rng(11);
  for (LegId leg : kAllLegs) {
    if (segment(leg) == kFront) {
      EXPECT_FALSE(nets.for_leg[index(leg)]) << "front legs use a fixed AEP";
      continue;
    }
    ASSERT_TRUE(nets.for_leg[index(leg)]) << name(leg);
    const auto test = targetNetSamples(robot.leg(*rostral(leg)), robot.leg(leg), step, 200, rng);
    const LandingError e = landingError(*nets.for_leg[index(leg)], robot.leg(leg), test);
    EXPECT_LT(e.mean, 0.002) << name(leg);
    EXPECT_LT(e.max, 0.006) << name(leg);
  }
}

}  // namespace
}  // namespace walknet
