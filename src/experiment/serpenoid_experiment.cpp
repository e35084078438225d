// serpenoid (ours; docs/EXPERIMENTS.md "serpenoid"): the human design tuned by the grid of experiment/serpenoid.h,
// by NLopt's optimizer (experiment/serpenoid_optimizer.h), or both, side by side in one summary.
#include <fmt/format.h>

#include "core/maximize.h"
#include "experiment/experiment.h"
#include "experiment/experiments.h"
#include "experiment/paper_figures.h"
#include "experiment/serpenoid.h"
#include "experiment/serpenoid_optimizer.h"

namespace snakebot::experiment {

void serpenoid_experiment(const ExperimentOptions& o, const Config& config, Summary& s) {
  const bool grid = o.search != "optimizer";
  double grid_tuned = 0;
  if (grid) {
    const SerpenoidSearch search = tune_serpenoid(config, o.grid_levels, o.threads, o.out);
    grid_tuned = search.tuned_score();
    s.paragraph(
        fmt::format("The compound serpenoid GenH = amp_h sin(omega_t time + omega_s segment_ID), GenV = amp_v "
                    "sin(omega_t time + omega_s segment_ID + phase) on a grid of {} values per parameter "
                    "({} gaits), task `{}`. Every point is in grid.csv; the tuned gait in best.xml "
                    "(`snakebot replay best.xml --out replay` shows it).",
                    o.grid_levels, search.grid.size(), config.fitness.task));
    add_serpenoid_figures(search, s);
  }
  if (!runs_optimizer(o)) return;
  OptimizerSettings settings;
  settings.trials = o.trials.value_or(default_optimizer_trials(config));
  settings.seeds = o.optimizer_seeds.value_or(kDefaultOptimizerSeeds);
  settings.first_seed = o.seed;
  settings.algorithm = o.algorithm ? global_algorithm_named(*o.algorithm) : kDefaultGlobalAlgorithm;
  const OptimizerSearch search =
      optimize_serpenoid(config, settings, o.threads, o.out, /*write_best_xml=*/!grid, o.quiet, o.stop_requested);
  s.paragraph(fmt::format(
      "The same five parameters tuned by NLopt's {} (ours: a derivative-free global optimizer, as a roboticist "
      "would tune a serpenoid) from {} seeds, {} trials each, task `{}`; each trial scored as the grid's points "
      "and the GP's genomes are. The curve of every seed is in optimizer_curve.csv, each seed's best in "
      "optimizer_seeds.csv, the tuned gait in optimizer_best.xml{}.",
      nlopt_algorithm_name(settings.algorithm), settings.seeds, settings.trials, config.fitness.task,
      grid ? "" : " and best.xml"));
  add_optimizer_figures(search, s);
  if (grid)
    s.figure({"optimizer tuned / grid tuned (min of fitness and fine step)",
              grid_tuned > 0 ? fixed(search.tuned_score() / grid_tuned, 3) : "n/a", paper::kSerpenoid, "ours"});
}

}  // namespace snakebot::experiment
