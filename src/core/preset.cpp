#include "core/preset.h"

#include <fmt/format.h>

#include <toml++/toml.h>
#include <sstream>
#include <utility>

#include "core/error.h"
#include "preset_forward_toml.h"
#include "preset_head_toml.h"
#include "preset_sidewinding_toml.h"
#include "preset_tunnel_toml.h"

namespace snakebot {
namespace {

// To add a preset: configs/presets/NAME.toml, an embed_text line in CMakeLists.txt, an entry here.
const std::vector<std::pair<std::string, const char*>>& presets() {
  static const std::vector<std::pair<std::string, const char*>> all = {
      {"sidewinding", embedded::preset_sidewinding_toml},
      {"forward", embedded::preset_forward_toml},
      {"tunnel", embedded::preset_tunnel_toml},
      {"head", embedded::preset_head_toml},
  };
  return all;
}

}  // namespace

std::vector<std::string> preset_overrides(const std::string& name) {
  const char* text = nullptr;
  std::vector<std::string> names;
  for (const auto& [n, t] : presets()) {
    names.push_back(n);
    if (n == name) text = t;
  }
  if (text == nullptr)
    throw UserError(fmt::format("--preset {}: unknown preset (known: {})", name, fmt::join(names, ", ")));
  // A preset is our own file, checked by the tests, so a parse error here is a bug, not a user error.
  const toml::table table = toml::parse(text, "presets/" + name + ".toml");
  std::vector<std::string> overrides;
  for (const auto& [section, node] : table) {
    const toml::table* keys = node.as_table();
    if (keys == nullptr) throw std::logic_error(fmt::format("preset {}: {} is not a [section]", name, section.str()));
    for (const auto& [key, value] : *keys) {
      std::ostringstream text_value;  // TOML text of the value, which load_config parses back exactly
      value.visit([&](const auto& v) { text_value << v; });
      overrides.push_back(fmt::format("{}.{}={}", section.str(), key.str(), text_value.str()));
    }
  }
  return overrides;
}

}  // namespace snakebot
