// Tests for gp/tree_gen.cpp.
// Random trees by the grammar: grow and full keep to their depth and to max_nodes, GenH never holds an
// ADF, and ramped half-and-half spreads depths and methods over the population and keeps the seeds.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>

#include "core/config.h"
#include "gp/operators.h"
#include "gp/tree_gen.h"

namespace snakebot::gp {
namespace {

bool has(const Expr& e, Op op) {
  return std::any_of(e.nodes.begin(), e.nodes.end(), [&](const Node& n) { return n.op == op; });
}

TEST(GpTreeGen, FullTreesHaveEveryLeafAtTheirDepth) {
  Rng rng(1);
  for (int d = 1; d <= 7; ++d) {
    for (int k = 0; k < 50; ++k) {
      const Expr e = random_tree(rng, Gene::V, {Method::Full, d, 100000, false});
      ASSERT_TRUE(well_formed(e, Gene::V));
      EXPECT_EQ(depth(e), d);
      for (std::size_t i = 0; i < e.nodes.size(); ++i)
        if (arity(e.nodes[i].op) == 0) {
          EXPECT_EQ(node_depth(e, i), d);
        }
    }
  }
}

TEST(GpTreeGen, GrowTreesStayWithinTheirDepthAndVary) {
  Rng rng(2);
  std::set<int> depths;
  for (int k = 0; k < 500; ++k) {
    const Expr e = random_tree(rng, Gene::H, {Method::Grow, 6, 100000, false});
    ASSERT_TRUE(well_formed(e, Gene::H));
    EXPECT_LE(depth(e), 6);
    depths.insert(depth(e));
  }
  EXPECT_TRUE(depths.contains(1));  // a lone terminal is a legal grow tree
  EXPECT_TRUE(depths.contains(6));
}

TEST(GpTreeGen, FunctionRootMeansNoLoneTerminal) {
  Rng rng(3);
  for (int k = 0; k < 500; ++k) {
    const Expr e = random_tree(rng, Gene::V, {Method::Grow, 2, 100000, true});
    EXPECT_GT(arity(e.nodes[0].op), 0);
    EXPECT_EQ(depth(e), 2);
  }
}

TEST(GpTreeGen, NodeLimitHoldsEvenWhenItBinds) {
  Rng rng(4);
  for (int max_nodes = 1; max_nodes <= 20; ++max_nodes) {
    for (int k = 0; k < 50; ++k) {
      const Expr e = random_tree(rng, Gene::V, {Method::Full, 8, max_nodes, false});
      ASSERT_TRUE(well_formed(e, Gene::V));
      EXPECT_LE(e.nodes.size(), static_cast<std::size_t>(max_nodes));
      EXPECT_LE(depth(e), 8);
    }
  }
}

TEST(GpTreeGen, AdfOnlyInGenVAndConstantsInRange) {
  Rng rng(5);
  int v_with_adf = 0;
  for (int k = 0; k < 300; ++k) {
    const Expr h = random_tree(rng, Gene::H, {Method::Full, 4, 1000, true});
    const Expr v = random_tree(rng, Gene::V, {Method::Full, 4, 1000, true});
    EXPECT_FALSE(has(h, Op::Adf));
    v_with_adf += has(v, Op::Adf) ? 1 : 0;
    for (const Expr* e : {&h, &v})
      for (const Node& n : e->nodes)
        if (n.op == Op::Const) {
          EXPECT_GE(n.value, 0.0);
          EXPECT_LE(n.value, 2.0);
        }
  }
  EXPECT_GT(v_with_adf, 100);  // 8 leaves, each ADF with probability 1/5
}

TEST(GpTreeGen, RampedHalfAndHalfSpreadsDepthsAndMethods) {
  GpParams gp = load_config().gp;  // init depths 2..6, population 200
  Rng rng(6);
  const std::vector<Genome> pop = initial_population(rng, gp);
  ASSERT_EQ(pop.size(), 200u);
  std::map<int, int> full_depths;  // depth of GenH of the full (even-round) individuals
  std::set<std::string> distinct;
  for (std::size_t i = 0; i < pop.size(); ++i) {
    const int d = gp.init_min_depth + static_cast<int>(i) % 5;
    const bool full = (i / 5) % 2 == 0;
    for (const Gene g : {Gene::H, Gene::V}) {
      const Expr& e = pop[i].gene(g);
      ASSERT_TRUE(well_formed(e, g));
      EXPECT_GE(depth(e), 2);  // a function root: no lone terminal
      if (full) {
        EXPECT_EQ(depth(e), d) << i;
      } else {
        EXPECT_LE(depth(e), d) << i;
      }
      EXPECT_LE(e.nodes.size(), static_cast<std::size_t>(gp.max_nodes));
    }
    if (full) ++full_depths[depth(pop[i].h)];
    distinct.insert(canonical(pop[i]));
  }
  EXPECT_EQ(full_depths, (std::map<int, int>{{2, 20}, {3, 20}, {4, 20}, {5, 20}, {6, 20}}));
  EXPECT_EQ(distinct.size(), 200u);  // duplicates are redrawn
}

TEST(GpTreeGen, SeedsFillTheFirstSlots) {
  GpParams gp = load_config().gp;
  gp.population = 12;
  Genome seed;
  seed.h.nodes = {Node{Op::Sin}, Node{Op::Time}};
  seed.v.nodes = {Node{Op::Adf}};
  Rng rng(7);
  const std::vector<Genome> pop = initial_population(rng, gp, {seed, seed});
  ASSERT_EQ(pop.size(), 12u);
  EXPECT_EQ(pop[0], seed);
  EXPECT_EQ(pop[1], seed);
  for (std::size_t i = 2; i < pop.size(); ++i) EXPECT_NE(pop[i], seed);
}

TEST(GpTreeGen, SameSeedSamePopulation) {
  const GpParams gp = load_config().gp;
  Rng a(9), b(9);
  EXPECT_EQ(initial_population(a, gp), initial_population(b, gp));
  EXPECT_EQ(a, b);
}

}  // namespace
}  // namespace snakebot::gp
