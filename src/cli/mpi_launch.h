#pragma once
// Whether this process is one rank of an `mpirun` job, read from the environment the launcher sets, so that
// the CLI can tell before initializing MPI (which a plain `snakebot evolve` never does): the launched ranks
// of a farmed command (cluster/farm_command.h), and which of them prints an error that every rank finds.
#include <optional>

namespace snakebot::cli {

// The job's size and this process's rank, from Open MPI's OMPI_COMM_WORLD_SIZE / _RANK (or PMI_SIZE /
// PMI_RANK of PMI launchers such as Slurm's srun); empty when not launched as a rank.
struct MpiLaunch {
  int size = 1;
  int rank = 0;
};
std::optional<MpiLaunch> mpi_launch();

// A rank other than 0 of such a job: it keeps quiet about errors that rank 0 reports too.
bool secondary_rank();

}  // namespace snakebot::cli
