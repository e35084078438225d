#include "gp/evaluator.h"

namespace snakebot::gp {

TrialOutcome run_trial_job(const Evaluator& evaluator, const TrialJob& job) {
  if (job.first) return {evaluator.confirm(*job.genome, *job.first), true};
  TrialOutcome out{evaluator.first(*job.genome), false};
  if (job.confirm_if_pending && evaluator.pending && evaluator.pending(out.score)) {
    out.score = evaluator.confirm(*job.genome, out.score);
    out.confirmed = true;
  }
  return out;
}

}  // namespace snakebot::gp
