#pragma once
// Many independent scored trials at once (grid searches, re-evaluations in other worlds), on the project's one
// parallel runner (gp/parallel_eval.h): each job writes its own slot, so the results do not depend on
// the number of threads.
#include <functional>
#include <vector>

#include "gp/parallel_eval.h"
#include "gp/score.h"

namespace snakebot::experiment {

inline std::vector<gp::Score> run_trials(const std::vector<std::function<gp::Score()>>& jobs, int threads) {
  gp::ParallelRunner runner(threads);
  return runner.map<gp::Score>(jobs.size(), [&](std::size_t i) { return jobs[i](); });
}

}  // namespace snakebot::experiment
