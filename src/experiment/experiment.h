#pragma once
// `snakebot experiment NAME` (docs/EXPERIMENTS.md): one of the seed's experiments, run into its directory,
// summarised in DIR/summary.md and DIR/summary.csv beside the seed's figures.
#include <string>
#include <vector>

#include "experiment/options.h"

namespace snakebot::experiment {

const std::vector<std::string>& experiment_names();

// Throws snakebot::UserError for a bad name, options the experiment does not take, or a directory that
// holds another experiment; Interrupted when a stop was requested (the same command continues).
void run_experiment(const ExperimentOptions& options);

}  // namespace snakebot::experiment
