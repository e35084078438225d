#pragma once
// What the trial farm (cluster/trial_farm.h) cost beyond the trials themselves, summed over a job: the
// figures of docs/CLUSTER.md "Measured" come from its line (`evolve` and `experiment` print it at the end
// unless --quiet).
#include <cstdint>
#include <string>

namespace snakebot::cluster {

struct FarmAccount {
  std::int64_t jobs = 0;         // trial jobs run (first trials, confirming trials)
  std::int64_t remote_jobs = 0;  // of which on ranks other than 0
  std::int64_t bytes_out = 0;    // job messages rank 0 sent
  std::int64_t bytes_back = 0;   // outcome messages rank 0 received
  double remote_turnaround = 0;  // seconds from sending a remote job to reading its outcome, summed
  double remote_on_rank = 0;     // seconds from a remote job's arrival to its outcome leaving, summed
  double remote_run = 0;         // seconds the remote jobs ran on their slots, summed
  double trial_seconds = 0;      // seconds every job ran on its slot, summed
  double batch_seconds = 0;      // wall time of the batches, summed
  double slot_seconds = 0;       // batch wall time x slots, summed: what the slots could have run

  // "farm: R ranks, S trial slots: J jobs (Jr on other ranks), B bytes out / b back per remote job, U us
  // per remote job beyond its trial (u of them on its rank), slots busy P% of the batches' time".
  std::string line(int ranks, int slots) const;
};

}  // namespace snakebot::cluster
