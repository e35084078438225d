#pragma once
// The options every simulating command shares: --config FILE (repeatable) and --set section.key=value.
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "core/config.h"

namespace snakebot::cli {

struct ConfigOptions {
  std::vector<std::string> files;
  std::vector<std::string> overrides;

  void add_to(CLI::App& command);
  Config load() const { return load_config(files, overrides); }
};

}  // namespace snakebot::cli
