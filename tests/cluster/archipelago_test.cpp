// Tests for src/cluster/archipelago.cpp, the rules of the island loop that need no MPI: each island's
// engine parameters (island 0 keeps the run's seed, no island has a stagnation rule of its own), the
// migration schedule, and the archipelago's termination (the first rule any island fired, else stagnation
// of the global best). The loop itself runs across ranks in tests/cluster/mpi/archipelago_test.cpp.
#include "cluster/archipelago.h"

#include <gtest/gtest.h>

#include <limits>
#include <optional>
#include <vector>

#include "gp/termination.h"

namespace snakebot::cluster {
namespace {

TEST(Archipelago, IslandZeroKeepsTheRunsSeedAndEveryOtherIslandHasItsOwn) {
  GpParams gp = load_config().gp;
  gp.seed = 1234;
  EXPECT_EQ(island_gp(gp, 0).seed, 1234);  // a lone island is a plain `evolve`
  EXPECT_EQ(island_gp(gp, 1).seed, island_seed(1234, 1));
  EXPECT_NE(island_gp(gp, 1).seed, 1234);
  EXPECT_NE(island_gp(gp, 2).seed, island_gp(gp, 1).seed);
}

TEST(Archipelago, NoIslandHasAStagnationRuleOfItsOwnAndTheRestIsTheRunsParameters) {
  GpParams gp = load_config().gp;
  gp.stagnation = 3;
  gp.population = 17;
  gp.generations = 9;
  gp.target_fitness = 55;
  for (int rank : {0, 1, 5}) {
    const GpParams local = island_gp(gp, rank);
    EXPECT_EQ(local.stagnation, std::numeric_limits<int>::max()) << rank;
    EXPECT_EQ(local.population, 17);
    EXPECT_EQ(local.generations, 9);
    EXPECT_EQ(local.target_fitness, 55);
  }
  EXPECT_EQ(gp.stagnation, 3);  // the archipelago's own rule keeps it
}

std::vector<int> migration_generations(int islands, int interval, int up_to) {
  IslandSettings s;
  s.migration_interval = interval;
  std::vector<int> into;
  for (int g = 0; g <= up_to; ++g)
    if (migrates_into(g, islands, s)) into.push_back(g);
  return into;
}

TEST(Archipelago, MigrantsEnterGenerationsMTwoMAndSoOnNeverGenerationZero) {
  EXPECT_EQ(migration_generations(2, 2, 7), (std::vector<int>{2, 4, 6}));
  EXPECT_EQ(migration_generations(3, 5, 16), (std::vector<int>{5, 10, 15}));
  EXPECT_EQ(migration_generations(2, 1, 3), (std::vector<int>{1, 2, 3}));
}

TEST(Archipelago, ALoneIslandNeverMigrates) { EXPECT_TRUE(migration_generations(1, 1, 10).empty()); }

IslandReport running() { return IslandReport{}; }
IslandReport stopped(gp::StopReason reason) {
  IslandReport r;
  r.stopped = reason;
  return r;
}

// The archipelago's rows with these global bests (all valid), each island's best alongside.
std::vector<ArchipelagoRow> history(const std::vector<double>& bests, const std::vector<std::vector<double>>& islands) {
  std::vector<ArchipelagoRow> rows;
  for (std::size_t g = 0; g < bests.size(); ++g) {
    ArchipelagoRow a;
    a.all.generation = static_cast<int>(g);
    a.all.best = bests[g];
    a.all.best_valid = true;
    a.island_best = islands[g];
    rows.push_back(a);
  }
  return rows;
}

GpParams stagnation_after(int generations) {
  GpParams gp = load_config().gp;
  gp.stagnation = generations;
  return gp;
}

TEST(Archipelago, NothingStopsWhileNoIslandStoppedAndTheGlobalBestImproves) {
  EXPECT_EQ(archipelago_stop(stagnation_after(2), {running(), running()}, history({1, 2, 3}, {{1, 0}, {2, 1}, {2, 3}})),
            std::nullopt);
}

TEST(Archipelago, OneIslandsRuleStopsEveryIsland) {
  EXPECT_EQ(archipelago_stop(stagnation_after(10), {running(), stopped(gp::StopReason::Target), running()},
                             history({1, 2}, {{1, 0, 0}, {0, 2, 0}})),
            gp::StopReason::Target);
}

TEST(Archipelago, OfSeveralIslandsRulesTheFirstInTerminationsOrderWins) {
  const auto rows = history({1, 2}, {{1, 0}, {0, 2}});
  const GpParams gp = stagnation_after(10);
  EXPECT_EQ(archipelago_stop(gp, {stopped(gp::StopReason::Generations), stopped(gp::StopReason::Target)}, rows),
            gp::StopReason::Target);
  EXPECT_EQ(archipelago_stop(gp, {stopped(gp::StopReason::Target), stopped(gp::StopReason::Generations)}, rows),
            gp::StopReason::Target);
  EXPECT_EQ(archipelago_stop(gp, {stopped(gp::StopReason::Trials), stopped(gp::StopReason::Generations)}, rows),
            gp::StopReason::Generations);
}

TEST(Archipelago, StagnationIsJudgedOnTheGlobalBestNotAnIslands) {
  // The global best 5 (island 0, generation 0) is not beaten for two generations, while island 1's own
  // best improves every generation: the archipelago has stagnated for 2.
  const auto rows = history({5, 4, 4.5}, {{5, 1}, {2, 4}, {3, 4.5}});
  EXPECT_EQ(archipelago_stop(stagnation_after(2), {running(), running()}, rows), gp::StopReason::Stagnation);
  EXPECT_EQ(archipelago_stop(stagnation_after(3), {running(), running()}, rows), std::nullopt);
  // A new global best in the last generation starts the count again.
  const auto improved = history({5, 4, 6}, {{5, 1}, {2, 4}, {3, 6}});
  EXPECT_EQ(archipelago_stop(stagnation_after(1), {running(), running()}, improved), std::nullopt);
}

TEST(Archipelago, AnIslandsRuleComesBeforeTheGlobalStagnation) {
  const auto stale = history({5, 5, 5}, {{5, 1}, {5, 1}, {5, 1}});
  EXPECT_EQ(archipelago_stop(stagnation_after(1), {running(), stopped(gp::StopReason::Trials)}, stale),
            gp::StopReason::Trials);
}

}  // namespace
}  // namespace snakebot::cluster
