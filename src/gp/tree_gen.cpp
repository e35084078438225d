#include "gp/tree_gen.h"

#include <algorithm>
#include <array>
#include <stdexcept>
#include <unordered_set>

namespace snakebot::gp {
namespace {

constexpr std::array kFunctions = {Op::Sin, Op::Cos, Op::Add, Op::Sub, Op::Mul, Op::Div};
constexpr std::array kTerminalsV = {Op::Time, Op::SegmentId, Op::Pi, Op::Const, Op::Adf};
constexpr std::size_t kTerminalsH = kTerminalsV.size() - 1;  // every terminal but ADF
constexpr std::size_t kMaxArity = 2;

// Redraws of an initial genome that duplicates an earlier one; a few suffice in practice, and a bounded
// number keeps tiny search spaces (init depth 1) from looping forever.
constexpr int kDuplicateRedraws = 10;

Node random_terminal(Rng& rng, Gene gene) {
  const std::size_t n = gene == Gene::H ? kTerminalsH : kTerminalsV.size();
  const Op op = kTerminalsV[rng.below(n)];
  return op == Op::Const ? Node{op, rng.uniform(0.0, 2.0)} : Node{op};
}

Genome random_genome(Rng& rng, const GpParams& gp, Method method, int depth) {
  const TreeSpec spec{method, depth, gp.max_nodes, true};
  Genome g;
  g.h = random_tree(rng, Gene::H, spec);
  g.v = random_tree(rng, Gene::V, spec);
  return g;
}

}  // namespace

Expr random_tree(Rng& rng, Gene gene, const TreeSpec& spec) {
  if (spec.depth < 1 || spec.max_nodes < 1) throw std::invalid_argument("random_tree: depth and max_nodes >= 1");
  Expr e;
  // Depths of the slots still to fill. Popping the last slot first yields prefix order, and the children of
  // one node share a depth, so their order on the stack does not matter.
  std::vector<int> open{1};
  while (!open.empty()) {
    const int d = open.back();
    open.pop_back();
    // Every open slot needs at least one node, so a function of arity k fits while
    // placed + this + open + k <= max_nodes. Arity 1 may fit where arity 2 does not.
    // placed + open <= max_nodes holds throughout, so `room` is never negative.
    const std::size_t room = static_cast<std::size_t>(spec.max_nodes) - (e.nodes.size() + 1 + open.size());
    const std::size_t max_arity = std::min(room, kMaxArity);
    std::size_t functions = 0;  // kFunctions is ordered by arity: the first `functions` entries fit
    for (Op f : kFunctions)
      if (static_cast<std::size_t>(arity(f)) <= max_arity) ++functions;
    if (d >= spec.depth) functions = 0;

    const std::size_t terminals = gene == Gene::H ? kTerminalsH : kTerminalsV.size();
    const bool want_function = spec.method == Method::Full || (spec.function_root && d == 1);
    Node node;
    if (functions > 0 && want_function) {
      node = Node{kFunctions[rng.below(functions)]};
    } else if (functions > 0) {  // grow: uniform over the fitting functions and all terminals
      const std::uint64_t k = rng.below(functions + terminals);
      node = k < functions ? Node{kFunctions[k]} : random_terminal(rng, gene);
    } else {
      node = random_terminal(rng, gene);
    }
    e.nodes.push_back(node);
    for (int c = 0; c < arity(node.op); ++c) open.push_back(d + 1);
  }
  return e;
}

std::vector<Genome> initial_population(Rng& rng, const GpParams& gp, std::vector<Genome> seeds) {
  if (seeds.size() > static_cast<std::size_t>(gp.population))
    throw std::invalid_argument("initial_population: more seeds than gp.population");
  std::vector<Genome> pop = std::move(seeds);
  std::unordered_set<std::string> seen;
  for (const Genome& g : pop) seen.insert(canonical(g));
  const int depths = gp.init_max_depth - gp.init_min_depth + 1;
  for (int i = 0; pop.size() < static_cast<std::size_t>(gp.population); ++i) {
    const int depth = gp.init_min_depth + i % depths;
    const Method method = (i / depths) % 2 == 0 ? Method::Full : Method::Grow;
    Genome g = random_genome(rng, gp, method, depth);
    for (int redraw = 0; redraw < kDuplicateRedraws && seen.contains(canonical(g)); ++redraw)
      g = random_genome(rng, gp, method, depth);
    seen.insert(canonical(g));
    pop.push_back(std::move(g));
  }
  return pop;
}

}  // namespace snakebot::gp
