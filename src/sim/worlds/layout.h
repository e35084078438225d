#pragma once
// The worlds of seed Section 3 (docs/WORLDS.md): the obstacles around the body's rest pose, built from the
// world section and sized to the body. The same world section (including world.seed) builds the same list,
// box for box.
#include <vector>

#include "core/config.h"
#include "sim/obstacle.h"

namespace snakebot::sim {

struct WorldLayout {
  std::vector<Obstacle> obstacles;
  // > 0 when the world has dynamic boxes: they fall into place for this long, the body held still,
  // before the trial starts (sim::Scene).
  double settle_s = 0;
};

// The obstacle worlds of seed Section 3.2 (Figs. 8-11), in the paper's order: where robustness is measured
// and where the launch rule is judged on flat ground (tasks/evaluate.h). The one list of them.
const std::vector<WorldKind>& obstacle_worlds();
bool is_obstacle_world(WorldKind world);

// Dispatches on world.name; WorldKind::Flat is the ground alone.
WorldLayout build_world_layout(const WorldParams& world, const BodyParams& body);

}  // namespace snakebot::sim
