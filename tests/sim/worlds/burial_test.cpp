// Tests for src/sim/worlds/burial.cpp: the burial world (seed Fig. 9), the body under settled boxes.
#include "sim/worlds/layout.h"

#include <gtest/gtest.h>

#include <cmath>

#include "support/worlds.h"

namespace snakebot::sim {
namespace {

using test::bottom;
using test::kD;
using test::kR;

TEST(WorldLayout, BuriedBodyStartsUnderBoxesAndWhereItLay) {
  Config c = load_config({}, {"world.name=burial"});
  ode::OdeScene scene(scene_config(c), start_obstacles(c.world, scene_config(c)));
  auto boxes = scene.world().obstacles();
  ASSERT_EQ(boxes.size(), 80u);
  int over_body = 0;
  for (const Obstacle& o : boxes)
    if (std::abs(o.position[0]) < kR && bottom(o) > 2 * kR - 0.05 * kD) ++over_body;
  EXPECT_GE(over_body, 20) << "boxes resting above the body";
  // Settling held the body still: it starts in its rest pose, at rest.
  for (int i = 0; i < scene.body().segments(); ++i) {
    const dReal* p = dBodyGetPosition(scene.body().sphere(i));
    EXPECT_EQ(p[0], 0.0);
    EXPECT_DOUBLE_EQ(p[1], 2 * kR * i);
    EXPECT_DOUBLE_EQ(p[2], kR);
    EXPECT_EQ(dBodyGetLinearVel(scene.body().sphere(i))[2], 0.0);
  }
}

}  // namespace
}  // namespace snakebot::sim
