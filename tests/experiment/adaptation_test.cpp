// Tests for experiment/adaptation.cpp: recovery from damage per generation and at the end, on constructed runs.
#include "experiment/adaptation.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace snakebot::experiment {
namespace {

gp::Score score(double fitness, double velocity, bool valid = true) {
  gp::Score s;
  s.fitness = fitness;
  s.trial.velocity = velocity;
  s.trial.valid = valid;
  return s;
}

RunRecord run(std::vector<double> best_per_generation, double velocity = 0) {
  RunRecord r;
  r.best_per_generation = std::move(best_per_generation);
  r.best = r.best_per_generation.empty() ? 0 : r.best_per_generation.back();
  r.velocity = velocity;
  return r;
}

TEST(Adaptation, TheHealthyReferenceIsTheFittestGaitWithItsOwnVelocity) {
  const Healthy h = fittest_healthy({score(10, 0.3), score(30, 0.2), score(20, 0.9)});
  EXPECT_EQ(h.fitness, 30);
  EXPECT_EQ(h.velocity, 0.2);  // the fittest's, not the fastest's
}

TEST(Adaptation, OfEquallyFitHealthyGaitsTheFirstIsTheReference) {
  const Healthy h = fittest_healthy({score(30, 0.1), score(30, 0.5)});
  EXPECT_EQ(h.velocity, 0.1);
}

TEST(Adaptation, AnInvalidFittestHealthyGaitHasVelocityZero) {
  const Healthy h = fittest_healthy({score(5, 0.4), score(8, 0.7, false)});
  EXPECT_EQ(h.fitness, 8);
  EXPECT_EQ(h.velocity, 0);
}

TEST(Adaptation, NoHealthyGaitThatScoresMeansFitnessZero) {
  EXPECT_EQ(fittest_healthy({}).fitness, 0);
  EXPECT_EQ(fittest_healthy({score(0, 1.0), score(-1, 2.0)}).fitness, 0);
  EXPECT_EQ(fittest_healthy({score(0, 1.0)}).velocity, 0);
}

TEST(Adaptation, MeanRecoveryIsTheMeanShareOfTheHealthyFitnessPerGeneration) {
  // healthy 40: run A 10, 20, 40 (25, 50, 100 %); run B 30, 30, 50 (75, 75, 125 %).
  const auto curve = mean_recovery({run({10, 20, 40}), run({30, 30, 50})}, 40);
  ASSERT_EQ(curve.size(), 3u);
  EXPECT_DOUBLE_EQ(curve[0], 50.0);
  EXPECT_DOUBLE_EQ(curve[1], 62.5);
  EXPECT_DOUBLE_EQ(curve[2], 112.5);
}

TEST(Adaptation, ARunThatEndedEarlyKeepsItsLastBest) {
  // healthy 10: run A stopped after generation 1 at 8 (80 %); run B goes on 2, 4, 6, 10.
  const auto curve = mean_recovery({run({4, 8}), run({2, 4, 6, 10})}, 10);
  ASSERT_EQ(curve.size(), 4u);
  EXPECT_DOUBLE_EQ(curve[0], (40.0 + 20.0) / 2);
  EXPECT_DOUBLE_EQ(curve[1], (80.0 + 40.0) / 2);
  EXPECT_DOUBLE_EQ(curve[2], (80.0 + 60.0) / 2);
  EXPECT_DOUBLE_EQ(curve[3], (80.0 + 100.0) / 2);
}

TEST(Adaptation, NoRunsHaveNoCurveAndARunWithoutAGenerationIsAnError) {
  EXPECT_TRUE(mean_recovery({}, 10).empty());
  EXPECT_THROW(mean_recovery({run({1, 2}), run({})}, 10), std::invalid_argument);
}

TEST(Adaptation, FinalRecoveryIsEachRunsBestAndVelocityAgainstTheHealthyGaits) {
  const auto f = final_recovery({run({5, 20}, 0.1), run({30}, 0.6)}, {.fitness = 40, .velocity = 0.4});
  ASSERT_EQ(f.fitness_pct.size(), 2u);
  EXPECT_DOUBLE_EQ(f.fitness_pct[0], 50.0);
  EXPECT_DOUBLE_EQ(f.fitness_pct[1], 75.0);
  ASSERT_EQ(f.velocity_pct.size(), 2u);
  EXPECT_DOUBLE_EQ(f.velocity_pct[0], 25.0);
  EXPECT_DOUBLE_EQ(f.velocity_pct[1], 150.0);
}

TEST(Adaptation, AHealthyGaitWithoutVelocityGivesNoVelocityRecovery) {
  const auto f = final_recovery({run({20}, 0.1)}, {.fitness = 40, .velocity = 0});
  EXPECT_EQ(f.fitness_pct, std::vector<double>{50.0});
  EXPECT_TRUE(f.velocity_pct.empty());
}

TEST(Adaptation, TheGenerationReachingALevelIsTheFirstAtOrAboveIt) {
  EXPECT_EQ(generation_reaching({50, 99.9, 100, 120}, 100), 2u);
  EXPECT_EQ(generation_reaching({101, 90}, 100), 0u);
  EXPECT_EQ(generation_reaching({50, 99.99}, 100), std::nullopt);
  EXPECT_EQ(generation_reaching({}, 100), std::nullopt);
}

TEST(Adaptation, PerRunCellsAreTwoDecimalsSeparatedBySpaces) {
  EXPECT_EQ(per_run({42.1, 50.333, 100}), "42.10 50.33 100.00");
  EXPECT_EQ(per_run({}), "");
}

}  // namespace
}  // namespace snakebot::experiment
