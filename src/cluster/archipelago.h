#pragma once
// The island model (docs/CLUSTER.md): one population per MPI rank, evolving with the one-population
// engine (gp/engine.h) one generation at a time; every M generations the islands exchange their best N
// genomes as XML text (cluster/migration.h), and after every generation they take the termination decision
// together. evolve_islands and resume_islands are collective: every rank of MPI_COMM_WORLD makes them, MPI
// initialized. The rules their loop follows come first, as functions that need no MPI.
#include <optional>
#include <string>
#include <vector>

#include "cluster/archipelago_history.h"
#include "cluster/island_report.h"
#include "cluster/island_settings.h"
#include "core/config.h"
#include "gp/genome.h"
#include "gp/termination.h"

namespace snakebot::cluster {

// The engine's parameters on island `rank`: its own seed (island_seed), and no stagnation rule of its own,
// because stagnation is judged on the archipelago's best (archipelago_stop), not the island's.
GpParams island_gp(const GpParams& gp, int rank);

// Whether migrants enter the population of `generation` before it is evaluated: only when there are other
// islands, into generations M, 2M, ... (M = settings.migration_interval), never into generation 0.
bool migrates_into(int generation, int islands, const IslandSettings& settings);

// The archipelago's termination after a generation (seed Table 1, over all islands): of the rules the
// islands' engines fired (an island past the target; the generation limit, which all islands reach
// together), the first in gp::termination's order; else, when the global best of `history` (the
// archipelago's rows, this generation's included) has not improved for gp.stagnation generations, Stagnation.
std::optional<gp::StopReason> archipelago_stop(const GpParams& gp, const std::vector<IslandReport>& reports,
                                               const std::vector<ArchipelagoRow>& history);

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
