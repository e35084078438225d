#pragma once
// `snakebot evolve --islands`: the entry point cmd_evolve.cpp hands the run to (its flags are in
// cli/island_options.h). Built only with MPI (CMakeLists.txt, SNAKEBOT_WITH_MPI).
#include <functional>
#include <string>
#include <vector>

#include "cluster/island_settings.h"
#include "core/config.h"

namespace snakebot::cluster {

// What `evolve --islands` was asked for; `new_config` is called for a new run only.
struct IslandCommand {
  IslandSettings settings;                  // of a new run; a resumed one keeps those of its archipelago.json
  std::vector<std::string> settings_given;  // the island setting flags given, refused with --resume
  std::string resume;
  std::string out;
  std::string seed_genomes;
  int threads = 1;
  bool quiet = false;
  std::function<Config()> new_config;
};

// Initializes MPI, runs (or resumes) this rank's island, finalizes MPI. A snakebot::UserError comes out of
// rank 0 only; the other ranks exit with status 2 after it, so the message is printed once.
void run_islands_command(const IslandCommand& command);

}  // namespace snakebot::cluster
