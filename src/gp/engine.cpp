#include "gp/engine.h"

#include <chrono>
#include <unordered_map>

#include "gp/breed.h"
#include "gp/selection.h"
#include "gp/tree_gen.h"

namespace snakebot::gp {

RunState new_run(const GpParams& gp, std::vector<Genome> seeds) {
  RunState state;
  state.rng = Rng(static_cast<std::uint64_t>(gp.seed));
  state.population = initial_population(state.rng, gp, std::move(seeds));
  return state;
}

Engine::Engine(const GpParams& gp, Evaluator evaluate, int threads) : gp_(gp), parallel_(std::move(evaluate), threads) {}

std::vector<Individual> Engine::evaluate(const std::vector<Genome>& population, FitnessCache& cache, int& simulated) {
  std::vector<Individual> pop(population.size());
  std::vector<const Genome*> todo;               // distinct genomes not in the cache, first occurrence first
  std::unordered_map<std::string, std::size_t> todo_index;
  for (std::size_t i = 0; i < population.size(); ++i) {
    pop[i].genome = population[i];
    pop[i].key = canonical(population[i]);
    if (!cache.contains(pop[i].key) && todo_index.emplace(pop[i].key, todo.size()).second)
      todo.push_back(&population[i]);
  }
  const std::vector<sim::TrialResult> results = parallel_(todo);
  for (const auto& [key, k] : todo_index) cache.emplace(key, results[k]);
  for (Individual& ind : pop) ind.result = cache.at(ind.key);
  simulated = static_cast<int>(todo.size());
  return pop;
}

bool Engine::run(RunState& state, const Observer& observer, const std::function<bool()>& stop_requested) {
  while (!state.stopped) {
    const auto start = std::chrono::steady_clock::now();
    int simulated = 0;
    const std::vector<Individual> pop = evaluate(state.population, state.cache, simulated);
    const std::size_t best = ranking(pop).front();
    if (!state.best || better(pop[best].result, state.best->result)) {
      state.best = pop[best];
      state.best_generation = state.generation;
      state.stale = 0;
    } else {
      ++state.stale;
    }
    GenerationStats stats = summarize(state.generation, pop, best, simulated);
    state.stopped = termination(gp_, state.generation, state.best->result, state.stale);
    if (!state.stopped) {
      state.population = breed(state.rng, gp_, pop);
      ++state.generation;
    }
    stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    state.history.push_back(stats);
    observer(state, pop);
    if (!state.stopped && stop_requested()) return false;
  }
  return true;
}

}  // namespace snakebot::gp
