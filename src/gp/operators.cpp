#include "gp/operators.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "gp/tree_gen.h"

namespace snakebot::gp {
namespace {

constexpr double kFunctionPointRate = 0.9;  // Koza 1992: 90 % of crossover points are functions

bool is_function(const Node& n) { return arity(n.op) > 0; }

std::size_t count_functions(const Expr& e) {
  return static_cast<std::size_t>(std::count_if(e.nodes.begin(), e.nodes.end(), is_function));
}

// Index of the k-th node (0-based) of the wanted class in e.
std::size_t nth_of_class(const Expr& e, bool function, std::size_t k) {
  for (std::size_t i = 0; i < e.nodes.size(); ++i)
    if (is_function(e.nodes[i]) == function && k-- == 0) return i;
  throw std::logic_error("nth_of_class: k out of range");
}

Expr replace_subtree(const Expr& e, std::size_t i, const Expr& donor, std::size_t j) {
  const std::size_t end_i = subtree_end(e, i), end_j = subtree_end(donor, j);
  Expr out;
  out.nodes.reserve(e.nodes.size() - (end_i - i) + (end_j - j));
  out.nodes.insert(out.nodes.end(), e.nodes.begin(), e.nodes.begin() + static_cast<std::ptrdiff_t>(i));
  out.nodes.insert(out.nodes.end(), donor.nodes.begin() + static_cast<std::ptrdiff_t>(j),
                   donor.nodes.begin() + static_cast<std::ptrdiff_t>(end_j));
  out.nodes.insert(out.nodes.end(), e.nodes.begin() + static_cast<std::ptrdiff_t>(end_i), e.nodes.end());
  return out;
}

bool within(const Expr& e, const TreeLimits& limits) {
  return e.nodes.size() <= static_cast<std::size_t>(limits.max_nodes) && depth(e) <= limits.max_depth;
}

}  // namespace

std::size_t pick_node(Rng& rng, const Expr& e) {
  const std::size_t functions = count_functions(e);
  if (functions > 0 && rng.chance(kFunctionPointRate)) return nth_of_class(e, true, rng.below(functions));
  return nth_of_class(e, false, rng.below(e.nodes.size() - functions));
}

NodeRef pick_node(Rng& rng, const Genome& g) {
  const Gene gene = rng.chance(0.5) ? Gene::H : Gene::V;
  return {gene, pick_node(rng, g.gene(gene))};
}

int node_depth(const Expr& e, std::size_t i) {
  // Children still owed by each open ancestor of the next node; the stack's size is that node's depth - 1.
  std::vector<int> open;
  for (std::size_t k = 0; k < i; ++k) {
    if (arity(e.nodes[k].op) > 0) {
      open.push_back(arity(e.nodes[k].op));
      continue;
    }
    while (!open.empty() && --open.back() == 0) open.pop_back();
  }
  return static_cast<int>(open.size()) + 1;
}

Genome crossover(Rng& rng, const Genome& a, const Genome& b, const TreeLimits& limits) {
  for (int attempt = 0; attempt < kCrossoverAttempts; ++attempt) {
    const NodeRef at = pick_node(rng, a);
    const std::size_t from = pick_node(rng, b.gene(at.gene));
    Expr spliced = replace_subtree(a.gene(at.gene), at.index, b.gene(at.gene), from);
    if (!within(spliced, limits)) continue;
    Genome child = a;
    child.gene(at.gene) = std::move(spliced);
    return child;
  }
  return a;
}

Genome mutate(Rng& rng, const Genome& g, const TreeLimits& limits, int subtree_depth) {
  const NodeRef at = pick_node(rng, g);
  const Expr& e = g.gene(at.gene);
  const std::size_t old_size = subtree_end(e, at.index) - at.index;
  TreeSpec spec;
  spec.method = Method::Grow;
  // The new subtree's root takes the old one's place: depth d there means d + node_depth - 1 overall.
  spec.depth = std::max(1, std::min(subtree_depth, limits.max_depth - node_depth(e, at.index) + 1));
  spec.max_nodes = std::max<int>(1, limits.max_nodes - static_cast<int>(e.nodes.size() - old_size));
  const Expr fresh = random_tree(rng, at.gene, spec);
  Genome child = g;
  child.gene(at.gene) = replace_subtree(e, at.index, fresh, 0);
  return child;
}

int constant_count(const Genome& g) {
  int n = 0;
  for (const Expr* e : {&g.h, &g.v})
    for (const Node& node : e->nodes) n += node.op == Op::Const;
  return n;
}

double reflect_into_constant_range(double x) {
  // Reflection at 0 and at 2 is a triangle wave of period 4.
  const double y = std::fmod(std::abs(x), 4.0);
  return y > 2.0 ? 4.0 - y : y;
}

Genome perturb_constant(Rng& rng, const Genome& g, double sigma) {
  const int n = constant_count(g);
  if (n == 0) return g;
  std::uint64_t k = rng.below(static_cast<std::uint64_t>(n));
  Genome child = g;
  for (Expr* e : {&child.h, &child.v})
    for (Node& node : e->nodes)
      if (node.op == Op::Const && k-- == 0) node.value = reflect_into_constant_range(node.value + sigma * rng.normal());
  return child;
}

Genome perturb_constants(Rng& rng, const Genome& g, double sigma) {
  std::vector<double> values = constants_of(g);  // one draw per constant, in constants_of's order
  for (double& x : values) x = reflect_into_constant_range(x + sigma * rng.normal());
  return with_constants(g, values);
}

std::vector<double> constants_of(const Genome& g) {
  std::vector<double> values;
  for (const Expr* e : {&g.h, &g.v})
    for (const Node& node : e->nodes)
      if (node.op == Op::Const) values.push_back(node.value);
  return values;
}

Genome with_constants(const Genome& g, const std::vector<double>& values) {
  if (values.size() != static_cast<std::size_t>(constant_count(g)))
    throw std::invalid_argument("with_constants: as many values as the genome has constants are needed");
  Genome child = g;
  std::size_t k = 0;
  for (Expr* e : {&child.h, &child.v})
    for (Node& node : e->nodes)
      if (node.op == Op::Const) node.value = values[k++];
  return child;
}

TiedConstants tie_equal(const std::vector<double>& constants) {
  TiedConstants tied;
  for (double c : constants) {
    const auto at = std::find(tied.values.begin(), tied.values.end(), c);
    tied.index.push_back(static_cast<std::size_t>(at - tied.values.begin()));
    if (at == tied.values.end()) tied.values.push_back(c);
  }
  return tied;
}

std::vector<double> TiedConstants::expand(const std::vector<double>& tied) const {
  if (tied.size() != values.size())
    throw std::invalid_argument("TiedConstants::expand: one value per distinct constant");
  std::vector<double> out;
  out.reserve(index.size());
  for (std::size_t i : index) out.push_back(tied[i]);
  return out;
}

}  // namespace snakebot::gp
