#include "gp/breed.h"

#include "gp/operators.h"
#include "gp/selection.h"

namespace snakebot::gp {

std::vector<Genome> breed(Rng& rng, const GpParams& gp, std::span<const Individual> pop) {
  const TreeLimits limits = TreeLimits::of(gp);
  std::vector<Genome> next;
  next.reserve(static_cast<std::size_t>(gp.population));
  for (std::size_t i : elites(pop, gp.elite)) next.push_back(pop[i].genome);
  while (next.size() < static_cast<std::size_t>(gp.population)) {
    Genome child;
    if (rng.chance(gp.tournament_ratio)) {
      child = pop[tournament(rng, pop, gp.tournament_size)].genome;
    } else {
      const std::size_t a = tournament(rng, pop, gp.tournament_size);
      const std::size_t b = tournament(rng, pop, gp.tournament_size);
      child = crossover(rng, pop[a].genome, pop[b].genome, limits);
    }
    // New subtrees are as deep as the initial trees at most, so mutation explores at the scale of generation 0.
    if (rng.chance(gp.mutation_ratio)) child = mutate(rng, child, limits, gp.init_max_depth);
    // Off by default, and then no draw is made, so the seed's GP is bit for bit what it was.
    if (gp.constant_mutation_ratio > 0 && rng.chance(gp.constant_mutation_ratio))
      child = perturb_constant(rng, child, gp.constant_sigma);
    next.push_back(std::move(child));
  }
  return next;
}

}  // namespace snakebot::gp
