// Tests for src/sim/worlds/ and src/sim/settle.cpp.
// The worlds of seed Section 3.2 as built (docs/WORLDS.md): every obstacle where its config says, read back
// from the ODE geoms of a real scene; seeded; obstacle contacts are support.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/config.h"
#include "sim/ode/ode_scene.h"
#include "sim/scene_config.h"
#include "sim/settle.h"
#include "sim/worlds/layout.h"

namespace snakebot::sim {
using namespace ode;
namespace {

constexpr double kR = 0.2, kD = 0.4;  // default segment radius and diameter
constexpr double kEps = 1e-9;

std::vector<Obstacle> built(const std::vector<std::string>& sets) {
  Config c = load_config({}, sets);
  OdeScene scene(scene_config(c), start_obstacles(c.world, scene_config(c)));
  return scene.world().obstacles();
}

double bottom(const Obstacle& o) { return o.position[2] - o.size[2] / 2; }

TEST(WorldLayout, FlatIsTheGroundAlone) { EXPECT_TRUE(built({}).empty()); }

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

TEST(WorldLayout, BuriedBodyStartsUnderBoxesAndWhereItLay) {
  Config c = load_config({}, {"world.name=burial"});
  OdeScene scene(scene_config(c), start_obstacles(c.world, scene_config(c)));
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

TEST(WorldLayout, TheSameSeedBuildsTheSameWorldAndAnotherSeedAnother) {
  for (const char* world : {"rugged", "boxes", "burial"}) {
    auto layout = [&](int seed) {
      const Config c = load_config({}, {std::string("world.name=") + world, "world.seed=" + std::to_string(seed)});
      return build_world_layout(c.world, c.body);
    };
    EXPECT_EQ(layout(1).obstacles, layout(1).obstacles) << world;
    EXPECT_NE(layout(1).obstacles, layout(2).obstacles) << world;
  }
}

TEST(WorldLayout, ObstacleContactsAreSupport) {
  Config c = load_config();
  World world(c.physics, c.contact, c.body.radius);
  SnakeBody body(world, c.body, c.actuator);
  // A static slab 0.1 high under the whole body, the body laid on it.
  Obstacle slab;
  slab.size = {2, 8, 0.1};
  slab.position = {0, 2.8, 0.05};
  world.add_obstacle(slab);
  for (int s = 0; s < body.segments(); ++s) {
    const dReal* p = dBodyGetPosition(body.sphere(s));
    dBodySetPosition(body.sphere(s), p[0], p[1], p[2] + 0.1);
  }
  for (int i = 0; i < 20; ++i) world.step(0.005);
  for (int s = 0; s < body.segments(); ++s) {
    EXPECT_TRUE(world.supported(s)) << s;
    EXPECT_NEAR(dBodyGetPosition(body.sphere(s))[2], kR + 0.1, 1e-4);  // on the slab, not through it
  }
}

}  // namespace
}  // namespace snakebot::sim
