#include "experiment/serpenoid_optimizer.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "core/error.h"
#include "core/files.h"
#include "experiment/options.h"
#include "experiment/paper_figures.h"
#include "experiment/runs.h"
#include "gp/parallel_eval.h"
#include "tasks/evaluate.h"

namespace snakebot::experiment {
namespace {

sim::SerpenoidParams params_of(const std::vector<double>& x) { return {x[0], x[1], x[2], x[3], x[4]}; }

std::string bounds_text(const std::vector<SerpenoidRange>& bounds) {
  std::vector<std::string> parts;
  for (const auto& b : bounds) parts.push_back(fmt::format("{} [{:.3f}, {:.3f}]", b.name, b.lo, b.hi));
  return fmt::format("{}", fmt::join(parts, ", "));
}

std::string edges_text(const std::vector<std::string>& edges) {
  return edges.empty() ? "none" : fmt::format("{}", fmt::join(edges, " "));
}

// One optimizer seed: NLopt proposes, score_serpenoid scores, in this thread from start to end.
OptimizerSeedRun run_seed(const Config& config, const OptimizerSettings& settings, const std::vector<Range>& box,
                          long long seed, bool quiet, const std::function<bool()>& stop_requested) {
  OptimizerSeedRun run;
  run.seed = seed;
  const int every = std::max(1, settings.trials / 10);
  const auto objective = [&](const std::vector<double>& x) {
    if (stop_requested()) throw Interrupted{};
    const gp::Score r = score_serpenoid(config, gp::serpenoid_genome(params_of(x)));
    if (run.fitness.empty() || r.fitness > run.best.fitness) {
      run.best = {params_of(x), r.fitness, r.trial.heading_deg, r.trial.valid, -1};
      run.best_trial = static_cast<int>(run.fitness.size()) + 1;
    }
    run.fitness.push_back(r.fitness);
    if (!quiet && (run.fitness.size() % every == 0))
      fmt::print(stderr, "serpenoid optimizer: seed {} trial {}/{} best {:.2f}\n", seed, run.fitness.size(),
                 settings.trials, run.best.fitness);
    return r.fitness;
  };
  const Maximization m =
      maximize(objective, box, settings.trials, static_cast<unsigned long>(seed), settings.algorithm);
  if (static_cast<int>(m.best) + 1 != run.best_trial)
    throw std::logic_error("serpenoid optimizer: best trial mismatch");
  run.best.fine_step_fitness =
      tasks::scored_trial(fine_step_config(config), gp::serpenoid_genome(run.best.params)).fitness;
  return run;
}

}  // namespace

int default_optimizer_trials(const Config& config) { return config.gp.population * (config.gp.generations + 1); }

std::vector<SerpenoidRange> optimizer_bounds(const Config& config) {
  // Every bound is one of the model's, none the box's own (the first measurement's box stopped omega_s
  // at 2, the schema's constants, and its best gaits sat there); gp/serpenoid_genome.h says why each.
  return gp::serpenoid_box(config.actuator.stop_deg);
}

std::vector<std::string> on_bound(const sim::SerpenoidParams& p, const std::vector<SerpenoidRange>& bounds) {
  const double values[] = {p.amp_h, p.amp_v, p.omega_t, p.omega_s, p.phase};
  std::vector<std::string> edges;
  for (std::size_t i = 0; i < bounds.size(); ++i) {
    const double margin = 0.01 * (bounds[i].hi - bounds[i].lo);
    if (values[i] <= bounds[i].lo + margin) edges.push_back(fmt::format("{}=lo", bounds[i].name));
    if (values[i] >= bounds[i].hi - margin) edges.push_back(fmt::format("{}=hi", bounds[i].name));
  }
  return edges;
}

double OptimizerSearch::tuned_score() const {
  const SerpenoidPoint& b = runs.at(tuned).best;
  return std::min(b.fitness, b.fine_step_fitness);
}

OptimizerSearch optimize_serpenoid(const Config& config, const OptimizerSettings& settings, int threads,
                                   const std::string& dir, bool write_best_xml, bool quiet,
                                   const std::function<bool()>& stop_requested) {
  OptimizerSearch search;
  search.settings = settings;
  search.bounds = optimizer_bounds(config);
  std::vector<Range> box;
  for (const auto& b : search.bounds) box.push_back({b.lo, b.hi});
  // One seed per job, on the project's runner. A job never waits on other jobs (score_serpenoid runs its
  // trials in the calling thread), so each seed's NLopt generator stays on its own thread (maximize.h).
  gp::ParallelRunner runner(threads);
  search.runs = runner.map<OptimizerSeedRun>(static_cast<std::size_t>(settings.seeds), [&](std::size_t i) {
    return run_seed(config, settings, box, settings.first_seed + static_cast<long long>(i), quiet, stop_requested);
  });
  for (std::size_t i = 0; i < search.runs.size(); ++i) {
    const SerpenoidPoint& b = search.runs[i].best;
    if (std::min(b.fitness, b.fine_step_fitness) > search.tuned_score()) search.tuned = i;
  }

  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw UserError(fmt::format("{}: cannot create: {}", dir, ec.message()));
  std::vector<std::vector<std::string>> rows;
  for (const auto& run : search.runs) {
    double best = run.fitness.front();
    for (std::size_t t = 0; t < run.fitness.size(); ++t) {
      best = std::max(best, run.fitness[t]);
      rows.push_back({fmt::format("{}", run.seed), fmt::format("{}", t + 1), fmt::format("{:.4f}", run.fitness[t]),
                      fmt::format("{:.4f}", best)});
    }
  }
  write_file_atomically(dir + "/optimizer_curve.csv", csv_table({"seed", "trial", "fitness", "best_so_far"}, rows));
  const SerpenoidPoint& t = search.runs[search.tuned].best;
  const gp::Genome genome = gp::serpenoid_genome(t.params);
  write_serpenoid_genome(dir + "/optimizer_best.xml", genome, t);
  if (write_best_xml) write_serpenoid_genome(dir + "/best.xml", genome, t);
  return search;
}

void add_optimizer_figures(const OptimizerSearch& search, Summary& summary) {
  const OptimizerSettings& s = search.settings;
  std::vector<double> bests, fines;
  Table table{"optimizer_seeds",
              "Each optimizer seed's fittest trial (the first to reach it), re-checked at the fine step; the whole "
              "curve per seed is optimizer_curve.csv.",
              {"seed", "best_fitness", "best_trial", "fitness_fine_step", "heading_deg", "valid", "amp_h", "amp_v",
               "omega_t", "omega_s", "phase", "on_bound"},
              {}};
  for (const auto& run : search.runs) {
    const SerpenoidPoint& b = run.best;
    bests.push_back(b.fitness);
    fines.push_back(b.fine_step_fitness);
    table.rows.push_back({fmt::format("{}", run.seed), fmt::format("{}", b.fitness), fmt::format("{}", run.best_trial),
                          fmt::format("{}", b.fine_step_fitness), fmt::format("{:.2f}", b.heading_deg),
                          b.valid ? "1" : "0", fmt::format("{}", b.params.amp_h), fmt::format("{}", b.params.amp_v),
                          fmt::format("{}", b.params.omega_t), fmt::format("{}", b.params.omega_s),
                          fmt::format("{}", b.params.phase), edges_text(on_bound(b.params, search.bounds))});
  }
  const SerpenoidPoint& t = search.runs[search.tuned].best;
  summary.figure({"optimizer",
                  fmt::format("NLopt {}, {} seeds ({} .. {}) x {} trials", nlopt_algorithm_name(s.algorithm), s.seeds,
                              s.first_seed, s.first_seed + s.seeds - 1, s.trials),
                  paper::kSerpenoid, "ours; the box: " + bounds_text(search.bounds)});
  summary.figure({"optimizer best fitness per seed", mean_sd_range(stats_of(bests)), paper::kSerpenoid,
                  "each seed's fittest trial; optimizer_seeds.csv, optimizer_curve.csv"});
  summary.figure({"optimizer best per seed at the fine step", mean_sd_range(stats_of(fines)), paper::kSerpenoid,
                  "a plain single trial at the fine step (fine_step_config)"});
  summary.figure({"optimizer tuned serpenoid fitness", fixed(t.fitness), paper::kSerpenoid,
                  fmt::format("seed {}: the seeds' best by min(fitness, fitness at the fine step); optimizer_best.xml",
                              search.runs[search.tuned].seed)});
  summary.figure({"optimizer tuned serpenoid fitness at the fine step", fixed(t.fine_step_fitness), paper::kSerpenoid,
                  "40 physics sub-steps (or 4x the run's, if finer)"});
  summary.figure(
      {"optimizer tuned serpenoid heading_deg", fixed(t.heading_deg, 1), paper::kSerpenoid, "90 = sidewinding"});
  summary.figure({"optimizer tuned serpenoid parameters", serpenoid_params_text(t.params), paper::kSerpenoid, ""});
  summary.figure({"optimizer tuned serpenoid on a bound in", edges_text(on_bound(t.params, search.bounds)),
                  paper::kSerpenoid, "within 1 % of the box's width of a bound: a better gait may lie beyond it"});
  summary.table(std::move(table));
}

}  // namespace snakebot::experiment
