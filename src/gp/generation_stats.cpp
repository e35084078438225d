#include "gp/generation_stats.h"

#include <algorithm>
#include <stdexcept>
#include <vector>

namespace snakebot::gp {

GenerationStats summarize(int generation, std::span<const Individual> pop, std::size_t best, int evaluations) {
  if (pop.empty()) throw std::invalid_argument("summarize: empty population");
  std::vector<double> fitness;
  double size_sum = 0;
  for (const Individual& ind : pop) {
    fitness.push_back(ind.result.fitness);
    size_sum += static_cast<double>(ind.genome.h.nodes.size() + ind.genome.v.nodes.size());
  }
  std::sort(fitness.begin(), fitness.end());
  const std::size_t n = fitness.size();
  GenerationStats s;
  s.generation = generation;
  s.best = pop[best].result.fitness;
  s.worst = fitness.front();
  double sum = 0;
  for (double f : fitness) sum += f;  // in sorted order, so the mean does not depend on member order
  s.mean = sum / static_cast<double>(n);
  s.median = n % 2 == 1 ? fitness[n / 2] : (fitness[n / 2 - 1] + fitness[n / 2]) / 2;
  s.best_size = static_cast<int>(pop[best].genome.h.nodes.size() + pop[best].genome.v.nodes.size());
  s.mean_size = size_sum / static_cast<double>(n);
  s.evaluations = evaluations;
  s.cache_hits = static_cast<int>(n) - evaluations;
  s.best_valid = pop[best].result.valid;
  s.best_heading_deg = pop[best].result.heading_deg;
  return s;
}

}  // namespace snakebot::gp
