// Tests for the lazy confirming trials of gp/engine.cpp (Engine::confirm, Evaluator::confirm_top), with a
// fake trial (no physics): confirming down to a share of the ranking gives exactly the best genomes and
// order that confirming every genome gives, runs fewer confirming trials, and does not depend on threads
// or on who runs the batches (Evaluator::batch, the trial farm's hook).
#include <gtest/gtest.h>

#include <atomic>
#include <memory>
#include <span>

#include "core/config.h"
#include "gp/engine.h"
#include "gp/selection.h"
#include "gp/tree_gen.h"

namespace snakebot::gp {
namespace {

// First trial: fitness from the genome's size and shape. The confirming trial lowers it by a factor drawn
// from the genome's text (some keep it, some lose most of it, a few become invalid), as gaits that depend
// on the step size do.
struct FakeScoring {
  std::shared_ptr<std::atomic<int>> confirms = std::make_shared<std::atomic<int>>(0);

  static double draw(const Genome& g) {
    const std::size_t h = std::hash<std::string>{}(canonical(g));
    return static_cast<double>(h % 1000) / 1000.0;
  }
  Evaluator evaluator(double top) const {
    Evaluator e;
    e.first = [](const Genome& g) {
      Score r;
      r.fitness = static_cast<double>(g.h.nodes.size() * 3 + g.v.nodes.size()) + draw(g);
      return r;
    };
    e.pending = [](const Score& r) { return r.trial.valid && r.fitness > 0 && !r.extra.contains("fitness_confirm"); };
    auto count = confirms;
    e.confirm = [count](const Genome& g, const Score& first) {
      ++*count;
      Score r = first;
      const double d = draw(g);
      r.extra["fitness_confirm"] = first.fitness * d;
      if (d < 0.05) {
        r.trial.valid = false;
        r.fitness = 0;
        r.trial.flags.push_back("confirm:launch");
      } else {
        r.fitness = first.fitness * (d < 0.5 ? d : 1.0);
      }
      return r;
    };
    e.confirm_top = top;
    return e;
  }
};

std::vector<Genome> population(int n, std::uint64_t seed) {
  GpParams gp = load_config().gp;
  gp.population = n;
  Rng rng(seed);
  return initial_population(rng, gp);
}

std::vector<Score> best_first(const std::vector<Individual>& pop, std::size_t count) {
  std::vector<Score> out;
  for (std::size_t i : elites(pop, static_cast<int>(count))) out.push_back(pop[i].result);
  return out;
}

bool same(const Score& a, const Score& b) {
  return a.fitness == b.fitness && a.trial.valid == b.trial.valid && a.trial.flags == b.trial.flags;
}

TEST(GpConfirmation, ConfirmingEveryGenomeIsTheWholeScore) {
  const GpParams gp = load_config().gp;
  FakeScoring fake;
  Engine engine(gp, fake.evaluator(1.0), 2);
  FitnessCache cache;
  int simulated = 0, confirmed = 0;
  const auto genomes = population(60, 5);
  const auto pop = engine.evaluate_population(genomes, cache, simulated, &confirmed);
  EXPECT_EQ(confirmed, simulated);  // every fake first trial is valid and above 0
  for (const Individual& ind : pop) EXPECT_TRUE(ind.result.extra.contains("fitness_confirm"));
}

TEST(GpConfirmation, TheBestShareIsExactlyWhatConfirmingEveryGenomeGives) {
  const GpParams gp = load_config().gp;
  for (std::uint64_t seed : {1, 2, 3, 4}) {
    const auto genomes = population(80, seed);
    FakeScoring all_fake, top_fake;
    Engine all(gp, all_fake.evaluator(1.0), 1), top(gp, top_fake.evaluator(0.25), 1);
    FitnessCache all_cache, top_cache;
    int s1 = 0, s2 = 0, c1 = 0, c2 = 0;
    const auto exact = all.evaluate_population(genomes, all_cache, s1, &c1);
    const auto lazy = top.evaluate_population(genomes, top_cache, s2, &c2);
    EXPECT_LT(c2, c1) << "seed " << seed;
    const std::size_t share = static_cast<std::size_t>(std::ceil(0.25 * static_cast<double>(all_cache.size())));
    const auto a = best_first(exact, share), b = best_first(lazy, share);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
      EXPECT_TRUE(same(a[i], b[i])) << "seed " << seed << " place " << i << ": " << a[i].fitness << " vs "
                                    << b[i].fitness;
      EXPECT_TRUE(b[i].extra.contains("fitness_confirm"));
    }
    // Below the share, a pending score is the first trial's: an upper bound of its confirmed one.
    for (std::size_t i = 0; i < lazy.size(); ++i) EXPECT_GE(lazy[i].result.fitness, exact[i].result.fitness);
  }
}

TEST(GpConfirmation, ThreadsDoNotChangeWhatIsConfirmed) {
  const GpParams gp = load_config().gp;
  const auto genomes = population(80, 9);
  FakeScoring f1, f2;
  Engine one(gp, f1.evaluator(0.1), 1), two(gp, f2.evaluator(0.1), 2);
  FitnessCache c1, c2;
  int s = 0, n1 = 0, n2 = 0;
  const auto a = one.evaluate_population(genomes, c1, s, &n1);
  const auto b = two.evaluate_population(genomes, c2, s, &n2);
  EXPECT_EQ(n1, n2);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_TRUE(same(a[i].result, b[i].result)) << i;
}

// A batch runner that runs the jobs last first, as a farm finishes them in any order.
BatchRunner backwards(const Evaluator& e, std::shared_ptr<std::atomic<int>> jobs) {
  return [e, jobs](std::span<const TrialJob> batch) {
    std::vector<TrialOutcome> out(batch.size());
    for (std::size_t k = batch.size(); k-- > 0;) out[k] = run_trial_job(e, batch[k]);
    *jobs += static_cast<int>(batch.size());
    return out;
  };
}

TEST(GpConfirmation, ABatchRunnerRunsEveryTrialAndChangesNothing) {
  GpParams gp = load_config().gp;
  gp.population = 40;
  gp.generations = 3;
  gp.stagnation = 1000;
  gp.local_search_every = 1;  // NLopt's search: one job at a time
  gp.local_search_method = LocalSearchMethod::Subplex;
  gp.local_search_trials = 5;
  for (const double top : {1.0, 0.2}) {  // first+confirm jobs; confirming rounds
    FakeScoring own, farmed;
    Evaluator e = farmed.evaluator(top);
    const auto jobs = std::make_shared<std::atomic<int>>(0);
    e.batch = backwards(farmed.evaluator(top), jobs);
    RunState a = new_run(gp), b = new_run(gp);
    const auto ignore = [](const RunState&, std::span<const Individual>) {};
    Engine(gp, own.evaluator(top), 1).run(a, ignore, [] { return false; });
    Engine(gp, e, 1).run(b, ignore, [] { return false; });
    ASSERT_EQ(a.history.size(), b.history.size());
    for (std::size_t i = 0; i < a.history.size(); ++i) {
      a.history[i].seconds = b.history[i].seconds = 0;
      EXPECT_EQ(a.history[i], b.history[i]) << "confirm_top " << top << ", generation " << i;
    }
    EXPECT_EQ(a.population, b.population);
    EXPECT_EQ(a.rng, b.rng);
    EXPECT_EQ(*own.confirms, *farmed.confirms);
    int trials = 0;  // first trials, the search's included
    for (const GenerationStats& row : a.history) trials += row.evaluations;
    EXPECT_GE(*jobs, trials);  // every one of them went through the runner
    EXPECT_GT(trials, 0);
  }
}

TEST(GpConfirmation, AConfirmedGenomeIsNeverConfirmedAgain) {
  const GpParams gp = load_config().gp;
  const auto genomes = population(40, 11);
  FakeScoring fake;
  Engine engine(gp, fake.evaluator(0.25), 1);
  FitnessCache cache;
  int s = 0, first = 0, again = 0;
  engine.evaluate_population(genomes, cache, s, &first);
  EXPECT_GT(first, 0);
  engine.evaluate_population(genomes, cache, s, &again);  // the same generation again: all known
  EXPECT_EQ(s, 0);
  EXPECT_EQ(again, 0);
  EXPECT_EQ(fake.confirms->load(), first);
}

}  // namespace
}  // namespace snakebot::gp
