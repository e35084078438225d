// Tests for gp/engine.cpp.
// The generational loop with a fake trial (no physics): each termination rule fires exactly when it
// should, the fitness cache simulates every distinct genome once and counts the rest as hits, a stop
// request leaves a state that continues to the same end, and seeded genomes fill the first slots.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <set>

#include "core/config.h"
#include "core/error.h"
#include "gp/engine.h"
#include "gp/serpenoid_genome.h"
#include "gp/tree_gen.h"

namespace snakebot::gp {
namespace {

GpParams small_gp() {
  GpParams gp = load_config().gp;
  gp.population = 20;
  gp.generations = 1000;
  gp.stagnation = 1000;
  gp.target_fitness = 1e9;
  return gp;
}

// Fitness = total node count, capped: the best climbs while crossover grows trees, then stalls at the cap.
struct SizeFitness {
  double cap = 1e9;
  std::shared_ptr<std::atomic<int>> calls = std::make_shared<std::atomic<int>>(0);
  Score operator()(const Genome& g) const {
    ++*calls;
    Score r;
    r.fitness = std::min(cap, static_cast<double>(g.h.nodes.size() + g.v.nodes.size()));
    return r;
  }
};

RunState run_to_end(const GpParams& gp, Evaluator evaluator, int threads = 1) {
  RunState state = new_run(gp);
  Engine engine(gp, std::move(evaluator), threads);
  EXPECT_TRUE(engine.run(
      state, [](const RunState&, std::span<const Individual>) {}, [] { return false; }));
  return state;
}

TEST(GpEngine, TargetStopsOnlyWhenExceeded) {
  GpParams gp = small_gp();
  const auto constant = [](double f) {
    return [f](const Genome&) {
      Score r;
      r.fitness = f;
      return r;
    };
  };
  gp.target_fitness = 100;
  RunState above = run_to_end(gp, constant(100.5));
  EXPECT_EQ(above.stopped, StopReason::Target);
  EXPECT_EQ(above.history.size(), 1u);  // generation 0 already exceeds it

  gp.stagnation = 3;
  RunState equal = run_to_end(gp, constant(100.0));  // 100 is not > 100
  EXPECT_EQ(equal.stopped, StopReason::Stagnation);

  // An invalid trial never reaches the target, whatever its fitness.
  RunState invalid = run_to_end(gp, [](const Genome&) {
    Score r;
    r.fitness = 500;
    r.trial.valid = false;
    return r;
  });
  EXPECT_EQ(invalid.stopped, StopReason::Stagnation);
}

TEST(GpEngine, GenerationLimitCountsGenerationZero) {
  GpParams gp = small_gp();
  gp.generations = 4;
  RunState state = run_to_end(gp, SizeFitness{});
  EXPECT_EQ(state.stopped, StopReason::Generations);
  ASSERT_EQ(state.history.size(), 5u);  // generations 0..4: the 5th would exceed the limit
  for (int g = 0; g < 5; ++g) EXPECT_EQ(state.history[g].generation, g);
  EXPECT_EQ(state.generation, 4);

  gp.generations = 0;
  EXPECT_EQ(run_to_end(gp, SizeFitness{}).history.size(), 1u);
}

TEST(GpEngine, TheTrialBudgetStopsAfterTheGenerationThatSpendsIt) {
  GpParams gp = small_gp();
  gp.generations = 50;
  gp.stagnation = 1000;
  gp.max_trials = 5 * gp.population / 2;  // reached within generation 2, or later where the cache saves trials
  SizeFitness fitness;
  RunState state = run_to_end(gp, fitness);
  ASSERT_EQ(state.stopped, StopReason::Trials);
  const long long spent = trials_spent(state.history);
  EXPECT_EQ(spent, fitness.calls->load());  // every trial is counted, none twice
  EXPECT_GE(spent, gp.max_trials);
  EXPECT_LT(spent - state.history.back().evaluations, gp.max_trials);  // the generation before had not
  EXPECT_GE(state.history.size(), 3u);
  EXPECT_EQ(describe(StopReason::Trials, gp), fmt::format("trial budget {} spent", gp.max_trials));
  EXPECT_EQ(stop_reason_named("trials"), StopReason::Trials);

  // The generation limit is checked first (both fire after generation 0 here), and 0 is no budget at all.
  gp.generations = 0;
  gp.max_trials = 1;
  EXPECT_EQ(run_to_end(gp, SizeFitness{}).stopped, StopReason::Generations);
  gp.generations = 4;
  gp.max_trials = 0;
  EXPECT_EQ(run_to_end(gp, SizeFitness{}).stopped, StopReason::Generations);
}

TEST(GpEngine, StagnationFiresAfterExactlyThatManyGenerationsWithoutImprovement) {
  GpParams gp = small_gp();
  gp.stagnation = 4;
  RunState state = run_to_end(gp, SizeFitness{200});  // generation 0 has at most 2 * 63 nodes
  ASSERT_EQ(state.stopped, StopReason::Stagnation);
  // Replay the rule on the history: with elitism, a row's best is the best so far.
  double best = -1;
  int stale = 0;
  for (std::size_t i = 0; i < state.history.size(); ++i) {
    if (state.history[i].best > best) {
      best = state.history[i].best;
      stale = 0;
    } else {
      ++stale;
    }
    EXPECT_EQ(stale >= 4, i + 1 == state.history.size()) << "generation " << i;
  }
  EXPECT_GT(state.history.size(), 5u);  // it improved at least once before stalling
  EXPECT_EQ(state.stale, 4);
}

TEST(GpEngine, CacheSimulatesEachDistinctGenomeOnce) {
  GpParams gp = small_gp();
  gp.generations = 6;
  SizeFitness fake;
  RunState state = run_to_end(gp, fake);
  int evaluations = 0;
  for (const GenerationStats& row : state.history) {
    EXPECT_EQ(row.evaluations + row.cache_hits, gp.population);
    if (row.generation > 0) {
      EXPECT_GE(row.cache_hits, gp.elite);  // the elites at least are known
    }
    evaluations += row.evaluations;
  }
  EXPECT_EQ(evaluations, fake.calls->load());
  EXPECT_EQ(static_cast<std::size_t>(evaluations), state.cache.size());
}

TEST(GpEngine, DuplicatesWithinAGenerationAreSimulatedOnce) {
  GpParams gp = small_gp();
  Genome g;
  g.h.nodes = {Node{Op::Sin}, Node{Op::Time}};
  g.v.nodes = {Node{Op::Adf}};
  SizeFitness fake;
  Engine engine(gp, fake, 2);
  FitnessCache cache;
  int simulated = -1;
  const std::vector<Individual> pop = engine.evaluate_population(std::vector<Genome>(7, g), cache, simulated);
  EXPECT_EQ(simulated, 1);
  EXPECT_EQ(fake.calls->load(), 1);
  for (const Individual& ind : pop) EXPECT_EQ(ind.result.fitness, 3.0);
  engine.evaluate_population(std::vector<Genome>(3, g), cache, simulated);
  EXPECT_EQ(simulated, 0);  // known from the cache across generations
}

TEST(GpEngine, ThreadsDoNotChangeTheRun) {
  GpParams gp = small_gp();
  gp.generations = 5;
  RunState one = run_to_end(gp, SizeFitness{}, 1);
  RunState two = run_to_end(gp, SizeFitness{}, 2);
  ASSERT_EQ(one.history.size(), two.history.size());
  for (std::size_t i = 0; i < one.history.size(); ++i) {
    GenerationStats a = one.history[i], b = two.history[i];
    a.seconds = b.seconds = 0;
    EXPECT_EQ(a, b);
  }
  EXPECT_EQ(one.best->genome, two.best->genome);
  EXPECT_EQ(one.population, two.population);
  EXPECT_EQ(one.rng, two.rng);
}

TEST(GpEngine, StopRequestLeavesAStateThatContinuesToTheSameEnd) {
  GpParams gp = small_gp();
  gp.generations = 5;
  const RunState whole = run_to_end(gp, SizeFitness{});

  RunState state = new_run(gp);
  Engine engine(gp, SizeFitness{}, 1);
  int observed = 0;
  const auto count = [&](const RunState&, std::span<const Individual>) { ++observed; };
  EXPECT_FALSE(engine.run(state, count, [&] { return observed == 2; }));  // stop after generation 1
  EXPECT_EQ(state.generation, 2);
  EXPECT_FALSE(state.stopped);
  EXPECT_TRUE(engine.run(state, count, [] { return false; }));
  EXPECT_EQ(observed, 6);
  EXPECT_EQ(state.best->genome, whole.best->genome);
  EXPECT_EQ(state.population, whole.population);
  EXPECT_EQ(state.cache.size(), whole.cache.size());
  for (std::size_t i = 0; i < whole.history.size(); ++i) EXPECT_EQ(state.history[i].best, whole.history[i].best);
}

TEST(GpEngine, ElitismKeepsTheBestFromFalling) {
  GpParams gp = small_gp();
  gp.generations = 8;
  // A rugged fake fitness: a hash of the genome, so offspring are usually worse than their parents.
  const RunState state = run_to_end(gp, [](const Genome& g) {
    Score r;
    r.fitness = static_cast<double>(std::hash<std::string>{}(canonical(g)) % 1000);
    return r;
  });
  for (std::size_t i = 1; i < state.history.size(); ++i) EXPECT_GE(state.history[i].best, state.history[i - 1].best);
}

// --- beyond Table 1: constant mutation and the (1+lambda) search ---------------------------------------

// Fitness peaks where the genome's first constant is 1.3; a genome without constants scores 0.
Score constant_near(const Genome& g) {
  Score r;
  for (const Expr* e : {&g.h, &g.v})
    for (const Node& n : e->nodes)
      if (n.op == Op::Const) {
        r.fitness = 100 - 50 * std::abs(n.value - 1.3);
        return r;
      }
  return r;
}

TEST(GpEngine, TheDefaultsAreTheSeedsGpAndDrawNothingMore) {
  GpParams gp = small_gp();
  gp.generations = 4;
  EXPECT_EQ(gp.constant_mutation_ratio, 0.0);
  EXPECT_EQ(gp.local_search_every, 0);
  const RunState seed = run_to_end(gp, constant_near);
  gp.constant_sigma = 1.5;  // has no effect while both extensions are off
  gp.local_search_trials = 7;
  const RunState again = run_to_end(gp, constant_near);
  EXPECT_EQ(seed.population, again.population);
  EXPECT_EQ(seed.rng, again.rng);
}

// The GP of the constant landscape with subtree mutation off, and its plain run: only the extension under
// test then moves constants other than by crossover.
struct ConstantLandscape {
  GpParams gp;
  RunState plain;
  explicit ConstantLandscape(int generations) : gp(small_gp()) {
    gp.generations = generations;
    gp.mutation_ratio = 0;
    plain = run_to_end(gp, constant_near);
  }
};

TEST(GpEngine, LocalSearchTunesTheBestGenomesConstantsAndCountsItsTrials) {
  ConstantLandscape landscape(6);
  GpParams gp = landscape.gp;
  const RunState& plain = landscape.plain;
  gp.local_search_every = 2;
  gp.local_search_trials = 15;
  gp.constant_sigma = 0.2;
  const RunState searched = run_to_end(gp, constant_near, 1);
  EXPECT_GT(searched.best->result.fitness, plain.best->result.fitness);
  // Generations 0, 2, 4 have a search: their rows count its trials beyond the population's.
  for (const GenerationStats& row : searched.history) {
    const int beyond_population = row.cache_hits + row.evaluations - gp.population;
    if (row.generation % 2 == 0) {
      EXPECT_GT(beyond_population, 0) << row.generation;
      EXPECT_LE(beyond_population, 15) << row.generation;
    } else {
      EXPECT_EQ(beyond_population, 0) << row.generation;
    }
  }
  // The same run on two threads, bit for bit.
  const RunState two = run_to_end(gp, constant_near, 2);
  EXPECT_EQ(searched.population, two.population);
  EXPECT_EQ(searched.rng, two.rng);
  EXPECT_EQ(searched.best->genome, two.best->genome);
}

TEST(GpEngine, AnNloptLocalSearchClimbsFromTheBestGenomesConstantsOnOneStreamOfDraws) {
  ConstantLandscape landscape(4);
  for (const LocalSearchMethod method : {LocalSearchMethod::Subplex, LocalSearchMethod::Bobyqa}) {
    GpParams gp = landscape.gp;
    gp.local_search_every = 2;
    gp.local_search_trials = 15;
    gp.constant_sigma = 0.2;
    gp.local_search_method = method;
    const RunState searched = run_to_end(gp, constant_near, 1);
    // The landscape's top is 100 (first constant 1.3): a local search from any constant reaches it
    // within 15 evaluations, which the plain GP does not in 4 generations.
    EXPECT_GT(searched.best->result.fitness, 99.0) << method;
    EXPECT_LT(landscape.plain.best->result.fitness, 99.0);
    for (const GenerationStats& row : searched.history) {
      const int beyond_population = row.cache_hits + row.evaluations - gp.population;
      EXPECT_LE(beyond_population, row.generation % 2 == 0 ? 15 : 0) << method << " " << row.generation;
    }
    EXPECT_GT(searched.history[0].cache_hits + searched.history[0].evaluations, gp.population) << method;
    // NLopt's local algorithms draw nothing: the run's stream is the one of the GP, whatever the threads.
    const RunState two = run_to_end(gp, constant_near, 2);
    EXPECT_EQ(searched.population, two.population) << method;
    EXPECT_EQ(searched.rng, two.rng) << method;
  }
}

TEST(GpEngine, ANloptSearchOnAnUnchangedBestRetracesItselfUnlessItsStepShrinks) {
  // A flat landscape: the seeded genome (first slot, first among equals) stays the best, so every search
  // is on it. With the same first step the deterministic search retraces its path, every point cached.
  GpParams gp = small_gp();
  gp.generations = 6;
  gp.local_search_every = 2;
  gp.local_search_trials = 10;
  gp.local_search_method = LocalSearchMethod::Subplex;
  Genome seed;
  seed.h.nodes = {Node{Op::Mul}, Node{Op::Const, 0.5}, Node{Op::Time}};
  seed.v.nodes = {Node{Op::Mul}, Node{Op::Const, 1.5}, Node{Op::Adf}};
  const auto flat = [](const Genome&) {
    Score r;
    r.fitness = 1;
    return r;
  };
  const auto new_points = [&](double shrink) {
    gp.local_search_shrink = shrink;
    RunState state = new_run(gp, {seed});
    Engine engine(gp, flat, 1);
    EXPECT_TRUE(engine.run(
        state, [](const RunState&, std::span<const Individual>) {}, [] { return false; }));
    EXPECT_EQ(state.best->genome, seed);
    std::vector<int> beyond;  // the search's new trials on generations 0, 2, 4, 6
    for (const GenerationStats& row : state.history)
      if (row.generation % 2 == 0) beyond.push_back(row.cache_hits + row.evaluations - gp.population);
    return beyond;
  };
  const std::vector<int> same = new_points(1.0), shrunk = new_points(0.5);
  ASSERT_EQ(same.size(), 4u);
  ASSERT_EQ(shrunk.size(), 4u);
  EXPECT_GT(same[0], 0);
  EXPECT_EQ(same[0], shrunk[0]);  // the first search is the same
  for (std::size_t k = 1; k < 4; ++k) {
    EXPECT_EQ(same[k], 0) << k;    // retraced: nothing new, nothing spent
    EXPECT_GT(shrunk[k], 0) << k;  // a finer search: new points
  }
}

TEST(GpEngine, ACrs2SearchLeavesTheLocalHillOfTheBestGenomesConstantsOnOneStreamOfDraws) {
  // Two hills in the seeded genome's one constant that counts (GenH's): a low one around its value 0.3
  // and the high one at 1.6. Every other genome scores 1, so every search is on the seeded genome's
  // structure. A local search from 0.3 climbs the low hill; CRS2, global over [0, 2], finds the high one.
  Genome seed;
  seed.h.nodes = {Node{Op::Mul}, Node{Op::Const, 0.3}, Node{Op::Time}};
  seed.v.nodes = {Node{Op::Mul}, Node{Op::Const, 1.0}, Node{Op::Adf}};
  const auto two_hills = [seed](const Genome& g) {
    Score r;
    r.fitness = 1;
    if (g.h.nodes.size() != 3 || g.v.nodes.size() != 3 || g.h.nodes[0].op != Op::Mul || g.h.nodes[1].op != Op::Const ||
        g.h.nodes[2].op != Op::Time || g.v.nodes[0].op != Op::Mul || g.v.nodes[1].op != Op::Const ||
        g.v.nodes[2].op != Op::Adf)
      return r;
    const double c = g.h.nodes[1].value;
    r.fitness = c < 0.8 ? 50 - 10 * std::abs(c - 0.3) : 100 - 50 * std::abs(c - 1.6);
    return r;
  };
  GpParams gp = small_gp();
  gp.generations = 3;
  gp.local_search_every = 1;
  gp.local_search_trials = 40;
  const auto run = [&](LocalSearchMethod method, int threads) {
    gp.local_search_method = method;
    RunState state = new_run(gp, {seed});
    Engine engine(gp, two_hills, threads);
    EXPECT_TRUE(engine.run(
        state, [](const RunState&, std::span<const Individual>) {}, [] { return false; }));
    return state;
  };
  const RunState local = run(LocalSearchMethod::Subplex, 1), global = run(LocalSearchMethod::Crs2, 1);
  EXPECT_LE(local.best->result.fitness, 50.0);
  EXPECT_GT(global.best->result.fitness, 95.0);
  EXPECT_GT(global.best->genome.h.nodes[1].value, 1.5);
  // Every search is a new one (its seed a new draw): each generation spends new trials on it, even when
  // the best has not changed.
  for (const GenerationStats& row : global.history) EXPECT_GT(row.cache_hits + row.evaluations, gp.population);
  // Its seeds come from the run's one stream on the main thread: the same run on two threads.
  const RunState two = run(LocalSearchMethod::Crs2, 2);
  EXPECT_EQ(two.population, global.population);
  EXPECT_EQ(two.rng, global.rng);
  EXPECT_EQ(two.history.size(), global.history.size());
  for (std::size_t g = 0; g < two.history.size(); ++g)
    EXPECT_EQ(two.history[g].evaluations, global.history[g].evaluations) << g;
}

TEST(GpEngine, ASearchOnDistinctConstantsMovesEqualOnesAsOne) {
  // The seeded genome has one value, 0.3, in both expressions; the landscape wants GenH's at 1.3 and
  // GenV's at 0.9. Searching each constant, they part; searching the distinct values, they stay equal.
  Genome seed;
  seed.h.nodes = {Node{Op::Mul}, Node{Op::Const, 0.3}, Node{Op::Time}};
  seed.v.nodes = {Node{Op::Mul}, Node{Op::Const, 0.3}, Node{Op::Adf}};
  const auto landscape = [](const Genome& g) {
    Score r;
    r.fitness = 1;
    if (g.h.nodes.size() == 3 && g.v.nodes.size() == 3 && g.h.nodes[1].op == Op::Const &&
        g.v.nodes[1].op == Op::Const && g.h.nodes[2].op == Op::Time && g.v.nodes[2].op == Op::Adf)
      r.fitness = 100 - 50 * std::abs(g.h.nodes[1].value - 1.3) - 10 * std::abs(g.v.nodes[1].value - 0.9);
    return r;
  };
  GpParams gp = small_gp();
  gp.generations = 2;
  gp.local_search_every = 1;
  gp.local_search_trials = 40;
  gp.constant_sigma = 0.2;
  for (const LocalSearchMethod method : {LocalSearchMethod::Subplex, LocalSearchMethod::Crs2}) {
    gp.local_search_method = method;
    const auto best = [&](LocalSearchConstants constants) {
      gp.local_search_constants = constants;
      RunState state = new_run(gp, {seed});
      Engine engine(gp, landscape, 1);
      EXPECT_TRUE(engine.run(
          state, [](const RunState&, std::span<const Individual>) {}, [] { return false; }));
      return state.best->genome;
    };
    const Genome each = best(LocalSearchConstants::Each), distinct = best(LocalSearchConstants::Distinct);
    EXPECT_NE(each.h.nodes[1].value, each.v.nodes[1].value) << method;
    EXPECT_EQ(distinct.h.nodes[1].value, distinct.v.nodes[1].value) << method;
    EXPECT_NE(distinct.h.nodes[1].value, 0.3) << method;  // it moved, as one
  }
}

TEST(GpEngine, ConstantMutationClimbsAConstantLandscape) {
  ConstantLandscape landscape(10);
  GpParams gp = landscape.gp;
  gp.constant_mutation_ratio = 0.5;
  gp.constant_sigma = 0.1;
  const RunState mutated = run_to_end(gp, constant_near);
  EXPECT_GT(mutated.best->result.fitness, landscape.plain.best->result.fitness);
  EXPECT_EQ(run_to_end(gp, constant_near, 2).population, mutated.population);  // threads change nothing
}

TEST(GpEngine, InitSerpenoidsFollowTheSeedsAsTheRunsFirstDraws) {
  GpParams gp = small_gp();
  gp.init_serpenoids = 5;
  const auto box = serpenoid_box(50);
  Genome seed;
  seed.h.nodes = {Node{Op::Time}};
  seed.v.nodes = {Node{Op::Adf}};
  const RunState state = new_run(gp, {seed}, box);
  ASSERT_EQ(state.population.size(), 20u);
  EXPECT_EQ(state.population[0], seed);
  Rng rng(static_cast<std::uint64_t>(gp.seed));
  std::vector<Genome> first{seed};
  for (int k = 0; k < 5; ++k) {
    first.push_back(serpenoid_genome(random_serpenoid(rng, box)));
    EXPECT_EQ(state.population[1 + k], first.back()) << k;
  }
  // The ramped half-and-half genomes follow from where the serpenoids left the stream.
  EXPECT_EQ(state.population, initial_population(rng, gp, first));
  EXPECT_EQ(state.rng, rng);

  // Off, nothing is drawn: the seed's generation 0, box or not.
  gp.init_serpenoids = 0;
  EXPECT_EQ(new_run(gp, {seed}, box).population, new_run(gp, {seed}).population);
  EXPECT_EQ(new_run(gp, {seed}, box).rng, new_run(gp, {seed}).rng);

  // What cannot start a run.
  gp.init_serpenoids = 20;
  EXPECT_THROW(new_run(gp, {seed}, box), UserError);  // 1 seed + 20 serpenoids > 20
  EXPECT_NO_THROW(new_run(gp, {}, box));              // all 20 serpenoids
  gp.init_serpenoids = 5;
  EXPECT_THROW(new_run(gp, {}, {}), std::invalid_argument);  // no box
  gp.max_depth = 5;
  EXPECT_THROW(new_run(gp, {}, box), UserError);  // GenV is 6 deep
}

}  // namespace
}  // namespace snakebot::gp
