#pragma once
// Many independent trials at once (grid searches, re-evaluations in other worlds), on the project's one
// parallel runner (gp/parallel_eval.h): each job writes its own slot, so the results do not depend on
// the number of threads.
#include <functional>
#include <vector>

#include "gp/parallel_eval.h"
#include "sim/trial.h"

namespace snakebot::experiment {

inline std::vector<sim::TrialResult> run_trials(const std::vector<std::function<sim::TrialResult()>>& jobs,
                                                int threads) {
  gp::ParallelRunner runner(threads);
  return runner.map<sim::TrialResult>(jobs.size(), [&](std::size_t i) { return jobs[i](); });
}

}  // namespace snakebot::experiment
