// Tests for experiment/robustness.cpp: the share of flat ground a gait keeps in each world, on constructed scores.
#include "experiment/robustness.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace snakebot::experiment {
namespace {

gp::Score score(double velocity, double fitness, bool valid = true) {
  gp::Score s;
  s.trial.velocity = velocity;
  s.trial.valid = valid;
  s.fitness = fitness;
  return s;
}

TEST(Robustness, TrialsSumPerWorldAndFlatGroundIsKeptApart) {
  RobustnessTrials g(2);
  g.add(-1, score(0.5, 40));
  g.add(0, score(0.25, 10));
  g.add(0, score(0.125, 20));
  g.add(1, score(1.0, 5));
  EXPECT_EQ(g.flat_velocity, 0.5);
  EXPECT_EQ(g.flat_fitness, 40);
  EXPECT_EQ(g.velocity_sum, (std::vector<double>{0.375, 1.0}));
  EXPECT_EQ(g.fitness_sum, (std::vector<double>{30, 5}));
  EXPECT_TRUE(g.moves_on_flat());
}

TEST(Robustness, AnInvalidTrialMovesNowhereButKeepsItsFitness) {
  RobustnessTrials g(1);
  g.add(0, score(3.0, 0, false));
  g.add(0, score(0.5, 7));
  EXPECT_EQ(g.velocity_sum, (std::vector<double>{0.5}));
  EXPECT_EQ(g.fitness_sum, (std::vector<double>{7}));
  g.add(-1, score(2.0, 12, false));  // launched on flat ground: its velocity counts as 0
  EXPECT_EQ(g.flat_velocity, 0);
  EXPECT_EQ(g.flat_fitness, 12);
  EXPECT_FALSE(g.moves_on_flat());
}

TEST(Robustness, AGaitMovesOnFlatOnlyWithVelocityAndFitnessAboveZero) {
  RobustnessTrials g(1);
  EXPECT_FALSE(g.moves_on_flat());  // no flat trial yet
  g.add(-1, score(0.1, 0));
  EXPECT_FALSE(g.moves_on_flat());
  g.add(-1, score(0, 5));
  EXPECT_FALSE(g.moves_on_flat());
  g.add(-1, score(-0.1, 5));
  EXPECT_FALSE(g.moves_on_flat());
  g.add(-1, score(0.1, 5));  // the last flat trial is the one that counts
  EXPECT_TRUE(g.moves_on_flat());
}

TEST(Robustness, ATrialInAWorldThatIsNotOneIsAnError) {
  RobustnessTrials g(2);
  EXPECT_THROW(g.add(2, score(1, 1)), std::out_of_range);
}

TEST(Robustness, KeptIsTheMeanOverTheWorldSeedsAsAShareOfFlatGround) {
  // Flat ground 2.0; three world seeds summing to 3.0 (mean 1.0 = 50 %), 6.0 (100 %), 0 (0 %), 1.5 (25 %).
  const Kept k = kept_share({3.0, 6.0, 0.0, 1.5}, 3, 2.0);
  ASSERT_EQ(k.per_world.size(), 4u);
  EXPECT_DOUBLE_EQ(k.per_world[0], 50.0);
  EXPECT_DOUBLE_EQ(k.per_world[1], 100.0);
  EXPECT_EQ(k.per_world[2], 0.0);
  EXPECT_DOUBLE_EQ(k.per_world[3], 25.0);
  EXPECT_DOUBLE_EQ(k.mean, (50.0 + 100.0 + 0.0 + 25.0) / 4);
}

TEST(Robustness, AGaitCanKeepMoreThanItHadOnFlatGround) {
  const Kept k = kept_share({4.0}, 1, 1.0);  // faster among the boxes than on flat ground: 400 %
  EXPECT_DOUBLE_EQ(k.per_world[0], 400.0);
  EXPECT_DOUBLE_EQ(k.mean, 400.0);
}

TEST(Robustness, KeptAsTheExperimentComputedItBitForBit) {
  // The experiment's own order of operations: 100 * sum / seeds / flat, then their sum / worlds.
  const std::vector<double> sums = {0.7, 0.31, 1.9};
  const Kept k = kept_share(sums, 7, 0.37);
  double total = 0;
  for (std::size_t w = 0; w < sums.size(); ++w) {
    EXPECT_EQ(k.per_world[w], 100.0 * sums[w] / 7 / 0.37);
    total += 100.0 * sums[w] / 7 / 0.37;
  }
  EXPECT_EQ(k.mean, total / 3);
}

TEST(Robustness, KeptOfAGaitThatDoesNotMoveOnFlatGroundIsAnError) {
  EXPECT_THROW(kept_share({1.0}, 3, 0.0), std::invalid_argument);
  EXPECT_THROW(kept_share({1.0}, 3, -1.0), std::invalid_argument);
  EXPECT_THROW(kept_share({1.0}, 0, 1.0), std::invalid_argument);
  try {
    kept_share({1.0}, 0, 1.0);
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "kept_share: 0 world seeds");
  }
}

}  // namespace
}  // namespace snakebot::experiment
