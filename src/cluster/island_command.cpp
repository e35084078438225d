#include "cluster/island_command.h"

#include <fmt/format.h>

#include <cstdlib>

#include "cluster/archipelago.h"
#include "cluster/mpi_collectives.h"
#include "core/error.h"
#include "gp/seed_genomes.h"

namespace snakebot::cluster {
namespace {

void run(const IslandCommand& command) {
  const IslandRun how{command.threads, command.quiet};
  if (!command.resume.empty()) {
    if (!command.settings_given.empty())
      throw UserError(
          fmt::format("--resume {}: {} cannot be combined with --resume (the run continues with the "
                      "island settings saved in its archipelago.json)",
                      command.resume, command.settings_given.front()));
    resume_islands(command.resume, how);
    return;
  }
  const Config config = command.new_config();
  if (command.settings.migrants >= config.gp.population)
    throw UserError(fmt::format("--migrants {}: must be below gp.population ({})", command.settings.migrants,
                                config.gp.population));
  std::vector<gp::Genome> seeds;
  if (!command.seed_genomes.empty()) seeds = gp::load_seed_genomes(command.seed_genomes, config.gp);
  evolve_islands(config, command.settings, std::move(seeds), command.out, how);
}

}  // namespace

void run_islands_command(const IslandCommand& command) {
  std::string error;
  int rank = 0;
  {
    const MpiSession mpi;
    rank = mpi.rank();
    try {
      run(command);
    } catch (const UserError& e) {
      error = e.what();
    }
  }
  if (error.empty()) return;
  if (rank == 0) throw UserError(error);
  std::exit(2);
}

}  // namespace snakebot::cluster
