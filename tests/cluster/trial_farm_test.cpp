// Tests for src/cluster/trial_farm.cpp, the part that needs no MPI: the pause between two polls that found
// nothing grows in 20 us steps to 200 us, stays there for about half a second of nothing, then is 2 ms. The
// farm itself runs across ranks in tests/cluster/mpi/trial_farm_test.cpp.
#include "cluster/trial_farm.h"

#include <gtest/gtest.h>

namespace snakebot::cluster {
namespace {

TEST(TrialFarm, TheIdlePauseGrowsIn20UsStepsTo200Us) {
  for (int idle = 1; idle < 10; ++idle) EXPECT_EQ(idle_pause_us(idle), 20 * idle) << idle;
  EXPECT_EQ(idle_pause_us(10), 200);
}

TEST(TrialFarm, AJobWaitsAtMost200UsOnASideUntilHalfASecondOfNothing) {
  long long waited = 0;
  int idle = 1;
  for (; idle_pause_us(idle) <= 200; ++idle) waited += idle_pause_us(idle);
  EXPECT_EQ(idle, 2500);  // the first longer pause
  EXPECT_GT(waited, 450'000);
  EXPECT_LT(waited, 550'000);
}

TEST(TrialFarm, AfterHalfASecondOfNothingThePauseIs2Ms) {
  for (int idle : {2500, 2501, 10'000, 1'000'000}) EXPECT_EQ(idle_pause_us(idle), 2000) << idle;
}

}  // namespace
}  // namespace snakebot::cluster
