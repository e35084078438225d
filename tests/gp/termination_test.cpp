// Tests for gp/termination.cpp: the three rules of seed Table 1 and our trial budget, each at its bound, in
// their order, and the names and sentences that history and stopped.json use.
#include "gp/termination.h"

#include <gtest/gtest.h>

namespace snakebot::gp {
namespace {

GpParams rules() {
  GpParams gp;
  gp.target_fitness = 100;
  gp.generations = 30;
  gp.stagnation = 16;
  gp.max_trials = 0;
  return gp;
}

Score best(double fitness, bool valid = true) {
  Score s;
  s.fitness = fitness;
  s.trial.valid = valid;
  return s;
}

TEST(GpTermination, NothingStopsARunBelowEveryBound) {
  EXPECT_EQ(termination(rules(), 0, best(100), 0, 0), std::nullopt);           // the target must be exceeded
  EXPECT_EQ(termination(rules(), 29, best(99), 15, 1'000'000), std::nullopt);  // no budget by default
}

TEST(GpTermination, TheTargetIsAValidFitnessAboveIt) {
  EXPECT_EQ(termination(rules(), 0, best(100.001), 0, 0), StopReason::Target);
  EXPECT_EQ(termination(rules(), 0, best(500, false), 0, 0), std::nullopt);  // an invalid best never stops it
}

TEST(GpTermination, TheGenerationLimitStopsAtItsGenerationCountingZero) {
  EXPECT_EQ(termination(rules(), 29, best(1), 0, 0), std::nullopt);
  EXPECT_EQ(termination(rules(), 30, best(1), 0, 0), StopReason::Generations);  // 31 generations: 0 .. 30
}

TEST(GpTermination, TheTrialBudgetStopsOnceSpent) {
  GpParams gp = rules();
  gp.max_trials = 400;
  EXPECT_EQ(termination(gp, 1, best(1), 0, 399), std::nullopt);
  EXPECT_EQ(termination(gp, 1, best(1), 0, 400), StopReason::Trials);
  EXPECT_EQ(termination(gp, 1, best(1), 0, 401), StopReason::Trials);
}

TEST(GpTermination, StagnationStopsAfterThatManyGenerationsWithoutImprovement) {
  EXPECT_EQ(termination(rules(), 20, best(1), 15, 0), std::nullopt);
  EXPECT_EQ(termination(rules(), 20, best(1), 16, 0), StopReason::Stagnation);
}

TEST(GpTermination, TheRulesAreCheckedInTheirOrder) {
  GpParams gp = rules();
  gp.max_trials = 10;
  EXPECT_EQ(termination(gp, 30, best(101), 16, 10), StopReason::Target);
  EXPECT_EQ(termination(gp, 30, best(1), 16, 10), StopReason::Generations);
  EXPECT_EQ(termination(gp, 3, best(1), 16, 10), StopReason::Trials);
}

TEST(GpTermination, EachReasonHasANameThatReadsBack) {
  for (StopReason r : {StopReason::Target, StopReason::Generations, StopReason::Trials, StopReason::Stagnation})
    EXPECT_EQ(stop_reason_named(name(r)), r) << name(r);
  EXPECT_EQ(name(StopReason::Target), "target");
  EXPECT_EQ(name(StopReason::Generations), "generations");
  EXPECT_EQ(name(StopReason::Trials), "trials");
  EXPECT_EQ(name(StopReason::Stagnation), "stagnation");
  EXPECT_EQ(stop_reason_named("Target"), std::nullopt);
  EXPECT_EQ(stop_reason_named(""), std::nullopt);
}

TEST(GpTermination, EachReasonIsDescribedWithItsLimit) {
  GpParams gp = rules();
  gp.max_trials = 5000;
  EXPECT_EQ(describe(StopReason::Target, gp), "best fitness above the target 100");
  EXPECT_EQ(describe(StopReason::Generations, gp), "generation limit 30 reached");
  EXPECT_EQ(describe(StopReason::Trials, gp), "trial budget 5000 spent");
  EXPECT_EQ(describe(StopReason::Stagnation, gp), "no improvement for 16 generations");
}

}  // namespace
}  // namespace snakebot::gp
