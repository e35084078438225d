#pragma once
// Static upright walls (pen, tunnel) and the rotation helper the worlds share.
#include <cmath>

#include "sim/obstacle.h"

namespace snakebot::sim::worlds {

// A static box standing on the ground, its footprint [x0, x1] x [y0, y1], `height` high.
inline Obstacle wall(double x0, double x1, double y0, double y1, double height) {
  Obstacle o;
  o.size = {x1 - x0, y1 - y0, height};
  o.position = {(x0 + x1) / 2, (y0 + y1) / 2, height / 2};
  return o;
}

// A rotation by `angle` radians about the vertical axis.
inline Quat yaw(double angle) { return {std::cos(angle / 2), 0, 0, std::sin(angle / 2)}; }

}  // namespace snakebot::sim::worlds
