// Tests for src/sim/worlds/boxes.cpp: the boxes world (seed Fig. 8), two piles beside the body.
#include "sim/worlds/layout.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "support/worlds.h"

namespace snakebot::sim {
namespace {

using test::built;
using test::kD;
using test::kEps;

TEST(WorldLayout, BoxesAreTwoPilesOfDynamicBoxesBesideTheBody) {
  auto boxes = built({"world.name=boxes"});
  ASSERT_EQ(boxes.size(), 80u);
  int west = 0, east = 0;
  for (const Obstacle& o : boxes) {
    EXPECT_TRUE(o.dynamic);
    EXPECT_NEAR(o.mass, 0.25, 1e-12);
    EXPECT_NEAR(o.size[0], kD, kEps);
    // The inner edge of each pile is 2 diameters from the axis (boxes are jittered by 0.05 edges).
    EXPECT_GT(std::abs(o.position[0]) - o.size[0] / 2, 2 * kD - 0.05 * o.size[0]);
    (o.position[0] < 0 ? west : east)++;
  }
  EXPECT_EQ(west, 40);
  EXPECT_EQ(east, 40);
  const double top = std::max_element(boxes.begin(), boxes.end(), [](auto& a, auto& b) {
                       return a.position[2] < b.position[2];
                     })->position[2];
  EXPECT_GT(top, 2 * kD);  // a pile, not a carpet: boxes lie on boxes
}

}  // namespace
}  // namespace snakebot::sim
