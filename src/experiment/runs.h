#pragma once
// A series of independent seeded GP runs of one configuration, each in its own run directory
// DIR/runs/run_NN (docs/EXPERIMENTS.md), and what each achieved, read back from the files it wrote.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/config.h"
#include "experiment/options.h"
#include "gp/score.h"
#include "report/gait_measures.h"
#include "report/gait_shape.h"

namespace snakebot::experiment {

// How a best gait is classified, by the summaries and by the paper's verdicts alike.
inline constexpr double kSidewindingHeading = 60;  // heading_deg at or above this counts as sidewinding
inline constexpr double kUnisonSpread = 0.05;      // rad: joints commanded within this of each other move in unison

struct RunRecord {
  std::string dir;
  long long seed = 0;
  double best = 0;  // best.json fitness
  int best_generation = 0;
  int generations = 0;  // generations evaluated (history.csv rows)
  std::string stop;     // why it ended (termination rule)
  double heading_deg = 0;
  bool valid = false;
  double distance = 0;
  double velocity = 0;  // best.json: the centre of mass's velocity over the whole trial (the seed's measure)
  std::map<std::string, double> extra;  // the task's figures of the best
  double fine_step_fitness = 0;         // the best re-evaluated at fine_step_config's sub-steps
  gp::Score guarded;                    // the best scored under our guards (guarded_config)
  double joint_spread_rad = 0;          // how differently the best commands its joints (joint_spread)
  report::LoopShape cs_loop;            // the central segment's loop around the centre of mass (seed Fig. 4a)
  report::GaitShape shape;              // the body's shape, its contacts and tracks, measured (gait_shape.h)
  std::vector<double> best_per_generation;
  double seconds = 0;  // wall time of its generations (history.csv)
};

// The run directories of a series: BASE/run_01 .. run_NN.
std::string run_dir(const std::string& base, int index);

// What a series runs.
struct RunSeries {
  std::string base;          // its runs go to BASE/run_01 .. run_NN
  int count = 0;             // NN
  Config config;             // of every run, but gp.seed = options.seed + i for run i
  std::string seed_genomes;  // directory whose genomes fill the first slots of each generation 0; empty: none
  std::string label;         // put before each run's "run i/NN" in the progress lines, e.g. "k=2 "
};

// Runs the GP runs of `series`. A run that already finished in its directory is kept as it is, one that
// was interrupted is resumed from its checkpoint, so the same command continues an interrupted
// experiment. Throws Interrupted when options.stop_requested() fires.
std::vector<RunRecord> run_series(const RunSeries& series, const ExperimentOptions& options);

// The directories of every finished run (a stopped.json) under `dir`, at any depth, sorted (the same order on
// every file system).
std::vector<std::string> finished_run_dirs(const std::string& dir);

// Writes the report (report.html, replay/) of every finished run under `dir`, at any depth, that has none:
// the runs of a kept section (experiment.cpp, "complete.json") carried over in git without them.
void write_missing_run_reports(const std::string& dir);

// A finished run's record from its directory (best.json, history.csv, checkpoint.json, config.toml), without
// the figures that need its best gait evaluated. Throws snakebot::UserError for missing or unreadable files.
RunRecord read_run(const std::string& dir);

// read_run, plus the best re-evaluated at the fine step (fine_step_config), its joint spread, the loop of its
// central segment and its shape (one recorded trial under the run's configuration).
RunRecord read_and_recheck_run(const std::string& dir);

// tasks::commanded_joint_spread of the genome in that file.
double joint_spread(const Config& config, const std::string& genome_path);

// `config` with kFineSubsteps physics sub-steps (or 4x its own, if that is finer) and a single trial per
// evaluation (no confirming trial): the re-check of a best gait; one whose fitness changes much exploits the
// integrator, not the physics (docs/MODEL.md "Step size"). A fixed absolute step, not a multiple of the
// default, so that re-checks made at different defaults compare (40 = 4x the old default of 10, 1.25 ms).
inline constexpr int kFineSubsteps = 40;
Config fine_step_config(const Config& config);
double fine_step_fitness(const Config& config, const std::string& genome_path);

// `config` with the fitness guards and validity rules of the defaults (the measured part of the trial, the
// confirming trial, the launch rule; docs/MODEL.md "Validity"): how a run made without them (section
// seed_literal) scores under the campaign's own rules. A run made under them scores its best fitness again.
Config guarded_config(const Config& config);

}  // namespace snakebot::experiment
