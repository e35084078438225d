#pragma once
// How gp::Engine scores a genome: the trial function(s) it is given, kept apart from the engine and the
// runner so that the tasks layer (tasks::genome_evaluator) can build one without either.
#include <functional>
#include <type_traits>
#include <utility>

#include "gp/genome.h"
#include "gp/score.h"
#include "gp/trial_job.h"

namespace snakebot::gp {

// One scored trial of one genome; must be safe to call from several threads at once (tasks::scored_trial is).
using TrialFunction = std::function<Score(const Genome&)>;

// How the engine scores a genome (docs/TASKS.md "Confirming trial", docs/PERFORMANCE.md). A genome's
// score is its first trial, lowered by a confirming trial when `pending` says the first one still needs
// it; the confirming trial can only lower the fitness or make it invalid. The engine runs confirming
// trials lazily: in the order of the generation's ranking, only until its best confirm_top share of
// distinct genomes (at least one) are all confirmed — whoever is still pending then ranks below them
// whatever its confirming trial would give. confirm_top = 1 confirms every pending genome (every result
// exact).
struct Evaluator {
  TrialFunction first;
  std::function<bool(const Score&)> pending;  // empty: nothing ever needs confirming
  std::function<Score(const Genome&, const Score& first)> confirm;
  double confirm_top = 1.0;
  // Empty: the engine runs its batches of trials on its own threads. Set: it hands every batch to this
  // instead (cluster/trial_farm.h: over MPI ranks), which must give what run_trial_job gives for each job.
  BatchRunner batch;

  Evaluator() = default;
  // A single trial that is the whole score (tests, fakes).
  template <class F>
  requires std::is_invocable_r_v<Score, F, const Genome&> Evaluator(F whole)
      : first(std::move(whole)) {}  // NOLINT(google-explicit-constructor)
};

// What every runner of jobs (gp/trial_job.h) calls, on whichever thread or rank: the job's first trial, its
// confirming trial, or both.
TrialOutcome run_trial_job(const Evaluator& evaluator, const TrialJob& job);

}  // namespace snakebot::gp
