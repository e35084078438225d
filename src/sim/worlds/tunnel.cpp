#include "sim/worlds/tunnel.h"

#include "sim/rest_pose.h"
#include "sim/worlds/builders.h"
#include "sim/worlds/walls.h"

namespace snakebot::sim::worlds {

TunnelGeometry tunnel_geometry(const WorldParams& w, const BodyParams& snake) {
  const double d = 2 * snake.radius;
  const Vec3 c = rest_footprint(snake).com;
  const double half_width = w.tunnel_width_diameters * d / 2, half_length = w.tunnel_length_bodies * snake.length() / 2;
  return {c[0] - half_width,
          c[0] + half_width,
          c[1] - half_length,
          c[1] + half_length,
          w.tunnel_height_diameters * d,
          w.wall_thickness_diameters * d};
}

WorldLayout tunnel(const WorldParams& w, const BodyParams& snake) {
  const TunnelGeometry g = tunnel_geometry(w, snake);
  WorldLayout layout;
  layout.obstacles = {wall(g.x_min - g.thickness, g.x_min, g.y_min, g.y_max, g.height),
                      wall(g.x_max, g.x_max + g.thickness, g.y_min, g.y_max, g.height)};
  return layout;
}

}  // namespace snakebot::sim::worlds
