// Tests for src/gp/evaluator.cpp (run_trial_job): what one job runs -- the first trial alone, the first and
// (if pending) its confirming trial, or the confirming trial of a given first -- and whether it says a
// confirmation ran.
#include <gtest/gtest.h>

#include "gp/evaluator.h"
#include "gp/trial_job.h"

namespace snakebot::gp {
namespace {

Genome constant(double c) {
  Genome g;
  g.h.nodes = {Node{Op::Const, c}};
  g.v.nodes = {Node{Op::Const, c}};
  return g;
}

// First trial: fitness = the constant x 10 (pending when above 0); confirming trial: half the first's.
Evaluator halving() {
  Evaluator e;
  e.first = [](const Genome& g) {
    Score s;
    s.fitness = g.h.nodes.front().value * 10;
    s.trial.valid = true;
    return s;
  };
  e.pending = [](const Score& s) { return s.fitness > 0 && !s.extra.contains("fitness_confirm"); };
  e.confirm = [](const Genome&, const Score& first) {
    Score s = first;
    s.fitness = first.fitness / 2;
    s.extra["fitness_confirm"] = s.fitness;
    return s;
  };
  return e;
}

TEST(GpTrialJob, AFirstTrialJobRunsTheFirstTrialOnly) {
  const Genome g = constant(1);
  const TrialOutcome o = run_trial_job(halving(), {&g, nullptr, false});
  EXPECT_EQ(o.score.fitness, 10);
  EXPECT_FALSE(o.confirmed);
}

TEST(GpTrialJob, FirstAndConfirmConfirmsOnlyAPendingFirstTrial) {
  const Genome pending = constant(1), zero = constant(0);
  const TrialOutcome a = run_trial_job(halving(), {&pending, nullptr, true});
  EXPECT_EQ(a.score.fitness, 5);
  EXPECT_TRUE(a.confirmed);
  const TrialOutcome b = run_trial_job(halving(), {&zero, nullptr, true});
  EXPECT_EQ(b.score.fitness, 0);
  EXPECT_FALSE(b.confirmed);
}

TEST(GpTrialJob, AConfirmingJobConfirmsTheFirstScoreItCarries) {
  const Genome g = constant(1);
  Score first;
  first.fitness = 30;  // not what g's first trial gives: the job must use the score it carries
  const TrialOutcome o = run_trial_job(halving(), {&g, &first, false});
  EXPECT_EQ(o.score.fitness, 15);
  EXPECT_TRUE(o.confirmed);
}

TEST(GpTrialJob, WithoutConfirmationFirstAndConfirmIsTheFirstTrial) {
  Evaluator e = halving();
  e.pending = nullptr;
  const Genome g = constant(1);
  const TrialOutcome o = run_trial_job(e, {&g, nullptr, true});
  EXPECT_EQ(o.score.fitness, 10);
  EXPECT_FALSE(o.confirmed);
}

}  // namespace
}  // namespace snakebot::gp
