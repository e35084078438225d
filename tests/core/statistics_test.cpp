// Tests for core/statistics.cpp: the exact binomial interval against published values, and the bootstrap's
// intervals of constructed samples (a constant sample, a mean's spread, two groups, reproducibility).
#include "core/statistics.h"

#include <gtest/gtest.h>

namespace snakebot {
namespace {

TEST(BinomialInterval, MatchesTheClopperPearsonTablesAtTheEdgesAndInside) {
  // 10/10: the lower bound is 0.025^(1/10) = 0.6915; 0/10 mirrors it.
  const Interval all = binomial_interval(10, 10);
  EXPECT_NEAR(all.low, 0.69150, 1e-4);
  EXPECT_NEAR(all.high, 1.0, 1e-12);
  const Interval none = binomial_interval(0, 10);
  EXPECT_NEAR(none.low, 0.0, 1e-12);
  EXPECT_NEAR(none.high, 0.30850, 1e-4);
  // 9/10: 0.5550 .. 0.9975 (Clopper & Pearson 1934; any exact-interval table).
  const Interval nine = binomial_interval(9, 10);
  EXPECT_NEAR(nine.low, 0.5550, 1e-4);
  EXPECT_NEAR(nine.high, 0.9975, 1e-4);
}

TEST(Bootstrap, AConstantSampleHasAPointInterval) {
  const Interval i = bootstrap_interval({3, 3, 3, 3}, mean_of);
  EXPECT_EQ(i.low, 3);
  EXPECT_EQ(i.high, 3);
}

TEST(Bootstrap, TheIntervalOfAMeanHoldsTheMeanAndLiesWithinTheSample) {
  const std::vector<double> v = {67.35, 29.20, 16.29, 30.79};
  const Interval i = bootstrap_interval(v, mean_of);
  EXPECT_LT(i.low, mean_of(v));
  EXPECT_GT(i.high, mean_of(v));
  EXPECT_GE(i.low, 16.29);
  EXPECT_LE(i.high, 67.35);
}

TEST(Bootstrap, IsTheSameOnEveryCall) {
  const std::vector<double> a = {1, 5, 2, 8, 3}, b = {2, 2, 9};
  const auto ratio = [](std::span<const double> x, std::span<const double> y) { return mean_of(x) / mean_of(y); };
  const Interval first = bootstrap_interval(a, b, ratio), second = bootstrap_interval(a, b, ratio);
  EXPECT_EQ(first.low, second.low);
  EXPECT_EQ(first.high, second.high);
}

TEST(Bootstrap, TwoGroupsFarApartAreAlwaysOrderedAndTwoEqualOnesAboutHalfTheTime) {
  const auto difference = [](std::span<const double> x, std::span<const double> y) { return mean_of(x) - mean_of(y); };
  EXPECT_EQ(bootstrap_share_positive({10, 11, 12}, {1, 2, 3}, difference), 1.0);
  EXPECT_EQ(bootstrap_share_positive({1, 2, 3}, {10, 11, 12}, difference), 0.0);
  const double even = bootstrap_share_positive({1, 2, 3, 4}, {1, 2, 3, 4}, difference);
  EXPECT_GT(even, 0.4);
  EXPECT_LT(even, 0.6);
}

TEST(Bootstrap, AnEmptySampleHasNoInterval) {
  const Interval i = bootstrap_interval({}, mean_of);
  EXPECT_EQ(i.low, 0);
  EXPECT_EQ(i.high, 0);
}

}  // namespace
}  // namespace snakebot
