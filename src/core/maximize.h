#pragma once
// Derivative-free maximization of a black-box function over a box, by NLopt (Debian's libnlopt-cxx-dev):
// global, the optimizer of the serpenoid baseline (experiment/serpenoid_optimizer.h, docs/EXPERIMENTS.md
// "serpenoid"); local from a given point, the GP's optional search on a genome's constants (gp/engine.h,
// docs/GP.md "Beyond Table 1"). The search itself is NLopt's; this wrapper only fixes the number of
// evaluations exactly, seeds NLopt's generator, and records every evaluation in order.
//
// Determinism: the points NLopt asks for depend only on `seed` (and on the values returned). NLopt's
// generator (nlopt_srand) is thread-local in Debian's build (its state sits in the library's TLS
// segment; tests/core/maximize_test.cpp runs one seed alone and beside others and compares bit for bit), so
// maximize() may run in several threads at once, each with its own seed, as long as each call stays on
// one thread from start to end: the objective must not wait on tasks of the same thread pool (a TBB
// worker waiting in a nested parallel loop could start another maximize() and reseed the generator).
#include <functional>
#include <string>
#include <vector>

namespace snakebot {

// The global derivative-free algorithms offered (NLopt's names): Controlled Random Search with local
// mutation (Kaelo & Ali 2006), Improved Stochastic Ranking Evolution Strategy (Runarsson & Yao 2005), and
// NLopt's evolutionary algorithm (da Silva Santos et al. 2010).
enum class GlobalAlgorithm { Crs2, Isres, Esch };
inline constexpr GlobalAlgorithm kDefaultGlobalAlgorithm = GlobalAlgorithm::Crs2;  // why: docs/EXPERIMENTS.md
// "crs2", "isres", "esch", in the order of the enum.
const std::vector<std::string>& global_algorithm_names();
std::string global_algorithm_name(GlobalAlgorithm a);
// NLopt's own name, e.g. "GN_CRS2_LM".
std::string nlopt_algorithm_name(GlobalAlgorithm a);
// Throws snakebot::UserError "--algorithm NAME: unknown algorithm (known: ...)".
GlobalAlgorithm global_algorithm_named(const std::string& name);

// One side of a search box: the parameter's bounds, lo <= hi.
struct Range {
  double lo = 0, hi = 0;
};

struct Maximization {
  std::vector<std::vector<double>> points;  // every point evaluated, in order: exactly `budget` of them
  std::vector<double> values;               // objective(points[i])
  std::size_t best = 0;                     // the first evaluation that reached the maximum of values
};

// Calls `objective` exactly `budget` (>= 1) times at points within `bounds`, the algorithm's search from
// the box's centre. Should the algorithm stop before the budget is spent, it is started again from its
// best point with what remains (the generator running on), so every seed spends the same budget. The
// objective's exceptions propagate.
Maximization maximize(const std::function<double(const std::vector<double>&)>& objective,
                      const std::vector<Range>& bounds, int budget, unsigned long seed, GlobalAlgorithm algorithm);

// The same from `start` (clamped into the box) instead of the centre: NLopt's x0, which CRS2 makes the
// first point of its initial population (evaluated first), the rest of it random in the box; the GP's
// global search on a genome's constants starts from their values (gp/engine.h).
Maximization maximize(const std::function<double(const std::vector<double>&)>& objective,
                      const std::vector<Range>& bounds, std::vector<double> start, int budget, unsigned long seed,
                      GlobalAlgorithm algorithm);

// The local derivative-free algorithms offered (NLopt's names): Rowan's Subplex, Nelder-Mead on a
// sequence of subspaces (NLopt's advice for noisy objectives), and Powell's BOBYQA, a quadratic model
// in a trust region. Both are deterministic: no seed.
enum class LocalAlgorithm { Subplex, Bobyqa };
// "subplex", "bobyqa", in the order of the enum.
const std::vector<std::string>& local_algorithm_names();
std::string local_algorithm_name(LocalAlgorithm a);

// Calls `objective` exactly `budget` (>= 1) times at points within `bounds`, the algorithm's search from
// `start` (clamped into the box; its first evaluation) with first steps of `step` (> 0) in every
// coordinate. Restarted from its best point, as maximize(), should it stop early.
Maximization maximize_from(const std::function<double(const std::vector<double>&)>& objective,
                           const std::vector<Range>& bounds, std::vector<double> start, double step, int budget,
                           LocalAlgorithm algorithm);

}  // namespace snakebot
