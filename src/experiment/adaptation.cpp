// adaptation (seed Section 3.3, Fig. 12a): for 1, 2, 4 and 8 damaged joints (spread evenly, both
// actuators dead), GP runs whose first generation holds the healthy gaits of --from plus random genomes;
// the best damaged fitness as a share of the best healthy fitness, per generation and at the end.
#include "experiment/adaptation.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include "core/damage_spec.h"
#include "core/error.h"
#include "core/files.h"
#include "experiment/experiments.h"
#include "experiment/gait_source.h"
#include "experiment/paper_figures.h"
#include "experiment/parallel_trials.h"
#include "experiment/runs.h"
#include "gp/genome_xml.h"
#include "report/convergence.h"
#include "tasks/evaluate.h"

namespace snakebot::experiment {

Healthy fittest_healthy(const std::vector<gp::Score>& scores) {
  Healthy h;
  for (const auto& r : scores)
    if (r.fitness > h.fitness) h.fitness = r.fitness, h.velocity = r.trial.valid ? r.trial.velocity : 0;
  return h;
}

std::vector<double> mean_recovery(const std::vector<RunRecord>& runs, double healthy) {
  std::size_t length = 0;
  for (const auto& r : runs) {
    if (r.best_per_generation.empty()) throw std::invalid_argument("mean_recovery: a run without a generation");
    length = std::max(length, r.best_per_generation.size());
  }
  std::vector<double> mean(length, 0);
  for (const auto& r : runs)
    for (std::size_t g = 0; g < length; ++g)
      mean[g] += 100.0 * r.best_per_generation[std::min(g, r.best_per_generation.size() - 1)] / healthy / runs.size();
  return mean;
}

FinalRecovery final_recovery(const std::vector<RunRecord>& runs, const Healthy& healthy) {
  FinalRecovery f;
  for (const auto& r : runs) {
    f.fitness_pct.push_back(100.0 * r.best / healthy.fitness);
    if (healthy.velocity > 0) f.velocity_pct.push_back(100.0 * r.velocity / healthy.velocity);
  }
  return f;
}

std::optional<std::size_t> generation_reaching(const std::vector<double>& curve, double pct) {
  const auto reached = std::find_if(curve.begin(), curve.end(), [&](double v) { return v >= pct; });
  if (reached == curve.end()) return std::nullopt;
  return static_cast<std::size_t>(reached - curve.begin());
}

std::string per_run(const std::vector<double>& values) {
  std::vector<std::string> cells;
  for (double v : values) cells.push_back(fixed(v, 2));
  return fmt::format("{}", fmt::join(cells, " "));
}

void adaptation_experiment(const ExperimentOptions& o, const Config& config, Summary& s) {
  const std::vector<Gait> gaits = gaits_from(o.from);
  if (static_cast<int>(gaits.size()) >= config.gp.population)
    throw UserError(fmt::format("--from {}: {} gaits do not leave room for random genomes in a population of {}",
                                o.from, gaits.size(), config.gp.population));
  // The healthy gaits as the seed genomes of every run, and their healthy fitness under this configuration.
  const std::string seeds_dir = o.out + "/seeds";
  std::filesystem::create_directories(seeds_dir);
  std::vector<gp::Genome> genomes;
  for (std::size_t i = 0; i < gaits.size(); ++i) {
    genomes.push_back(gp::read_genome_file(gaits[i].genome_path));
    gp::write_genome_file(fmt::format("{}/gait_{:02d}.xml", seeds_dir, i + 1), genomes.back(),
                          {{"source", gaits[i].genome_path}});
  }
  std::vector<std::function<gp::Score()>> jobs;
  for (const auto& g : genomes) jobs.push_back([&config, &g] { return tasks::scored_trial(config, g); });
  const auto healthy_results = run_trials(jobs, o.threads);
  const Healthy fittest = fittest_healthy(healthy_results);
  const double healthy = fittest.fitness, healthy_velocity = fittest.velocity;
  if (healthy <= 0) throw UserError(fmt::format("--from {}: none of its gaits moves on the healthy body", o.from));

  const int count = o.runs.value_or(4);
  s.paragraph(
      fmt::format("{} healthy gaits from {} (best healthy fitness {:.3f} under this configuration) seed "
                  "generation 0 of every run, with {} random genomes; {} runs per damage level (gp.seed "
                  "{} ..). Recovery = best damaged fitness / best healthy fitness; its mean over the runs "
                  "per generation is recovery.svg and recovery_kN.csv.",
                  gaits.size(), o.from, healthy, config.gp.population - static_cast<int>(gaits.size()), count, o.seed));
  s.figure({"best healthy fitness", fixed(healthy, 3), "not given as a number", "the best of the seeded gaits"});
  s.figure({"its velocity (units/s)", fixed(healthy_velocity, 4), "not given as a number",
            "whole trial, centre of mass: the seed's measure"});
  Table t{"adaptation",
          "Recovery per damage level",
          {"damaged_joints", "joints", "recovery_gen0_pct", "recovery_final_pct", "sd", "generation_reaching_100",
           "velocity_recovery_final_pct", "seed", "recovery_runs", "velocity_recovery_runs"},
          {}};
  std::vector<std::string> curves, labels;
  for (std::size_t level = 0; level < std::size(paper::kDamageLevels); ++level) {
    const int k = paper::kDamageLevels[level];
    std::vector<std::string> overrides = o.overrides;
    overrides.push_back(fmt::format("damage.spec=k:{}", k));
    const Config damaged = load_config(o.config_files, overrides, o.scenario);
    const auto runs = run_series({.base = fmt::format("{}/k{}", o.out, k),
                                  .count = count,
                                  .config = damaged,
                                  .seed_genomes = seeds_dir,
                                  .label = fmt::format("k={} ", k)},
                                 o);
    const std::vector<double> curve = mean_recovery(runs, healthy);
    const FinalRecovery recovered = final_recovery(runs, fittest);
    const std::vector<double>& finals = recovered.fitness_pct;
    const std::vector<double>& velocity_finals = recovered.velocity_pct;  // the seed's measure
    const Stats final_stats = stats_of(finals), velocity_stats = stats_of(velocity_finals);
    const std::optional<std::size_t> reached = generation_reaching(curve, 100.0);
    std::vector<std::vector<std::string>> rows;
    for (std::size_t g = 0; g < curve.size(); ++g) rows.push_back({fmt::format("{}", g), fmt::format("{}", curve[g])});
    const std::string path = fmt::format("{}/recovery_k{}.csv", o.out, k);
    write_file_atomically(path, csv_table({"generation", "best"}, rows));
    curves.push_back(path);
    labels.push_back(fmt::format("{} damaged", k));
    const std::string joints =
        fmt::format("{}", fmt::join(damaged_joints(damaged.damage.spec, damaged.body.segments - 1), " "));
    const std::string reached_text = reached ? fmt::format("{}", *reached) : "not reached";
    t.rows.push_back({fmt::format("{}", k), joints, fixed(curve.front(), 1), fixed(final_stats.mean, 1),
                      fixed(final_stats.sd, 1), reached_text,
                      velocity_stats.n > 0 ? fixed(velocity_stats.mean, 1) : "n/a", paper::kRecovery[level],
                      per_run(finals), per_run(velocity_finals)});
    s.figure({fmt::format("recovery with {} damaged joint{} (%)", k, k > 1 ? "s" : ""), mean_sd_range(final_stats, 1),
              paper::kRecovery[level],
              fmt::format("by fitness (ours); generation 0: {:.1f} %; mean reaches 100 %: {}", curve.front(),
                          reached_text)});
    s.figure({fmt::format("velocity recovery with {} damaged joint{} (%)", k, k > 1 ? "s" : ""),
              velocity_stats.n > 0 ? mean_sd_range(velocity_stats, 1) : "n/a", paper::kRecovery[level],
              "the seed's measure: whole-trial velocity of each run's best / of the fittest healthy gait"});
  }
  report::write_convergence_svg(curves, o.out + "/recovery.svg",
                                {"Recovery from damage (% of the best healthy fitness)", labels});
  s.table(t);
}

}  // namespace snakebot::experiment
