#include "walknet/leg_agent/ground_plane.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace walknet {
namespace {

// Six feet of a stance, x forward and y left in the body frame [m].
const Eigen::Vector2d kFeet[6] = {{0.33, 0.31}, {0.0, 0.31}, {-0.33, 0.30}, {0.28, -0.31}, {0.02, -0.32}, {-0.3, -0.3}};

double plane(const Eigen::Vector2d& p) { return -0.2 + std::tan(0.1) * p.x() + std::tan(15.0 * M_PI / 180) * p.y(); }

Eigen::Vector3d onPlane(int i, double dz = 0.0) { return {kFeet[i].x(), kFeet[i].y(), plane(kFeet[i]) + dz}; }

std::vector<Eigen::Vector3d> othersOnPlane(int self) {
  std::vector<Eigen::Vector3d> feet;
  for (int i = 0; i < 6; ++i)
    if (i != self) feet.push_back(onPlane(i));
  return feet;
}

TEST(GroundPlane, AFootOnTheSlopeOfTheOthersIsNotBelowIt) {
  for (int self = 0; self < 6; ++self) {
    const auto below = heightBelowOthersPlane(onPlane(self), othersOnPlane(self));
    ASSERT_TRUE(below) << self;
    EXPECT_NEAR(*below, 0.0, 1e-12) << self;
  }
}

TEST(GroundPlane, AFootThatReadsLowerThanTheOthersPlaneIsBelowItByTheDifference) {
  for (double dz : {-0.04, 0.03}) {
    const auto below = heightBelowOthersPlane(onPlane(1, dz), othersOnPlane(1));
    ASSERT_TRUE(below);
    EXPECT_NEAR(*below, -dz, 1e-12);
  }
}

// One leg of six that reads its foot 5 cm off (its geometry changed), this one or
// another, is left out of the plane: the others calibrate nothing, it calibrates its error.
TEST(GroundPlane, OneLegOfSixThatReadsWrongIsLeftOut) {
  for (int self = 0; self < 6; ++self)
    for (int wrong = 0; wrong < 6; ++wrong) {
      std::vector<Eigen::Vector3d> others;
      for (int i = 0; i < 6; ++i)
        if (i != self) others.push_back(onPlane(i, i == wrong ? 0.05 : 0.0));
      const auto below = heightBelowOthersPlane(onPlane(self, self == wrong ? 0.05 : 0.0), others);
      ASSERT_TRUE(below) << self << " " << wrong;
      EXPECT_NEAR(*below, self == wrong ? -0.05 : 0.0, 1e-12) << self << " " << wrong;
    }
}

// The short-tibia robot as its legs read it at the standing start: each side's feet in a
// row (y = ±0.313), L2's foot read 0.144 m too low and 4 cm inwards. A row of three with
// any one foot of the other side fits a plane exactly, so a plane of the five others
// that leaves out whichever fits best took L2 in for L1 and L3 (they calibrated -0.154 m,
// and the injured-leg walk fell at 0.31 s).
TEST(GroundPlane, ARowOfThreeFeetWithOneWrongFootBesideItDoesNotTiltThePlane) {
  const std::vector<Eigen::Vector3d> read = {{0.316, 0.313, -0.2},   {0.0067, 0.2722, -0.3443}, {-0.436, 0.313, -0.2},
                                             {0.316, -0.313, -0.2},  {0.072, -0.313, -0.2},     {-0.364, -0.313, -0.2}};
  for (int self = 0; self < 6; ++self) {
    std::vector<Eigen::Vector3d> others;
    for (int i = 0; i < 6; ++i)
      if (i != self) others.push_back(read[std::size_t(i)]);
    const auto below = heightBelowOthersPlane(read[std::size_t(self)], others);
    ASSERT_TRUE(below) << self;
    EXPECT_NEAR(*below, self == 1 ? 0.1443 : 0.0, 1e-9) << self;
  }
}

TEST(GroundPlane, FewerThanThreeFeetOrFeetOnOneLineGiveNoPlane) {
  EXPECT_FALSE(heightBelowOthersPlane(onPlane(1), {}));
  EXPECT_FALSE(heightBelowOthersPlane(onPlane(1), {onPlane(0), onPlane(2)}));
  EXPECT_FALSE(heightBelowOthersPlane(onPlane(1), {Eigen::Vector3d(0.3, 0.31, -0.2), Eigen::Vector3d(-0.3, 0.31, -0.1),
                                                   Eigen::Vector3d(0.6, 0.31, -0.25)}))
      << "three feet in a row along one side";
  const auto three = heightBelowOthersPlane(onPlane(1), {onPlane(0), onPlane(2), onPlane(4)});
  ASSERT_TRUE(three);
  EXPECT_NEAR(*three, 0.0, 1e-12);
}

}  // namespace
}  // namespace walknet
