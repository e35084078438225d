// The island model's pure parts: topology, per-island seeds, the combined history and the global
// stagnation count.
#include <gtest/gtest.h>

#include <set>

#include "dist/archipelago_history.h"
#include "dist/island_settings.h"
#include "dist/island_topology.h"

namespace snakebot::dist {
namespace {

TEST(DistTopology, RingSendsToTheNextAndReceivesFromThePrevious) {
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

TEST(DistSettings, IslandZeroKeepsTheRunSeedAndTheOthersDiffer) {
  EXPECT_EQ(island_seed(42, 0), 42);
  std::set<long long> seeds;
  for (int r = 0; r < 100; ++r) {
    EXPECT_GE(island_seed(42, r), 0);
    seeds.insert(island_seed(42, r));
  }
  EXPECT_EQ(seeds.size(), 100u);
  EXPECT_NE(island_seed(42, 1), island_seed(43, 1));
}

TEST(DistSettings, JsonRoundTrip) {
  const IslandSettings s{3, 4, Topology::All};
  EXPECT_EQ(island_settings_from_json(to_json(s), "t"), s);
}

IslandReport island(int generation, double best, std::vector<double> fitness, int evaluations, double seconds) {
  IslandReport r;
  r.row.generation = generation;
  r.row.best = best;
  r.row.best_valid = true;
  r.row.evaluations = evaluations;
  r.row.seconds = seconds;
  r.fitness = std::move(fitness);
  return r;
}

TEST(DistHistory, CombinedRowIsTheArchipelagoAsOnePopulation) {
  const ArchipelagoRow a = combine({island(3, 5, {1, 5, 2}, 3, 1.5), island(3, 9, {9, 0, 4}, 2, 2.5)});
  EXPECT_EQ(a.generation, 3);
  EXPECT_EQ(a.best, 9);
  EXPECT_EQ(a.best_island, 1);
  EXPECT_DOUBLE_EQ(a.mean, 21.0 / 6);
  EXPECT_DOUBLE_EQ(a.median, 3);  // of 0 1 2 4 5 9
  EXPECT_EQ(a.worst, 0);
  EXPECT_EQ(a.evaluations, 5);
  EXPECT_EQ(a.seconds, 2.5);
  EXPECT_EQ(a.island_best, (std::vector<double>{5, 9}));
  EXPECT_EQ(archipelago_row_from_json(to_json(a)), a);
}

TEST(DistHistory, StagnationCountsGenerationsSinceTheGlobalBestImproved) {
  std::vector<ArchipelagoRow> rows;
  for (double best : {1.0, 3.0, 3.0, 2.0}) {
    ArchipelagoRow r;
    r.best = best;
    r.best_valid = true;
    rows.push_back(r);
  }
  EXPECT_EQ(generations_without_improvement(rows), 2);
  rows.back().best = 4;
  EXPECT_EQ(generations_without_improvement(rows), 0);
  rows.back().best_valid = false;  // an invalid best never beats a valid one
  EXPECT_EQ(generations_without_improvement(rows), 2);
}

}  // namespace
}  // namespace snakebot::dist
