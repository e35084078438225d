// robustness (seed Section 3.2): the healthy best-of-run gaits, evolved on flat ground, each evaluated in
// the four obstacle worlds (options.world_seeds worlds of each, world.seed 1..N); the share of its
// flat-ground fitness (velocity) it keeps.
#include <fmt/format.h>

#include "core/error.h"
#include "experiment/experiments.h"
#include "experiment/gait_source.h"
#include "experiment/paper_figures.h"
#include "experiment/parallel_trials.h"
#include "gp/genome_xml.h"
#include "tasks/evaluate.h"

namespace snakebot::experiment {
namespace {

const std::vector<std::string> kWorlds = {"boxes", "burial", "rugged", "pen"};

// The gait's own run configuration (when it has one), then the experiment's --config files and --set values.
Config gait_config(const ExperimentOptions& o, const Gait& g, const std::string& world, int world_seed) {
  std::vector<std::string> files;
  if (g.config) files.push_back(*g.config);
  files.insert(files.end(), o.config_files.begin(), o.config_files.end());
  std::vector<std::string> overrides = o.overrides;
  overrides.push_back("world.name=" + world);
  overrides.push_back(fmt::format("world.seed={}", world_seed));
  overrides.push_back("fitness.task=any");
  return load_config(files, overrides);
}

}  // namespace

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
    jobs.push_back({i, -1, gait_config(o, gaits[i], "flat", 1)});
    for (int w = 0; w < static_cast<int>(kWorlds.size()); ++w)
      for (int k = 1; k <= o.world_seeds; ++k) jobs.push_back({i, w, gait_config(o, gaits[i], kWorlds[w], k)});
  }
  std::vector<std::function<sim::TrialResult()>> trials;
  for (const auto& j : jobs) trials.push_back([&j, &genomes] { return tasks::evaluate(j.config, genomes[j.gait]); });
  const auto results = run_trials(trials, o.threads);

  // kept[gait][world]: mean over the world seeds of fitness in the world / fitness on flat ground, in %.
  std::vector<double> flat(gaits.size(), 0);
  std::vector<std::vector<double>> sum(gaits.size(), std::vector<double>(kWorlds.size(), 0));
  for (std::size_t n = 0; n < jobs.size(); ++n) {
    if (jobs[n].world < 0) flat[jobs[n].gait] = results[n].fitness;
    else sum[jobs[n].gait][jobs[n].world] += results[n].fitness;
  }
  Table t{"robustness", "Velocity kept per gait (% of its flat-ground fitness, mean over the world seeds)",
          {"gait", "flat_fitness"}, {}};
  for (const auto& w : kWorlds) t.columns.push_back(w + "_pct");
  t.columns.push_back("mean_pct");
  std::vector<std::vector<double>> per_world(kWorlds.size());
  std::vector<double> per_gait;
  int moving = 0;
  for (std::size_t i = 0; i < gaits.size(); ++i) {
    std::vector<std::string> row = {gaits[i].name, fixed(flat[i], 3)};
    if (flat[i] <= 0) {  // a gait that does not move on flat ground keeps no share of anything
      for (std::size_t w = 0; w <= kWorlds.size(); ++w) row.push_back("n/a");
      t.rows.push_back(row);
      continue;
    }
    ++moving;
    double gait_sum = 0;
    for (std::size_t w = 0; w < kWorlds.size(); ++w) {
      const double pct = 100.0 * sum[i][w] / o.world_seeds / flat[i];
      per_world[w].push_back(pct);
      gait_sum += pct;
      row.push_back(fixed(pct, 1));
    }
    per_gait.push_back(gait_sum / kWorlds.size());
    row.push_back(fixed(per_gait.back(), 1));
    t.rows.push_back(row);
  }
  if (moving == 0) throw UserError(fmt::format("--from {}: none of its gaits moves on flat ground", o.from));

  s.paragraph(fmt::format("{} gaits from {}, each evaluated on flat ground and in {} worlds of each obstacle kind "
                          "(world.seed 1 .. {}), under its own run's configuration; any-direction fitness. A "
                          "gait's share = its mean fitness in the world / its flat-ground fitness.",
                          gaits.size(), o.from, o.world_seeds, o.world_seeds));
  s.figure({"gaits (moving on flat ground)", fmt::format("{} ({})", gaits.size(), moving), "10", ""});
  for (std::size_t w = 0; w < kWorlds.size(); ++w)
    s.figure({fmt::format("velocity kept in {} (%)", kWorlds[w]), mean_sd_range(stats_of(per_world[w]), 1),
              paper::kRobustness, "mean +- sd (min .. max) over the gaits"});
  s.figure({"velocity kept, mean of the four worlds (%)", mean_sd_range(stats_of(per_gait), 1), paper::kRobustness, ""});
  s.table(t);
}

}  // namespace snakebot::experiment
