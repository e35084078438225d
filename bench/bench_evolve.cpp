// The cost of evolution, generation by generation: a population of random genomes (ramped half-and-half,
// as in generation 0) evaluated by the engine's ParallelEvaluator on 1 and on 2 threads, and the breeding
// of a 200-member generation. Counters: evals_per_s (trials per wall second) and ode_share (time inside
// ODE collide + step over wall time x threads: the part of the machine's time that is physics).
#include <benchmark/benchmark.h>

#include <chrono>
#include <vector>

#include "core/config.h"
#include "gp/breed.h"
#include "gp/parallel_eval.h"
#include "gp/tree_gen.h"
#include "sim/world.h"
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

void BM_EvaluateGeneration(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(0));
  const Config config = load_config();
  const std::vector<gp::Genome> genomes = random_genomes(kBatch);
  std::vector<const gp::Genome*> batch;
  for (const gp::Genome& g : genomes) batch.push_back(&g);
  gp::ParallelEvaluator evaluate([&](const gp::Genome& g) { return tasks::evaluate(config, g); }, threads);
  double wall = 0;
  long long ode_ns = 0;
  for (auto _ : state) {
    const long long ode0 = sim::ode_time_ns();
    const auto t0 = std::chrono::steady_clock::now();
    const auto results = evaluate(batch);
    wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ode_ns += sim::ode_time_ns() - ode0;
    benchmark::DoNotOptimize(results.data());
  }
  state.counters["evals_per_s"] = static_cast<double>(state.iterations()) * kBatch / wall;
  state.counters["ode_share"] = ode_ns * 1e-9 / (wall * threads);
}
BENCHMARK(BM_EvaluateGeneration)->Arg(1)->Arg(2)->Iterations(2)->UseRealTime()->Unit(benchmark::kSecond);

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
