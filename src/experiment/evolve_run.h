#pragma once
// One GP run in its run directory, from wherever its state stands to its end: the loop `snakebot evolve`
// and every evolving experiment share (docs/GP.md, docs/EXPERIMENTS.md).
#include <functional>
#include <string>

#include "gp/engine.h"
#include "gp/run_directory.h"
#include "tasks/evaluate.h"

namespace snakebot::experiment {

// How a run's genomes are scored: tasks::genome_evaluator, or under `mpirun` the same with its trials farmed
// out to the ranks (cluster/trial_farm.h), which the CLI passes in.
using EvaluatorFactory = std::function<gp::Evaluator(const Config&)>;

struct EvolveRunOptions {
  int threads = 1;
  bool quiet = false;  // no progress lines on stderr
  std::string label;   // put before every progress line, e.g. "run 3/10 "
  std::function<bool()> stop_requested = [] { return false; };
  EvaluatorFactory evaluator = tasks::genome_evaluator;
};

// Evaluates and breeds generations of `state`, recording each in `run` (outputs and checkpoint), until a
// termination rule fires -- then writes the run's report (report::write_run_report) and returns true -- or
// stop_requested() is true after a generation: returns false, and `evolve --resume DIR` continues.
bool evolve(const gp::RunDirectory& run, gp::RunState& state, const EvolveRunOptions& options);

}  // namespace snakebot::experiment
