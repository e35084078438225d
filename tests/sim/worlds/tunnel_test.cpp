// Tests for src/sim/worlds/tunnel.cpp: the walls of the tunnel world (seed Fig. 6) where its config says.
#include "sim/worlds/tunnel.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "support/worlds.h"

namespace snakebot::sim {
namespace {

using test::bottom;
using test::built;
using test::kD;
using test::kEps;

TEST(WorldLayout, TunnelWallsAreWhereTheConfigSays) {
  for (double width : {3.0, 5.0}) {
    auto walls = built({"world.name=tunnel", "world.tunnel_width_diameters=" + std::to_string(width)});
    ASSERT_EQ(walls.size(), 2u);
    std::sort(walls.begin(), walls.end(), [](auto& a, auto& b) { return a.position[0] < b.position[0]; });
    const Obstacle &left = walls[0], &right = walls[1];
    // Inner faces width diameters apart, centred on the body's axis x = 0.
    EXPECT_NEAR(left.position[0] + left.size[0] / 2, -width * kD / 2, kEps);
    EXPECT_NEAR(right.position[0] - right.size[0] / 2, width * kD / 2, kEps);
    for (const Obstacle& w : walls) {
      EXPECT_FALSE(w.dynamic);
      EXPECT_NEAR(w.size[0], 1.0 * kD, kEps);  // wall_thickness_diameters = 1
      EXPECT_NEAR(w.size[1], 2 * 6.0, kEps);   // tunnel_length_bodies = 2, body length 6
      EXPECT_NEAR(w.position[1], 2.8, kEps);   // centred on the body's centre of mass
      EXPECT_NEAR(w.size[2], 1.0 * kD, kEps);  // tunnel_height_diameters = 1
      EXPECT_NEAR(bottom(w), 0.0, kEps);
      EXPECT_EQ(w.orientation, (Quat{1, 0, 0, 0}));  // parallel to the long axis
    }
  }
}

}  // namespace
}  // namespace snakebot::sim
