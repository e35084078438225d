// Tests for src/sim/worlds/layout.cpp: the world a config names, built from its seed.
#include "sim/worlds/layout.h"

#include <gtest/gtest.h>

#include "support/worlds.h"

namespace snakebot::sim {
namespace {

using test::built;

// The layout of the world load_config({}, sets) describes.
WorldLayout layout_of(const std::vector<std::string>& sets) {
  const Config c = load_config({}, sets);
  return build_world_layout(c.world, c.body);
}

TEST(WorldLayout, FlatIsTheGroundAlone) { EXPECT_TRUE(built({}).empty()); }

TEST(WorldLayout, TheSameSeedBuildsTheSameWorldAndAnotherSeedAnother) {
  for (const char* world : {"rugged", "boxes", "burial"}) {
    auto layout = [&](int seed) {
      return layout_of({std::string("world.name=") + world, "world.seed=" + std::to_string(seed)});
    };
    EXPECT_EQ(layout(1).obstacles, layout(1).obstacles) << world;
    EXPECT_NE(layout(1).obstacles, layout(2).obstacles) << world;
  }
}

TEST(WorldLayout, TheObstacleWorldsAreTheFourOfRobustness) {
  EXPECT_EQ(obstacle_worlds(),
            (std::vector<WorldKind>{WorldKind::Boxes, WorldKind::Burial, WorldKind::Rugged, WorldKind::Pen}));
}

TEST(WorldLayout, OnlyTheWorldsOfDynamicBoxesSettle) {
  for (const char* world : {"boxes", "burial"})
    EXPECT_DOUBLE_EQ(layout_of({std::string("world.name=") + world, "world.settle_s=1.5"}).settle_s, 1.5) << world;
  for (const char* world : {"flat", "rugged", "pen", "tunnel"})
    EXPECT_EQ(layout_of({std::string("world.name=") + world, "world.settle_s=1.5"}).settle_s, 0.0) << world;
}

}  // namespace
}  // namespace snakebot::sim
