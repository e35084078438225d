#include "gp/generation_stats.h"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

#include "core/json_row.h"
#include "gp/selection.h"

namespace snakebot::gp {

long long trials_spent(const std::vector<GenerationStats>& history) {
  long long total = 0;
  for (const GenerationStats& s : history) total += s.evaluations;
  return total;
}

GenerationStats summarize(int generation, std::span<const Individual> pop, std::size_t best, int evaluations) {
  if (pop.empty()) throw std::invalid_argument("summarize: empty population");
  std::vector<double> fitness;
  double size_sum = 0;
  for (const Individual& ind : pop) {
    fitness.push_back(ind.result.fitness);
    size_sum += static_cast<double>(ind.genome.h.nodes.size() + ind.genome.v.nodes.size());
  }
  const std::size_t n = fitness.size();
  GenerationStats s;
  s.generation = generation;
  s.best = pop[best].result.fitness;
  summarize_fitness(s, std::move(fitness));
  s.best_size = static_cast<int>(pop[best].genome.h.nodes.size() + pop[best].genome.v.nodes.size());
  s.mean_size = size_sum / static_cast<double>(n);
  s.evaluations = evaluations;
  s.cache_hits = static_cast<int>(n) - evaluations;
  s.best_valid = pop[best].result.trial.valid;
  s.best_heading_deg = pop[best].result.trial.heading_deg;
  return s;
}

void summarize_fitness(GenerationStats& s, std::vector<double> fitness) {
  if (fitness.empty()) throw std::invalid_argument("summarize_fitness: no fitness values");
  std::sort(fitness.begin(), fitness.end());
  const std::size_t n = fitness.size();
  double sum = 0;
  for (double f : fitness) sum += f;
  s.mean = sum / static_cast<double>(n);
  s.median = n % 2 == 1 ? fitness[n / 2] : (fitness[n / 2 - 1] + fitness[n / 2]) / 2;
  s.worst = fitness.front();
}

bool better_row(const GenerationStats& a, const GenerationStats& b) {
  const auto generation_best = [](const GenerationStats& s) {
    Score best;
    best.trial.valid = s.best_valid;
    best.fitness = s.best;
    return best;
  };
  return better(generation_best(a), generation_best(b));
}

nlohmann::ordered_json to_json(const GenerationStats& s) {
  nlohmann::ordered_json j;
  for_each_column(s, [&j](const char* name, const auto& value) { j[name] = value; });
  return j;
}

GenerationStats generation_stats_from_json(const nlohmann::ordered_json& j) {
  const JsonRow row(j);
  GenerationStats s;
  for_each_column(s, [&row](const char* name, auto& value) { row.read(name, value); });
  return s;
}

// Doubles as fmt "{}" (the shortest text that reads back exactly), so equal runs give equal files; seconds
// stay last, the one column that differs between equal runs.
std::string history_csv(const std::vector<GenerationStats>& history) {
  std::string out =
      "generation,best,mean,median,worst,best_size,mean_size,evaluations,cache_hits,best_valid,best_heading_deg,"
      "seconds\n";
  for (const GenerationStats& s : history)
    out += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{:.3f}\n", s.generation, s.best, s.mean, s.median, s.worst,
                       s.best_size, s.mean_size, s.evaluations, s.cache_hits, s.best_valid ? 1 : 0, s.best_heading_deg,
                       s.seconds);
  return out;
}

}  // namespace snakebot::gp
