#include "gp/selection.h"

#include <algorithm>
#include <numeric>
#include <unordered_set>

namespace snakebot::gp {

bool better(const Score& a, const Score& b) {
  if (a.trial.valid != b.trial.valid) return a.trial.valid;
  return a.fitness > b.fitness;
}

std::vector<std::size_t> ranking(std::span<const Individual> pop) {
  std::vector<std::size_t> order(pop.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t x, std::size_t y) { return better(pop[x].result, pop[y].result); });
  return order;
}

std::size_t tournament(Rng& rng, std::span<const Individual> pop, int size) {
  std::size_t winner = rng.below(pop.size());
  for (int k = 1; k < size; ++k) {
    const std::size_t entrant = rng.below(pop.size());
    if (better(pop[entrant].result, pop[winner].result)) winner = entrant;
  }
  return winner;
}

std::vector<std::size_t> elites(std::span<const Individual> pop, int count) {
  std::vector<std::size_t> chosen;
  std::unordered_set<std::string_view> keys;
  for (std::size_t i : ranking(pop)) {
    if (chosen.size() >= static_cast<std::size_t>(count)) break;
    if (keys.insert(pop[i].key).second) chosen.push_back(i);
  }
  return chosen;
}

}  // namespace snakebot::gp
