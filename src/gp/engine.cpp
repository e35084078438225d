#include "gp/engine.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <unordered_map>
#include <unordered_set>

#include "core/error.h"
#include "core/maximize.h"
#include "gp/breed.h"
#include "gp/operators.h"
#include "gp/seed_genomes.h"
#include "gp/selection.h"
#include "gp/tree_gen.h"

namespace snakebot::gp {

RunState new_run(const GpParams& gp, std::vector<Genome> seeds, const std::vector<SerpenoidRange>& serpenoid_box) {
  RunState state;
  state.rng = Rng(static_cast<std::uint64_t>(gp.seed));
  if (gp.init_serpenoids > 0) {
    if (serpenoid_box.empty()) throw std::invalid_argument("new_run: gp.init_serpenoids without a serpenoid box");
    if (seeds.size() + static_cast<std::size_t>(gp.init_serpenoids) > static_cast<std::size_t>(gp.population))
      throw UserError(fmt::format("{} seed genomes and gp.init_serpenoids ({}) exceed gp.population ({})", seeds.size(),
                                  gp.init_serpenoids, gp.population));
    for (int i = 0; i < gp.init_serpenoids; ++i) {
      Genome g = serpenoid_genome(random_serpenoid(state.rng, serpenoid_box));
      check_seed_limits(g, gp, "gp.init_serpenoids");
      seeds.push_back(std::move(g));
    }
  }
  state.population = initial_population(state.rng, gp, std::move(seeds));
  return state;
}

Engine::Engine(const GpParams& gp, Evaluator evaluator, int threads)
    : gp_(gp), evaluator_(std::move(evaluator)), parallel_(threads) {}

std::vector<Individual> Engine::evaluate_population(const std::vector<Genome>& population, FitnessCache& cache,
                                                    int& simulated, int* confirmed) {
  std::vector<Individual> pop(population.size());
  std::vector<const Genome*> todo;  // distinct genomes not in the cache, first occurrence first
  std::vector<std::pair<std::string, const Genome*>> distinct;  // every distinct genome, first occurrence first
  std::unordered_map<std::string, std::size_t> todo_index;
  std::unordered_set<std::string> seen;
  for (std::size_t i = 0; i < population.size(); ++i) {
    pop[i].genome = population[i];
    pop[i].key = canonical(population[i]);
    if (seen.insert(pop[i].key).second) distinct.emplace_back(pop[i].key, &population[i]);
    if (!cache.contains(pop[i].key) && todo_index.emplace(pop[i].key, todo.size()).second)
      todo.push_back(&population[i]);
  }
  // Confirming every genome (confirm_top = 1): each genome's confirming trial follows its first in the same
  // job, so the two threads share one batch with one tail instead of two (docs/PERFORMANCE.md "Parallel
  // efficiency"); the results are the same as confirming in rounds.
  const bool confirm_all = evaluator_.pending && evaluator_.confirm_top >= 1.0;
  std::vector<TrialJob> jobs;
  jobs.reserve(todo.size());
  for (const Genome* g : todo) jobs.push_back({g, nullptr, confirm_all});
  const std::vector<TrialOutcome> results = run_jobs(jobs);
  int confirmations = static_cast<int>(
      std::count_if(results.begin(), results.end(), [](const TrialOutcome& r) { return r.confirmed; }));
  for (const auto& [key, k] : todo_index) cache.emplace(key, results[k].score);
  confirmations += confirm(distinct, cache);
  for (Individual& ind : pop) ind.result = cache.at(ind.key);
  simulated = static_cast<int>(todo.size());
  if (confirmed) *confirmed = confirmations;
  return pop;
}

std::vector<TrialOutcome> Engine::run_jobs(std::span<const TrialJob> jobs) {
  if (evaluator_.batch) return evaluator_.batch(jobs);
  return parallel_.map<TrialOutcome>(jobs.size(), [&](std::size_t k) { return run_trial_job(evaluator_, jobs[k]); });
}

int Engine::confirm(const std::vector<std::pair<std::string, const Genome*>>& keys, FitnessCache& cache) {
  if (!evaluator_.pending || keys.empty()) return 0;
  // At least one place; 1.0 gives every place whatever the rounding.
  const std::size_t best = std::clamp<std::size_t>(
      static_cast<std::size_t>(std::ceil(evaluator_.confirm_top * static_cast<double>(keys.size()) - 1e-9)), 1,
      keys.size());
  int confirmations = 0;
  // Rounds: rank the distinct genomes by their current scores (a pending score is an upper bound: the
  // confirming trial can only lower it); confirm, in one parallel batch, the pending ones among the best
  // `best` places; repeat until those places hold confirmed scores only. Nothing below them can rise
  // above them, so the best `best` genomes and their order are exactly what confirming every genome
  // would give. The batches depend on the scores only, never on the number of threads.
  while (true) {
    std::vector<std::size_t> order(keys.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return better(cache.at(keys[a].first), cache.at(keys[b].first));
    });
    std::vector<std::size_t> batch;
    for (std::size_t place = 0; place < std::min(best, order.size()); ++place)
      if (evaluator_.pending(cache.at(keys[order[place]].first))) batch.push_back(order[place]);
    if (batch.empty()) return confirmations;
    std::vector<TrialJob> jobs;
    for (std::size_t k : batch) jobs.push_back({keys[k].second, &cache.at(keys[k].first), false});
    const std::vector<TrialOutcome> results = run_jobs(jobs);
    for (std::size_t k = 0; k < batch.size(); ++k) cache[keys[batch[k]].first] = results[k].score;
    confirmations += static_cast<int>(batch.size());
  }
}

Individual Engine::nlopt_search(const Individual& parent, double step, std::uint64_t seed, FitnessCache& cache,
                                int& simulated) {
  simulated = 0;
  Individual best = parent;
  // With gp.local_search_constants = "distinct", equal constants (a frequency crossover copied into both
  // expressions) are one parameter, so that the search keeps what they share.
  const bool tie = gp_.local_search_constants == LocalSearchConstants::Distinct;
  const TiedConstants tied = tie_equal(constants_of(parent.genome));
  const auto objective = [&](const std::vector<double>& values) {
    Individual ind;
    ind.genome = with_constants(parent.genome, tie ? tied.expand(values) : values);
    ind.key = canonical(ind.genome);
    auto it = cache.find(ind.key);
    if (it == cache.end()) {
      const TrialJob first{&ind.genome, nullptr, false};
      it = cache.emplace(ind.key, run_jobs(std::span(&first, 1)).front().score).first;
      ++simulated;
    }
    if (evaluator_.pending && evaluator_.pending(it->second)) {
      const TrialJob confirming{&ind.genome, &it->second, false};
      it->second = run_jobs(std::span(&confirming, 1)).front().score;
    }
    ind.result = it->second;
    if (better(ind.result, best.result)) best = ind;
    return ind.result.fitness;
  };
  const std::vector<double> start = tie ? tied.values : constants_of(parent.genome);
  const std::vector<Range> range(start.size(), Range{0.0, 2.0});  // the grammar's constants
  if (gp_.local_search_method == LocalSearchMethod::Crs2)
    maximize(objective, range, start, gp_.local_search_trials, seed, GlobalAlgorithm::Crs2);
  else
    maximize_from(
        objective, range, start, step, gp_.local_search_trials,
        gp_.local_search_method == LocalSearchMethod::Bobyqa ? LocalAlgorithm::Bobyqa : LocalAlgorithm::Subplex);
  return best;
}

Individual Engine::gaussian_search(RunState& state, const Individual& parent, int& simulated) {
  std::vector<Genome> candidates;
  candidates.reserve(static_cast<std::size_t>(gp_.local_search_trials));
  for (int k = 0; k < gp_.local_search_trials; ++k)
    candidates.push_back(perturb_constants(state.rng, parent.genome, gp_.constant_sigma));
  const std::vector<Individual> scored = evaluate_population(candidates, state.cache, simulated);
  return scored[ranking(scored).front()];
}

int Engine::local_search(RunState& state, std::vector<Individual>& pop) {
  if (gp_.local_search_every <= 0 || state.generation % gp_.local_search_every != 0) return 0;
  const std::vector<std::size_t> order = ranking(pop);
  const Individual& parent = pop[order.front()];
  if (constant_count(parent.genome) == 0) return 0;
  int simulated = 0;
  Individual child;
  if (gp_.local_search_method == LocalSearchMethod::Crs2) {
    // CRS2 is random: its seed is the search's one draw from the run's stream, so the run stays one stream
    // of draws on the main thread, and a search on an unchanged best is a new search, not a retraced one.
    child = nlopt_search(parent, 0, state.rng.next(), state.cache, simulated);
  } else if (gp_.local_search_method == LocalSearchMethod::Subplex ||
             gp_.local_search_method == LocalSearchMethod::Bobyqa) {
    // A deterministic search from an unchanged best with the same first step retraces its last path, every
    // point of it cached: free, and useless. So each search since the best last improved (state.stale
    // generations ago) starts with a step gp.local_search_shrink times the last one's (1: always sigma).
    const int searches_since = (state.stale + gp_.local_search_every - 1) / gp_.local_search_every;
    const double step = gp_.constant_sigma * std::pow(gp_.local_search_shrink, std::min(searches_since, 60));
    child = nlopt_search(parent, step, 0, state.cache, simulated);
  } else {
    child = gaussian_search(state, parent, simulated);
  }
  // Lamarckian: a better child takes the place of the generation's worst member, so that selection and
  // elitism see it as one of the population.
  if (better(child.result, parent.result)) pop[order.back()] = child;
  return simulated;
}

bool Engine::run(RunState& state, const Observer& observer, const std::function<bool()>& stop_requested) {
  while (!state.stopped) {
    const auto start = std::chrono::steady_clock::now();
    int simulated = 0;
    std::vector<Individual> pop = evaluate_population(state.population, state.cache, simulated);
    const int searched = local_search(state, pop);
    const std::size_t best = ranking(pop).front();
    GenerationStats& stats = state.history.emplace_back(summarize(state.generation, pop, best, simulated));
    stats.evaluations += searched;  // every trial the generation cost; cache_hits stays the population's
    state.stale = generations_without_improvement(state.history);
    if (state.stale == 0) {  // this generation's best is the best so far
      state.best = pop[best];
      state.best_generation = state.generation;
    }
    state.stopped = termination(gp_, state.generation, state.best->result, state.stale, trials_spent(state.history));
    if (!state.stopped) {
      state.population = breed(state.rng, gp_, pop);
      ++state.generation;
    }
    stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    observer(state, pop);
    if (!state.stopped && stop_requested()) return false;
  }
  return true;
}

}  // namespace snakebot::gp
