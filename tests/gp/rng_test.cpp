// Tests for gp/rng.cpp.
// The run's random stream: the reference xoshiro256** outputs, splitmix64 seeding, unbiased ranges and a
// state that round-trips through its text (the checkpoint depends on it).
#include <gtest/gtest.h>

#include <cmath>

#include <array>
#include <stdexcept>

#include "gp/rng.h"

namespace snakebot::gp {
namespace {

TEST(GpRng, ReferenceOutputsFromKnownState) {
  // State {1, 2, 3, 4}: values of the authors' reference implementation (xoshiro256starstar.c).
  Rng rng = Rng::from_state("xoshiro256** 0000000000000001 0000000000000002 0000000000000003 0000000000000004");
  EXPECT_EQ(rng.next(), 11520u);
  EXPECT_EQ(rng.next(), 0u);
  EXPECT_EQ(rng.next(), 1509978240u);
  EXPECT_EQ(rng.next(), 1215971899390074240u);
}

TEST(GpRng, SeedingIsSplitmix64) {
  // splitmix64 from 0 yields e220a8397b1dcdaf, 6e789e6aa1b965f4, ... (Vigna's reference).
  EXPECT_EQ(Rng(0).state(), "xoshiro256** e220a8397b1dcdaf 6e789e6aa1b965f4 06c45d188009454f f88bb8a8724c81ec");
}

TEST(GpRng, SameSeedSameStreamOtherSeedOtherStream) {
  Rng a(42), b(42), c(43);
  bool differs = false;
  for (int i = 0; i < 1000; ++i) {
    const auto x = a.next();
    EXPECT_EQ(x, b.next());
    differs = differs || x != c.next();
  }
  EXPECT_TRUE(differs);
}

TEST(GpRng, StateRoundTripsAndContinuesTheStream) {
  Rng a(7);
  for (int i = 0; i < 10; ++i) a.next();
  Rng b = Rng::from_state(a.state());
  EXPECT_EQ(a, b);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(a.next(), b.next());
}

TEST(GpRng, RejectsBadStateText) {
  EXPECT_THROW(Rng::from_state(""), std::invalid_argument);
  EXPECT_THROW(Rng::from_state("xoshiro256** 1 2 3"), std::invalid_argument);
  EXPECT_THROW(Rng::from_state("xoshiro256** 1 2 3 4 junk"), std::invalid_argument);
  EXPECT_THROW(Rng::from_state("xoshiro256** 0 0 0 0"), std::invalid_argument);  // xoshiro's fixed point
  EXPECT_THROW(Rng::from_state("pcg64 1 2 3 4"), std::invalid_argument);
}

TEST(GpRng, UniformDrawsStayInRangeAndCoverIt) {
  Rng rng(1);
  std::array<int, 7> counts{};
  double lo = 1, hi = 0;
  for (int i = 0; i < 70000; ++i) {
    const auto k = rng.below(7);
    ASSERT_LT(k, 7u);
    ++counts[k];
    const double u = rng.uniform01();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    lo = std::min(lo, u);
    hi = std::max(hi, u);
    const double c = rng.uniform(0.0, 2.0);
    ASSERT_GE(c, 0.0);
    ASSERT_LT(c, 2.0);
  }
  for (int c : counts) EXPECT_NEAR(c, 10000, 500);  // ~5 standard deviations
  EXPECT_LT(lo, 0.001);
  EXPECT_GT(hi, 0.999);
  EXPECT_EQ(rng.below(1), 0u);
  EXPECT_THROW(rng.below(0), std::invalid_argument);
}

TEST(GpRng, ChanceMatchesItsProbability) {
  Rng rng(3);
  int hits = 0;
  for (int i = 0; i < 100000; ++i) hits += rng.chance(0.1) ? 1 : 0;
  EXPECT_NEAR(hits, 10000, 500);
  EXPECT_FALSE(Rng(3).chance(0.0));
  EXPECT_TRUE(Rng(3).chance(1.0));
}

TEST(GpRng, NormalDrawsHaveMeanZeroAndUnitVariance) {
  Rng rng(5);
  double sum = 0, sum2 = 0;
  int beyond_two = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double x = rng.normal();
    ASSERT_TRUE(std::isfinite(x));
    sum += x;
    sum2 += x * x;
    beyond_two += std::abs(x) > 2 ? 1 : 0;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.01);
  EXPECT_NEAR(sum2 / n, 1.0, 0.01);
  EXPECT_NEAR(static_cast<double>(beyond_two) / n, 0.0455, 0.002);  // P(|x| > 2) of a standard normal
  Rng a(9), b(9);
  EXPECT_EQ(a.normal(), b.normal());
}

}  // namespace
}  // namespace snakebot::gp
