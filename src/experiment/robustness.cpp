// robustness (seed Section 3.2): the healthy best-of-run gaits, evolved on flat ground, each evaluated in
// the four obstacle worlds (options.world_seeds worlds of each, world.seed 1..N); the share of its
// flat-ground velocity (the seed's measure) and guarded fitness (ours) it keeps.
#include "experiment/robustness.h"

#include <fmt/format.h>

#include <stdexcept>

#include "core/error.h"
#include "experiment/experiments.h"
#include "experiment/gait_source.h"
#include "experiment/paper_figures.h"
#include "experiment/parallel_trials.h"
#include "gp/genome_xml.h"
#include "sim/worlds/layout.h"
#include "tasks/evaluate.h"

namespace snakebot::experiment {
namespace {

const std::vector<WorldKind>& kWorlds = sim::obstacle_worlds();

// The gait's own run configuration (when it has one), the experiment's --config files and --set values,
// then the world.
Config world_config(const ExperimentOptions& o, const Gait& g, WorldKind world, int world_seed) {
  std::vector<std::string> overrides = o.overrides;
  overrides.push_back(fmt::format("world.name={}", world));
  overrides.push_back(fmt::format("world.seed={}", world_seed));
  overrides.push_back("fitness.task=any");
  return gait_config(g, o.config_files, overrides);
}

}  // namespace

void RobustnessTrials::add(int world, const gp::Score& score) {
  const double v = score.trial.valid ? score.trial.velocity : 0;
  if (world < 0) {
    flat_velocity = v;
    flat_fitness = score.fitness;
  } else {
    velocity_sum.at(world) += v;
    fitness_sum.at(world) += score.fitness;
  }
}

bool RobustnessTrials::moves_on_flat() const { return !(flat_fitness <= 0 || flat_velocity <= 0); }

Kept kept_share(const std::vector<double>& sum_in_world, int world_seeds, double on_flat) {
  if (world_seeds < 1) throw std::invalid_argument(fmt::format("kept_share: {} world seeds", world_seeds));
  if (!(on_flat > 0)) throw std::invalid_argument(fmt::format("kept_share: {} on flat ground", on_flat));
  Kept k;
  double sum = 0;
  for (double in_world : sum_in_world) {
    k.per_world.push_back(100.0 * in_world / world_seeds / on_flat);
    sum += k.per_world.back();
  }
  k.mean = sum / sum_in_world.size();
  return k;
}

void robustness_experiment(const ExperimentOptions& o, const Config&, Summary& s) {
  const std::vector<Gait> gaits = gaits_from(o.from);
  std::vector<gp::Genome> genomes;
  for (const auto& g : gaits) genomes.push_back(gp::read_genome_file(g.genome_path));

  // Every (gait, world, world seed) trial, flat first; flat ground needs one world only.
  struct Job {
    std::size_t gait;
    int world;  // -1 = flat
    Config config;
  };
  std::vector<Job> jobs;
  for (std::size_t i = 0; i < gaits.size(); ++i) {
    jobs.push_back({i, -1, world_config(o, gaits[i], WorldKind::Flat, 1)});
    for (int w = 0; w < static_cast<int>(kWorlds.size()); ++w)
      for (int k = 1; k <= o.world_seeds; ++k) jobs.push_back({i, w, world_config(o, gaits[i], kWorlds[w], k)});
  }
  std::vector<std::function<gp::Score()>> trials;
  for (const auto& j : jobs)
    trials.push_back([&j, &genomes] { return tasks::scored_trial(j.config, genomes[j.gait]); });
  const auto results = run_trials(trials, o.threads);

  // The seed's measure (Sections 3.2-3.3): the velocity of the centre of mass over the whole trial in the
  // world / the same gait's on flat ground. Ours beside it: the guarded fitness (second half, confirming
  // trial) in the world / on flat ground. Both in %, each the mean over the world seeds.
  std::vector<RobustnessTrials> trials_of(gaits.size(), RobustnessTrials(kWorlds.size()));
  for (std::size_t n = 0; n < jobs.size(); ++n) trials_of[jobs[n].gait].add(jobs[n].world, results[n]);
  Table t{"robustness",
          "Kept per gait: velocity (the seed's measure, whole trial) and fitness (ours, guarded), % of flat "
          "ground, mean over the world seeds",
          {"gait", "flat_velocity", "flat_fitness"},
          {}};
  for (const auto& w : kWorlds) t.columns.push_back(fmt::format("{}_pct", w));
  t.columns.push_back("mean_pct");
  for (const auto& w : kWorlds) t.columns.push_back(fmt::format("{}_fitness_pct", w));
  t.columns.push_back("mean_fitness_pct");
  std::vector<std::vector<double>> per_world(kWorlds.size()), per_world_fitness(kWorlds.size());
  std::vector<double> per_gait, per_gait_fitness;
  int moving = 0;
  for (std::size_t i = 0; i < gaits.size(); ++i) {
    const RobustnessTrials& g = trials_of[i];
    std::vector<std::string> row = {gaits[i].name, fixed(g.flat_velocity, 4), fixed(g.flat_fitness, 3)};
    if (!g.moves_on_flat()) {  // a gait that does not move on flat ground keeps nothing
      for (std::size_t w = 0; w < 2 * (kWorlds.size() + 1); ++w) row.push_back("n/a");
      t.rows.push_back(row);
      continue;
    }
    ++moving;
    const auto kept = [&](const std::vector<double>& sum_in_world, double on_flat,
                          std::vector<std::vector<double>>& by_world, std::vector<double>& by_gait) {
      const Kept k = kept_share(sum_in_world, o.world_seeds, on_flat);
      for (std::size_t w = 0; w < kWorlds.size(); ++w) {
        by_world[w].push_back(k.per_world[w]);
        row.push_back(fixed(k.per_world[w], 1));
      }
      by_gait.push_back(k.mean);
      row.push_back(fixed(by_gait.back(), 1));
    };
    kept(g.velocity_sum, g.flat_velocity, per_world, per_gait);
    kept(g.fitness_sum, g.flat_fitness, per_world_fitness, per_gait_fitness);
    t.rows.push_back(row);
  }
  if (moving == 0) throw UserError(fmt::format("--from {}: none of its gaits moves on flat ground", o.from));

  s.paragraph(
      fmt::format("{} gaits from {}, each evaluated on flat ground and in {} worlds of each obstacle kind "
                  "(world.seed 1 .. {}), under its own run's configuration. Velocity kept (the seed's "
                  "measure) = the centre of mass's velocity over the whole trial in the world / on flat "
                  "ground; fitness kept (ours) = the guarded any-direction fitness (second half of the "
                  "trial, confirming trial) in the world / on flat ground. In these worlds the launch "
                  "rule is judged on flat ground (docs/MODEL.md \"Validity\").",
                  gaits.size(), o.from, o.world_seeds, o.world_seeds));
  s.figure({"gaits (moving on flat ground)", fmt::format("{} ({})", gaits.size(), moving), "10", ""});
  for (std::size_t w = 0; w < kWorlds.size(); ++w)
    s.figure({fmt::format("velocity kept in {} (%)", kWorlds[w]), mean_sd_range(stats_of(per_world[w]), 1),
              paper::kRobustness, "mean +- sd (min .. max) over the gaits"});
  s.figure({"velocity kept, mean of the four worlds (%)", mean_sd_range(stats_of(per_gait), 1), paper::kRobustness,
            "whole-trial velocity of the centre of mass, as the seed"});
  for (std::size_t w = 0; w < kWorlds.size(); ++w)
    s.figure({fmt::format("fitness kept in {} (%)", kWorlds[w]), mean_sd_range(stats_of(per_world_fitness[w]), 1),
              "not in the seed", "ours: the guarded fitness (second half, confirming trial)"});
  s.figure({"fitness kept, mean of the four worlds (%)", mean_sd_range(stats_of(per_gait_fitness), 1),
            "not in the seed", "ours: the guarded fitness (second half, confirming trial)"});
  s.table(t);
}

}  // namespace snakebot::experiment
