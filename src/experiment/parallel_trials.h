#pragma once
// Many independent trials at once (grid searches, re-evaluations in other worlds): each job writes its
// own slot, so the results do not depend on the number of threads.
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <functional>
#include <vector>

#include "sim/trial.h"

namespace snakebot::experiment {

inline std::vector<sim::TrialResult> run_trials(const std::vector<std::function<sim::TrialResult()>>& jobs,
                                                int threads) {
  std::vector<sim::TrialResult> results(jobs.size());
  tbb::task_arena arena(threads);
  arena.execute([&] {
    tbb::parallel_for(std::size_t{0}, jobs.size(), [&](std::size_t i) { results[i] = jobs[i](); });
  });
  return results;
}

}  // namespace snakebot::experiment
