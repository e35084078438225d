#pragma once
// tunnel (seed Section 3.1, Fig. 6): two static walls parallel to the body's long axis (Y), three segment
// diameters apart, of finite length, centred on the body's start (so the centre of mass leaves it after
// half its length of travel, forwards or backwards alike). The tunnel task reads the same geometry.
#include "core/config.h"

namespace snakebot::sim::worlds {

struct TunnelGeometry {
  double x_min, x_max;  // the inner faces of the walls: the clear width between them
  double y_min, y_max;  // the walls' extent along the long axis
  double height, thickness;
};

TunnelGeometry tunnel_geometry(const WorldParams& world, const BodyParams& snake);

}  // namespace snakebot::sim::worlds
