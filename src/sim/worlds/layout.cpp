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

WorldLayout build_world_layout(const WorldParams& world, const BodyParams& body) {
  switch (world.name) {
    case WorldKind::Flat: return {};
    case WorldKind::Boxes: return worlds::boxes(world, body);
    case WorldKind::Burial: return worlds::burial(world, body);
    case WorldKind::Rugged: return worlds::rugged(world, body);
    case WorldKind::Pen: return worlds::pen(world, body);
    case WorldKind::Tunnel: return worlds::tunnel(world, body);
  }
  throw std::logic_error("build_world_layout: a world without a builder");
}

}  // namespace snakebot::sim
