// Tests for src/sim/worlds/rugged.cpp: the rugged world's field of obstacles (seed Fig. 10), static or dynamic.
#include "sim/worlds/layout.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "support/worlds.h"

namespace snakebot::sim {
namespace {

using test::bottom;
using test::built;
using test::kD;
using test::kEps;
using test::kR;

TEST(WorldLayout, RuggedHas200StaticObstaclesOfSizesInRange) {
  auto rocks = built({"world.name=rugged"});
  ASSERT_EQ(rocks.size(), 200u);
  double smallest = 1, largest = 0;
  for (const Obstacle& o : rocks) {
    EXPECT_FALSE(o.dynamic);
    EXPECT_DOUBLE_EQ(o.size[0], o.size[1]);
    EXPECT_DOUBLE_EQ(o.size[0], o.size[2]);
    EXPECT_NEAR(bottom(o), 0.0, kEps);  // standing on the ground
    // Within +-1.5 body lengths of the start (0, 2.8), and not on the body at rest.
    EXPECT_LE(std::abs(o.position[0]), 9.0);
    EXPECT_LE(std::abs(o.position[1] - 2.8), 9.0);
    const double reach = o.size[0] * std::sqrt(0.5);
    EXPECT_FALSE(std::abs(o.position[0]) < kR + reach && o.position[1] > -kR - reach &&
                 o.position[1] < 29 * kR + reach);
    smallest = std::min(smallest, o.size[0]);
    largest = std::max(largest, o.size[0]);
  }
  EXPECT_GE(smallest, 0.1 * kD);  // seed: sizes uniform in 0.1 .. 1 diameter
  EXPECT_LE(largest, 1.0 * kD);
  EXPECT_LT(smallest, 0.15 * kD);  // and they do span the range
  EXPECT_GT(largest, 0.95 * kD);
}

// world.rugged_obstacles = "dynamic" (ours, for the sensitivity study): the same kind of field, as boxes of
// the box worlds' density that start apart from each other; "static" is the default and is unchanged.
TEST(WorldLayout, DynamicRuggedObstaclesAreBoxesOfTheBoxDensityThatDoNotOverlap) {
  const auto rocks = built({"world.name=rugged", "world.rugged_obstacles=dynamic", "world.rugged_count=60"});
  ASSERT_EQ(rocks.size(), 60u);
  const double density = 0.25 / (kD * kD * kD);  // box_mass per box of one diameter
  for (std::size_t i = 0; i < rocks.size(); ++i) {
    EXPECT_TRUE(rocks[i].dynamic);
    EXPECT_NEAR(rocks[i].mass, density * std::pow(rocks[i].size[0], 3), 1e-9);
    for (std::size_t k = 0; k < i; ++k) {
      const double dx = rocks[i].position[0] - rocks[k].position[0], dy = rocks[i].position[1] - rocks[k].position[1];
      EXPECT_GE(std::hypot(dx, dy), (rocks[i].size[0] + rocks[k].size[0]) * std::sqrt(0.5) - 0.01) << i << " " << k;
    }
  }
  const auto fixed = built({"world.name=rugged", "world.rugged_count=60"});
  for (const Obstacle& o : fixed) EXPECT_FALSE(o.dynamic);
}

}  // namespace
}  // namespace snakebot::sim
