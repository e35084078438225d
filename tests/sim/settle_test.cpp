// Tests for src/sim/settle.cpp: where a world's obstacles are when the trial starts: as built in a static
// world; in a world of dynamic boxes, where settling leaves them, the same for every trial of that world.
#include "sim/settle.h"

#include <gtest/gtest.h>

#include "core/config.h"
#include "sim/worlds/layout.h"

namespace snakebot::sim {
namespace {

// The obstacles a trial of `c` starts among, and those settling gives from scratch.
std::vector<Obstacle> start_of(const Config& c) { return start_obstacles(c.world, scene_config(c)); }
std::vector<Obstacle> settled_of(const Config& c) { return settle_obstacles(c.world, scene_config(c)); }

TEST(Settle, AStaticWorldStartsAsBuilt) {
  for (const char* world : {"flat", "rugged", "pen", "tunnel"}) {
    const Config c = load_config({}, {std::string("world.name=") + world});
    EXPECT_EQ(start_of(c), build_world_layout(c.world, c.body).obstacles) << world;
    EXPECT_EQ(settled_of(c), build_world_layout(c.world, c.body).obstacles) << world;
  }
}

TEST(Settle, BoxesStartWhereSettlingLeavesThemWhateverTheTrialsLength) {
  // A short settling of a small pile on the body keeps this fast; the physics is the campaign's.
  const std::vector<std::string> world = {"world.name=burial", "world.box_count=20", "world.settle_s=0.25"};
  const Config c = load_config({}, world);
  const std::vector<Obstacle> built = build_world_layout(c.world, c.body).obstacles, settled = settled_of(c);
  ASSERT_EQ(settled.size(), built.size());
  int fell = 0;
  for (std::size_t i = 0; i < built.size(); ++i) fell += settled[i].position[2] < built[i].position[2] - 1e-3;
  EXPECT_GT(fell, 0);               // they started apart, with gaps, and fell into place
  EXPECT_EQ(start_of(c), settled);  // the cache holds what settling from scratch gives, bit for bit
  // What settling does not read (the trial's length, damage, the task) shares the settled boxes.
  std::vector<std::string> other = world;
  other.insert(other.end(), {"trial.steps=60", "damage.spec=k:2", "fitness.task=forward"});
  EXPECT_EQ(start_of(load_config({}, other)), settled);
  // What it reads (the world's seed) does not.
  other = world;
  other.push_back("world.seed=2");
  EXPECT_NE(start_of(load_config({}, other)), settled);
}

}  // namespace
}  // namespace snakebot::sim
