#pragma once
// One population, its trials farmed out over the MPI ranks (docs/CLUSTER.md "One population over the
// ranks"): rank 0 runs the GP engine unchanged, with a gp::Evaluator whose batches go to trial slots on
// every rank (each rank's own threads), the next job to whichever slot is free, so that long and short
// trials (early ends) keep every slot busy. Every draw of the run's RNG stays on rank 0 and every trial's
// score comes back as the exact doubles a local trial gives, so the run is the one `--threads 1` gives, for
// any number of ranks. Built only with MPI; MPI initialized (cluster/mpi_collectives.h MpiSession).
#include <cstdint>
#include <map>
#include <span>
#include <string>
#include <vector>

#include "cluster/farm_account.h"
#include "cluster/trial_slots.h"
#include "core/config.h"
#include "gp/evaluator.h"

namespace snakebot::cluster {

// Rank 0's side. Its constructor and destructor pair with serve_trials() on every other rank.
class TrialFarm {
 public:
  // Learns how many slots every other rank serves; `own_threads` are rank 0's own slots (0: rank 0 only
  // hands out work).
  explicit TrialFarm(int own_threads);
  ~TrialFarm();  // tells the other ranks to stop serving
  TrialFarm(const TrialFarm&) = delete;
  TrialFarm& operator=(const TrialFarm&) = delete;

  // tasks::genome_evaluator(config), its batches run by the farm.
  gp::Evaluator evaluator(const Config& config);
  int ranks() const { return static_cast<int>(remote_slots_.size()) + 1; }
  int slots() const;  // every rank's, rank 0's own included
  const FarmAccount& account() const { return account_; }

 private:
  std::vector<gp::TrialOutcome> run(const std::string& config_toml, const gp::Evaluator& local,
                                    std::span<const gp::TrialJob> jobs);
  void send_config(const std::string& config_toml);

  TrialSlots own_;
  std::vector<int> remote_slots_;  // [r - 1]: rank r's slots
  std::string served_config_;      // the configuration the other ranks hold
  FarmAccount account_;
};

// Both sides of the farm poll instead of blocking in MPI, whose blocking calls spin on a core (Open MPI): a
// rank that waits -- rank 0 between outcomes, a serving rank between generations -- then leaves its core to
// the trials of a rank beside it. The pause after the `idle`-th poll in a row that found nothing (1, 2, ...),
// in microseconds: it grows to 200 us while nothing comes (short against a trial's 10-300 ms: a job waits at
// most that long on each side), and to 2 ms after half a second of nothing (between runs).
int idle_pause_us(int idle);

// Every other rank: announces its `threads` slots, then runs the jobs rank 0 sends, with the configuration
// it sends, until it says stop. A job that fails ends the whole job (MPI_Abort) with one line.
void serve_trials(int threads);

}  // namespace snakebot::cluster
