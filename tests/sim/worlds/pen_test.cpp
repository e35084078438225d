// Tests for src/sim/worlds/pen.cpp: the four walls of the pen world (seed Fig. 11) around the start.
#include "sim/worlds/layout.h"

#include <gtest/gtest.h>

#include <cmath>

#include "support/worlds.h"

namespace snakebot::sim {
namespace {

using test::bottom;
using test::built;
using test::kD;
using test::kEps;
using test::kR;

TEST(WorldLayout, PenWallsAreOneDiameterHighAroundTheStart) {
  auto walls = built({"world.name=pen"});
  ASSERT_EQ(walls.size(), 4u);
  // The clear inside: the body's rest footprint [-R, R] x [-R, 29 R] grown by the 2-diameter margin.
  const double x0 = -kR - 2 * kD, x1 = kR + 2 * kD, y0 = -kR - 2 * kD, y1 = 29 * kR + 2 * kD;
  int west = 0, east = 0, south = 0, north = 0;
  for (const Obstacle& w : walls) {
    EXPECT_FALSE(w.dynamic);
    EXPECT_NEAR(w.size[2], kD, kEps);  // seed Fig. 11: as high as one diameter
    EXPECT_NEAR(bottom(w), 0.0, kEps);
    const double lo_x = w.position[0] - w.size[0] / 2, hi_x = w.position[0] + w.size[0] / 2;
    const double lo_y = w.position[1] - w.size[1] / 2, hi_y = w.position[1] + w.size[1] / 2;
    const bool spans_y = lo_y <= y0 + kEps && hi_y >= y1 - kEps, spans_x = lo_x <= x0 + kEps && hi_x >= x1 - kEps;
    if (std::abs(hi_x - x0) < kEps && spans_y) ++west;
    if (std::abs(lo_x - x1) < kEps && spans_y) ++east;
    if (std::abs(hi_y - y0) < kEps && spans_x) ++south;
    if (std::abs(lo_y - y1) < kEps && spans_x) ++north;
  }
  EXPECT_EQ(west + east + south + north, 4);  // each wall closes one whole side
  EXPECT_EQ(west * east * south * north, 1);
}

}  // namespace
}  // namespace snakebot::sim
