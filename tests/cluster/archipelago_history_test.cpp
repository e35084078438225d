// Tests for cluster/archipelago_history.cpp: the combined row of the archipelago as one population and the
// global stagnation count.
#include <gtest/gtest.h>

#include <vector>

#include "cluster/archipelago_history.h"

namespace snakebot::cluster {
namespace {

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

TEST(ClusterHistory, CombinedRowIsTheArchipelagoAsOnePopulation) {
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

TEST(ClusterHistory, StagnationCountsGenerationsSinceTheGlobalBestImproved) {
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
}  // namespace snakebot::cluster
