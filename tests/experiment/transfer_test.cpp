// Tests for experiment/transfer.cpp: what a gait keeps in the other engine, its change of heading and of kind.
#include "experiment/transfer.h"

#include <gtest/gtest.h>

#include "experiment/runs.h"

namespace snakebot::experiment {
namespace {

gp::Score score(double fitness, double heading_deg, bool valid = true, std::vector<std::string> flags = {}) {
  gp::Score s;
  s.fitness = fitness;
  s.trial.heading_deg = heading_deg;
  s.trial.valid = valid;
  s.trial.flags = std::move(flags);
  return s;
}

constexpr double kSpread = 0.5;  // joints that do not move in unison

TEST(Transfer, AGaitsKindFollowsTheSummariesRules) {
  EXPECT_EQ(gait_kind(score(10, 90).trial, kSpread), "sidewinding");
  EXPECT_EQ(gait_kind(score(10, kSidewindingHeading).trial, kSpread), "sidewinding");  // at the bound
  EXPECT_EQ(gait_kind(score(10, kSidewindingHeading - 0.01).trial, kSpread), "not sideways");
  EXPECT_EQ(gait_kind(score(10, 90).trial, kUnisonSpread - 0.001), "rolling arc");
  EXPECT_EQ(gait_kind(score(10, 90).trial, kUnisonSpread), "sidewinding");
  EXPECT_EQ(gait_kind(score(0, 90, false, {"launch", "nonfinite"}).trial, kSpread), "invalid: launch");
  EXPECT_EQ(gait_kind(score(0, 90, false).trial, kSpread), "invalid: ?");
}

TEST(Transfer, TheHeadingChangeIsTheShorterTurnFromMinus180UpTo180) {
  EXPECT_DOUBLE_EQ(heading_change_deg(80, 100), 20);
  EXPECT_DOUBLE_EQ(heading_change_deg(100, 80), -20);
  EXPECT_DOUBLE_EQ(heading_change_deg(170, -170), 20);  // across the back, not 340 the long way
  EXPECT_DOUBLE_EQ(heading_change_deg(-170, 170), -20);
  EXPECT_DOUBLE_EQ(heading_change_deg(0, 180), -180);  // a reversal is -180, never +180
  EXPECT_DOUBLE_EQ(heading_change_deg(180, 0), -180);
  EXPECT_DOUBLE_EQ(heading_change_deg(0, 179), 179);
  EXPECT_DOUBLE_EQ(heading_change_deg(45, 45), 0);
}

TEST(Transfer, AMovingGaitKeepsTheShareOfItsHomeFitness) {
  const Transfer t = transfer_of(score(40, 90), score(10, 70), kSpread);
  EXPECT_TRUE(t.moves);
  ASSERT_TRUE(t.kept_pct);
  EXPECT_DOUBLE_EQ(*t.kept_pct, 25.0);
  ASSERT_TRUE(t.heading_change_deg);
  EXPECT_DOUBLE_EQ(*t.heading_change_deg, -20.0);
  EXPECT_EQ(t.home_kind, "sidewinding");
  EXPECT_EQ(t.other_kind, "sidewinding");
}

TEST(Transfer, AGaitThatBarelyMovesAtHomeIsListedButNotScored) {
  const Transfer t = transfer_of(score(kMovingFitness - 0.01, 90), score(50, 90), kSpread);
  EXPECT_FALSE(t.moves);
  EXPECT_FALSE(t.kept_pct);
  EXPECT_FALSE(t.heading_change_deg);
  EXPECT_EQ(t.home_kind, "sidewinding");                                             // its kinds are still given
  EXPECT_TRUE(transfer_of(score(kMovingFitness, 90), score(1, 90), kSpread).moves);  // at the bound it moves
}

TEST(Transfer, AGaitInvalidAtHomeIsNotScoredWhateverItsFitness) {
  const Transfer t = transfer_of(score(50, 90, false, {"explosion"}), score(50, 90), kSpread);
  EXPECT_FALSE(t.moves);
  EXPECT_EQ(t.home_kind, "invalid: explosion");
}

TEST(Transfer, AGaitInvalidInTheOtherEngineKeepsItsShareButHasNoHeadingChange) {
  const Transfer t = transfer_of(score(20, 90), score(0, 10, false, {"launch"}), kSpread);
  EXPECT_TRUE(t.moves);
  ASSERT_TRUE(t.kept_pct);
  EXPECT_EQ(*t.kept_pct, 0.0);
  EXPECT_FALSE(t.heading_change_deg);
  EXPECT_EQ(t.other_kind, "invalid: launch");
}

TEST(Transfer, TotalsCountOnlyTheGaitsThatMoveAtHome) {
  TransferTotals totals;
  totals.add(transfer_of(score(40, 90), score(20, 120), kSpread));       // sidewinds in both: 50 %, +30
  totals.add(transfer_of(score(10, 80), score(30, 30), kSpread));        // sidewinder that stops: 300 %, -50
  totals.add(transfer_of(score(10, 20), score(5, 20, false), kSpread));  // not sideways, then invalid: 50 %
  totals.add(transfer_of(score(0.5, 90), score(40, 90), kSpread));       // does not move at home: left out
  totals.add(transfer_of(score(20, 30), score(20, 40), kSpread));        // not sideways in both: 100 %, +10
  EXPECT_EQ(totals.scored, 4);
  EXPECT_EQ(totals.kept_pct, (std::vector<double>{50, 300, 50, 100}));
  ASSERT_EQ(totals.heading_change.size(), 3u);
  EXPECT_DOUBLE_EQ(totals.heading_change[0], 30);
  EXPECT_DOUBLE_EQ(totals.heading_change[1], 50);  // absolute
  EXPECT_DOUBLE_EQ(totals.heading_change[2], 10);
  EXPECT_EQ(totals.same_kind, 2);
  EXPECT_EQ(totals.home_sidewinders, 2);
  EXPECT_EQ(totals.still_sidewinding, 1);
}

TEST(Transfer, ARollingArcIsNotASidewinderInEitherEngine) {
  TransferTotals totals;
  totals.add(transfer_of(score(40, 90), score(40, 90), kUnisonSpread / 2));
  EXPECT_EQ(totals.scored, 1);
  EXPECT_EQ(totals.same_kind, 1);
  EXPECT_EQ(totals.home_sidewinders, 0);
  EXPECT_EQ(totals.still_sidewinding, 0);
}

}  // namespace
}  // namespace snakebot::experiment
