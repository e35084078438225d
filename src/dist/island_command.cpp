#include "dist/island_command.h"

#include <fmt/format.h>

#include <cstdlib>

#include "core/error.h"
#include "dist/archipelago.h"
#include "dist/mpi_collectives.h"
#include "gp/seed_genomes.h"

namespace snakebot::dist {
namespace {

constexpr const char* kSettingFlags[] = {"--migration-interval", "--migrants", "--topology"};

void run(const IslandOptions& islands, const EvolveRun& run) {
  const IslandRun how{run.threads, run.quiet};
  if (!run.resume.empty()) {
    for (const char* flag : kSettingFlags)
      if (islands.command->count(flag) > 0)
        throw UserError(fmt::format("--resume {}: {} cannot be combined with --resume (the run continues with the "
                                    "island settings saved in its archipelago.json)",
                                    run.resume, flag));
    resume_islands(run.resume, how);
    return;
  }
  IslandSettings settings = islands.settings;
  settings.topology = *topology_named(islands.topology);  // CLI::IsMember checked the name
  const Config config = run.new_config();
  if (settings.migrants >= config.gp.population)
    throw UserError(fmt::format("--migrants {}: must be below gp.population ({})", settings.migrants,
                                config.gp.population));
  std::vector<gp::Genome> seeds;
  if (!run.seed_genomes.empty()) seeds = gp::load_seed_genomes(run.seed_genomes, config.gp);
  evolve_islands(config, settings, std::move(seeds), run.out, how);
}

}  // namespace

void IslandOptions::add_to(CLI::App& cmd) {
  command = &cmd;
  cmd.add_flag("--islands", enabled,
               "One population per MPI rank with migration between them (mpirun -np K; docs/CLUSTER.md)");
  cmd.add_option("--migration-interval", settings.migration_interval,
                 "With --islands: migrate every M generations (default 5)")
      ->check(CLI::PositiveNumber);
  cmd.add_option("--migrants", settings.migrants,
                 "With --islands: each island sends its best N genomes to each neighbour (default 2)")
      ->check(CLI::NonNegativeNumber);
  cmd.add_option("--topology", topology, "With --islands: who receives an island's migrants: ring or all (default ring)")
      ->check(CLI::IsMember({"ring", "all"}));
  for (const char* flag : kSettingFlags) cmd.get_option(flag)->needs(cmd.get_option("--islands"));
}

void run_islands_command(const IslandOptions& islands, const EvolveRun& evolve) {
  std::string error;
  int rank = 0;
  {
    const MpiSession mpi;
    rank = mpi.rank();
    try {
      run(islands, evolve);
    } catch (const UserError& e) {
      error = e.what();
    }
  }
  if (error.empty()) return;
  if (rank == 0) throw UserError(error);
  std::exit(2);
}

}  // namespace snakebot::dist
