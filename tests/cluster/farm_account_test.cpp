// Tests for src/cluster/farm_account.cpp: the farm's accounting line gives the per-remote-job figures as
// totals over the remote jobs, the overhead as time beyond the trials' own run, the slots' busy share, and
// zeros (never NaN) when nothing ran remotely.
#include <gtest/gtest.h>

#include "cluster/farm_account.h"

namespace snakebot::cluster {
namespace {

// Figures chosen so that every quotient is exact in binary: the expected line is worked out by hand.
FarmAccount account() {
  FarmAccount a;
  a.jobs = 10;
  a.remote_jobs = 4;
  a.bytes_out = 1000;         // 250 per remote job
  a.bytes_back = 600;         // 150
  a.remote_turnaround = 0.5;  // 0.5 - 0.25 = 0.25 s beyond the trials: 62500 us per job
  a.remote_on_rank = 0.375;   // 0.375 - 0.25 = 0.125 s of it on the remote rank: 31250 us per job
  a.remote_run = 0.25;
  a.trial_seconds = 3;  // of 4 slot-seconds: 75%
  a.batch_seconds = 2;
  a.slot_seconds = 4;
  return a;
}

TEST(FarmAccount, PerRemoteJobFiguresAreTotalsOverRemoteJobs) {
  EXPECT_EQ(account().line(2, 3),
            "farm: 2 ranks, 3 trial slots: 10 jobs (4 on other ranks), 250 bytes out / 150 back per remote job, "
            "62500 us per remote job beyond its trial (31250 of them on its rank), slots busy 75.0% of the batches' "
            "time");
}

TEST(FarmAccount, OverheadIsTheTimeBeyondTheRemoteTrialsOwnRun) {
  FarmAccount a = account();
  a.remote_run = 0.125;  // the trials ran shorter: more of the same turnaround is overhead
  const std::string line = a.line(2, 3);
  EXPECT_NE(line.find("93750 us per remote job beyond its trial (62500 of them on its rank)"), std::string::npos)
      << line;
}

TEST(FarmAccount, BusyShareIsTrialTimeOverWhatTheSlotsCouldHaveRun) {
  FarmAccount a = account();
  a.trial_seconds = 1;
  a.slot_seconds = 8;
  const std::string line = a.line(2, 3);
  EXPECT_NE(line.find("slots busy 12.5% of the batches' time"), std::string::npos) << line;
}

TEST(FarmAccount, NoRemoteJobsAndNoBatchGiveZerosNotNaN) {
  FarmAccount a;
  a.jobs = 5;  // all of them on rank 0's own slots
  a.trial_seconds = 1;
  EXPECT_EQ(a.line(1, 2),
            "farm: 1 ranks, 2 trial slots: 5 jobs (0 on other ranks), 0 bytes out / 0 back per remote job, "
            "0 us per remote job beyond its trial (0 of them on its rank), slots busy 0.0% of the batches' time");
}

}  // namespace
}  // namespace snakebot::cluster
