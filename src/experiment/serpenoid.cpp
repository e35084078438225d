#include "experiment/serpenoid.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <filesystem>
#include <numbers>
#include <numeric>

#include "core/error.h"
#include "core/files.h"
#include "experiment/experiment.h"
#include "experiment/experiments.h"
#include "experiment/paper_figures.h"
#include "experiment/parallel_trials.h"
#include "experiment/runs.h"
#include "gp/genome_xml.h"
#include "tasks/evaluate.h"

namespace snakebot::experiment {
namespace {

std::vector<double> levels_over(double lo, double hi, int levels) {
  if (levels == 1) return {(lo + hi) / 2};
  std::vector<double> v;
  for (int i = 0; i < levels; ++i) v.push_back(lo + (hi - lo) * i / (levels - 1));
  return v;
}

constexpr std::size_t kRechecked = 10;

}  // namespace

double SerpenoidSearch::tuned_score() const {
  const SerpenoidPoint& p = grid.at(tuned);
  return std::min(p.fitness, p.fine_step_fitness);
}

const std::vector<SerpenoidRange>& serpenoid_ranges() {
  // Wide enough that no edge of the grid is an edge of the box only (issue 12): the grid before this one
  // ([0.1, 0.8], [0.1, 0.7], [0.4, 2.0]) had its best at amp 0.8, omega_t 0.7, omega_s 2.0, on four upper
  // bounds. Now every upper bound is one of the model's: amplitudes just below the joints' +-50 deg stops
  // (0.873 rad, beyond which the stops clip the wave), omega_s = pi rad/joint (beyond it a wave aliases
  // to the mirrored one of 2 pi - omega_s), omega_t = pi/2 rad/step (a period of 4 control steps; the
  // servo's 10 rad/s cap flattens faster waves), phase = pi (the other half mirrors the travel).
  static const std::vector<SerpenoidRange> ranges = {{"amp_h", 0.1, 0.85},
                                                     {"amp_v", 0.1, 0.85},
                                                     {"omega_t", 0.1, std::numbers::pi / 2},
                                                     {"omega_s", 0.4, std::numbers::pi},
                                                     {"phase", 0, std::numbers::pi}};
  return ranges;
}

std::vector<sim::SerpenoidParams> serpenoid_grid(int levels) {
  const auto& r = serpenoid_ranges();
  std::vector<sim::SerpenoidParams> grid;
  for (double ah : levels_over(r[0].lo, r[0].hi, levels))
    for (double av : levels_over(r[1].lo, r[1].hi, levels))
      for (double wt : levels_over(r[2].lo, r[2].hi, levels))
        for (double ws : levels_over(r[3].lo, r[3].hi, levels))
          for (double ph : levels_over(r[4].lo, r[4].hi, levels)) grid.push_back({ah, av, wt, ws, ph});
  return grid;
}

std::vector<std::string> on_grid_edge(const sim::SerpenoidParams& p, int levels) {
  if (levels < 2) return {};
  const double values[] = {p.amp_h, p.amp_v, p.omega_t, p.omega_s, p.phase};
  std::vector<std::string> edges;
  for (std::size_t i = 0; i < serpenoid_ranges().size(); ++i) {
    const SerpenoidRange& r = serpenoid_ranges()[i];
    if (values[i] == r.lo || values[i] == r.hi) edges.push_back(r.name);
  }
  return edges;
}

gp::Score score_serpenoid(const Config& config, const gp::Genome& genome) {
  return tasks::scored_trial(config, genome);
}

std::string serpenoid_params_text(const sim::SerpenoidParams& p) {
  return fmt::format("amp_h {:.3f}, amp_v {:.3f}, omega_t {:.3f}/step, omega_s {:.3f}/joint, phase {:.3f}", p.amp_h,
                     p.amp_v, p.omega_t, p.omega_s, p.phase);
}

void write_serpenoid_genome(const std::string& path, const gp::Genome& genome, const SerpenoidPoint& point) {
  gp::write_genome_file(path, genome,
                        {{"name", "tuned-serpenoid"},
                         {"note", serpenoid_params_text(point.params)},
                         {"fitness", fmt::format("{}", point.fitness)},
                         {"heading_deg", fmt::format("{}", point.heading_deg)}});
}

SerpenoidSearch tune_serpenoid(const Config& config, int levels, int threads, const std::string& dir) {
  SerpenoidSearch search;
  search.levels = levels;
  std::vector<gp::Genome> genomes;
  for (const auto& p : serpenoid_grid(levels)) {
    search.grid.push_back({p});
    genomes.push_back(gp::serpenoid_genome(p));
  }
  std::vector<std::function<gp::Score()>> jobs;
  for (const auto& g : genomes) jobs.push_back([&config, &g] { return score_serpenoid(config, g); });
  const auto results = run_trials(jobs, threads);
  for (std::size_t i = 0; i < results.size(); ++i) {
    search.grid[i].fitness = results[i].fitness;
    search.grid[i].heading_deg = results[i].trial.heading_deg;
    search.grid[i].valid = results[i].trial.valid;
  }
  // The fittest points (ties: grid order), re-evaluated at the fine step (fine_step_config).
  std::vector<std::size_t> order(search.grid.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return search.grid[a].fitness > search.grid[b].fitness; });
  order.resize(std::min(order.size(), kRechecked));
  const Config fine = fine_step_config(config);
  jobs.clear();
  for (std::size_t i : order) jobs.push_back([&fine, &genomes, i] { return tasks::scored_trial(fine, genomes[i]); });
  const auto fine_results = run_trials(jobs, threads);
  for (std::size_t k = 0; k < order.size(); ++k) search.grid[order[k]].fine_step_fitness = fine_results[k].fitness;
  search.tuned = order.front();
  for (std::size_t i : order)
    if (std::min(search.grid[i].fitness, search.grid[i].fine_step_fitness) > search.tuned_score()) search.tuned = i;

  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw UserError(fmt::format("{}: cannot create: {}", dir, ec.message()));
  std::vector<std::vector<std::string>> rows;
  for (const auto& p : search.grid)
    rows.push_back({fmt::format("{}", p.params.amp_h), fmt::format("{}", p.params.amp_v),
                    fmt::format("{}", p.params.omega_t), fmt::format("{}", p.params.omega_s),
                    fmt::format("{}", p.params.phase), fmt::format("{}", p.fitness),
                    fmt::format("{:.2f}", p.heading_deg), p.valid ? "1" : "0",
                    p.fine_step_fitness < 0 ? "" : fmt::format("{}", p.fine_step_fitness)});
  write_file_atomically(dir + "/grid.csv", csv_table({"amp_h", "amp_v", "omega_t", "omega_s", "phase", "fitness",
                                                      "heading_deg", "valid", "fitness_fine_step"},
                                                     rows));
  write_serpenoid_genome(dir + "/best.xml", genomes[search.tuned], search.grid[search.tuned]);
  return search;
}

void add_serpenoid_figures(const SerpenoidSearch& search, Summary& summary) {
  const SerpenoidPoint& t = search.grid[search.tuned];
  int valid = 0;
  for (const auto& p : search.grid) valid += p.valid;
  summary.figure(
      {"grid points (valid)", fmt::format("{} ({})", search.grid.size(), valid), paper::kSerpenoid, "grid.csv"});
  summary.figure({"tuned serpenoid fitness", fixed(t.fitness), paper::kSerpenoid,
                  "best of the 10 fittest by min(fitness, fitness at the fine step); best.xml"});
  summary.figure({"tuned serpenoid fitness at the fine step", fixed(t.fine_step_fitness), paper::kSerpenoid,
                  "40 physics sub-steps (or 4x the run's, if finer)"});
  summary.figure({"tuned serpenoid heading_deg", fixed(t.heading_deg, 1), paper::kSerpenoid, "90 = sidewinding"});
  summary.figure({"tuned serpenoid parameters", serpenoid_params_text(t.params), paper::kSerpenoid, ""});
  const std::vector<std::string> edges = on_grid_edge(t.params, search.levels);
  summary.figure({"tuned serpenoid on the grid's edge in",
                  edges.empty() ? "none" : fmt::format("{}", fmt::join(edges, ", ")), paper::kSerpenoid,
                  "an edge means a better gait may lie outside the grid (widen it)"});
}

}  // namespace snakebot::experiment
