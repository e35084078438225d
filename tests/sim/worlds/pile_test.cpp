// Tests for src/sim/worlds/pile.cpp: a stepped pile's layers, counts, spacing and jitter, on constructed specs.
#include "sim/worlds/pile.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>

namespace snakebot::sim::worlds {
namespace {

// A pile 3 columns wide over y in [0, 2.25]: with edge 0.4 and pitch 0.5, rows = (2.25 - 0.4) / 0.5 + 1 = 4
// (truncated), so layer 0 holds 3 x 4 = 12 boxes, layer 1 2 x 3 = 6, layer 2 1 x 2 = 2, layer 3 1 x 1 ...
PileSpec spec(int count) {
  PileSpec s;
  s.x_centre = 1.0;
  s.y_min = 0;
  s.y_max = 2.25;
  s.base_cols = 3;
  s.count = count;
  s.edge = 0.4;
  s.mass = 0.25;
  s.base_z = 0.1;
  return s;
}

// The layer of a box from its height: base_z + edge / 2 + layer * 1.02 * edge.
int layer_of(const Obstacle& o) { return static_cast<int>(std::lround((o.position[2] - 0.1 - 0.2) / (1.02 * 0.4))); }

TEST(WorldPile, TheWidthOfABottomLayerIsItsCubesAtThePitch) {
  EXPECT_DOUBLE_EQ(pile_width(1, 0.4), 0.4);
  EXPECT_DOUBLE_EQ(pile_width(3, 0.4), (2 * 1.25 + 1) * 0.4);
}

TEST(WorldPile, LayersFillBottomUpEachOneColumnAndRowSmaller) {
  WorldRng rng(1);
  const auto boxes = stepped_pile(spec(21), rng);
  ASSERT_EQ(boxes.size(), 21u);
  std::map<int, int> per_layer;
  for (const Obstacle& o : boxes) ++per_layer[layer_of(o)];
  EXPECT_EQ(per_layer, (std::map<int, int>{{0, 12}, {1, 6}, {2, 2}, {3, 1}}));
}

TEST(WorldPile, EveryBoxIsADynamicCubeOfTheSpecNearItsCell) {
  WorldRng rng(7);
  for (const Obstacle& o : stepped_pile(spec(12), rng)) {  // the bottom layer alone
    EXPECT_TRUE(o.dynamic);
    EXPECT_EQ(o.mass, 0.25);
    EXPECT_EQ(o.size, (Vec3{0.4, 0.4, 0.4}));
    EXPECT_DOUBLE_EQ(o.position[2], 0.1 + 0.2);  // resting its underside on base_z
    // Columns at x = 1 + (-1, 0, 1) * 0.5 and rows at y = 1.125 + (-1.5 .. 1.5) * 0.5, jittered by at most 0.05 edges.
    const double dx = (o.position[0] - 1.0) / 0.5, dy = (o.position[1] - 1.125) / 0.5 + 1.5;
    EXPECT_NEAR(dx, std::round(dx), 0.05 * 0.4 / 0.5 + 1e-12);
    EXPECT_NEAR(dy, std::round(dy), 0.05 * 0.4 / 0.5 + 1e-12);
    // Turned about the vertical only, by at most 8 degrees: q = (cos a/2, 0, 0, sin a/2).
    EXPECT_EQ(o.orientation[1], 0.0);
    EXPECT_EQ(o.orientation[2], 0.0);
    EXPECT_LE(std::abs(2 * std::asin(o.orientation[3])), 8.0 * std::numbers::pi / 180 + 1e-12);
  }
}

TEST(WorldPile, AnyBoxesThatFitAreAPileEvenOnANarrowStrip) {
  PileSpec s = spec(3);
  s.y_max = 0.1;  // narrower than one cube: still one row
  s.base_cols = 1;
  WorldRng rng(3);
  const auto boxes = stepped_pile(s, rng);
  ASSERT_EQ(boxes.size(), 3u);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(layer_of(boxes[k]), k);  // a column of three, one per layer
}

TEST(WorldPile, TheSameGeneratorStateBuildsTheSamePile) {
  WorldRng a(5), b(5), c(6);
  const auto first = stepped_pile(spec(15), a);
  EXPECT_EQ(first, stepped_pile(spec(15), b));
  EXPECT_NE(first, stepped_pile(spec(15), c));
  WorldRng none(5);
  EXPECT_TRUE(stepped_pile(spec(0), none).empty());
}

}  // namespace
}  // namespace snakebot::sim::worlds
