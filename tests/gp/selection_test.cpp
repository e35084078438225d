// Tests for gp/selection.cpp: (valid, fitness) order, binary tournaments and distinct elites.
#include <gtest/gtest.h>

#include "gp/selection.h"

namespace snakebot::gp {
namespace {

Score result(double fitness, bool valid = true) {
  Score r;
  r.fitness = fitness;
  r.trial.valid = valid;
  return r;
}

Individual member(const Genome& g, double fitness, bool valid = true) {
  return {g, canonical(g), result(fitness, valid)};
}

Genome constant_genome(double c) {
  Genome g;
  g.h.nodes = {Node{Op::Const, c}};
  g.v.nodes = {Node{Op::Const, c}};
  return g;
}

TEST(GpSelection, InvalidNeverBeatsValid) {
  EXPECT_TRUE(better(result(1), result(100, false)));
  EXPECT_FALSE(better(result(100, false), result(1)));
  EXPECT_TRUE(better(result(2), result(1)));
  EXPECT_FALSE(better(result(1), result(1)));  // strict
}

TEST(GpSelection, BinaryTournamentLetsTheWorseWinOnlyAgainstItself) {
  // Member 0 is invalid (however fit), member 1 valid: 0 wins only when both entrants are 0, p = 1/4.
  const std::vector<Individual> pop = {member(constant_genome(0), 100, false), member(constant_genome(1), 1)};
  Rng rng(1);
  int zero_wins = 0;
  for (int k = 0; k < 40000; ++k) zero_wins += tournament(rng, pop, 2) == 0 ? 1 : 0;
  EXPECT_NEAR(zero_wins, 10000, 400);
}

TEST(GpSelection, RankingIsStableAndElitesAreDistinct) {
  const std::vector<Individual> pop = {member(constant_genome(0), 5), member(constant_genome(1), 9),
                                       member(constant_genome(1), 9), member(constant_genome(2), 5),
                                       member(constant_genome(0.5), 50, false)};
  EXPECT_EQ(ranking(pop), (std::vector<std::size_t>{1, 2, 0, 3, 4}));
  EXPECT_EQ(elites(pop, 3), (std::vector<std::size_t>{1, 0, 3}));  // 2 is a copy of 1
  EXPECT_EQ(elites(pop, 10).size(), 4u);                           // only 4 distinct genomes
}

}  // namespace
}  // namespace snakebot::gp
