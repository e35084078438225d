#include "cli/config_options.h"

namespace snakebot::cli {

void ConfigOptions::add_to(CLI::App& command) {
  command.add_option("--config", files, "TOML file overriding the defaults (repeatable, applied in order)");
  command.add_option("--set", overrides, "Override one value: section.key=value (repeatable)");
}

}  // namespace snakebot::cli
