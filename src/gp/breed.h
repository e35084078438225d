#pragma once
// The next generation from an evaluated one (docs/GP.md "Breeding"): the elites unchanged, then offspring
// that are, each on its own, a tournament winner's copy (probability gp.tournament_ratio) or the child of
// typed crossover between two tournament winners, and then mutated with probability gp.mutation_ratio.
#include <span>
#include <vector>

#include "core/config.h"
#include "gp/individual.h"
#include "gp/rng.h"

namespace snakebot::gp {

std::vector<Genome> breed(Rng& rng, const GpParams& gp, std::span<const Individual> pop);

}  // namespace snakebot::gp
