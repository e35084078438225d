#pragma once
// `snakebot experiment NAME` (docs/EXPERIMENTS.md): one of the paper's experiments, run into its directory,
// summarised in DIR/summary.md and DIR/summary.csv beside the paper's figures.
#include <string>
#include <vector>

#include "core/config.h"
#include "experiment/options.h"

namespace snakebot::experiment {

class Summary;

// What --from means to an experiment.
enum class FromDir { Refused, Optional, Required };

// One experiment: adding one is an entry in experiments() (experiment.cpp) and its function.
struct Experiment {
  std::string name;
  bool evolves = false;                 // its GP runs are configured by configs/presets/NAME.toml
  bool takes_runs = false;              // --runs and --seed (it runs GP)
  FromDir from = FromDir::Refused;      // --from: a sidewinding experiment's directory (or genomes)
  std::vector<std::string> owned_keys;  // config keys it sets itself: the flags that set them are refused
  bool takes_world_seeds = false;       // --world-seeds
  bool takes_grid_levels = false;       // --grid-levels
  bool takes_search = false;            // --search, and with an optimizer --trials, --optimizer-seeds, --algorithm
  // Runs what it needs into options.out and fills the summary (experiments.h).
  void (*run)(const ExperimentOptions& options, const Config& config, Summary& summary) = nullptr;
  // Entries a directory may hold without DIR/experiment.json and still be taken as this experiment's:
  // paper adopts the section directories of a campaign started section by section.
  std::vector<std::string> adopts;
  std::vector<std::string> owned_sets;  // config keys it sets itself that --set may not give either
};

const std::vector<Experiment>& experiments();
const std::vector<std::string>& experiment_names();
// Throws snakebot::UserError naming the known experiments for an unknown name.
const Experiment& experiment_named(const std::string& name);
// The serpenoid's searches (--search): "grid", "optimizer", "both".
const std::vector<std::string>& search_modes();
// Whether `options` runs the serpenoid optimizer (--search optimizer or both).
bool runs_optimizer(const ExperimentOptions& options);

// Throws snakebot::UserError for a bad name, options the experiment does not take, or a directory that
// holds another experiment; Interrupted when a stop was requested (the same command continues).
// An experiment's summary: its title, and what run_experiment adds after the experiment's own figures (the
// commands that reproduce it, how it was computed). `experiment paper` writes its summary early with them too.
std::string experiment_title(const ExperimentOptions& options);
void finish_summary(Summary& summary, const ExperimentOptions& options);

void run_experiment(const ExperimentOptions& options);

}  // namespace snakebot::experiment
