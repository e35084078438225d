// Tests for core/maximize.cpp on cheap analytic functions: NLopt's global algorithms find a known
// maximum, spend exactly their budget inside the box, repeat themselves for a seed -- also when other seeds
// run at the same time in other threads (NLopt's generator must then be thread-local: Debian's build has it
// so); the local ones climb from their start, which they evaluate first, in one and in many dimensions.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <thread>
#include <vector>

#include "core/error.h"
#include "core/maximize.h"

namespace snakebot {
namespace {

const std::vector<GlobalAlgorithm> kAll = {GlobalAlgorithm::Crs2, GlobalAlgorithm::Isres, GlobalAlgorithm::Esch};

// A smooth hill with its top at (0.3, 0.7, 0.1, 0.9, 0.5), value 10.
double hill(const std::vector<double>& x) {
  const double top[] = {0.3, 0.7, 0.1, 0.9, 0.5};
  double d2 = 0;
  for (std::size_t i = 0; i < x.size(); ++i) d2 += (x[i] - top[i]) * (x[i] - top[i]);
  return 10 - d2;
}

// Rastrigin turned upside down, shifted off the box's centre: many local maxima, the global one 0 at 1.2.
double rastrigin(const std::vector<double>& x) {
  double f = 0;
  for (double xi : x) {
    const double y = xi - 1.2;
    f += y * y - 10 * std::cos(2 * std::numbers::pi * y) + 10;
  }
  return -f;
}

// Ackley turned upside down: a funnel of many local maxima, the global one 0 at 0.73 in every coordinate.
double ackley(const std::vector<double>& x) {
  double squares = 0, cosines = 0;
  for (double xi : x) {
    const double y = (xi - 0.73) * 10;
    squares += y * y;
    cosines += std::cos(2 * std::numbers::pi * y);
  }
  const double n = static_cast<double>(x.size());
  return 20 * std::exp(-0.2 * std::sqrt(squares / n)) + std::exp(cosines / n) - 20 - std::numbers::e;
}

const std::vector<Range> kUnitBox(5, Range{0, 1});

TEST(Maximize, EveryAlgorithmClimbsASmoothHill) {
  for (GlobalAlgorithm a : kAll) {
    const Maximization m = maximize(hill, kUnitBox, 3000, 1, a);
    EXPECT_NEAR(m.values[m.best], 10, 1e-2) << global_algorithm_name(a);
  }
  // CRS2 (the serpenoid's default) gets the top itself to three decimals.
  const Maximization m = maximize(hill, kUnitBox, 3000, 1, GlobalAlgorithm::Crs2);
  const double top[] = {0.3, 0.7, 0.1, 0.9, 0.5};
  for (int i = 0; i < 5; ++i) EXPECT_NEAR(m.points[m.best][i], top[i], 1e-3) << i;
}

TEST(Maximize, Crs2FindsTheGlobalMaximumAmongManyLocalOnes) {
  const Maximization m = maximize(ackley, kUnitBox, 6200, 3, GlobalAlgorithm::Crs2);
  EXPECT_GT(m.values[m.best], -1e-3);
  for (double xi : m.points[m.best]) EXPECT_NEAR(xi, 0.73, 1e-3);
}

TEST(Maximize, SpendsExactlyItsBudgetInsideTheBoxAndRecordsTheFirstBest) {
  // 7 and 30 trials are fewer than every algorithm's initial population; 500 more.
  for (GlobalAlgorithm a : kAll)
    for (int budget : {1, 7, 30, 500}) {
      const Maximization m = maximize(hill, kUnitBox, budget, 2, a);
      ASSERT_EQ(m.values.size(), static_cast<std::size_t>(budget)) << global_algorithm_name(a);
      ASSERT_EQ(m.points.size(), m.values.size());
      for (std::size_t i = 0; i < m.points.size(); ++i) {
        EXPECT_EQ(m.values[i], hill(m.points[i]));
        for (double xi : m.points[i]) EXPECT_TRUE(xi >= 0 && xi <= 1) << xi;
        if (i < m.best) {
          EXPECT_LT(m.values[i], m.values[m.best]);
        }
        EXPECT_LE(m.values[i], m.values[m.best]);
      }
    }
  EXPECT_THROW(maximize(hill, kUnitBox, 0, 1, GlobalAlgorithm::Crs2), std::invalid_argument);
}

TEST(Maximize, Crs2FromAStartEvaluatesItFirstClampedIntoTheBoxAndStillSearchesTheWholeBox) {
  const std::vector<double> start = {0.9, 0.1, 1.5, 0.2, -0.5};  // two coordinates outside the unit box
  const Maximization m = maximize(ackley, kUnitBox, start, 3000, 3, GlobalAlgorithm::Crs2);
  ASSERT_EQ(m.values.size(), 3000u);
  EXPECT_EQ(m.points[0], (std::vector<double>{0.9, 0.1, 1.0, 0.2, 0.0}));
  // From a start far from it, the global maximum all the same (a local search from there stays put:
  // MaximizeFrom.StaysNearItsStartWhereTheFunctionHasManyLocalMaxima).
  EXPECT_GT(m.values[m.best], -1e-2);
  // The centre is the start of the overload without one: the same search as starting from it explicitly.
  EXPECT_EQ(maximize(hill, kUnitBox, 200, 5, GlobalAlgorithm::Crs2).points,
            maximize(hill, kUnitBox, std::vector<double>(5, 0.5), 200, 5, GlobalAlgorithm::Crs2).points);
  EXPECT_THROW(maximize(hill, kUnitBox, std::vector<double>(4, 0.5), 10, 1, GlobalAlgorithm::Crs2),
               std::invalid_argument);
}

TEST(Maximize, OneSeedGivesOneSearchAndAnotherSeedAnother) {
  for (GlobalAlgorithm a : kAll) {
    const Maximization first = maximize(rastrigin, kUnitBox, 300, 11, a);
    EXPECT_EQ(maximize(rastrigin, kUnitBox, 300, 11, a).points, first.points) << global_algorithm_name(a);
    EXPECT_NE(maximize(rastrigin, kUnitBox, 300, 12, a).points, first.points) << global_algorithm_name(a);
  }
}

TEST(Maximize, ASeedRunBesideOthersInOtherThreadsIsTheSeedRunAlone) {
  // Each evaluation sleeps a little, so the four searches interleave evaluation by evaluation: with one
  // generator shared by the threads, each would draw numbers meant for the others.
  const auto slow = [](const std::vector<double>& x) {
    std::this_thread::sleep_for(std::chrono::microseconds(100));
    return rastrigin(x);
  };
  for (GlobalAlgorithm a : kAll) {
    std::vector<Maximization> alone;
    for (unsigned long seed = 21; seed < 25; ++seed) alone.push_back(maximize(rastrigin, kUnitBox, 150, seed, a));
    std::vector<Maximization> together(4);
    std::vector<std::thread> threads;
    for (unsigned long i = 0; i < 4; ++i)
      threads.emplace_back([&, i] { together[i] = maximize(slow, kUnitBox, 150, 21 + i, a); });
    for (auto& t : threads) t.join();
    for (std::size_t i = 0; i < 4; ++i) {
      EXPECT_EQ(together[i].points, alone[i].points) << global_algorithm_name(a) << " seed " << 21 + i;
      EXPECT_EQ(together[i].values, alone[i].values) << global_algorithm_name(a) << " seed " << 21 + i;
    }
  }
}

TEST(Maximize, TheObjectivesErrorReachesTheCaller) {
  int calls = 0;
  const auto failing = [&](const std::vector<double>& x) {
    if (++calls == 5) throw UserError("objective: broken");
    return hill(x);
  };
  EXPECT_THROW(maximize(failing, kUnitBox, 100, 1, GlobalAlgorithm::Crs2), UserError);
  EXPECT_EQ(calls, 5);
}

TEST(Maximize, AlgorithmsAreNamed) {
  EXPECT_EQ(global_algorithm_named("isres"), GlobalAlgorithm::Isres);
  EXPECT_EQ(nlopt_algorithm_name(GlobalAlgorithm::Crs2), "GN_CRS2_LM");
  EXPECT_EQ(global_algorithm_name(GlobalAlgorithm::Esch), "esch");
  EXPECT_THROW(global_algorithm_named("bobyqa"), UserError);
}

const std::vector<LocalAlgorithm> kLocal = {LocalAlgorithm::Subplex, LocalAlgorithm::Bobyqa};

TEST(MaximizeFrom, EveryLocalAlgorithmClimbsTheHillFromItsStartWhichItEvaluatesFirst) {
  for (LocalAlgorithm a : kLocal) {
    const std::vector<double> start = {0.9, 0.1, 0.6, 0.4, 0.2};
    const Maximization m = maximize_from(hill, kUnitBox, start, 0.1, 400, a);
    ASSERT_EQ(m.values.size(), 400u) << local_algorithm_name(a);
    EXPECT_EQ(m.points.front(), start) << local_algorithm_name(a);
    EXPECT_NEAR(m.values[m.best], 10, 1e-3) << local_algorithm_name(a);
    for (const auto& p : m.points)
      for (double xi : p) EXPECT_TRUE(xi >= 0 && xi <= 1) << xi;
  }
}

TEST(MaximizeFrom, StaysNearItsStartWhereTheFunctionHasManyLocalMaxima) {
  // Started on the local maximum of Rastrigin at 0.2 (one period below the global one at 1.2) in a box
  // that holds both, a local search improves nothing: it is a local search, not a global one.
  const std::vector<Range> box(3, Range{0, 2});
  for (LocalAlgorithm a : kLocal) {
    const Maximization m = maximize_from(rastrigin, box, {0.2, 0.2, 0.2}, 0.05, 200, a);
    for (double xi : m.points[m.best]) EXPECT_NEAR(xi, 0.2, 0.05) << local_algorithm_name(a);
  }
}

TEST(MaximizeFrom, WorksInOneDimensionClampsItsStartAndRepeatsItself) {
  const auto peak = [](const std::vector<double>& x) { return -(x[0] - 0.35) * (x[0] - 0.35); };
  const std::vector<Range> box = {Range{0, 1}};
  for (LocalAlgorithm a : kLocal) {
    const Maximization m = maximize_from(peak, box, {1.7}, 0.2, 60, a);
    ASSERT_EQ(m.values.size(), 60u) << local_algorithm_name(a);
    EXPECT_EQ(m.points.front(), std::vector<double>{1.0}) << local_algorithm_name(a);
    EXPECT_NEAR(m.points[m.best][0], 0.35, 1e-3) << local_algorithm_name(a);
    EXPECT_EQ(maximize_from(peak, box, {1.7}, 0.2, 60, a).points, m.points) << local_algorithm_name(a);
  }
  EXPECT_THROW(maximize_from(peak, box, {0.5}, 0.0, 10, LocalAlgorithm::Subplex), std::invalid_argument);
  EXPECT_THROW(maximize_from(peak, box, {0.5, 0.5}, 0.1, 10, LocalAlgorithm::Subplex), std::invalid_argument);
  EXPECT_THROW(maximize_from(peak, box, {0.5}, 0.1, 0, LocalAlgorithm::Bobyqa), std::invalid_argument);
}

}  // namespace
}  // namespace snakebot
