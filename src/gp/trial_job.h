#pragma once
// One job of a batch of trials, as gp::Engine hands it to whatever runs its trials: its own threads
// (gp/parallel_eval.h) or, in an MPI job, the ranks (cluster/trial_farm.h). A job's outcome depends on the
// genome, the first trial's score it carries and the configuration only -- never on where it runs.
// Every runner runs a job with gp/evaluator.h's run_trial_job.
#include <functional>
#include <span>
#include <vector>

#include "gp/genome.h"
#include "gp/score.h"

namespace snakebot::gp {

struct TrialJob {
  const Genome* genome = nullptr;
  // Set: run the confirming trial of this first trial. Empty: run the first trial, and its confirming
  // trial right after it if `confirm_if_pending` and the first one is pending (gp/evaluator.h).
  const Score* first = nullptr;
  bool confirm_if_pending = false;
};

struct TrialOutcome {
  Score score;
  bool confirmed = false;  // a confirming trial ran in this job
};

// Runs a whole batch and returns the outcomes indexed like the jobs. The engine waits for the batch.
using BatchRunner = std::function<std::vector<TrialOutcome>(std::span<const TrialJob>)>;

}  // namespace snakebot::gp
