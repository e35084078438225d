// Tests for gp/operators.cpp.
// Strongly typed crossover and grammar mutation over many thousands of operations: every child is well
// formed, passes the XML schema, keeps to the depth and size limits, and changes only one expression.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/config.h"
#include "gp/genome_xml.h"
#include "gp/operators.h"
#include "gp/tree_gen.h"

namespace snakebot::gp {
namespace {

// Every child must satisfy this; it also goes through the file format, whose schema types the nodes
// (HExpr under GenH, VExpr under GenV), so an ADF in GenH would fail here too.
void expect_valid_child(const Genome& child, const TreeLimits& limits) {
  for (const Gene g : {Gene::H, Gene::V}) {
    ASSERT_TRUE(well_formed(child.gene(g), g)) << canonical(child);
    ASSERT_LE(depth(child.gene(g)), limits.max_depth) << canonical(child);
    ASSERT_LE(child.gene(g).nodes.size(), static_cast<std::size_t>(limits.max_nodes)) << canonical(child);
  }
  ASSERT_EQ(parse_genome_xml(genome_to_xml(child), "child.xml"), child);
}

// A breeding pool: ramped half-and-half genomes, each child replacing a random member unless it is
// smaller. That pressure for size (bloat) soon fills the pool with trees at the depth and size limits, where
// the operators must reject and redraw. (Without it, random subtree crossover drifts to lone terminals.)
struct Pool {
  GpParams gp;
  Rng rng{11};
  std::vector<Genome> genomes;
  Pool(int max_depth, int max_nodes) {
    gp = load_config().gp;
    gp.population = 50;
    gp.max_depth = max_depth;
    gp.max_nodes = max_nodes;
    gp.init_max_depth = std::min(gp.init_max_depth, max_depth);
    genomes = initial_population(rng, gp);
  }
  const Genome& any() { return genomes[rng.below(genomes.size())]; }
  void offer(Genome g) {
    Genome& victim = genomes[rng.below(genomes.size())];
    if (size(g) >= size(victim)) victim = std::move(g);
  }
  static std::size_t size(const Genome& g) { return g.h.nodes.size() + g.v.nodes.size(); }
  bool at_limit(const Genome& g) const {
    for (const Gene gene : {Gene::H, Gene::V})
      if (depth(g.gene(gene)) == gp.max_depth || g.gene(gene).nodes.size() == static_cast<std::size_t>(gp.max_nodes))
        return true;
    return false;
  }
};

TEST(GpOperators, TwentyThousandCrossoversGiveValidTypedChildren) {
  for (const auto& [max_depth, max_nodes] : {std::pair{17, 200}, std::pair{6, 30}}) {
    Pool pool(max_depth, max_nodes);
    const TreeLimits limits = TreeLimits::of(pool.gp);
    int changed = 0, at_limit = 0;
    for (int k = 0; k < 10000; ++k) {
      const Genome a = pool.any(), b = pool.any();
      const Genome child = crossover(pool.rng, a, b, limits);
      expect_valid_child(child, limits);
      // One expression is swapped into, the other is the first parent's unchanged.
      EXPECT_TRUE(child.h == a.h || child.v == a.v);
      changed += child != a ? 1 : 0;
      at_limit += pool.at_limit(child) ? 1 : 0;
      pool.offer(child);
    }
    EXPECT_GT(changed, 8000);   // the fallback (copy of the first parent) stays the exception...
    EXPECT_GT(at_limit, 5000);  // ...even though most children are at a limit
  }
}

TEST(GpOperators, CrossoverWithoutSelectionKeepsTheMeanSize) {
  // Generations of a population of 200 in which every member is the crossover child of two random
  // members: no selection, so any steady change of the mean size is the operator's own bias. Choosing the
  // point over both expressions' nodes together shrank the mean from ~19 to 2 (lone terminals) within 25
  // generations; choosing the expression first keeps it within random drift.
  for (std::uint64_t seed : {1, 2, 3}) {
    GpParams gp = load_config().gp;
    Rng rng(seed);
    std::vector<Genome> pop = initial_population(rng, gp);
    const auto mean_size = [&] {
      double sum = 0;
      for (const Genome& g : pop) sum += static_cast<double>(g.h.nodes.size() + g.v.nodes.size());
      return sum / static_cast<double>(pop.size());
    };
    const double initial = mean_size();
    for (int generation = 0; generation < 30; ++generation) {
      std::vector<Genome> next;
      for (std::size_t k = 0; k < pop.size(); ++k)
        next.push_back(crossover(rng, pop[rng.below(pop.size())], pop[rng.below(pop.size())], TreeLimits::of(gp)));
      pop = std::move(next);
    }
    EXPECT_GT(mean_size(), 0.4 * initial) << "seed " << seed;
    EXPECT_LT(mean_size(), 2.5 * initial) << "seed " << seed;
  }
}

TEST(GpOperators, PickNodeChoosesEitherExpressionEvenALoneTerminal) {
  Genome g;
  g.h.nodes = {Node{Op::Time}};
  g.v.nodes = {Node{Op::Add}, Node{Op::Sin}, Node{Op::Adf}, Node{Op::Mul}, Node{Op::Pi}, Node{Op::Time}};
  Rng rng(16);
  int in_h = 0;
  for (int k = 0; k < 20000; ++k) in_h += pick_node(rng, g).gene == Gene::H ? 1 : 0;
  EXPECT_NEAR(in_h, 10000, 400);
}

TEST(GpOperators, CrossoverTakesTheSubtreeFromTheSameExpressionOfTheDonor) {
  // GenH of the donor holds only `time` leaves, its GenV only `ADF`: a child's GenH can only gain `time`,
  // its GenV only `ADF`, whatever the points.
  Genome a, b;
  a.h.nodes = {Node{Op::Add}, Node{Op::Pi}, Node{Op::Pi}};
  a.v.nodes = {Node{Op::Sub}, Node{Op::Pi}, Node{Op::Pi}};
  b.h.nodes = {Node{Op::Mul}, Node{Op::Time}, Node{Op::Sin}, Node{Op::Time}};
  b.v.nodes = {Node{Op::Div}, Node{Op::Adf}, Node{Op::Cos}, Node{Op::Adf}};
  Rng rng(12);
  const auto has = [](const Expr& e, Op op) {
    return std::any_of(e.nodes.begin(), e.nodes.end(), [&](const Node& n) { return n.op == op; });
  };
  int h_changed = 0, v_changed = 0;
  for (int k = 0; k < 2000; ++k) {
    const Genome child = crossover(rng, a, b, {17, 200});
    EXPECT_FALSE(has(child.h, Op::Adf));
    EXPECT_FALSE(has(child.v, Op::Time));
    h_changed += child.h != a.h ? 1 : 0;
    v_changed += child.v != a.v ? 1 : 0;
  }
  EXPECT_GT(h_changed, 500);
  EXPECT_GT(v_changed, 500);
}

TEST(GpOperators, CrossoverOverTheLimitsRetriesThenKeepsTheFirstParent) {
  // a is two lone terminals and the depth limit is 1, so a child fits only when the donor's point is a
  // terminal (probability 0.1: b's expressions have one function and one terminal each). All
  // kCrossoverAttempts = 10 attempts fail with probability 0.9^10 = 0.349, and then the child is a.
  Genome a, b;
  a.h.nodes = {Node{Op::Pi}};
  a.v.nodes = {Node{Op::Pi}};
  b.h.nodes = {Node{Op::Sin}, Node{Op::Time}};
  b.v.nodes = {Node{Op::Cos}, Node{Op::Adf}};
  Rng rng(13);
  int kept = 0;
  for (int k = 0; k < 2000; ++k) {
    const Genome child = crossover(rng, a, b, {1, 200});
    const bool took_h = child.h.nodes == std::vector<Node>{Node{Op::Time}} && child.v == a.v;
    const bool took_v = child.v.nodes == std::vector<Node>{Node{Op::Adf}} && child.h == a.h;
    EXPECT_TRUE(child == a || took_h || took_v) << canonical(child);
    kept += child == a ? 1 : 0;
  }
  EXPECT_NEAR(kept, 2000 * 0.3487, 80);  // ~4 standard deviations
}

TEST(GpOperators, TwentyThousandMutationsGiveValidChildren) {
  for (const auto& [max_depth, max_nodes] : {std::pair{17, 200}, std::pair{5, 20}}) {
    Pool pool(max_depth, max_nodes);
    const TreeLimits limits = TreeLimits::of(pool.gp);
    int changed = 0, at_limit = 0;
    for (int k = 0; k < 10000; ++k) {
      const Genome parent = pool.any();
      const Genome child = mutate(pool.rng, parent, limits, pool.gp.init_max_depth);
      expect_valid_child(child, limits);
      EXPECT_TRUE(child.h == parent.h || child.v == parent.v);
      changed += child != parent ? 1 : 0;
      at_limit += pool.at_limit(child) ? 1 : 0;
      pool.offer(child);
    }
    EXPECT_GT(changed, 9000);  // a redrawn subtree equal to the old one (time for time) is rare
    EXPECT_GT(at_limit, 5000);
  }
}

TEST(GpOperators, MutationOfAFullTreeAtTheLimitsStaysWithinThem) {
  Rng rng(14);
  Genome g;
  g.h = random_tree(rng, Gene::H, {Method::Full, 4, 15, true});
  g.v = random_tree(rng, Gene::V, {Method::Full, 4, 15, true});
  for (int k = 0; k < 2000; ++k) {
    const Genome child = mutate(rng, g, {4, 15}, 6);
    expect_valid_child(child, {4, 15});
  }
}

TEST(GpOperators, PickNodePrefersFunctionsNineToOne) {
  Expr e;  // (add (sin time) Pi): 2 functions, 2 terminals
  e.nodes = {Node{Op::Add}, Node{Op::Sin}, Node{Op::Time}, Node{Op::Pi}};
  Rng rng(15);
  int functions = 0;
  for (int k = 0; k < 20000; ++k) functions += arity(e.nodes[pick_node(rng, e)].op) > 0 ? 1 : 0;
  EXPECT_NEAR(functions, 18000, 300);
  Expr leaf;
  leaf.nodes = {Node{Op::Time}};
  EXPECT_EQ(pick_node(rng, leaf), 0u);
}

TEST(GpOperators, NodeDepth) {
  Expr e;  // (add (sin time) Pi)
  e.nodes = {Node{Op::Add}, Node{Op::Sin}, Node{Op::Time}, Node{Op::Pi}};
  EXPECT_EQ(node_depth(e, 0), 1);
  EXPECT_EQ(node_depth(e, 1), 2);
  EXPECT_EQ(node_depth(e, 2), 3);
  EXPECT_EQ(node_depth(e, 3), 2);
}

TEST(GpOperators, ReflectionKeepsConstantsInTheGrammarsRange) {
  EXPECT_DOUBLE_EQ(reflect_into_constant_range(0.5), 0.5);
  EXPECT_DOUBLE_EQ(reflect_into_constant_range(-0.25), 0.25);
  EXPECT_DOUBLE_EQ(reflect_into_constant_range(2.25), 1.75);
  EXPECT_DOUBLE_EQ(reflect_into_constant_range(4.5), 0.5);
  EXPECT_DOUBLE_EQ(reflect_into_constant_range(-2.5), 1.5);
  EXPECT_DOUBLE_EQ(reflect_into_constant_range(2.0), 2.0);
}

// Constant mutation keeps the structure: the same ops in the same order, only constants moved, and
// every child still a well-formed genome the schema accepts.
TEST(GpOperators, ConstantMutationMovesOnlyConstantsAndStaysInRange) {
  Pool pool(17, 200);
  const TreeLimits limits{17, 200};
  int moved_one = 0, with_constants = 0;
  for (int i = 0; i < 2000; ++i) {
    const Genome parent = pool.any();
    const Genome one = perturb_constant(pool.rng, parent, 0.5);
    const Genome all = perturb_constants(pool.rng, parent, 0.5);
    expect_valid_child(one, limits);
    expect_valid_child(all, limits);
    int changed_one = 0, changed_all = 0;
    for (const Gene g : {Gene::H, Gene::V}) {
      const auto& p = parent.gene(g).nodes;
      ASSERT_EQ(one.gene(g).nodes.size(), p.size());
      ASSERT_EQ(all.gene(g).nodes.size(), p.size());
      for (std::size_t k = 0; k < p.size(); ++k) {
        ASSERT_EQ(one.gene(g).nodes[k].op, p[k].op);
        ASSERT_EQ(all.gene(g).nodes[k].op, p[k].op);
        if (p[k].op != Op::Const) {
          ASSERT_EQ(one.gene(g).nodes[k].value, p[k].value);
          continue;
        }
        changed_one += one.gene(g).nodes[k].value != p[k].value;
        changed_all += all.gene(g).nodes[k].value != p[k].value;
      }
    }
    if (constant_count(parent) == 0) {
      EXPECT_EQ(one, parent);
      EXPECT_EQ(all, parent);
      continue;
    }
    ++with_constants;
    EXPECT_LE(changed_one, 1);
    moved_one += changed_one;
    EXPECT_EQ(changed_all, constant_count(parent));
  }
  EXPECT_GT(with_constants, 500);
  EXPECT_EQ(moved_one, with_constants);
}

TEST(GpOperators, ConstantMutationOfAGenomeWithoutConstantsDrawsNothing) {
  Genome g;
  g.h.nodes = {Node{Op::Sin}, Node{Op::Time}};
  g.v.nodes = {Node{Op::Adf}};
  Rng rng(4), untouched(4);
  EXPECT_EQ(perturb_constant(rng, g, 0.1), g);
  EXPECT_EQ(perturb_constants(rng, g, 0.1), g);
  EXPECT_EQ(rng, untouched);
}

TEST(GpOperators, ConstantsAreReadAndReplacedInOneOrderGenHFirst) {
  Genome g;  // H = (+ 0.5 (* 1.5 time)), V = (sin 0.25)
  g.h.nodes = {Node{Op::Add}, Node{Op::Const, 0.5}, Node{Op::Mul}, Node{Op::Const, 1.5}, Node{Op::Time}};
  g.v.nodes = {Node{Op::Sin}, Node{Op::Const, 0.25}};
  EXPECT_EQ(constants_of(g), (std::vector<double>{0.5, 1.5, 0.25}));
  const Genome moved = with_constants(g, {1.0, 2.0, 0.0});
  EXPECT_EQ(constants_of(moved), (std::vector<double>{1.0, 2.0, 0.0}));
  EXPECT_EQ(with_constants(moved, constants_of(g)), g);  // the structure is untouched
  EXPECT_EQ(moved.h.nodes[4].op, Op::Time);
  EXPECT_THROW(with_constants(g, {1.0}), std::invalid_argument);
}

TEST(GpOperators, EqualConstantsAreTiedIntoOneValueInOrderOfFirstOccurrence) {
  const TiedConstants tied = tie_equal({0.5, 1.0, 0.5, 2.0, 1.0});
  EXPECT_EQ(tied.values, (std::vector<double>{0.5, 1.0, 2.0}));
  EXPECT_EQ(tied.index, (std::vector<std::size_t>{0, 1, 0, 2, 1}));
  EXPECT_EQ(tied.expand({0.1, 0.2, 0.3}), (std::vector<double>{0.1, 0.2, 0.1, 0.3, 0.2}));
  EXPECT_EQ(tied.expand(tied.values), (std::vector<double>{0.5, 1.0, 0.5, 2.0, 1.0}));
  EXPECT_THROW(tied.expand({0.1, 0.2}), std::invalid_argument);
  // Equal means bit for bit: a constant one ulp apart is its own parameter.
  EXPECT_EQ(tie_equal({1.0, std::nextafter(1.0, 2.0)}).values.size(), 2u);
  EXPECT_TRUE(tie_equal({}).values.empty());
}

}  // namespace
}  // namespace snakebot::gp
