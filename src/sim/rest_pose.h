#pragma once
// Where the body lies before the trial, the same in every engine: the spheres of seed Table 2 straight
// along +Y from the origin, segment i centred at (0, 2 R i, R), resting on the ground. The worlds are built
// around this box (sim/worlds/), and both engines build the body here (sim/ode/, sim/mujoco/).
#include "core/config.h"
#include "sim/obstacle.h"

namespace snakebot::sim {

struct RestFootprint {
  double x_min, x_max, y_min, y_max, top;  // the bounding box of the spheres (bottom: the ground)
  Vec3 com;
};

inline RestFootprint rest_footprint(const BodyParams& b) {
  const double r = b.radius;
  return {-r, r, -r, (2 * b.segments - 1) * r, 2 * r, {0, (b.segments - 1) * r, r}};
}

// The centre of segment i at rest.
inline Vec3 rest_position(const BodyParams& b, int i) { return {0, 2 * b.radius * i, b.radius}; }

}  // namespace snakebot::sim
