#ifdef SNAKEBOT_WITH_MPI
#include "cli/island_options.h"

namespace snakebot::cli {
namespace {

constexpr const char* kSettingFlags[] = {"--migration-interval", "--migrants", "--topology"};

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
  cmd.add_option("--topology", topology,
                 "With --islands: who receives an island's migrants: ring or all (default ring)")
      ->check(CLI::IsMember({"ring", "all"}));
  for (const char* flag : kSettingFlags) cmd.get_option(flag)->needs(cmd.get_option("--islands"));
}

cluster::IslandSettings IslandOptions::chosen_settings() const {
  cluster::IslandSettings s = settings;
  s.topology = *cluster::topology_named(topology);  // CLI::IsMember checked the name
  return s;
}

std::vector<std::string> IslandOptions::settings_given() const {
  std::vector<std::string> given;
  for (const char* flag : kSettingFlags)
    if (command->count(flag) > 0) given.emplace_back(flag);
  return given;
}

}  // namespace snakebot::cli
#endif
