#pragma once
// The best human design on the same model (docs/EXPERIMENTS.md "serpenoid"): a grid search over the
// compound-serpenoid sidewinding gait (sim/reference_gaits.h)
//   GenH = amp_h sin(omega_t time + omega_s segment_ID),  GenV = amp_v sin(omega_t time + omega_s segment_ID + phase)
// each grid point written as a genome (gp/serpenoid_genome.h) and evaluated like any evolved one. The tuned gait is the
// best of the ten fittest points by the lower of its fitness and its fitness at the fine step (fine_step_config), so
// that a step-size artefact cannot win.
#include <string>
#include <vector>

#include "core/config.h"
#include "experiment/summary.h"
#include "gp/genome.h"
#include "gp/score.h"
#include "gp/serpenoid_genome.h"
#include "sim/reference_gaits.h"

namespace snakebot::experiment {

struct SerpenoidPoint {
  sim::SerpenoidParams params;
  double fitness = 0, heading_deg = 0;
  bool valid = false;
  double fine_step_fitness = -1;  // only for the ten fittest; -1 = not re-evaluated
};

struct SerpenoidSearch {
  std::vector<SerpenoidPoint> grid;  // in grid order
  std::size_t tuned = 0;             // index of the tuned gait in grid
  int levels = 1;                    // values per parameter
  double tuned_score() const;        // min(fitness, fine_step_fitness) of the tuned gait
};

// `levels` values per parameter, evenly spaced over serpenoid_ranges(): amp_h, amp_v in [0.1, 0.85] rad,
// omega_t in [0.1, pi/2] rad/step, omega_s in [0.4, pi] rad/joint, phase in [0, pi] (one level: the middle
// of each range). The grid's range of each parameter, in the order of sim::SerpenoidParams.
using gp::SerpenoidRange;
const std::vector<SerpenoidRange>& serpenoid_ranges();
std::vector<sim::SerpenoidParams> serpenoid_grid(int levels);
// The parameters of `p` that sit on a bound of their range (none for a grid of one level).
std::vector<std::string> on_grid_edge(const sim::SerpenoidParams& p, int levels);

// How every serpenoid gait is scored, by the grid and by the optimizer (experiment/serpenoid_optimizer.h):
// as the GP scores an evolved genome (tasks::scored_trial under `config`, its confirming trial included).
gp::Score score_serpenoid(const Config& config, const gp::Genome& genome);
// "amp_h 0.350, amp_v 0.600, omega_t 0.400/step, omega_s 1.200/joint, phase 1.571"
std::string serpenoid_params_text(const sim::SerpenoidParams& p);
// A tuned gait's genome file, its parameters, fitness and heading in the file's metadata.
void write_serpenoid_genome(const std::string& path, const gp::Genome& genome, const SerpenoidPoint& point);

// Evaluates the grid under `config` and writes into `dir`: grid.csv (every point), best.xml (the tuned gait)
// and, for the serpenoid experiment, adds its figures to `summary` when given.
SerpenoidSearch tune_serpenoid(const Config& config, int levels, int threads, const std::string& dir);
void add_serpenoid_figures(const SerpenoidSearch& search, Summary& summary);

}  // namespace snakebot::experiment
