#pragma once
// Runs many trials at once on a fixed number of threads (TBB). Each trial builds its own ODE world
// (sim/world.h), so trials are independent; results land in slots indexed like the input, so their order
// never depends on scheduling.
#include <tbb/task_arena.h>

#include <functional>
#include <vector>

#include "gp/genome.h"
#include "sim/trial.h"

namespace snakebot::gp {

// One trial of one genome; must be safe to call from several threads at once (tasks::evaluate is).
using Evaluator = std::function<sim::TrialResult(const Genome&)>;

class ParallelEvaluator {
 public:
  ParallelEvaluator(Evaluator evaluate, int threads);
  int threads() const { return threads_; }
  std::vector<sim::TrialResult> operator()(const std::vector<const Genome*>& genomes);

 private:
  Evaluator evaluate_;
  int threads_;
  tbb::task_arena arena_;  // limits this evaluator to `threads` workers whatever the machine has
};

}  // namespace snakebot::gp
