#pragma once
// The flags of `snakebot evolve --islands` (docs/CLUSTER.md). Built only with MPI (SNAKEBOT_WITH_MPI).
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "cluster/island_settings.h"

namespace snakebot::cli {

struct IslandOptions {
  bool enabled = false;
  cluster::IslandSettings settings;  // its topology set from `topology` by chosen_settings()
  std::string topology = "ring";
  CLI::App* command = nullptr;

  void add_to(CLI::App& command);
  cluster::IslandSettings chosen_settings() const;
  std::vector<std::string> settings_given() const;  // --migration-interval, --migrants, --topology, as given
};

}  // namespace snakebot::cli
