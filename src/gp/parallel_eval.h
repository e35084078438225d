#pragma once
// Runs many independent jobs at once on a fixed number of threads (TBB). Each trial builds its own ODE
// world (sim/scene.h), so trials are independent; every job writes only its own slot, indexed like the
// input, so results never depend on scheduling or on the number of threads. The one runner of the
// project: the GP engine and the experiments' batches of trials both use it (what the engine runs on it is
// gp/evaluator.h).
#include <tbb/task_arena.h>

#include <cstddef>
#include <functional>
#include <vector>

namespace snakebot::gp {

class ParallelRunner {
 public:
  explicit ParallelRunner(int threads);
  int threads() const { return threads_; }
  // Calls job(i) for every i in [0, count), on up to threads() workers at once.
  void for_each(std::size_t count, const std::function<void(std::size_t)>& job);
  // results[i] = job(i).
  template <class Result>
  std::vector<Result> map(std::size_t count, const std::function<Result(std::size_t)>& job) {
    std::vector<Result> results(count);
    for_each(count, [&](std::size_t i) { results[i] = job(i); });
    return results;
  }

 private:
  int threads_;
  tbb::task_arena arena_;  // limits this runner to `threads` workers whatever the machine has
};

}  // namespace snakebot::gp
