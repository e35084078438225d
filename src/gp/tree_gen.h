#pragma once
// Random expressions by the grammar of docs/GENOME.md: functions {sin, cos, add, sub, mul, div}, terminals
// {time, segment_ID, Pi, const U[0,2]} and, in GenV only, ADF. Koza's grow and full methods, and the
// ramped half-and-half initial population (docs/GP.md "Initial population").
#include <vector>

#include "core/config.h"
#include "gp/genome.h"
#include "gp/rng.h"

namespace snakebot::gp {

enum class Method { Grow, Full };

struct TreeSpec {
  Method method = Method::Grow;
  int depth = 1;               // Full: every leaf at this depth; Grow: no leaf deeper (a lone terminal is 1)
  int max_nodes = 1;           // never more nodes than this (see below); at least 1
  bool function_root = false;  // Koza's initial trees start with a function, so none is a lone terminal
};

// One random tree of type `gene`. Nodes are drawn in prefix order; a function is only drawn while the tree
// can still be closed with terminals inside max_nodes, so the size limit holds by construction (when it
// binds, the remaining slots become terminals and a Full tree is not full).
Expr random_tree(Rng& rng, Gene gene, const TreeSpec& spec);

// Ramped half-and-half (Koza 1992): the i-th new individual gets depth init_min_depth + i mod (number of
// depths), full for even rounds over the depths and grow for odd ones; GenH and GenV share depth and method.
// A genome equal to an earlier one (seeds included) is redrawn up to a few times, to start diverse.
// Returns `seeds` followed by random genomes up to gp.population.
std::vector<Genome> initial_population(Rng& rng, const GpParams& gp, std::vector<Genome> seeds = {});

}  // namespace snakebot::gp
