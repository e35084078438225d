// Tests for cluster/island_settings.cpp: per-island seeds and the settings' JSON.
#include <gtest/gtest.h>

#include <set>

#include "cluster/island_settings.h"

namespace snakebot::cluster {
namespace {

TEST(ClusterSettings, IslandZeroKeepsTheRunSeedAndTheOthersDiffer) {
  EXPECT_EQ(island_seed(42, 0), 42);
  std::set<long long> seeds;
  for (int r = 0; r < 100; ++r) {
    EXPECT_GE(island_seed(42, r), 0);
    seeds.insert(island_seed(42, r));
  }
  EXPECT_EQ(seeds.size(), 100u);
  EXPECT_NE(island_seed(42, 1), island_seed(43, 1));
}

TEST(ClusterSettings, JsonRoundTrip) {
  const IslandSettings s{3, 4, Topology::All};
  EXPECT_EQ(island_settings_from_json(to_json(s), "t"), s);
}

}  // namespace
}  // namespace snakebot::cluster
