#pragma once
// Named experiment settings (`evolve --preset NAME`, and the configuration of each evolving `snakebot
// experiment`): TOML files configs/presets/NAME.toml compiled into the binary (CMakeLists.txt embed_text). A preset is
// applied as --set overrides ahead of the user's own, so the order of precedence is: defaults < preset < --set.
#include <string>
#include <vector>

namespace snakebot {

// The preset's values as "section.key=value" overrides for load_config. Throws snakebot::UserError naming
// the known presets for an unknown name.
std::vector<std::string> preset_overrides(const std::string& name);

}  // namespace snakebot
