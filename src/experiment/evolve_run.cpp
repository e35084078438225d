#include "experiment/evolve_run.h"

#include <fmt/format.h>

#include <cstdio>

#include "gp/run_progress.h"
#include "report/run_report.h"

namespace snakebot::experiment {

bool evolve(const gp::RunDirectory& run, gp::RunState& state, const EvolveRunOptions& options) {
  const Config& config = run.config();
  bool finished = false;
  {
    gp::Engine engine(config.gp, options.evaluator(config), options.threads);
    finished = engine.run(
        state,
        [&](const gp::RunState& s, std::span<const gp::Individual> evaluated) {
          run.record(s, evaluated);
          if (!options.quiet)
            fmt::print(stderr, "{}{}\n", options.label, gp::progress_line(gp::progress_of(config.gp, s)));
        },
        options.stop_requested);
  }
  // The run's convergence figure, the best gait's replay and report.html, from the files the run has just
  // written, so that `snakebot report DIR` gives the same.
  if (finished) report::write_run_report(run.dir());
  return finished;
}

}  // namespace snakebot::experiment
