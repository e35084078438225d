#pragma once
// The paper's experiments (Section 3; docs/EXPERIMENTS.md), one function each, listed in experiments()
// (experiment.cpp). Each runs what it needs into options.out and fills the summary.
#include "core/config.h"
#include "experiment/options.h"
#include "experiment/summary.h"

namespace snakebot::experiment {

// sidewinding, forward, tunnel, head: options.runs (default 10) GP runs of `config` (its preset applied).
void sidewinding_experiment(const ExperimentOptions& options, const Config& config, Summary& summary);
void forward_experiment(const ExperimentOptions& options, const Config& config, Summary& summary);
void tunnel_experiment(const ExperimentOptions& options, const Config& config, Summary& summary);
void head_experiment(const ExperimentOptions& options, const Config& config, Summary& summary);
// robustness: the gaits of --from in boxes, burial, rugged and pen, against flat ground.
void robustness_experiment(const ExperimentOptions& options, const Config& config, Summary& summary);
// adaptation: for 1, 2, 4 and 8 damaged joints, options.runs (default 4) runs seeded with the gaits of --from.
void adaptation_experiment(const ExperimentOptions& options, const Config& config, Summary& summary);
// serpenoid: the grid search of experiment/serpenoid.h.
void serpenoid_experiment(const ExperimentOptions& options, const Config& config, Summary& summary);
// transfer: the gaits of --from, each scored in the engine it was evolved in and in the other one.
void transfer_experiment(const ExperimentOptions& options, const Config& config, Summary& summary);
// paper: all of the above in the paper's order into options.out/NAME, and options.out/paper.html.
void paper_experiment(const ExperimentOptions& options, const Config& config, Summary& summary);

}  // namespace snakebot::experiment
