#pragma once
// The variation operators of seed Section 2.2 on flat prefix trees: strongly typed subtree crossover and
// grammar-driven subtree mutation (docs/GP.md "Crossover", "Mutation"). Both keep every expression within
// TreeLimits and every child well formed: GenH never receives an ADF, because a GenH node is only ever
// replaced by a GenH subtree (the XSD type HExpr) and a GenV node by a GenV subtree (VExpr).
#include <cstddef>
#include <vector>

#include "core/config.h"
#include "gp/genome.h"
#include "gp/rng.h"

namespace snakebot::gp {

struct TreeLimits {  // per expression (GenH and GenV alike)
  int max_depth = 1;
  int max_nodes = 1;
  static TreeLimits of(const GpParams& gp) { return {gp.max_depth, gp.max_nodes}; }
};

struct NodeRef {
  Gene gene = Gene::H;
  std::size_t index = 0;
};

// Koza's crossover-point choice: with probability 0.9 a function node, otherwise a terminal (always a
// terminal when there is no function node), uniform within that class.
std::size_t pick_node(Rng& rng, const Expr& e);
// The expression first, GenH or GenV with probability 1/2, then a node in it as above. Drawing over both
// expressions' nodes together instead would be biased to shrink: a lone-terminal expression has no
// function node, would almost never be chosen, and so could never grow back; with no selection at all the
// population collapsed to lone terminals in ~25 generations (docs/GP.md "Crossover").
NodeRef pick_node(Rng& rng, const Genome& g);

// Depth of node i (the root is 1).
int node_depth(const Expr& e, std::size_t i);

// One child: a node of `a`, then a node of the same type (gene) in `b`; the child is `a` with the first
// subtree replaced by the second. A child over the limits is redrawn (new points) up to
// kCrossoverAttempts times; after that the child is a copy of `a`.
inline constexpr int kCrossoverAttempts = 10;
Genome crossover(Rng& rng, const Genome& a, const Genome& b, const TreeLimits& limits);

// A random node (pick_node) is replaced by a grow tree of the node's type, at most `subtree_depth` deep and
// small enough that the expression stays within the limits; that always fits, so it never fails.
Genome mutate(Rng& rng, const Genome& g, const TreeLimits& limits, int subtree_depth);

// Constant mutation (docs/GP.md "Beyond Table 1"): the structure kept, constants moved by Gaussian steps of
// standard deviation `sigma`, reflected back into the grammar's range [0, 2]. perturb_constant moves one
// constant (uniform over both expressions), perturb_constants every one. A genome without constants is
// returned unchanged and draws nothing.
int constant_count(const Genome& g);
double reflect_into_constant_range(double x);
Genome perturb_constant(Rng& rng, const Genome& g, double sigma);
Genome perturb_constants(Rng& rng, const Genome& g, double sigma);

// The constants of `g` in one fixed order (GenH's nodes, then GenV's), and `g` with them replaced by
// `values` (as many as constant_count(g)): the vector a numerical search on the constants works on.
std::vector<double> constants_of(const Genome& g);
Genome with_constants(const Genome& g, const std::vector<double>& values);

// The distinct values among `constants` in order of first occurrence, and for each constant the index of
// its value among them: a search that moves equal constants as one parameter works on `values` and
// expands them back with expand(). Equal means bit for bit: copies that crossover made of one constant.
struct TiedConstants {
  std::vector<double> values;
  std::vector<std::size_t> index;  // constants[i] == values[index[i]]
  std::vector<double> expand(const std::vector<double>& tied) const;
};
TiedConstants tie_equal(const std::vector<double>& constants);

}  // namespace snakebot::gp
