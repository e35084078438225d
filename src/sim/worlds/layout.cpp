#include "sim/worlds/layout.h"

#include <stdexcept>

#include "sim/worlds/builders.h"

namespace snakebot::sim {

const std::vector<std::string>& obstacle_worlds() {
  static const std::vector<std::string> worlds = {"boxes", "burial", "rugged", "pen"};
  return worlds;
}

WorldLayout build_world_layout(const Config& config) {
  const std::string& name = config.world.name;
  if (name == "flat") return {};
  if (name == "boxes") return worlds::boxes(config);
  if (name == "burial") return worlds::burial(config);
  if (name == "rugged") return worlds::rugged(config);
  if (name == "pen") return worlds::pen(config);
  if (name == "tunnel") return worlds::tunnel(config);
  // The config loader admits only the names above.
  throw std::logic_error("build_world_layout: unknown world " + name);
}

}  // namespace snakebot::sim
