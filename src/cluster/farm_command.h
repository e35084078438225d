#pragma once
// `mpirun -np K snakebot evolve|experiment ...` without --islands: the entry point the CLI hands the
// command to (docs/CLUSTER.md "One population over the ranks"). Built only with MPI.
#include <functional>

#include "cluster/trial_farm.h"

namespace snakebot::cluster {

struct FarmedCommand {
  int threads = 1;      // trial slots of each rank other than 0 (its own --threads)
  int own_threads = 1;  // rank 0's own trial slots (--rank0-threads, default --threads)
  bool quiet = false;   // no farm line at the end
  // Rank 0's whole command (files, engine, reports), its trials run through the farm; returns the exit status.
  std::function<int(TrialFarm&)> lead;
};

// Initializes MPI; rank 0 runs `lead`, the other ranks serve its trials until it ends; finalizes MPI and
// returns rank 0's status (0 elsewhere). A snakebot::UserError comes out of rank 0 only, after the other
// ranks have stopped, so the message is printed once; any other failure on rank 0 ends the whole job with
// one line (MPI_Abort), as does one on a serving rank.
int run_farmed(const FarmedCommand& command);

}  // namespace snakebot::cluster
