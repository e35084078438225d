#pragma once
// The generational loop of seed Section 2.2 (docs/GP.md): evaluate the population (new genomes in
// parallel, known ones from the fitness cache), record the generation, check termination, breed the next.
// Everything a run needs to continue lives in RunState, which the checkpoint saves after every generation.
#include <functional>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/config.h"
#include "gp/evaluator.h"
#include "gp/generation_stats.h"
#include "gp/individual.h"
#include "gp/parallel_eval.h"
#include "gp/rng.h"
#include "gp/serpenoid_genome.h"
#include "gp/termination.h"

namespace snakebot::gp {

// canonical(genome) -> its score. Trials are deterministic, so a genome met again (an elite, a copy, a
// crossover that swapped equal subtrees) is never simulated twice in a run. Ordered, so that a checkpoint
// lists it in one fixed order.
using FitnessCache = std::map<std::string, Score>;

struct RunState {
  int generation = 0;              // index of `population`: 0 = the initial one
  std::vector<Genome> population;  // to be evaluated next; once `stopped`, the last evaluated one
  Rng rng;
  std::optional<Individual> best;  // best so far over all generations
  int best_generation = -1;        // where `best` was first met
  int stale = 0;                   // generations since `best` last improved
  FitnessCache cache;
  std::vector<GenerationStats> history;
  std::optional<StopReason> stopped;  // set when a termination rule fired: the run is over
};

// Generation 0 of a run: the RNG seeded with gp.seed; `seeds`, then gp.init_serpenoids compound
// serpenoids drawn uniformly in `serpenoid_box` (the run's first draws; gp/serpenoid_genome.h), then
// ramped half-and-half genomes. Throws snakebot::UserError if seeds and serpenoids exceed gp.population
// or a serpenoid exceeds gp.max_depth / gp.max_nodes, std::invalid_argument for serpenoids without a box.
RunState new_run(const GpParams& gp, std::vector<Genome> seeds = {},
                 const std::vector<SerpenoidRange>& serpenoid_box = {});

class Engine {
 public:
  // Called after every generation with the state (next population already bred, or `stopped` set) and
  // the generation just evaluated; history.back() is its row.
  using Observer = std::function<void(const RunState&, std::span<const Individual> evaluated)>;

  Engine(const GpParams& gp, Evaluator evaluator, int threads);

  // Runs generations until a termination rule fires (returns true) or, checked after each generation,
  // stop_requested() is true (returns false; `state` then continues exactly where it stopped).
  bool run(RunState& state, const Observer& observer, const std::function<bool()>& stop_requested);

  // The population with every member's score: cached ones looked up, the others simulated in parallel
  // (each distinct genome once) and added to the cache, then the confirming trials the ranking needs
  // (Evaluator::confirm_top) run and their results replace the cached first trials. `simulated`
  // receives how many genomes had their first trial; `confirmed`, if given, how many confirming trials ran.
  std::vector<Individual> evaluate_population(const std::vector<Genome>& population, FitnessCache& cache,
                                              int& simulated, int* confirmed = nullptr);

 private:
  // The search on the best member's constants of docs/GP.md "Beyond Table 1", when gp.local_search_every
  // says this generation has one, by gp.local_search_method: "gaussian", the (1+λ) search (λ =
  // gp.local_search_trials copies with every constant moved, sigma gp.constant_sigma, scored like the
  // population), or an NLopt search from the best (nlopt_search: local, or CRS2 with one draw of the
  // run's stream as its seed). The best genome found, if better
  // than its parent, replaces the worst member of `pop`. Returns the trials it simulated.
  int local_search(RunState& state, std::vector<Individual>& pop);

  // The (1+λ) search: λ copies of `parent` with every constant moved, scored in one parallel batch like
  // the population. Returns the best copy; `simulated` receives the trials it ran.
  Individual gaussian_search(RunState& state, const Individual& parent, int& simulated);

  // λ evaluations of NLopt's algorithm of gp.local_search_method on the constants of `parent`, from their
  // values, within the grammar's range [0, 2]: a local one (subplex, bobyqa) with first steps of `step`
  // (local_search: gp.constant_sigma, shrunk by gp.local_search_shrink for each search since the best last
  // improved), or CRS2, global over that range, its generator seeded with `seed` (its initial population:
  // the parent's constants, then random points). With gp.local_search_constants = "distinct" the search's
  // parameters are the distinct constant values (gp::tie_equal), every copy of one moving with it. The
  // search asks for one point at a time, so it runs on the calling thread; each point is scored as a
  // genome of the population (the cache, then its first trial and, if pending, its confirming trial: exact
  // whatever fitness.confirm_top). Returns the best genome it scored; `simulated` receives the trials it ran.
  Individual nlopt_search(const Individual& parent, double step, std::uint64_t seed, FitnessCache& cache,
                          int& simulated);

  // Every trial the engine runs goes through here: to evaluator_.batch if set, else to its own threads.
  std::vector<TrialOutcome> run_jobs(std::span<const TrialJob> jobs);

  // Runs the confirming trials of evaluate_population() over the distinct genomes `keys` (first occurrence first).
  int confirm(const std::vector<std::pair<std::string, const Genome*>>& keys, FitnessCache& cache);

  GpParams gp_;
  Evaluator evaluator_;
  ParallelRunner parallel_;
};

}  // namespace snakebot::gp
