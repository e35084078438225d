#pragma once
// Obstacles are boxes: what a world is built from (sim/worlds/layout.h) and what a replay draws.
#include <array>

namespace snakebot::sim {

using Vec3 = std::array<double, 3>;
using Quat = std::array<double, 4>;  // ODE order: w, x, y, z

// One box: full edge lengths `size`, centred at `position`. A static box is fixed to the world (a geom
// without a body); a dynamic one is a rigid body of `mass` pushed around by the snake and the other boxes.
struct Obstacle {
  Vec3 size{};
  Vec3 position{};
  Quat orientation{1, 0, 0, 0};
  bool dynamic = false;
  double mass = 0;  // kg; 0 for static boxes
  bool operator==(const Obstacle&) const = default;
};

// Where a dynamic box is at one frame.
struct ObstaclePose {
  Vec3 position{};
  Quat orientation{1, 0, 0, 0};
  bool operator==(const ObstaclePose&) const = default;
};

}  // namespace snakebot::sim
