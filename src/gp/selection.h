#pragma once
// Who survives and who breeds (docs/GP.md "Selection", "Elitism"). Individuals are compared by
// (valid, fitness): an invalid trial (a launch, an explosion) never beats a valid one, whatever its fitness.
#include <cstddef>
#include <span>
#include <vector>

#include "gp/individual.h"
#include "gp/rng.h"
#include "gp/score.h"

namespace snakebot::gp {

// True when a is strictly better than b.
bool better(const Score& a, const Score& b);

// Indices of `pop`, best first; equals keep their population order, so the ranking is deterministic.
std::vector<std::size_t> ranking(std::span<const Individual> pop);

// A tournament of `size` entrants drawn uniformly with replacement; the best wins, the earliest drawn
// among equals. Returns the winner's index.
std::size_t tournament(Rng& rng, std::span<const Individual> pop, int size);

// The best `count` individuals with distinct genomes (canonical keys), best first. Copies of one genome
// are one elite: when the population holds fewer distinct genomes, fewer indices come back.
std::vector<std::size_t> elites(std::span<const Individual> pop, int count);

}  // namespace snakebot::gp
