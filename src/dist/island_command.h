#pragma once
// `snakebot evolve --islands`: the flags of the island model and the entry point cmd_evolve.cpp hands the
// run to. Built only with MPI (CMakeLists.txt, SNAKEBOT_WITH_MPI).
#include <CLI/CLI.hpp>
#include <functional>
#include <string>

#include "core/config.h"
#include "dist/island_settings.h"

namespace snakebot::dist {

struct IslandOptions {
  bool enabled = false;
  IslandSettings settings;
  std::string topology = "ring";
  CLI::App* command = nullptr;

  void add_to(CLI::App& command);
};

// What `evolve` knows of the run besides the island flags; `new_config` is called for a new run only.
struct EvolveRun {
  std::string resume;
  std::string out;
  std::string seed_genomes;
  int threads = 1;
  bool quiet = false;
  std::function<Config()> new_config;
};

// Initializes MPI, runs (or resumes) this rank's island, finalizes MPI. A snakebot::UserError comes out of
// rank 0 only; the other ranks exit with status 2 after it, so the message is printed once.
void run_islands_command(const IslandOptions& islands, const EvolveRun& run);

}  // namespace snakebot::dist
