// The ground's shapes (docs/simulator.md, "Terrain"): full-width steps over a floor, random
// tiles from a seed, and the column tests of the swing leg on them.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "walknet/sim_kinematic/terrain.hpp"

namespace walknet {
namespace {

TEST(TerrainSteps, EachStepSetsTheGroundFromItsXOnAcrossTheWholeWidth) {
  const Terrain t({}, {{0.5, 0.10}, {1.5, -0.05}});
  EXPECT_EQ(t.floor(), -0.05);
  EXPECT_EQ(t.surfaceHeight(0.0, 0.0), 0.0);
  EXPECT_EQ(t.surfaceHeight(-900.0, 0.0), 0.0);
  EXPECT_EQ(t.surfaceHeight(1.0, 0.0), 0.10);
  EXPECT_EQ(t.surfaceHeight(1.0, -500.0), 0.10);
  EXPECT_EQ(t.surfaceHeight(1.0, 900.0), 0.10);
  EXPECT_EQ(t.surfaceHeight(2.0, 0.0), -0.05);
  EXPECT_EQ(t.surfaceHeight(900.0, 3.0), -0.05);
  // An edge belongs to the higher side: a foot on it stands on the top.
  EXPECT_EQ(t.surfaceHeight(0.5, 0.0), 0.10);
  EXPECT_EQ(t.surfaceHeight(1.5, 0.0), 0.10);
}

TEST(TerrainRamps, TheFloorRisesLinearlyOverTheRampAndStaysRisenBeyondIt) {
  Ramp up;
  up.from = 1.0;
  up.to = 2.0;
  up.rise = 0.2;
  Ramp across;
  across.along_y = true;
  across.from = 0.0;
  across.to = 1.0;
  across.rise = -0.1;
  const Terrain t({}, {}, {}, {up, across});
  EXPECT_NEAR(t.surfaceHeight(0.5, -3.0), 0.0, 1e-12);
  EXPECT_NEAR(t.surfaceHeight(1.5, -3.0), 0.1, 1e-12);
  EXPECT_NEAR(t.surfaceHeight(1.75, -800.0), 0.15, 1e-12) << "full width";
  EXPECT_NEAR(t.surfaceHeight(5.0, -3.0), 0.2, 1e-12);
  EXPECT_NEAR(t.surfaceHeight(0.5, 0.25), -0.025, 1e-12) << "the cross ramp goes down along y";
  EXPECT_NEAR(t.surfaceHeight(1.5, 2.0), 0.1 - 0.1, 1e-12) << "ramps add up";
  const Terrain with_block({{1.4, 1.6, -1.0, 1.0, 0.05}}, {}, {}, {up});
  EXPECT_NEAR(with_block.surfaceHeight(1.5, 0.0), 0.1, 1e-12) << "a column lower than the ramp there is buried";
  EXPECT_NEAR(with_block.surfaceHeight(1.1, 0.0), 0.02, 1e-12);
}

TEST(TerrainSteps, ALevelIsAColumnDownToTheFloorWithNothingUnderIt) {
  const Terrain t({}, {{0.6, -0.10}});  // the robot starts on the upper level and steps down
  EXPECT_EQ(t.floor(), -0.10);
  EXPECT_TRUE(t.insideBlock({0.5, 0.0, -0.05}, 0.0)) << "under the upper level is solid";
  EXPECT_FALSE(t.insideBlock({0.7, 0.0, -0.05}, 0.0));
  // A swing foot moving back under the edge stops at its face (normal +x).
  const auto stop = t.stopAtFace({0.7, 0.0, -0.05}, {0.55, 0.0, -0.05}, 1e-4);
  ASSERT_TRUE(stop);
  EXPECT_EQ(stop->normal, Eigen::Vector3d(1, 0, 0));
  EXPECT_NEAR(stop->point.x(), 0.6 + 1e-4, 1e-12);
  // Coming down over the upper level, it lands on its top.
  EXPECT_FALSE(t.stopAtFace({0.5, 0.0, 0.05}, {0.5, 0.0, -0.01}, 1e-4));
}

TileField tiles(std::uint64_t seed) {
  TileField f;
  f.x_lo = 0.0, f.x_hi = 2.0, f.y_lo = -0.5, f.y_hi = 0.5;
  f.size = 0.04;  // 50 x 25 tiles
  f.height_lo = 0.01, f.height_hi = 0.05;
  f.seed = seed;
  return f;
}

double tileTop(const Terrain& t, int i, int j) { return t.surfaceHeight(0.02 + 0.04 * i, -0.48 + 0.04 * j); }

TEST(TerrainTiles, TopsAreDrawnUniformlyFromTheHeightsAndTheSameForTheSameSeed) {
  const Terrain a({}, {}, {tiles(7)}), b({}, {}, {tiles(7)}), other({}, {}, {tiles(8)});
  double sum = 0.0, lowest = 1.0, highest = -1.0;
  int differ = 0;
  for (int j = 0; j < 25; ++j)
    for (int i = 0; i < 50; ++i) {
      const double top = tileTop(a, i, j);
      EXPECT_EQ(top, tileTop(b, i, j));
      if (top != tileTop(other, i, j)) ++differ;
      sum += top;
      lowest = std::min(lowest, top);
      highest = std::max(highest, top);
    }
  EXPECT_GE(lowest, 0.01);
  EXPECT_LT(highest, 0.05);
  // 1250 uniform tops: the mean within 3 standard errors (0.04 / sqrt(12 * 1250)) of 0.03.
  EXPECT_NEAR(sum / 1250, 0.03, 0.001);
  EXPECT_GT(highest - lowest, 0.035);
  EXPECT_GT(differ, 1200) << "another seed, other tiles";
}

TEST(TerrainTiles, TheFirstTopIsTheGeneratorsFirstNumberOnEveryPlatform) {
  // std::mt19937_64 is specified bit for bit; the top is 53 of its bits scaled, with no
  // std distribution in between (those differ between standard libraries).
  std::mt19937_64 reference(7);
  const double expected = 0.01 + 0.04 * (double(reference() >> 11) * 0x1.0p-53);
  EXPECT_EQ(tileTop(Terrain({}, {}, {tiles(7)}), 0, 0), expected);
  // Row by row along x: the second number is the tile next to it in x.
  const double second = 0.01 + 0.04 * (double(reference() >> 11) * 0x1.0p-53);
  EXPECT_EQ(tileTop(Terrain({}, {}, {tiles(7)}), 1, 0), second);
}

TEST(TerrainTiles, EdgesBelongToTheHigherTileAndTheFieldEndsAtItsRegion) {
  TileField f = tiles(3);
  f.x_hi = 0.10;  // 2.5 tiles along x: the last column is cut at the region's edge
  const Terrain t({}, {}, {f});
  const double first = t.surfaceHeight(0.02, 0.0), second = t.surfaceHeight(0.06, 0.0);
  EXPECT_EQ(t.surfaceHeight(0.04, 0.0), std::max(first, second));
  EXPECT_GE(t.surfaceHeight(0.099, 0.0), 0.01) << "the cut column";
  EXPECT_EQ(t.surfaceHeight(0.1001, 0.0), 0.0) << "past the region, the floor";
  EXPECT_EQ(t.surfaceHeight(0.05, 0.5001), 0.0);
}

TEST(TerrainTiles, AFootMovingTowardsAHigherTileStopsAtItsFace) {
  const Terrain t({}, {}, {tiles(11)});
  // Find two neighbours along x, the second higher, and move from over the first into the second.
  for (int i = 0; i + 1 < 50; ++i) {
    const double low = tileTop(t, i, 12), high = tileTop(t, i + 1, 12);
    if (high < low + 0.01) continue;
    const double face = 0.04 * (i + 1), y = -0.48 + 0.04 * 12;
    const double z = 0.5 * (low + high);
    const auto stop = t.stopAtFace({face - 0.01, y, z}, {face + 0.01, y, z}, 1e-4);
    ASSERT_TRUE(stop);
    EXPECT_EQ(stop->normal, Eigen::Vector3d(-1, 0, 0));
    EXPECT_NEAR(stop->point.x(), face - 1e-4, 1e-12);
    EXPECT_TRUE(t.segmentHitsBlock({face - 0.01, y, z + 0.1}, {face + 0.01, y, z - 0.003}, 0.0)) << "a tibia across";
    EXPECT_FALSE(t.insideBlock({face - 0.01, y, z}, 0.0));
    return;
  }
  FAIL() << "no higher neighbour by 1 cm in the row";
}

}  // namespace
}  // namespace walknet
