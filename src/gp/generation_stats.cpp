#include "gp/generation_stats.h"

#include <algorithm>
#include <limits>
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

nlohmann::ordered_json to_json(const GenerationStats& s) {
  return {{"generation", s.generation}, {"best", s.best}, {"mean", s.mean}, {"median", s.median},
          {"worst", s.worst}, {"best_size", s.best_size}, {"mean_size", s.mean_size},
          {"evaluations", s.evaluations}, {"cache_hits", s.cache_hits}, {"best_valid", s.best_valid},
          {"best_heading_deg", s.best_heading_deg}, {"seconds", s.seconds}};
}

GenerationStats generation_stats_from_json(const nlohmann::ordered_json& j) {
  // JSON has no NaN: nlohmann writes it as null (e.g. the heading of a snake that did not move).
  auto number = [](const nlohmann::ordered_json& x) {
    return x.is_null() ? std::numeric_limits<double>::quiet_NaN() : x.get<double>();
  };
  GenerationStats s;
  s.generation = j.at("generation").get<int>();
  s.best = number(j.at("best"));
  s.mean = number(j.at("mean"));
  s.median = number(j.at("median"));
  s.worst = number(j.at("worst"));
  s.best_size = j.at("best_size").get<int>();
  s.mean_size = number(j.at("mean_size"));
  s.evaluations = j.at("evaluations").get<int>();
  s.cache_hits = j.at("cache_hits").get<int>();
  s.best_valid = j.at("best_valid").get<bool>();
  s.best_heading_deg = number(j.at("best_heading_deg"));
  s.seconds = number(j.at("seconds"));
  return s;
}

}  // namespace snakebot::gp
