#pragma once
// What `snakebot experiment NAME ...` was asked for (docs/EXPERIMENTS.md). Filled by cli/cmd_experiment.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/config.h"
#include "gp/evaluator.h"

namespace snakebot::experiment {

struct ExperimentOptions {
  std::string name;         // sidewinding, forward, tunnel, head, robustness, adaptation, serpenoid
  std::optional<int> runs;  // evolving runs (per damage level for adaptation); default per experiment
  long long seed = 1;       // run i (0-based) uses gp.seed = seed + i
  std::string out;          // the experiment directory
  std::string
      from;  // robustness/adaptation: where the healthy gaits come from; forward/tunnel: the sidewinding baseline
  int world_seeds = 3;                   // robustness: worlds built per obstacle world (world.seed 1..N)
  int grid_levels = 3;                   // serpenoid: values per parameter
  std::string search = "grid";           // serpenoid: grid, optimizer (NLopt) or both
  std::optional<int> trials;             // serpenoid optimizer: trials per seed (default: one GP run's)
  std::optional<int> optimizer_seeds;    // serpenoid optimizer: seeds `seed` .. seed + K - 1 (default 4)
  std::optional<std::string> algorithm;  // serpenoid optimizer: crs2, isres or esch (core/maximize.h)
  int threads = 1;
  bool quiet = false;
  // paper: a section that completed before on the same inputs (all its runs finished, or computed whole:
  // robustness, serpenoid) is not computed again (experiment.cpp, "complete.json").
  bool keep_complete = false;
  // paper: write DIR/paper.html and DIR/summary.* from the files in DIR, and compute nothing.
  bool summarize_only = false;
  std::vector<std::string> config_files;  // --config
  std::vector<std::string> overrides;     // --set
  std::vector<FlagValue> scenario;        // --world/--damage/--task
  std::string command_line;               // as typed, for "Reproduce"
  std::function<bool()> stop_requested = [] { return false; };
  // How the GP runs score their genomes; empty: tasks::genome_evaluator. Under `mpirun` the CLI gives the
  // trial farm's (cluster/trial_farm.h), whose results are the same.
  std::function<gp::Evaluator(const Config&)> evaluator;
};

// Thrown when a stop was requested (Ctrl-C): the experiment's finished runs are kept and the same command
// continues it.
struct Interrupted {};

}  // namespace snakebot::experiment
