#pragma once
// The human design done as a roboticist would (issue 16; docs/EXPERIMENTS.md "serpenoid"): the five
// parameters of the compound serpenoid (experiment/serpenoid.h) tuned by a standard derivative-free
// global optimizer (NLopt, core/maximize.h) on a budget of trials equal to one GP run's, from
// several optimizer seeds. Each trial is a serpenoid genome scored exactly as the grid scores its points
// and as the GP scores a genome (score_serpenoid: the fitness with its confirming trial); each seed's
// best is re-checked at the fine step (fine_step_config), as the grid's ten fittest are.
#include <functional>
#include <string>
#include <vector>

#include "core/config.h"
#include "core/maximize.h"
#include "experiment/serpenoid.h"
#include "experiment/summary.h"

namespace snakebot::experiment {

inline constexpr int kDefaultOptimizerSeeds = 4;

struct OptimizerSettings {
  int trials = 0;                      // evaluations per optimizer seed
  int seeds = kDefaultOptimizerSeeds;  // optimizer seeds first_seed .. first_seed + seeds - 1
  long long first_seed = 1;
  GlobalAlgorithm algorithm = kDefaultGlobalAlgorithm;
};

// The default budget: the evaluations of one GP run under the same configuration, gp.population x
// (gp.generations + 1) -- Table 1's 200 x 31 = 6,200.
int default_optimizer_trials(const Config& config);

// The optimizer's box, gp::serpenoid_box at the model's joint stops, in the order of sim::SerpenoidParams:
// amp_h, amp_v in [0, the joint stop] (50 deg = 0.873 rad at Table 2's stops), omega_t in [0.05, pi/2]
// rad/step, omega_s in [0.2, pi] rad/joint, phase in [0, pi]. Wider than the grid's ranges
// (serpenoid_ranges) wherever the model allows.
std::vector<SerpenoidRange> optimizer_bounds(const Config& config);
// The parameters of `p` within 1 % of the range's width of a bound of `bounds`.
std::vector<std::string> on_bound(const sim::SerpenoidParams& p, const std::vector<SerpenoidRange>& bounds);

struct OptimizerSeedRun {
  long long seed = 0;
  std::vector<double> fitness;  // every trial's fitness, in the order the optimizer asked for them
  SerpenoidPoint best;          // the fittest trial (the first one to reach it), re-checked at the fine step
  int best_trial = 0;           // 1-based
};

struct OptimizerSearch {
  OptimizerSettings settings;
  std::vector<SerpenoidRange> bounds;
  std::vector<OptimizerSeedRun> runs;  // in seed order
  std::size_t tuned = 0;               // the run whose best has the highest min(fitness, fine_step_fitness)
  double tuned_score() const;
};

// Runs the seeds (in parallel over `threads`, each seed's trials one after another: NLopt asks for one
// point at a time) and writes into `dir`: optimizer_curve.csv (seed, trial, fitness, best_so_far),
// optimizer_best.xml (the tuned gait) and, with `write_best_xml`, best.xml too. Progress lines unless
// `quiet`; throws Interrupted when `stop_requested()` fires (no checkpoint: the same command starts again
// and, the seeds being the same, gives the same result).
OptimizerSearch optimize_serpenoid(const Config& config, const OptimizerSettings& settings, int threads,
                                   const std::string& dir, bool write_best_xml, bool quiet,
                                   const std::function<bool()>& stop_requested);
// Its figures and the per-seed table optimizer_seeds (DIR/optimizer_seeds.csv).
void add_optimizer_figures(const OptimizerSearch& search, Summary& summary);

}  // namespace snakebot::experiment
