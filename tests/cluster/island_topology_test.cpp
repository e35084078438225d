// Tests for cluster/island_topology.cpp: who sends migrants to whom (ring, all), and the names.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "cluster/island_topology.h"

namespace snakebot::cluster {
namespace {

TEST(ClusterTopology, RingSendsToTheNextAndReceivesFromThePrevious) {
  EXPECT_EQ(destinations(Topology::Ring, 0, 3), std::vector<int>{1});
  EXPECT_EQ(destinations(Topology::Ring, 2, 3), std::vector<int>{0});
  EXPECT_EQ(sources(Topology::Ring, 0, 3), std::vector<int>{2});
  EXPECT_EQ(destinations(Topology::All, 1, 3), (std::vector<int>{0, 2}));
  EXPECT_EQ(sources(Topology::All, 1, 3), (std::vector<int>{0, 2}));
  EXPECT_TRUE(destinations(Topology::Ring, 0, 1).empty());
  EXPECT_TRUE(sources(Topology::All, 0, 1).empty());
  // Every island's destinations are exactly the islands that list it as a source.
  for (Topology t : {Topology::Ring, Topology::All})
    for (int k = 2; k <= 5; ++k)
      for (int r = 0; r < k; ++r)
        for (int d : destinations(t, r, k)) {
          const std::vector<int> s = sources(t, d, k);
          EXPECT_NE(std::find(s.begin(), s.end(), r), s.end());
        }
  EXPECT_EQ(topology_named("all"), Topology::All);
  EXPECT_FALSE(topology_named("star").has_value());
}

}  // namespace
}  // namespace snakebot::cluster
