// The cost of evolution, generation by generation: a population of random genomes (ramped half-and-half,
// as in generation 0) scored by gp::Engine on 1 and on 2 threads, and the breeding of a 200-member
// generation. Counters: genomes_per_s and trials_per_s (first and confirming trials) per wall second, and
// ode_share (time inside ODE collide + step over wall time x threads: the part of the machine's time that
// is physics). docs/PERFORMANCE.md has the figures.
#include <benchmark/benchmark.h>

#include <chrono>
#include <vector>

#include "core/config.h"
#include "gp/breed.h"
#include "gp/engine.h"
#include "gp/tree_gen.h"
#include "sim/physics_time.h"
#include "tasks/evaluate.h"

namespace {

using namespace snakebot;

// 32 trials: enough that the last, unequal trials of a batch do not dominate the 2-thread figure.
constexpr int kBatch = 32;

std::vector<gp::Genome> random_genomes(int count) {
  GpParams gp = load_config().gp;
  gp.population = count;
  gp::Rng rng(1);
  return gp::initial_population(rng, gp);
}

// A generation's scoring as gp::Engine does it (first trials in parallel, then the confirming trials the
// ranking needs), of kBatch random genomes with an empty cache. Arg 0: threads; arg 1: fitness.confirm_top
// in percent (100 = every genome confirmed); arg 2: 1 = without the exact savings (every trial run to its
// full length), for comparison; arg 3: physics.substeps (0 = the default).
void BM_ScoreGeneration(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(0));
  Config config = load_config();
  config.fitness.confirm_top = static_cast<double>(state.range(1)) / 100.0;
  const bool full_length = state.range(2) != 0;
  if (state.range(3) > 0) config.physics.substeps = static_cast<int>(state.range(3));
  const std::vector<gp::Genome> genomes = random_genomes(kBatch);
  gp::Evaluator scoring = tasks::genome_evaluator(config);
  if (full_length)
    scoring.first = [&config](const gp::Genome& g) { return tasks::first_trial(config, g, {.to_full_length = true}); };
  gp::Engine engine(config.gp, scoring, threads);
  double wall = 0;
  long long ode_ns = 0, trials = 0;
  for (auto _ : state) {
    gp::FitnessCache cache;
    int simulated = 0, confirmed = 0;
    const long long ode0 = sim::physics_time_ns();
    const auto t0 = std::chrono::steady_clock::now();
    const auto pop = engine.evaluate_population(genomes, cache, simulated, &confirmed);
    wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ode_ns += sim::physics_time_ns() - ode0;
    trials += simulated + confirmed;
    benchmark::DoNotOptimize(pop.data());
  }
  state.counters["genomes_per_s"] = static_cast<double>(state.iterations()) * kBatch / wall;
  state.counters["trials_per_s"] = static_cast<double>(trials) / wall;
  state.counters["ode_share"] = ode_ns * 1e-9 / (wall * threads);
}
BENCHMARK(BM_ScoreGeneration)
    ->Args({1, 100, 0, 0})
    ->Args({2, 100, 0, 0})
    ->Args({2, 100, 1, 0})
    ->Args({2, 25, 0, 0})
    ->Args({1, 100, 0, 5})
    ->Args({2, 100, 0, 5})
    ->Args({2, 25, 0, 5})
    ->Iterations(2)
    ->UseRealTime()
    ->Unit(benchmark::kSecond);

// The GP's own work per generation (selection, crossover, mutation of 200 offspring), for comparison
// with the ~20 s that 200 trials take on two cores.
void BM_BreedGeneration(benchmark::State& state) {
  const GpParams gp = load_config().gp;
  std::vector<gp::Individual> pop;
  for (const gp::Genome& g : random_genomes(gp.population)) {
    gp::Individual ind{g, gp::canonical(g), {}};
    ind.result.fitness = static_cast<double>(pop.size() % 17);
    pop.push_back(std::move(ind));
  }
  gp::Rng rng(2);
  for (auto _ : state) benchmark::DoNotOptimize(gp::breed(rng, gp, pop));
}
BENCHMARK(BM_BreedGeneration)->Unit(benchmark::kMillisecond);

}  // namespace
