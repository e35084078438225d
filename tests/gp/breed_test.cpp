// Tests for gp/breed.cpp: the next generation's elites, and its reproduction / crossover / mutation split.
#include "gp/breed.h"

#include <gtest/gtest.h>

#include <set>

#include "core/config.h"
#include "gp/selection.h"
#include "gp/tree_gen.h"

namespace snakebot::gp {
namespace {

Individual member(const Genome& g, double fitness) {
  Score r;
  r.fitness = fitness;
  return {g, canonical(g), r};
}

struct GpBreed : ::testing::Test {
  GpParams gp = load_config().gp;
  std::vector<Individual> pop;
  void SetUp() override {
    gp.population = 40;
    Rng rng(2);
    const std::vector<Genome> genomes = initial_population(rng, gp);
    for (std::size_t i = 0; i < genomes.size(); ++i) pop.push_back(member(genomes[i], static_cast<double>(i % 13)));
  }
  std::set<std::string> member_keys() const {
    std::set<std::string> keys;
    for (const Individual& m : pop) keys.insert(m.key);
    return keys;
  }
};

TEST_F(GpBreed, ElitesComeFirstUnchanged) {
  Rng rng(3);
  const std::vector<Genome> next = breed(rng, gp, pop);
  ASSERT_EQ(next.size(), 40u);
  const std::vector<std::size_t> best = elites(pop, gp.elite);
  for (std::size_t k = 0; k < best.size(); ++k) EXPECT_EQ(next[k], pop[best[k]].genome);
}

TEST_F(GpBreed, ReproductionOnlyCopiesMembers) {
  gp.tournament_ratio = 1.0;
  gp.mutation_ratio = 0.0;
  Rng rng(4);
  const std::set<std::string> keys = member_keys();
  for (const Genome& g : breed(rng, gp, pop)) EXPECT_TRUE(keys.contains(canonical(g)));
}

TEST_F(GpBreed, DefaultSplitMakesMostlyNewGenomes) {
  Rng rng(5);
  const std::set<std::string> keys = member_keys();
  int copies = 0;
  const std::vector<Genome> next = breed(rng, gp, pop);
  for (std::size_t i = static_cast<std::size_t>(gp.elite); i < next.size(); ++i)
    copies += keys.contains(canonical(next[i])) ? 1 : 0;
  // 10 % reproduction, plus the few crossovers that swap equal subtrees or fall back to the parent.
  EXPECT_LT(copies, 18);
  EXPECT_GT(copies, 0);
}

TEST_F(GpBreed, MutationRatioOneMutatesEveryOffspring) {
  gp.tournament_ratio = 1.0;  // copies only, so any new genome is the mutation's doing
  gp.mutation_ratio = 1.0;
  Rng rng(6);
  const std::set<std::string> keys = member_keys();
  int fresh = 0;
  const std::vector<Genome> next = breed(rng, gp, pop);
  for (std::size_t i = static_cast<std::size_t>(gp.elite); i < next.size(); ++i)
    fresh += keys.contains(canonical(next[i])) ? 0 : 1;
  EXPECT_GT(fresh, 28);  // of 36; a mutation may redraw a subtree identically (e.g. time for time)
}

}  // namespace
}  // namespace snakebot::gp
