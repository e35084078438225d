#include "sim/worlds/layout.h"

#include <algorithm>
#include <stdexcept>

#include "sim/worlds/builders.h"

namespace snakebot::sim {

const std::vector<WorldKind>& obstacle_worlds() {
  static const std::vector<WorldKind> worlds = {WorldKind::Boxes, WorldKind::Burial, WorldKind::Rugged, WorldKind::Pen};
  return worlds;
}

bool is_obstacle_world(WorldKind world) {
  return std::find(obstacle_worlds().begin(), obstacle_worlds().end(), world) != obstacle_worlds().end();
}

WorldLayout build_world_layout(const Config& config) {
  switch (config.world.name) {
    case WorldKind::Flat: return {};
    case WorldKind::Boxes: return worlds::boxes(config);
    case WorldKind::Burial: return worlds::burial(config);
    case WorldKind::Rugged: return worlds::rugged(config);
    case WorldKind::Pen: return worlds::pen(config);
    case WorldKind::Tunnel: return worlds::tunnel(config);
  }
  throw std::logic_error("build_world_layout: a world without a builder");
}

}  // namespace snakebot::sim
