#pragma once
// The flags that pick what a trial runs in and for (docs/WORLDS.md, docs/TASKS.md): --world NAME,
// --damage LIST, --task NAME. Each sets one config string (world.name, damage.spec, fitness.task) after
// --config and --set, and names itself in errors. On eval, replay, evolve and experiment.
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "core/config.h"

namespace snakebot::cli {

struct ScenarioOptions {
  std::string world, damage, task;
  bool damage_given = false;  // --damage "" (no damage) differs from no --damage at all

  void add_to(CLI::App& command);
  std::vector<FlagValue> values() const;
};

}  // namespace snakebot::cli
