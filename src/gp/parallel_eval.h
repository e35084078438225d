#pragma once
// Runs many independent jobs at once on a fixed number of threads (TBB). Each trial builds its own ODE
// world (sim/scene.h), so trials are independent; every job writes only its own slot, indexed like the
// input, so results never depend on scheduling or on the number of threads. The one runner of the
// project: the GP engine and the experiments' batches of trials both use it.
#include <tbb/task_arena.h>

#include <cstddef>
#include <functional>
#include <type_traits>
#include <vector>

#include "gp/genome.h"
#include "sim/trial.h"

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

// One trial of one genome; must be safe to call from several threads at once (tasks::evaluate is).
using TrialFunction = std::function<sim::TrialResult(const Genome&)>;

// How the engine scores a genome (docs/TASKS.md "Confirming trial", docs/PERFORMANCE.md). A genome's
// score is its first trial, lowered by a confirming trial when `pending` says the first one still needs
// it; the confirming trial can only lower the fitness or make it invalid. The engine runs confirming
// trials lazily: in the order of the generation's ranking, only until its best confirm_top share of
// distinct genomes (at least one) are all confirmed — whoever is still pending then ranks below them
// whatever its confirming trial would give. confirm_top = 1 confirms every pending genome (every result
// exact).
struct Evaluator {
  TrialFunction first;
  std::function<bool(const sim::TrialResult&)> pending;  // empty: nothing ever needs confirming
  std::function<sim::TrialResult(const Genome&, const sim::TrialResult& first)> confirm;
  double confirm_top = 1.0;

  Evaluator() = default;
  // A single trial that is the whole score (tests, fakes).
  template <class F>
    requires std::is_invocable_r_v<sim::TrialResult, F, const Genome&>
  Evaluator(F whole) : first(std::move(whole)) {}  // NOLINT(google-explicit-constructor)
};

}  // namespace snakebot::gp
