#include "cluster/farm_command.h"

#include <fmt/format.h>

#include <cstdio>
#include <optional>

#include "cluster/mpi_collectives.h"
#include "core/error.h"

namespace snakebot::cluster {

int run_farmed(const FarmedCommand& command) {
  std::optional<UserError> error;
  int status = 0;
  {
    const MpiSession mpi;
    if (mpi.rank() != 0) {
      serve_trials(command.threads);
      return 0;  // after MPI_Finalize, which the session's end calls
    }
    try {
      TrialFarm farm(command.own_threads);
      if (farm.slots() == 0) throw UserError("--rank0-threads 0 with one rank: no rank would run the trials");
      status = command.lead(farm);
      if (!command.quiet) fmt::print(stderr, "{}\n", farm.account().line(farm.ranks(), farm.slots()));
    } catch (const UserError& e) {
      error = e;  // the farm's end has told the other ranks to stop
    } catch (const std::exception& e) {
      fmt::print(stderr, "snakebot: internal error on rank 0: {}; aborting the job\n", e.what());
      std::fflush(stderr);
      abort_job(1);
    }
  }
  if (error) throw *error;
  return status;
}

}  // namespace snakebot::cluster
