#pragma once
// The island model (docs/CLUSTER.md): one population per MPI rank, evolving with the one-population
// engine (gp/engine.h) one generation at a time; every M generations the islands exchange their best N
// genomes as XML text (cluster/migration.h), and after every generation they take the termination decision
// together. Every call below is collective: every rank of MPI_COMM_WORLD makes it, MPI initialized.
#include <string>
#include <vector>

#include "cluster/island_settings.h"
#include "core/config.h"
#include "gp/genome.h"

namespace snakebot::cluster {

struct IslandRun {
  int threads = 1;     // trials in parallel on each rank
  bool quiet = false;  // no progress lines
};

// A new island run with `config` in directory `out` (written by rank 0). `seeds` fill the first slots of
// every island's generation 0. Prints the summary line on rank 0's stdout at the end. Throws
// snakebot::UserError, on every rank alike, for a problem found before the first generation.
void evolve_islands(const Config& config, const IslandSettings& settings, std::vector<gp::Genome> seeds,
                    const std::string& out, const IslandRun& run);

// Continues the island run in `dir` from its last complete generation, with as many ranks as it had.
void resume_islands(const std::string& dir, const IslandRun& run);

}  // namespace snakebot::cluster
