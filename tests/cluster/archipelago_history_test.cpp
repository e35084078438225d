// Tests for cluster/archipelago_history.cpp: the combined row of the archipelago as one population, its JSON
// form, and the global stagnation count.
#include <gtest/gtest.h>

#include <vector>

#include "cluster/archipelago_history.h"
#include "gp/termination.h"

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
  EXPECT_EQ(a.all.generation, 3);
  EXPECT_EQ(a.all.best, 9);
  EXPECT_EQ(a.best_island, 1);
  EXPECT_DOUBLE_EQ(a.all.mean, 21.0 / 6);
  EXPECT_DOUBLE_EQ(a.all.median, 3);  // of 0 1 2 4 5 9
  EXPECT_EQ(a.all.worst, 0);
  EXPECT_EQ(a.all.evaluations, 5);
  EXPECT_EQ(a.all.seconds, 2.5);
  EXPECT_EQ(a.island_best, (std::vector<double>{5, 9}));
  EXPECT_EQ(archipelago_row_from_json(to_json(a)), a);
}

// archipelago.json keeps the keys and their order it had before the row held a gp::GenerationStats.
TEST(ClusterHistory, JsonRowKeepsItsKeysInTheirOrder) {
  const ArchipelagoRow a = combine({island(3, 5, {1, 5, 2}, 3, 1.5), island(3, 9, {9, 0, 4}, 2, 2.5)});
  EXPECT_EQ(to_json(a).dump(),
            R"({"generation":3,"best":9.0,"mean":3.5,"median":3.0,"worst":0.0,"best_island":1,"best_valid":true,)"
            R"("best_heading_deg":0.0,"evaluations":5,"cache_hits":0,"island_best":[5.0,9.0],"seconds":2.5})");
}

TEST(ClusterHistory, StagnationCountsGenerationsSinceTheGlobalBestImproved) {
  std::vector<ArchipelagoRow> rows;
  for (double best : {1.0, 3.0, 3.0, 2.0}) {
    ArchipelagoRow r;
    r.all.best = best;
    r.all.best_valid = true;
    r.all.evaluations = 2;
    rows.push_back(r);
  }
  EXPECT_EQ(gp::generations_without_improvement(as_one_population(rows)), 2);
  rows.back().all.best = 4;
  EXPECT_EQ(gp::generations_without_improvement(as_one_population(rows)), 0);
  rows.back().all.best_valid = false;  // an invalid best never beats a valid one
  EXPECT_EQ(gp::generations_without_improvement(as_one_population(rows)), 2);
  EXPECT_EQ(gp::trials_spent(as_one_population(rows)), 8);
}

}  // namespace
}  // namespace snakebot::cluster
